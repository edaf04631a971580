"""The paper-reproduction sections: which of its claims hold, and its Tables 4, 5,
6 and 8 and max-out counts beside ours. Only for the profiles with paper values."""

from __future__ import annotations

import math
from collections.abc import Collection, Iterable, Mapping

import pandas as pd

from tuner.controllers import registry
from tuner.experiment.file import Experiment
from tuner.paths import shown
from tuner.report import markdown as md
from tuner.report import paper_values as pv
from tuner.report.claims import Claim
from tuner.report.inputs import Inputs, profile_of
from tuner.report.labels import CONTROLLER_NAMES, PAPER_PROFILES, SHORT
from tuner.report.tables.tuning import stale_studies, untuned_studies
from tuner.stages.statistics import ALPHA

ARRIVAL_TABLES = {"random": ("Table 5", "table5_random"), "platoon": ("Table 6", "table6_platoon")}
WORDS = {"delay_s": "average delay", "stops": "stops", "queue_m": "average queue"}


def header(inputs: Inputs, csv_files: list[str]) -> str:
    experiment, results = inputs.experiment, inputs.results
    seeds = [int(x) for x in sorted(results["seed"].unique())]
    horizon = (
        f"{experiment.horizon_s / 60:g} minutes of each profile"
        if experiment.horizon_s
        else "each profile's full hour, as the paper"
    )
    source_text = (
        "each study's best trial (`--params best`)"
        if inputs.source == "best"
        else "the paper's Table 4 parameters (`--params paper`)"
    )
    plural = "y" if len(inputs.studies) == 1 else "ies"
    files = ", ".join(f"`{name}`" for name in csv_files)
    used = md.seeds_used(experiment, results)  # with adaptive replication
    return f"""# Report: {experiment.name}

Comert, Cetin and Begashaw, *A Simple Traffic Signal Control Using Queue Length Information*,
recomputed with tuner in SUMO beside the paper's published numbers, with what the paper leaves
out: confidence intervals and paired tests.

- Experiment `{shown(experiment.path)}`: profiles {", ".join(experiment.profiles)};
  {len(inputs.studies)} tuned stud{plural}; simulated horizon: {horizon}.
- Robustness stage: {len(seeds)} held-out seed{"s" if len(seeds) != 1 else ""}
  ({md.seed_range(seeds)}), the same for both controllers, so every comparison is paired (the
  paper: 30 seeds, no intervals). The perturbed scenarios use {source_text}.{used}
- Conventions: % improvement = (Typ - QL-B) / Typ x 100, as the paper computes it. "95 % CI" is
  the t-interval of the mean paired difference Typ - QL-B (positive: QL-B better); p is the
  two-sided Wilcoxon signed-rank test of the same differences (exact, zero differences
  dropped), and p (Holm) that p adjusted over its table's tests (below).
- Every table is also a CSV file beside this one: {files}.
"""


def caveats(experiment: Experiment, n_min: int) -> list[str]:
    """A short horizon or too few seeds for a test that can reach significance."""
    lines = []
    if experiment.horizon_s is not None and any(
        experiment.horizon_s < profile_of(s).duration_s for s in experiment.studies
    ):
        lines += [
            f"Caution: this experiment simulates only {experiment.horizon_s / 60:g} "
            "minutes of each one-hour profile, so its numbers are not comparable with the "
            "paper's; the verdicts below only exercise the pipeline.",
            "",
        ]
    if 0 < n_min < 6:
        lines += [
            f"With {n_min} paired seeds the smallest possible two-sided Wilcoxon p is "
            f"{2.0 ** (1 - n_min):.3g}, so no difference below can reach p < {ALPHA:g}; "
            "run more robustness seeds for tests that can.",
            "",
        ]
    return lines


def _family_note(scenario_tables: Mapping[str, pd.DataFrame]) -> list[str]:
    """How significance is counted, with the size of each table's family."""
    sizes = sorted(
        {
            int(sum(t[f"{SHORT[m]}_p_holm"].notna().sum() for m in pv.MEASURES))
            for t in scenario_tables.values()
        }
    )
    m = max(sizes, default=0)
    return [
        f"Significant means a Holm-adjusted p < {ALPHA:g}. Each table of scenarios (Tables "
        f"5 and 6) is one family of {' / '.join(str(k) for k in sizes)} tests (scenario x "
        "measure); Holm's step-down adjustment keeps the chance of even one false "
        f'"significant" in a family at or below {ALPHA:g} without assuming the tests '
        "independent (they share seeds and demand). Counting raw p < "
        f"{ALPHA:g} instead, {m} tests of two equal controllers would give about "
        f"{m * ALPHA:.1f} false ones. A claim of no difference is an equivalence test "
        "(two one-sided t-tests, TOST, at 5 %) within +-"
        f"{pv.EQUIVALENCE_MARGIN_PCT:g} % of the reference's mean delay: it holds where the "
        "90 % interval of the paired difference lies inside that margin, fails where it lies "
        "wholly beyond it, and is not testable with these seeds otherwise (an interval wider "
        "than the margin's band, or across its edge).",
        "",
    ]


def summary(
    experiment: Experiment, scenario_tables: Mapping[str, pd.DataFrame], claims: Iterable[Claim]
) -> str:
    lines = ["## Summary: which of the paper's conclusions hold here", ""]
    n_min = min((int(t["n"].min()) for t in scenario_tables.values()), default=0)
    lines += caveats(experiment, n_min)
    if scenario_tables:
        lines += _family_note(scenario_tables)
    for arrivals, table in scenario_tables.items():
        parts, worse_sig = [], 0
        for measure in pv.MEASURES:
            short = SHORT[measure]
            imp, significant = table[f"{short}_imp_pct"], table[f"{short}_p_holm"] < ALPHA
            worse_sig += int((significant & (imp < 0)).sum())
            parts.append(
                f"{WORDS[measure]} in {int((significant & (imp > 0)).sum())} of "
                f"{len(table)} scenarios (its mean lower in {int((imp > 0).sum())})"
            )
        lines.append(
            f"- {arrivals.capitalize()} arrivals: QL-B is significantly better in "
            + ", ".join(parts)
            + f"; it is significantly worse in {worse_sig} "
            f"scenario-measure pair{'s' if worse_sig != 1 else ''}."
        )
    lines += ["", "| Paper's claim | Here | Our numbers |", "|:--|:--|:--|"]
    lines += [f"| {c.text} | {c.verdict_text} | {c.numbers} |" for c in claims]
    return "\n".join(lines)


def tuning_notes(inputs: Inputs, profiles: Collection[str]) -> list[str]:
    """Stale robustness runs and untuned studies of these profiles, said."""
    lines = []
    stale = stale_studies(inputs.studies, inputs.results, profiles)
    if stale:
        lines += [
            "",
            f"Note: the robustness results for {', '.join(stale)} were run with "
            "parameters other than the study's current best trial (the study was tuned "
            "further afterwards); rerun `tuner robustness` to refresh them.",
        ]
    missing = untuned_studies(inputs.experiment.studies, inputs.studies, profiles)
    if missing:
        lines += ["", f"Not tuned yet: {', '.join(missing)} (only the paper's row is shown)."]
    return lines


def table4(inputs: Inputs, t4: pd.DataFrame, vs_paper: pd.DataFrame) -> str:
    tuned_on = sorted({study.arrivals for study in inputs.experiment.studies})
    arrivals = f"{tuned_on[0]} arrivals" if len(tuned_on) == 1 else "each study's arrivals"
    lines = [
        "## Table 4: optimum parameters per profile",
        "",
        "The paper's optimum and ours for each profile and controller. Training delay: the "
        f"study's objective (mean delay over the training seeds, {arrivals}, base "
        "demand). Held-out delay: the robustness stage at base demand, random arrivals, "
        "on seeds never used in tuning, mean with 95 % CI. Simulations: what the study "
        "used in all.",
        "",
    ]
    headers = [
        "Profile",
        "Controller",
        "Source",
        "Parameters",
        "Training delay (s)",
        "Held-out delay (s)",
        "95 % CI",
        "Seeds",
        "Trials (pruned)",
        "Simulations",
    ]
    rows = []
    for r in t4.to_dict("records"):
        trials = (
            f"{r['trials']:.0f} ({r['pruned_trials']:.0f})"
            if not math.isnan(r["trials"])
            else md.DASH
        )
        rows.append(
            [
                r["profile"],
                CONTROLLER_NAMES[r["controller"]],
                "paper" if r["source"] == "paper" else "**tuned**",
                md.params_text(r, r["controller"]),
                md.num(r["training_delay_s"]) + (" (pruned)" if r["training_pruned"] else ""),
                md.num(r["heldout_delay_s"]),
                md.ci(r["heldout_ci_low"], r["heldout_ci_high"]),
                str(r["heldout_seeds"]),
                trials,
                md.num(r["simulations"], 0),
            ]
        )
    lines.append(md.table(headers, rows, "llll" + "r" * 6))
    if not vs_paper.empty:
        lines += [
            "",
            "Tuned minus paper, held-out delay at base demand, paired by seed "
            "(negative: the tuned optimum is better); p (Holm) over these rows; the margin "
            f"is {pv.EQUIVALENCE_MARGIN_PCT:g} % of the paper parameters' delay, and the "
            "paper's are shown to be the optimum within it where the 90 % interval's lower "
            "end is above -margin (TOST's lower test):",
            "",
        ]
        lines.append(md.tuned_minus(vs_paper, CONTROLLER_NAMES, "paper"))
    lines += tuning_notes(inputs, set(t4["profile"]))
    return "\n".join(lines)


def scenarios(arrivals: str, table: pd.DataFrame, source: str) -> str:
    number, _ = ARRIVAL_TABLES[arrivals]
    n = int(table["n"].min())
    records = table.to_dict("records")
    other_demand = any(
        r["paper_scenario"] and r["demand"] != pv.demand_change(r["paper_scenario"])
        for r in records
    )
    demand = (
        f"; the demand column is ours, the paper's at +-{pv.PERTURBATION * 100:.0f} %"
        if other_demand
        else ""
    )
    lines = [
        f"## {number}: performance measures per demand scenario, {arrivals} arrivals",
        "",
        f"Scenario P-S: profile P, demand change S (major, minor street){demand}. Ours: mean "
        f"over {n} paired seed{'s' if n != 1 else ''}"
        f"{'' if source == 'best' else ' (paper parameters)'}; paper: as printed. p (Holm): "
        "adjusted over the table's tests (every scenario and measure below), one family.",
    ]
    sic = {
        (scenario, key): value
        for (a, scenario, key), value in pv.CORRECTIONS.items()
        if a == arrivals and (table["paper_scenario"] == scenario).any()
    }
    headers = [
        "Scenario",
        "Demand",
        "Typ",
        "QL-B",
        "%Imp",
        "95 % CI Typ-QL",
        "p",
        "p (Holm)",
        "Paper Typ",
        "Paper QL-B",
        "Paper %Imp",
    ]
    for measure in pv.MEASURES:
        short = SHORT[measure]
        lines += ["", f"**{pv.MEASURE_LABELS[measure]}**", ""]
        rows = []
        for r in records:
            paper = {part: md.paper_num(r[f"paper_{short}{part}"]) for part in ("_typ", "_ql")}
            for part in paper:
                if (r["paper_scenario"], f"{measure}{part}") in sic:
                    paper[part] += " (sic)"
            rows.append(
                [
                    r["scenario"],
                    r["demand"],
                    md.num(r[f"{short}_typ"]),
                    md.num(r[f"{short}_ql"]),
                    md.num(r[f"{short}_imp_pct"], 1) + " %",
                    md.ci(r[f"{short}_diff_ci_low"], r[f"{short}_diff_ci_high"]),
                    md.p_value(r[f"{short}_p"]),
                    md.p_value(r[f"{short}_p_holm"]),
                    paper["_typ"],
                    paper["_ql"],
                    md.paper_num(r[f"paper_{short}_imp_pct"], pct=True),
                ]
            )
        lines.append(md.table(headers, rows, "ll" + "r" * 9))
    for (scenario, key), value in sic.items():
        printed = pv.paper_row(arrivals, scenario)
        assert printed is not None  # a correction is of a row the paper prints
        lines += [
            "",
            f"(sic): in {scenario} the paper prints {printed[key]:.2f}; with its "
            f"{printed[key.rsplit('_', 1)[0] + '_imp_pct']:.0f} % improvement it is surely "
            f"{value:.2f}.",
        ]
    return "\n".join(lines)


def table8(t8: pd.DataFrame) -> str:
    lines = [
        "## Table 8: average improvements over typical actuated control",
        "",
        "Mean of the per-scenario % improvements over the perturbed scenarios (P-1 .. P-4 "
        "of every profile), as the paper averages (its Table 8 equals the mean of its "
        "Tables 5 and 6 columns). Each cell: ours (paper).",
        "",
    ]
    headers = [
        "",
        *(
            f"{a.capitalize()}: {pv.STREET_LABELS[s]}"
            for a in pv.ARRIVAL_TYPES
            for s in pv.STREET_LABELS
        ),
    ]
    rows = []
    for r in t8.to_dict("records"):
        cells = [r["measure"]]
        for arrivals in pv.ARRIVAL_TYPES:
            for street in pv.STREET_LABELS:
                ours = r[f"{arrivals}_{street}_pct"]
                paper = r[f"paper_{arrivals}_{street}_pct"]
                cells.append(
                    f"{md.num(ours, 1)} % ({paper:.0f} %)"
                    if not math.isnan(ours)
                    else f"{md.DASH} ({paper:.0f} %)"
                )
        rows.append(cells)
    lines.append(md.table(headers, rows))
    counts = sorted({int(t8.iloc[0][f"{a}_overall_n"]) for a in pv.ARRIVAL_TYPES} - {0})
    if counts:
        paper_n = len(pv.TABLE5_RANDOM)
        lines += [
            "",
            f"Averaged over {' / '.join(str(c) for c in counts)} scenario(s) (the "
            f"paper: {paper_n}).",
        ]
    return "\n".join(lines)


def max_outs(mo: pd.DataFrame) -> str:
    lines = [
        "## Max-outs in scenarios 1-1 and 3-1",
        "",
        "Mean max-outs per run (the paper quotes counts for one hour under typical "
        "control in its text).",
        "",
    ]
    rows = [
        [
            r["scenario"],
            r["arrivals"],
            r["street"],
            md.num(r[registry.BASELINE], 1),
            md.num(r[registry.CHALLENGER], 1),
            str(r["n"]),
            md.paper_num(r["paper_typical"], 0),
        ]
        for r in mo.to_dict("records")
    ]
    lines.append(
        md.table(
            ["Scenario", "Arrivals", "Street", "Typ", "QL-B", "Runs", "Paper Typ"], rows, "lllrrrr"
        )
    )
    return "\n".join(lines)


def absent_profiles(experiment: Experiment) -> list[str]:
    """The paper's profiles not in this experiment, said."""
    absent = [p for p in PAPER_PROFILES if p not in experiment.profiles]
    if not absent:
        return []
    return [
        f"- The paper's {', '.join(absent)} {'is' if len(absent) == 1 else 'are'} not in this "
        "experiment: their rows of Tables 4-6 are left out."
    ]


def errata() -> str:
    return "\n".join(["## The paper's own inconsistencies", ""] + [f"- {t}" for t in pv.ERRATA])
