"""The sections for an engineer's own profiles (no paper values): the recommended
timing sheet, and QL-B against typical actuated control (the baseline) on held-out
seeds at the profile's demand, under the +-perturbation scenarios and with platoon
arrivals. No paper numbers, no paper table numbering."""

from __future__ import annotations

import math

import pandas as pd

from tuner.controllers import registry
from tuner.experiment.file import Experiment
from tuner.paths import shown
from tuner.report import markdown as md
from tuner.report import paper_values as pv
from tuner.report.inputs import Inputs, profile_of
from tuner.report.labels import CONTROLLER_NAMES, SHORT
from tuner.report.tables.tuning import stale_studies, untuned_studies
from tuner.stages.statistics import ALPHA

# The timing sheet's rows: each controller's, then the intersection's ("both").
CONTROLLER_TITLES = {name: c.long_label for name, c in registry.CONTROLLERS.items()} | {
    "both": "Both controllers (the intersection's timing)"
}
MEASURE_NAMES = {
    "delay_s": "Average delay (s/veh)",
    "stops": "Stops per vehicle",
    "queue_m": "Average queue (m)",
}


def header(inputs: Inputs, csv_files: list[str]) -> str:
    experiment, results = inputs.experiment, inputs.results
    seeds = [int(x) for x in sorted(results["seed"].unique())]
    training = sorted({len(s.training_seeds) for s in experiment.studies})
    horizon = (
        f"{experiment.horizon_s / 60:g} minutes of each profile"
        if experiment.horizon_s
        else "each profile in full"
    )
    files = ", ".join(f"`{name}`" for name in csv_files)
    used = md.seeds_used(experiment, results)  # with adaptive replication
    intro = (
        f"Tuned actuated signal timing for {', '.join(inputs.own_profiles)} at "
        f"`{experiment.intersection_file.name}`, simulated in SUMO: typical actuated control "
        "(fixed max greens, the baseline) and QL-B (max greens set each cycle from the queues "
        "at the end of red), each tuned with Optuna on "
        f"{'/'.join(str(n) for n in training)} training seeds, then tested on {len(seeds)} "
        f"held-out seed{'s' if len(seeds) != 1 else ''} ({md.seed_range(seeds)}) at the "
        f"profile's demand, at +-{experiment.robustness.perturbation * 100:.0f} % on each "
        "street and with platoon arrivals from the upstream signal."
    )
    return f"""# Signal timing report: {experiment.name}

{intro}

- Experiment `{shown(experiment.path)}`; simulated horizon: {horizon}.{used}
- Both controllers run on the same seeds, so every comparison is paired by seed. % improvement =
  (Typ - QL-B) / Typ x 100 (positive: QL-B better); "95 % CI" is the t-interval of the mean
  paired difference Typ - QL-B; p is the two-sided Wilcoxon signed-rank test of the same
  differences (exact, zero differences dropped), p (Holm) that p adjusted over every test of
  its table, one family: significant means p (Holm) < {ALPHA:g}, which keeps the chance of
  even one false "significant" in the table at or below {ALPHA:g}.
- Every table is also a CSV file beside this one: {files}.
"""


def summary(experiment: Experiment, table: pd.DataFrame, mixed: bool = False) -> str:
    """What QL-B does against the baseline, in a few lines; `mixed`: the experiment
    also has the paper's profiles (their summary comes first)."""
    lines = ["## Summary" + (": profiles without paper values" if mixed else ""), ""]
    if table.empty:
        return "\n".join(lines + ["No robustness results for these profiles yet."])
    if experiment.horizon_s is not None and any(
        experiment.horizon_s < profile_of(s).duration_s for s in experiment.studies
    ):
        lines += [
            f"Caution: this experiment simulates only {experiment.horizon_s / 60:g} "
            "minutes of each profile: the timing below is tuned for that part of it.",
            "",
        ]
    n_min = int(table["n"].min()) if len(table) else 0
    if 0 < n_min < 6:
        lines += [
            f"With {n_min} paired seeds the smallest possible two-sided Wilcoxon p is "
            f"{2.0 ** (1 - n_min):.3g}, so no difference can reach p < {ALPHA:g}: raise "
            "`robustness.seeds.count` for tests that can.",
            "",
        ]
    for profile, sub in table.groupby("profile", sort=False):
        base = sub[(sub["demand"] == "base") & (sub["arrivals"] == "random")]
        if len(base):
            b = base.iloc[0]
            lines.append(
                f"- {profile}, your demand (random arrivals): QL-B changes delay by "
                f"{md.num(-b['delay_imp_pct'], 1, True)} % ({md.num(b['delay_typ'])} -> "
                f"{md.num(b['delay_ql'])} s/veh; 95 % CI of Typ - QL-B "
                f"{md.ci(b['delay_diff_ci_low'], b['delay_diff_ci_high'])} s, p "
                f"{md.p_value(b['delay_p'])}, Holm {md.p_value(b['delay_p_holm'])})."
            )
        for measure in pv.MEASURES:
            short = SHORT[measure]
            imp, significant = sub[f"{short}_imp_pct"], sub[f"{short}_p_holm"] < ALPHA
            lines.append(
                f"- {profile}, {MEASURE_NAMES[measure].lower()}: QL-B is significantly "
                f"lower (Holm) in {int((significant & (imp > 0)).sum())} of {len(sub)} "
                f"demand x arrival cases (its mean lower in {int((imp > 0).sum())}), "
                f"significantly higher in {int((significant & (imp < 0)).sum())}."
            )
    return "\n".join(lines)


def timing_sheet(
    inputs: Inputs, sheet: pd.DataFrame, t4: pd.DataFrame, vs_ref: pd.DataFrame
) -> str:
    """The recommended parameters of each controller with units, the intersection's
    own timing, and how each was found (`t4`: tables.tuning.table4 for these profiles)."""
    experiment = inputs.experiment
    lines = [
        "## Recommended timing",
        "",
        "The tuned parameters of each controller (each study's best complete trial), then "
        f"the timing of `{experiment.intersection_file.name}` that both controllers share. "
        "Key them into the controller as they stand; QL-B needs each approach's queue at "
        "the end of its red (from detection or connected vehicles).",
    ]
    for profile in dict.fromkeys(sheet.loc[sheet["profile"] != "", "profile"]):
        lines += ["", f"### {profile}", ""]
        rows = []
        for r in sheet[sheet["profile"].isin([profile, ""])].to_dict("records"):
            rows.append(
                [
                    CONTROLLER_TITLES[r["controller"]],
                    f"`{r['parameter']}`",
                    f"{r['value']} {r['unit']}",
                    r["meaning"],
                ]
            )
        lines.append(md.table(["Controller", "Parameter", "Value", "Meaning"], rows, "llrl"))
    if t4.empty:
        return "\n".join(lines)
    lines += [
        "",
        "How they were found: training delay is the tuning objective (mean over the "
        "training seeds, random arrivals, your demand); held-out delay is the same "
        "demand on the held-out seeds, mean with 95 % CI. Reference: the profile's "
        "`[paper_optimum]` parameters, when it gives them.",
        "",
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
                "**tuned**" if r["source"] == "tuned" else r["source"],
                md.params_text(r, r["controller"]),
                md.num(r["training_delay_s"]),
                md.num(r["heldout_delay_s"]),
                md.ci(r["heldout_ci_low"], r["heldout_ci_high"]),
                str(r["heldout_seeds"]),
                trials,
                md.num(r["simulations"], 0),
            ]
        )
    lines.append(
        md.table(
            [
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
            ],
            rows,
            "llll" + "r" * 6,
        )
    )
    if not vs_ref.empty:
        lines += [
            "",
            "Tuned minus reference, held-out delay at your demand, paired by seed "
            "(negative: the tuned timing is better); p (Holm) over these rows; margin: "
            f"{pv.EQUIVALENCE_MARGIN_PCT:g} % of the reference's delay, and the 90 % "
            "interval of TOST against it (inside +-margin: the two are shown to be the "
            "same within it):",
            "",
        ]
        lines.append(md.tuned_minus(vs_ref, CONTROLLER_NAMES, "reference"))
    profiles = set(t4["profile"])
    stale = stale_studies(inputs.studies, inputs.results, profiles)
    if stale:
        lines += [
            "",
            f"Note: {', '.join(stale)} was tuned further after its held-out runs; "
            "rerun `tuner robustness` to test its current best.",
        ]
    missing = untuned_studies(experiment.studies, inputs.studies, profiles)
    if missing:
        lines += ["", f"Not tuned yet: {', '.join(missing)}; run `tuner tune`."]
    return "\n".join(lines)


def comparison(table: pd.DataFrame, source: str) -> str:
    """QL-B against the baseline per demand level and arrival type, one table per measure."""
    n = int(table["n"].min())
    lines = [
        "## QL-B against typical actuated control",
        "",
        f"Held-out seeds, {n} paired per row"
        f"{'' if source == 'best' else ' (reference parameters)'}. "
        "Demand: your profile (base) and each street's volume changed by the robustness "
        "stage's perturbation; arrivals: random, or platoons from the upstream signal on "
        "the major street.",
    ]
    headers = [
        "Profile",
        "Demand",
        "Arrivals",
        "Seeds",
        "Typ",
        "QL-B",
        "%Imp",
        "95 % CI Typ-QL",
        "p",
        "p (Holm)",
    ]
    for measure in pv.MEASURES:
        short = SHORT[measure]
        lines += ["", f"**{MEASURE_NAMES[measure]}**", ""]
        rows = [
            [
                r["profile"],
                r["demand"],
                r["arrivals"],
                str(r["n"]),
                md.num(r[f"{short}_typ"]),
                md.num(r[f"{short}_ql"]),
                md.num(r[f"{short}_imp_pct"], 1) + " %",
                md.ci(r[f"{short}_diff_ci_low"], r[f"{short}_diff_ci_high"]),
                md.p_value(r[f"{short}_p"]),
                md.p_value(r[f"{short}_p_holm"]),
            ]
            for r in table.to_dict("records")
        ]
        lines.append(md.table(headers, rows, "lll" + "r" * 7))
    return "\n".join(lines)
