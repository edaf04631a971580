"""The connected-vehicle tables: the paper's Table 3 (the queue estimators at p = 50 %)
beside ours, the estimators' errors against the penetration rate, and the penetration
sweep of QL-B from estimated queues."""

from __future__ import annotations

import math
from typing import Any

import pandas as pd

from tuner.controllers import registry
from tuner.report import paper_values as pv
from tuner.report.labels import SHORT, scenario_order
from tuner.report.tables.comparison import ARRIVALS_ORDER, paired_columns
from tuner.stages import comparison_tables, statistics


def table3(ours: pd.DataFrame) -> pd.DataFrame:
    """The paper's Table 3 (estimators at p = 50 %) beside ours, one row per rho
    of either: rho, cycles (ours), then for the true queue and each estimator
    the mean (veh), RMSE (veh) and RMSE relative to the true mean (%), ours and
    the paper's (`paper_` columns). `ours` is tuner.stages.estimation's
    table3_estimators.csv."""
    if "penetration" in ours.columns:
        ours = ours[(ours["penetration"] - pv.TABLE3_PENETRATION).abs() < 1e-9]
    rhos = sorted(set(ours["rho"].round(6)) | set(pv.TABLE3_ESTIMATORS))
    parts = ("mean_veh", "rmse_veh", "rmse_pct")
    columns = ["true_mean_veh"] + [f"{e}_{part}" for e in pv.ESTIMATORS for part in parts]
    rows = []
    for rho in rhos:
        hit = ours[(ours["rho"] - rho).abs() < 1e-6]
        mine = hit.iloc[0] if len(hit) else None
        paper = pv.table3_row(rho) or {}
        row: dict[str, float] = {
            "rho": rho,
            "cycles": mine["cycles"] if mine is not None and "cycles" in mine else math.nan,
        }
        for column in columns:
            row[column] = float(mine[column]) if mine is not None and column in mine else math.nan
            row[f"paper_{column}"] = paper.get(column, math.nan)
        rows.append(row)
    return pd.DataFrame(rows)


def errors_vs_penetration(errors: pd.DataFrame) -> pd.DataFrame:
    """tuner.stages.estimation's errors per rho and p, sorted by p then rho: the true
    mean queue and each estimator's mean, RMSE and relative RMSE."""
    columns = ["penetration", "rho", "cycles", "true_mean_veh"] + [
        f"{e}_{part}"
        for e in pv.ESTIMATORS
        for part in ("mean_veh", "rmse_veh", "rmse_pct")
        if f"{e}_{part}" in errors.columns
    ]
    return errors[columns].sort_values(["penetration", "rho"]).reset_index(drop=True)


def sweep_table(results: pd.DataFrame, sweep: pd.DataFrame, source: str) -> pd.DataFrame:
    """The penetration sweep: per sweep scenario, arrival type and queue source
    (each estimator and rate p, then true queues), for each of the paper's
    measures (overall): typical and QL-B means, QL-B's % improvement with the
    95 % CI of the paired difference (seconds, veh or m, and as % of typical),
    the Wilcoxon p and its Holm adjustment, and QL-B from estimates minus QL-B from
    true queues (paired, with CI, p, Holm-adjusted p and TOST against
    +-pv.EQUIVALENCE_MARGIN_PCT of QL-B's mean from true queues: the margin, the 90 %
    interval, p)."""
    if sweep.empty:
        return pd.DataFrame()
    sweep = sweep[sweep["params_source"] == source]
    if sweep.empty:
        return pd.DataFrame()
    main = results[results["params_source"] == source]
    long = comparison_tables.penetration_sweep(
        main, sweep, pv.MEASURES, baseline=registry.BASELINE, challenger=registry.CHALLENGER
    )
    keys = ["profile", "scenario", "arrivals", "estimator", "penetration"]
    rows = []
    for group, sub in long.groupby(keys, sort=False):
        row: dict[str, Any] = dict(zip(keys, group, strict=True))
        row["n"] = int(sub["n"].min())
        for measure in pv.MEASURES:
            m = sub[sub["measure"] == measure].iloc[0]
            short = SHORT[measure]
            row.update(paired_columns(m, short))
            row[f"{short}_imp_ci_low"] = m["improvement_ci_low"]
            row[f"{short}_imp_ci_high"] = m["improvement_ci_high"]
            row[f"{short}_loss"] = m["loss_mean"]
            row[f"{short}_loss_ci_low"] = m["loss_ci_low"]
            row[f"{short}_loss_ci_high"] = m["loss_ci_high"]
            row[f"{short}_loss_p"] = m["loss_p"]
            row[f"{short}_loss_p_holm"] = m["loss_p_holm"]
            margin = pv.EQUIVALENCE_MARGIN_PCT / 100 * m["true_queues_mean"]
            eq = statistics.equivalence(m["loss_mean"], m["loss_sd"], m["loss_n"], margin)
            row[f"{short}_loss_margin"] = margin
            row[f"{short}_loss_eq_ci_low"] = eq.ci_low
            row[f"{short}_loss_eq_ci_high"] = eq.ci_high
            row[f"{short}_loss_tost_p"] = eq.p_value
        rows.append(row)
    out = pd.DataFrame(rows)
    out["_o"] = out["scenario"].map(scenario_order)
    out["_a"] = out["arrivals"].map(ARRIVALS_ORDER).fillna(2)
    out["_r"] = out["estimator"] == "true"
    out = out.sort_values(["_o", "profile", "_a", "arrivals", "_r", "estimator", "penetration"])
    return out.drop(columns=["_o", "_a", "_r"]).reset_index(drop=True)
