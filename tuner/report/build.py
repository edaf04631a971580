"""`tuner report`: build reports/<name>/ from the gathered inputs (its command line:
`tuner.report.command`).

The report is written into a temporary directory beside reports/<name>/ and
swapped in at the end, so a build that fails leaves the previous report as it
was. For the paper's profiles the report is the paper reproduction (its claims,
Tables 4-8, Figs. 7-10); for an engineer's own profiles it leads with the timing
sheet and QL-B against the baseline; a mixed experiment gets both, each for its
profiles. On a SUMO-network site it is `tuner.report.network_site`'s.
"""

from __future__ import annotations

import shutil
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from tuner.controllers import registry
from tuner.experiment.file import Experiment
from tuner.paths import shown
from tuner.report import (
    claims,
    cv,
    engineer,
    figures,
    league,
    paper,
)
from tuner.report import paper_values as pv
from tuner.report.csvfile import write_csv
from tuner.report.inputs import Inputs, gather, profile_of
from tuner.report.intersection.calibration import calibration
from tuner.report.intersection.scenario_1_1 import scenario_1_1, scenario_1_1_section
from tuner.report.intersection.simulator import simulator
from tuner.report.markdown import Figure
from tuner.report.network_site import build as site_report
from tuner.report.plots import cv as cv_plots
from tuner.report.tables.comparison import comparison, max_outs_table, scenario_table, table8
from tuner.report.tables.cv import errors_vs_penetration, sweep_table, table3
from tuner.report.tables.tuning import table4, timing_sheet, tuned_vs_paper

# Writes a table as CSV in the report directory (when it has rows) and returns it.
Save = Callable[[pd.DataFrame, str], pd.DataFrame]


@dataclass
class Notes:
    """What the report could not show, and why; printed in report.md."""

    skipped: list[str] = field(default_factory=list)

    def add(self, text: str) -> None:
        if text not in self.skipped:
            self.skipped.append(text)


def build_report(experiment: Experiment, storage: str | None = None) -> Path:
    """Write reports/<name>/ and return the path of report.md.

    InputError (exit 2) when no study is tuned yet or the robustness stage has
    not run; everything else that is missing is skipped and listed in the report.
    """
    if experiment.intersection.own_demand:  # no profiles: the network site's report
        inputs = None
    else:
        inputs = gather(experiment, storage)
    final = Path(experiment.report_dir)
    final.parent.mkdir(parents=True, exist_ok=True)
    work = final.parent / f".{final.name}.building"
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir()
    try:
        if inputs is None:
            site_report.write(experiment, storage, work)
        else:
            write(inputs, work)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    old = final.parent / f".{final.name}.old"
    shutil.rmtree(old, ignore_errors=True)
    if final.exists():
        final.rename(old)
    work.rename(final)
    shutil.rmtree(old, ignore_errors=True)
    return final / "report.md"


@dataclass(frozen=True)
class PaperTables:
    """The paper reproduction's tables, for the profiles with paper values."""

    table4: pd.DataFrame
    vs_paper: pd.DataFrame
    scenarios: dict[str, pd.DataFrame]  # arrivals -> Table 5 or 6 (only those with results)
    table8: pd.DataFrame
    max_outs: pd.DataFrame


@dataclass(frozen=True)
class OwnTables:
    """The engineer's tables, for the profiles without paper values."""

    sheet: pd.DataFrame
    table4: pd.DataFrame
    vs_reference: pd.DataFrame
    comparison: pd.DataFrame


@dataclass(frozen=True)
class CvTables:
    """The connected-vehicle section's tables and the estimator experiment's figure."""

    table3: pd.DataFrame | None
    errors: pd.DataFrame | None
    figure: Figure | None
    sweep: pd.DataFrame


def _saver(out: Path) -> Save:
    """A function writing a table to `out` as CSV (when it has rows) and returning it."""

    def save(table: pd.DataFrame, name: str) -> pd.DataFrame:
        if not table.empty:
            write_csv(table, out / name)
        return table

    return save


def _paper_tables(inputs: Inputs, save: Save, notes: Notes) -> PaperTables:
    profiles, source = inputs.paper_profiles, inputs.source
    results = inputs.results[inputs.results["profile"].isin(profiles)]
    studies = [s for s in inputs.experiment.studies if profile_of(s).name in profiles]
    by_name = {d.study.name: d for d in inputs.studies}
    scenario_tables: dict[str, pd.DataFrame] = {}
    for arrivals in pv.ARRIVAL_TYPES:
        number, name = paper.ARRIVAL_TABLES[arrivals]
        table = save(scenario_table(results, arrivals, source), f"{name}.csv")
        if table.empty:
            notes.add(f"{number}: no {arrivals}-arrival results.")
        else:
            scenario_tables[arrivals] = table
    return PaperTables(
        save(table4(studies, by_name, results), "table4_optimum.csv"),
        save(tuned_vs_paper(results), "table4_tuned_vs_paper.csv"),
        scenario_tables,
        save(table8(results, source), "table8_average.csv"),
        save(max_outs_table(results, source), "max_outs.csv"),
    )


def _own_tables(inputs: Inputs, save: Save) -> OwnTables:
    experiment, profiles = inputs.experiment, inputs.own_profiles
    results = inputs.results[inputs.results["profile"].isin(profiles)]
    studies = [s for s in experiment.studies if profile_of(s).name in profiles]
    by_name = {d.study.name: d for d in inputs.studies}
    t4 = table4(studies, by_name, results)
    if len(t4):
        t4["source"] = t4["source"].replace({"paper": "reference"})
    return OwnTables(
        save(
            timing_sheet(studies, by_name, experiment.template.timing),
            "timing_sheet.csv",
        ),
        save(t4, "tuning.csv"),
        save(tuned_vs_paper(results), "tuned_vs_reference.csv"),
        save(comparison(results, inputs.source), "controllers.csv"),
    )


def _cv_tables(inputs: Inputs, save: Save, out: Path, notes: Notes) -> CvTables:
    experiment, est = inputs.experiment, inputs.estimation
    t3 = errors = figure = None
    if est is not None and est.table3 is not None:
        t3 = save(table3(est.table3), "table3_estimators.csv")
    if est is not None and est.errors is not None:
        errors = save(errors_vs_penetration(est.errors), "estimation_errors_vs_p.csv")
    if est is not None and est.cycles is not None and est.errors is not None:
        path = cv_plots.estimation(est.cycles, est.errors, out / "estimation.png")
        figure = Figure(path.name, figures.CAPTIONS["estimation"])
    sweep = save(sweep_table(inputs.results, inputs.sweep, inputs.source), "penetration_sweep.csv")
    if sweep.empty and experiment.robustness.penetration_rates and inputs.sweep_scenarios:
        notes.add(
            "Penetration sweep: no sweep runs stored; run `tuner robustness "
            f"{shown(experiment.path)}` to add them."
        )
    return CvTables(t3, errors, figure, sweep)


def write(inputs: Inputs, out: Path) -> Path:
    """Every table, figure and report.md of the report into `out`."""
    notes = Notes(list(inputs.notes))
    save = _saver(out)
    theirs = _paper_tables(inputs, save, notes) if inputs.paper_profiles else None
    mine = _own_tables(inputs, save) if inputs.own_profiles else None
    cvt = _cv_tables(inputs, save, out, notes)
    peers = _league(inputs, save, out) if league.wanted(inputs.results) else ""
    drawn = figures.draw(inputs, theirs.scenarios if theirs else {}, cvt.sweep, out, notes)
    csv_files = sorted(p.name for p in out.glob("*.csv"))
    text = (
        "\n\n".join(
            s.strip()
            for s in _sections(inputs, theirs, mine, cvt, drawn, csv_files, notes, peers)
            if s
        )
        + "\n"
    )
    path = out / "report.md"
    path.write_text(text, encoding="utf-8")
    return path


def _league(inputs: Inputs, save: Save, out: Path) -> str:
    """The league section, its tables (CSV) and its figure."""
    table = save(league.table(inputs.results, inputs.source), "league.csv")
    if table.empty:
        return ""
    ranking = save(league.standings(table), "league_standings.csv")
    return league.section(table, ranking, league.figure(table, out))


def _sections(
    inputs: Inputs,
    theirs: PaperTables | None,
    mine: OwnTables | None,
    cvt: CvTables,
    drawn: dict[str, list[Figure]],
    csv_files: list[str],
    notes: Notes,
    peers: str,
) -> list[str]:
    """report.md's sections in order: the paper's summary or the engineer's lead, the
    league of controllers, the intersection, the paper's tables, connected vehicles,
    figures, notes."""
    experiment, source = inputs.experiment, inputs.source
    sections: list[str] = []
    if theirs:
        evidence = claims.Evidence(
            theirs.scenarios,
            theirs.table8,
            theirs.table4,
            theirs.vs_paper,
            theirs.max_outs,
            figures.minor_queue_peaks_m(inputs.figure_runs),
            inputs.paper_optimum,
            cvt.table3,
            cvt.sweep,
        )
        found = claims.check(evidence, estimation=inputs.estimation is not None)
        sections += [
            paper.header(inputs, csv_files),
            paper.summary(experiment, theirs.scenarios, found),
        ]
    if mine:
        if not theirs:
            sections.append(engineer.header(inputs, csv_files))
        sections += [
            engineer.summary(experiment, mine.comparison, mixed=bool(theirs)),
            engineer.timing_sheet(inputs, mine.sheet, mine.table4, mine.vs_reference),
            engineer.comparison(mine.comparison, source) if len(mine.comparison) else "",
        ]
    sections.append(peers)
    sections += [
        simulator(inputs, paper=bool(theirs)),
        calibration(
            experiment.template,
            experiment.intersection_file,
            inputs.scores,
            paper=bool(theirs),
            area_scores=inputs.area_scores,
        ),
    ]
    if theirs:
        sections.append(paper.table4(inputs, theirs.table4, theirs.vs_paper))
        sections += [paper.scenarios(a, t, source) for a, t in theirs.scenarios.items()]
        sections += [
            paper.table8(theirs.table8) if not theirs.table8.empty else "",
            paper.max_outs(theirs.max_outs) if not theirs.max_outs.empty else "",
            _scenario_1_1(inputs),
        ]
    if theirs or inputs.estimation is not None or experiment.robustness.penetration_rates:
        sections.append(
            cv.section(
                inputs,
                cvt.table3,
                cvt.errors,
                cvt.figure,
                cvt.sweep,
                next(iter(drawn["sweep"]), None),
            )
        )
    sections.append(figures.section(drawn, paper=bool(theirs)))
    sections.append(_notes(experiment, notes, with_paper=bool(theirs)))
    return sections


def _scenario_1_1(inputs: Inputs) -> str:
    """Scenario 1-1 explained, when the experiment has the paper's profile 1."""
    experiment = inputs.experiment
    profile = experiment.profile("profile1")
    paper_typical = inputs.paper_optimum.get("profile1", {}).get(registry.BASELINE)
    if profile is None or not paper_typical:
        return ""
    table = scenario_1_1(inputs.results, inputs.source, inputs.cycles_1_1)
    return scenario_1_1_section(
        table,
        inputs.saturation_flow_veh_h,
        profile,
        experiment.template.timing,
        experiment.robustness.perturbation,
        paper_typical,
    )


def _notes(experiment: Experiment, notes: Notes, with_paper: bool) -> str:
    lines = ["## Not in this report", ""]
    if with_paper:
        lines += paper.absent_profiles(experiment)
    lines += [f"- {text}" for text in notes.skipped]
    if len(lines) == 2:
        lines.append("- Nothing: every table and figure above is complete.")
    if with_paper:
        lines += ["", paper.errata()]
    return "\n".join(lines)
