"""The report's figures: the data each one draws, and every call to tuner.report.plots.

`draw` writes every PNG into the report directory and returns them with their
captions by section; `section` is the markdown that shows them.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Protocol

import pandas as pd

from tuner.controllers import registry
from tuner.report import markdown as md
from tuner.report import paper_values as pv
from tuner.report.inputs import Inputs, ScenarioRuns, StudyData
from tuner.report.labels import CONTROLLER_NAMES, PARAMS, SHORT
from tuner.report.markdown import Figure
from tuner.report.plots import cv as cv_plots
from tuner.report.plots import paper as paper_plots
from tuner.report.plots import tuning as tuning_plots
from tuner.report.tables.comparison import demand_label
from tuner.report.tables.tuning import grid_simulations
from tuner.simulation.measures import TIME_SERIES_BIN_S, Cycle
from tuner.simulation.outcome import Evaluation

CAPTIONS = {
    "series": (
        "{fig}delay, queue and stops over time on the major and minor street, {where}, "
        "{arrivals} arrivals, both controllers. Each point pools {n} "
        "held-out seed{plural} ({seeds}): delay and stops per vehicle arriving in that 5-minute "
        "bin (a gap: no vehicle reached the approach), and the queue's time average over the "
        "bin, averaged over the seeds."
    ),
    "greens": (
        "{fig}green time of each street and cycle length by cycle, {where}, {arrivals} "
        "arrivals, one run: the first held-out seed, {seed}. Dashed: the max green in force "
        "(fixed for typical control, set each cycle from the queues for QL-B); crosses: "
        "max-outs ({counts})."
    ),
    "convergence": (
        "Tuning: each trial's mean training delay against the simulations used so far, per "
        "study. Filled dots: complete trials; {pruning}; star: {reference}, enqueued as a "
        "trial; line: the best complete trial so far. The y axis is cut at the 90th percentile "
        "of the trials."
    ),
    "pruned": (
        "hollow grey: trials stopped by the Wilcoxon pruner{which} (their value is the mean "
        "over the seeds they ran, shown but never taken as best)"
    ),
    "unpruned": 'no trial pruned (pruner "none": every trial ran every training seed)',
    "grid": (
        " A full grid over the same stepped search space on the same training seeds would "
        "cost: {costs} simulations."
    ),
    "landscape": (
        "Parameter landscape of {study}: every trial in parameter space, coloured by mean "
        "training delay (s/veh; colours saturate at the 90th percentile); hollow grey: pruned "
        "trials; star: the tuned optimum{reference}."
    ),
    "estimation": (
        "The estimator experiment (the paper's Figs. 3-4 and the errors against p), from "
        "`tuner estimation`: top, the true end-of-red queue and each estimator cycle by cycle at "
        "p = 0.5 for each rho (first seed); bottom, each estimator's RMSE relative to the true "
        "mean queue against the penetration rate p, one line per rho."
    ),
    "sweep": (
        "QL-B's delay improvement over typical actuated control when its end-of-red queues are "
        "estimated ({estimator}) from connected vehicles at penetration rate p, one line per "
        "scenario and arrival type, {n} paired seeds each; error bars: the 95 % CI of the mean "
        "paired difference as a % of typical's mean delay. Dashed level and star at the right: "
        "QL-B from true queues (the paper's assumption) on the same seeds."
    ),
    "compare": (
        "Our % improvement of QL-B over typical control against the paper's (Tables 5 and 6), "
        "one point per scenario and measure (scenario 1-1, the paper's largest, ringed). On "
        "the dashed line we agree with the paper; above it QL-B does better here than there."
    ),
}
TITLES = {
    "series": "Performance over time",
    "greens": "Green times and cycle lengths",
    "tuning": "Tuning: simulations used and the parameter landscape",
    "compare": "Ours against the paper",
}
PAPER_TITLES = {"series": " (paper's Figs. 7-8)", "greens": " (paper's Figs. 9-10)"}
REFERENCES = {
    "paper": ("the paper's Table 4 optimum", "the paper's Table 4 values", "paper's Table 4"),
    "own": (
        "the profile's reference parameters ([paper_optimum])",
        "the profile's reference parameters",
        "reference parameters",
    ),
}


class Notes(Protocol):
    """Where a figure that cannot be drawn is said (tuner.report.build.Notes)."""

    def add(self, text: str) -> None: ...


# --------------------------------------------------------------------------- figure data


def complete_cycles(run: Evaluation) -> list[Cycle]:
    """The complete cycles of one run, in order."""
    return [c for c in run.cycles if c.complete]


def mean_time_series(runs: Mapping[str, Sequence[Evaluation]], bin_s: float) -> pd.DataFrame:
    """Per controller, street and bin, over the seeds: delay and stops per vehicle
    pooled over the vehicles of every seed (a seed's bin weighs by its vehicles;
    NaN when no seed has a vehicle in the bin), and the plain mean of the queue
    (each seed's queue is already a time average over the bin). `runs`:
    controller -> that controller's runs."""
    frames = []
    for controller, dicts in runs.items():
        for run in dicts:
            df = pd.DataFrame([dataclasses.asdict(b) for b in run.time_series])
            df["controller"] = controller
            frames.append(df)
    if not frames:
        return pd.DataFrame()
    df = pd.concat(frames, ignore_index=True)
    for measure in ("delay_s", "stops"):
        df[f"{measure}_total"] = df[measure] * df["vehicles"]
    keys = ["controller", "street", "begin_s"]
    out = (
        df.groupby(keys, sort=True)
        .agg(
            delay_total=("delay_s_total", "sum"),
            stops_total=("stops_total", "sum"),
            vehicles=("vehicles", "sum"),
            queue_m=("queue_m", "mean"),
            seeds=("queue_m", "size"),
        )
        .reset_index()
    )
    vehicles = out["vehicles"].where(out["vehicles"] > 0)
    out["delay_s"] = out["delay_total"] / vehicles
    out["stops"] = out["stops_total"] / vehicles
    out["bin_s"] = bin_s
    return out[[*keys, "bin_s", "delay_s", "queue_m", "stops", "vehicles", "seeds"]]


def minor_queue_peaks_m(figure_runs: Iterable[ScenarioRuns]) -> dict[str, float]:
    """Per paper figure scenario, the highest 5-minute mean minor-street queue under
    typical control (the paper reads it off its Figs. 7-8)."""
    peaks: dict[str, float] = {}
    for case in figure_runs:
        if case.paper_figures is None or not case.seeds:
            continue
        series = mean_time_series(case.runs, TIME_SERIES_BIN_S)
        baseline = series["controller"] == registry.BASELINE
        minor = series[baseline & (series["street"] == "minor")]
        if len(minor):
            peaks[case.label] = float(minor["queue_m"].max())
    return peaks


def sweep_lines(table: pd.DataFrame, short: str = "delay") -> pd.DataFrame:
    """The sweep figure's points: one line per scenario and arrival type."""
    lines = pd.DataFrame(
        {
            "line": table["scenario"] + ", " + table["arrivals"] + " arrivals",
            "penetration": table["penetration"],
            "improvement_pct": table[f"{short}_imp_pct"],
            "improvement_ci_low": table[f"{short}_imp_ci_low"],
            "improvement_ci_high": table[f"{short}_imp_ci_high"],
            "reference": table["estimator"] == "true",
        }
    )
    return lines.reset_index(drop=True)


def improvement_points(scenario_tables: Mapping[str, pd.DataFrame]) -> pd.DataFrame:
    """Our % improvement against the paper's, one point per scenario and measure."""
    points = []
    for arrivals, table in scenario_tables.items():
        for row in table.itertuples(index=False):
            for measure in pv.MEASURES:
                short = SHORT[measure]
                paper = getattr(row, f"paper_{short}_imp_pct")
                ours = getattr(row, f"{short}_imp_pct")
                if not (math.isnan(paper) or math.isnan(ours)):
                    points.append(
                        {
                            "arrivals": arrivals,
                            "measure": pv.MEASURE_LABELS[measure],
                            "scenario": row.scenario,
                            "paper_pct": paper,
                            "ours_pct": ours,
                            "highlight": row.paper_scenario == "1-1",
                        }
                    )
    return pd.DataFrame(points)


# --------------------------------------------------------------------------- drawing


def _scenario_figures(
    case: ScenarioRuns, out: Path, notes: Notes, figures: dict[str, list[Figure]]
) -> None:
    """Time series and green times of one scenario (the paper's Figs. 7-10 for its own)."""
    paper = case.paper_figures
    what = (
        f"Figs. {paper[0]} and {paper[1]} (scenario {case.label}, {case.arrivals} arrivals)"
        if paper
        else f"Figures of {case.profile} at base demand"
    )
    if case.scenario is None:
        notes.add(f"{what}: no {case.arrivals} results for this scenario in this experiment.")
        return
    if not case.seeds:
        notes.add(f"{what}: scenario {case.label} has no seed run by both controllers.")
        return
    seeds = list(case.seeds)
    names = (
        (f"fig{paper[0]}_series_{case.label}.png", f"fig{paper[1]}_greens_{case.label}.png")
        if paper
        else (f"series_{case.profile}.png", f"greens_{case.profile}.png")
    )
    fig = ("Fig. {0} (the paper's Fig. {0}): " if paper else "").format
    run = case.runs[registry.PAPER_CONTROLLERS[0]][0]  # a run's scales: its demand as simulated
    demand = demand_label(run.major_scale, run.minor_scale)
    where = (
        f"scenario {case.label} (demand {demand})" if paper else f"{case.profile} at base demand"
    )
    title = f"Scenario {case.label}" if paper else f"{case.profile}, base demand"
    plural = "s" if len(seeds) > 1 else ""
    paper_plots.time_series(
        mean_time_series(case.runs, TIME_SERIES_BIN_S),
        f"{title}, {case.arrivals} arrivals: mean of {len(seeds)} seed{plural} per 5-minute bin",
        out / names[0],
    )
    caption = CAPTIONS["series"].format(
        fig=fig(paper[0]) if paper else "",
        where=where,
        arrivals=case.arrivals,
        n=len(seeds),
        plural=plural,
        seeds=md.seed_range(seeds),
    )
    figures["series"].append(Figure(names[0], caption[0].upper() + caption[1:]))
    cycles = {c: complete_cycles(case.runs[c][0]) for c in registry.PAPER_CONTROLLERS}
    if not all(cycles.values()):
        notes.add(
            f"{f'Fig. {paper[1]}' if paper else what}: scenario {case.label} seed "
            f"{seeds[0]} has no complete cycle."
        )
        return
    paper_plots.green_times(
        cycles,
        f"{title}, {case.arrivals} arrivals, seed {seeds[0]}: green times and cycle lengths",
        out / names[1],
    )
    counts = ", ".join(
        f"{CONTROLLER_NAMES[c]} {sum(k.green('major').max_out for k in cycles[c])} major / "
        f"{sum(k.green('minor').max_out for k in cycles[c])} minor"
        for c in registry.PAPER_CONTROLLERS
    )
    where = f"scenario {case.label}" if paper else where
    caption = CAPTIONS["greens"].format(
        fig=fig(paper[1]) if paper else "",
        where=where,
        arrivals=case.arrivals,
        seed=seeds[0],
        counts=counts,
    )
    figures["greens"].append(Figure(names[1], caption[0].upper() + caption[1:]))


def _pruning(studies: Sequence[StudyData]) -> str:
    """The convergence caption's words for the pruner the studies used."""
    pruned = [d.study.name for d in studies if d.study.pruner == "wilcoxon"]
    if not pruned:
        return CAPTIONS["unpruned"]
    which = "" if len(pruned) == len(studies) else f" (in {', '.join(pruned)}; the others: none)"
    return CAPTIONS["pruned"].format(which=which)


def draw(
    inputs: Inputs,
    scenario_tables: Mapping[str, pd.DataFrame],
    sweep: pd.DataFrame,
    out: Path,
    notes: Notes,
) -> dict[str, list[Figure]]:
    """Draw every figure into `out`; return {section: [Figure, ...]} (section
    "sweep" for the connected-vehicle section). Figures that cannot be drawn are
    said in `notes`."""
    figures: dict[str, list[Figure]] = {k: [] for k in (*TITLES, "sweep")}
    for case in inputs.figure_runs:
        _scenario_figures(case, out, notes, figures)
    reference, values, legend = REFERENCES["paper" if inputs.paper_profiles else "own"]
    panels = [
        {
            "title": f"{d.study.name}: {d.simulations} simulations, "
            f"{int(d.trials['pruned'].sum())} of {len(d.trials)} trials pruned",
            "trials": d.trials,
        }
        for d in inputs.studies
    ]
    tuning_plots.convergence(panels, out / "tuning_convergence.png", reference=legend)
    costs = [
        f"{d.study.name} {grid_simulations(d.study):,}"
        for d in inputs.studies
        if grid_simulations(d.study) is not None
    ]
    caption = CAPTIONS["convergence"].format(reference=reference, pruning=_pruning(inputs.studies))
    if costs:
        caption += CAPTIONS["grid"].format(costs="; ".join(costs))
    figures["tuning"].append(Figure("tuning_convergence.png", caption))
    for data in inputs.studies:
        name = f"landscape_{data.study.name}.png"
        tuning_plots.landscape(
            data.trials,
            list(PARAMS[data.study.controller]),
            data.best,
            data.study.paper_params,
            f"{data.study.name}: parameter landscape ({len(data.trials)} trials)",
            out / name,
            reference=legend,
        )
        marked = f"; X: {values}" if data.study.paper_params else ""
        figures["tuning"].append(
            Figure(name, CAPTIONS["landscape"].format(study=data.study.name, reference=marked))
        )
    if inputs.paper_profiles:
        points = improvement_points(scenario_tables)
        if len(points):
            paper_plots.improvements(points, out / "improvements_vs_paper.png", "scenario 1-1")
            figures["compare"].append(Figure("improvements_vs_paper.png", CAPTIONS["compare"]))
        else:
            notes.add("Improvement comparison figure: no scenario of the paper's profiles.")
    if not sweep.empty:
        cv_plots.penetration_sweep(sweep_lines(sweep), out / "penetration_sweep.png")
        estimator = ", ".join(sorted(set(sweep.loc[sweep["estimator"] != "true", "estimator"])))
        figures["sweep"].append(
            Figure(
                "penetration_sweep.png",
                CAPTIONS["sweep"].format(estimator=estimator, n=int(sweep["n"].min())),
            )
        )
    return figures


def section(figures: Mapping[str, list[Figure]], paper: bool) -> str:
    """The figures section; `paper`: titles name the paper's figure numbers."""
    lines = ["## Figures"]
    for key, title in TITLES.items():
        if not figures[key]:
            continue
        lines += ["", f"### {title}{PAPER_TITLES.get(key, '') if paper else ''}"]
        for fig in figures[key]:
            lines += md.image(fig)
    return "\n".join(lines)
