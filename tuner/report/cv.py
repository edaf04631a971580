"""The section "Queue lengths from connected vehicles": the estimator experiment
beside the paper's Table 3 (only when the experiment has an [estimation]), and
QL-B run from CV estimates in the penetration sweep."""

from __future__ import annotations

import pandas as pd

from tuner.paths import shown
from tuner.report import markdown as md
from tuner.report import paper_values as pv
from tuner.report.inputs import EstimatorExperiment, Inputs
from tuner.report.labels import ESTIMATION_FILES, SHORT
from tuner.report.markdown import Figure

QUEUE_SOURCE_NAMES = {"true": "true queues"}


def _estimators(
    estimation: EstimatorExperiment,
    t3: pd.DataFrame | None,
    errors: pd.DataFrame | None,
    figure: Figure | None,
) -> list[str]:
    folder = shown(estimation.dir)
    lines = ["### Estimators: the paper's Table 3", ""]
    if t3 is None:
        return lines + [
            f"Not available: `{folder}/{ESTIMATION_FILES['table3']}` is missing; run "
            f"`tuner estimation` first (it writes `{folder}/`)."
        ]
    lines += [
        "A single approach under a fixed-time signal (45 s red, capacity about 1,000 veh/h), "
        "Poisson arrivals at degree of saturation rho, "
        f"p = {pv.TABLE3_PENETRATION * 100:.0f} %; from `{folder}/` (`tuner estimation`). "
        "Per rho: the mean end-of-red queue, each estimator's mean (veh), its RMSE against the "
        "true queue cycle by cycle (veh) and that RMSE relative to the true mean. Est. 1 knows p "
        "and the arrival rate; Est. 2 and 3 estimate both from the CVs. Each cell: ours "
        "(paper's).",
        "",
    ]
    headers = [
        "rho",
        "Cycles",
        "True QL",
        "Est. 1",
        "Est. 2",
        "Est. 3",
        "RMSE 1",
        "RMSE 2",
        "RMSE 3",
        "%RMSE 1",
        "%RMSE 2",
        "%RMSE 3",
    ]
    rows = []
    for r in t3.to_dict("records"):
        cells = [
            f"{r['rho']:g}",
            md.num(r["cycles"], 0),
            md.ours_and_paper(r["true_mean_veh"], r["paper_true_mean_veh"]),
        ]
        for part, pct in (("mean_veh", False), ("rmse_veh", False), ("rmse_pct", True)):
            cells += [
                md.ours_and_paper(r[f"{e}_{part}"], r[f"paper_{e}_{part}"], pct=pct)
                for e in pv.ESTIMATORS
            ]
        rows.append(cells)
    lines.append(md.table(headers, rows))
    if errors is not None and not errors.empty:
        lines += [
            "",
            "Errors against the penetration rate (`estimation_errors_vs_p.csv` has "
            "every rho): each estimator's RMSE relative to the true mean queue, the mean "
            "over the rho values (their range in brackets).",
            "",
        ]
        rows = []
        for p, sub in errors.groupby("penetration", sort=True):
            cells = [f"{p:g}", str(sub["rho"].nunique())]
            for e in pv.ESTIMATORS:
                v = sub[f"{e}_rmse_pct"].dropna()
                cells.append(
                    f"{v.mean():.0f} % ({v.min():.0f}-{v.max():.0f} %)" if len(v) else md.DASH
                )
            rows.append(cells)
        lines.append(
            md.table(["p", "rho values", "Est. 1 %RMSE", "Est. 2 %RMSE", "Est. 3 %RMSE"], rows)
        )
    if figure is not None:
        lines += md.image(figure)
    return lines


def _sweep(inputs: Inputs, table: pd.DataFrame, figure: Figure | None) -> list[str]:
    experiment = inputs.experiment
    rob = experiment.robustness
    lines = ["### QL control from CV estimates: the penetration sweep", ""]
    if inputs.sweep_skipped:
        lines += [
            f"Sweep scenario{'s' if len(inputs.sweep_skipped) > 1 else ''} "
            f"{', '.join(inputs.sweep_skipped)}: the profile is not in this "
            "experiment, skipped.",
            "",
        ]
    if not rob.penetration_rates:
        return lines + [
            "No penetration sweep in this experiment: set "
            "`robustness.penetration_rates` (and, if wanted, `sweep_scenarios` and "
            f"`estimator`) in `{shown(experiment.path)}` and rerun `tuner "
            "robustness`."
        ]
    if table.empty:
        return lines + [
            f"No sweep runs stored yet: run `tuner robustness {shown(experiment.path)}`."
        ]
    estimators = ", ".join(sorted(set(table.loc[table["estimator"] != "true", "estimator"])))
    n = int(table["n"].min())
    lines += [
        f"QL-B with its frozen parameters, its end-of-red queues estimated by {estimators} from "
        "the CVs (each vehicle connected with probability p, from a stream of its own, so the "
        "demanded vehicles are those of the main stage), against typical actuated control on "
        f"the same scenario and {n} seed{'s' if n != 1 else ''}; the last row of each scenario "
        "is QL-B from true queues. %Imp: (Typ - QL-B) / Typ; its 95 % CI is that of the mean "
        "paired difference, as a % of Typ; p: Wilcoxon; Holm: that p adjusted over the "
        "sweep's tests against Typ (every row and measure), one family. QL-B - true: QL-B "
        "from estimates minus QL-B from true queues, paired by seed (positive: the estimates "
        "cost that much), its tests a second family; TOST: the 90 % interval that shows it "
        f"within +-{pv.EQUIVALENCE_MARGIN_PCT:g} % of QL-B's mean from true queues (the "
        "margin) when inside it.",
    ]
    headers = [
        "Scenario",
        "Arrivals",
        "Queues",
        "CV rate p",
        "Seeds",
        "Typ",
        "QL-B",
        "%Imp",
        "95 % CI of %Imp",
        "p",
        "Holm",
        "QL-B - true",
        "95 % CI",
        "p (vs true)",
        "Holm",
        "Margin",
        "TOST 90 % CI",
    ]
    for measure in pv.MEASURES:
        short = SHORT[measure]
        lines += ["", f"**{pv.MEASURE_LABELS[measure]}**", ""]
        rows = []
        for r in table.to_dict("records"):
            ref = r["estimator"] == "true"
            rows.append(
                [
                    r["scenario"],
                    r["arrivals"],
                    QUEUE_SOURCE_NAMES.get(r["estimator"], r["estimator"]),
                    md.DASH if ref else f"{r['penetration']:g}",
                    str(r["n"]),
                    md.num(r[f"{short}_typ"]),
                    md.num(r[f"{short}_ql"]),
                    md.num(r[f"{short}_imp_pct"], 1) + " %",
                    md.ci(r[f"{short}_imp_ci_low"], r[f"{short}_imp_ci_high"], 1),
                    md.p_value(r[f"{short}_p"]),
                    md.p_value(r[f"{short}_p_holm"]),
                    md.DASH if ref else md.num(r[f"{short}_loss"], 2, True),
                    md.DASH
                    if ref
                    else md.ci(r[f"{short}_loss_ci_low"], r[f"{short}_loss_ci_high"]),
                    md.DASH if ref else md.p_value(r[f"{short}_loss_p"]),
                    md.DASH if ref else md.p_value(r[f"{short}_loss_p_holm"]),
                    md.DASH if ref else "+-" + md.num(r[f"{short}_loss_margin"]),
                    md.DASH
                    if ref
                    else md.ci(r[f"{short}_loss_eq_ci_low"], r[f"{short}_loss_eq_ci_high"]),
                ]
            )
        lines.append(md.table(headers, rows, "llll" + "r" * 13))
    if figure is not None:
        lines += md.image(figure)
    return lines


def section(
    inputs: Inputs,
    t3: pd.DataFrame | None,
    errors: pd.DataFrame | None,
    estimation_figure: Figure | None,
    sweep: pd.DataFrame,
    sweep_figure: Figure | None,
) -> str:
    """`t3`, `errors`: tuner.report.tables.cv.table3 and errors_vs_penetration (None when
    absent); `sweep`: tables.cv.sweep_table; the figures as tuner.report.markdown.Figure."""
    lines = ["## Queue lengths from connected vehicles", ""]
    if inputs.estimation is not None:
        lines += [
            "The paper (section 2.2) estimates each cycle's end-of-red queue from the "
            "connected vehicles (CVs) in it at penetration rate p, then evaluates its "
            "control with true queues only. Here: the estimators' accuracy beside its "
            "Table 3, and how much of QL-B's gain survives when its queues are estimated "
            "from CVs.",
            "",
        ]
        lines += _estimators(inputs.estimation, t3, errors, estimation_figure) + [""]
    else:
        lines += [
            "How much of QL-B's gain survives when its end-of-red queues are estimated "
            "from the connected vehicles (CVs) at penetration rate p, as the paper's "
            "section 2.2 proposes. (The estimators' own accuracy is measured only when "
            "the experiment has an `[estimation]` section.)",
            "",
        ]
    return "\n".join(lines + _sweep(inputs, sweep, sweep_figure))
