"""The report's tables: pure functions from the gathered inputs to DataFrames.

tuner.stages.statistics computes every comparison; these functions select, pair with
the paper's values (tuner.report.paper_values) and lay out. Rows are sorted so that the
same inputs in any order give the same table.
"""

from __future__ import annotations

import json
import math
from collections.abc import Collection, Iterable, Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from tuner.controllers import registry
from tuner.experiment import Study
from tuner.report import paper_values as pv
from tuner.report.inputs import StudyData, profile_of
from tuner.report.labels import (
    CONTROLLERS,
    FIGURE_SCENARIOS,
    PARAMS,
    SHORT,
    paper_key,
    scenario_order,
)
from tuner.site.intersection import Timing
from tuner.stages import comparison_tables, statistics
from tuner.vocabulary import is_base

ARRIVALS_ORDER = {"random": 0, "platoon": 1}
STREETS_ORDER = {"major": 0, "minor": 1}


def _base_random(results: pd.DataFrame) -> pd.DataFrame:
    return results[
        results["scenario"].map(is_base)
        & (results["arrivals"] == "random")
        & (results["street"] == "overall")
    ]


def table4(
    studies: Sequence[Study], data_by_name: Mapping[str, StudyData], results: pd.DataFrame
) -> pd.DataFrame:
    """Optimum per profile and controller: the paper's and ours, each with its
    training delay, held-out delay at base demand (random arrivals, mean over
    seeds, 95 % CI) and the simulations the study used. `studies`: the
    experiment's (tuner.experiment.Study); `data_by_name`: the tuned ones
    (tuner.report.inputs.StudyData) by study name."""
    base = _base_random(results)
    names = dict.fromkeys(p for study in studies for p in PARAMS[study.controller])
    rows = []
    for study in studies:
        data, profile = data_by_name.get(study.name), profile_of(study).name
        runs = base[(base["profile"] == profile) & (base["controller"] == study.controller)]
        sources = {"paper": study.paper_params, "tuned": data.best if data else None}
        for source, params in sources.items():
            if params is None:
                continue
            held = runs[runs["params_source"] == ("best" if source == "tuned" else "paper")]
            values = held.sort_values("seed")["delay_s"].to_numpy(dtype=float)
            low, high = statistics.mean_ci(values) if len(values) else (math.nan, math.nan)
            training, partial = math.nan, False
            if data is not None:
                if source == "tuned":
                    training = float(data.complete["value"].min())
                else:
                    paper_trials = data.trials[data.trials["paper"]]
                    if len(paper_trials):  # the latest retry, as tuning.paper_trial
                        training = float(paper_trials["value"].iloc[-1])
                        partial = bool(paper_trials["pruned"].iloc[-1])
            tuned = data if source == "tuned" else None  # the study's tuning, on its row
            rows.append(
                {
                    "profile": profile,
                    "controller": study.controller,
                    "source": source,
                    **{p: params.get(p, math.nan) for p in names},
                    "training_delay_s": training,
                    "training_pruned": partial,
                    "heldout_delay_s": float(values.mean()) if len(values) else math.nan,
                    "heldout_ci_low": low,
                    "heldout_ci_high": high,
                    "heldout_seeds": len(values),
                    "trials": len(tuned.trials) if tuned else math.nan,
                    "pruned_trials": int(tuned.trials["pruned"].sum()) if tuned else math.nan,
                    "simulations": tuned.simulations if tuned else math.nan,
                }
            )
    df = pd.DataFrame(rows)
    if df.empty:
        return df
    order = {
        "source": {"paper": 0, "tuned": 1},
        "controller": {c: k for k, c in enumerate(CONTROLLERS)},
    }
    return df.sort_values(
        ["profile", "controller", "source"],
        key=lambda col: col.map(order[col.name]) if col.name in order else col,
    ).reset_index(drop=True)


def tuned_vs_paper(results: pd.DataFrame) -> pd.DataFrame:
    """Held-out delay of the tuned optimum against the paper's Table 4 (or a
    profile's own reference parameters) at base demand, random arrivals, paired
    by seed: per profile and controller, the reference's mean delay, the mean
    difference tuned - paper with its 95 % CI, Wilcoxon p and p_holm (Holm over
    the table's rows), and TOST against +-margin_s, pv.EQUIVALENCE_MARGIN_PCT of the
    reference's mean: eq_ci_low, eq_ci_high (the 90 % interval) and tost_p."""
    base = _base_random(results)
    rows = []
    groups = sorted(
        base.groupby(["profile", "controller"], sort=False),
        key=lambda item: (item[0][0], CONTROLLERS.index(item[0][1])),
    )
    for (profile, controller), sub in groups:
        wide = sub.pivot_table(index="seed", columns="params_source", values="delay_s")
        if not {"best", "paper"} <= set(wide.columns):
            continue
        both = wide[["best", "paper"]].dropna().sort_index()
        diff = (both["best"] - both["paper"]).to_numpy()
        low, high = statistics.mean_ci(diff)
        margin_s = pv.EQUIVALENCE_MARGIN_PCT / 100 * float(both["paper"].mean())
        sd = float(diff.std(ddof=1)) if len(diff) > 1 else math.nan
        eq = statistics.equivalence(float(diff.mean()), sd, len(diff), margin_s)
        rows.append(
            {
                "profile": profile,
                "controller": controller,
                "n": len(diff),
                "reference_mean": float(both["paper"].mean()),
                "diff_mean": float(diff.mean()),
                "ci_low": low,
                "ci_high": high,
                "p_value": statistics.wilcoxon_p(diff),
                "margin_s": margin_s,
                "eq_ci_low": eq.ci_low,
                "eq_ci_high": eq.ci_high,
                "tost_p": eq.p_value,
            }
        )
    columns = [
        "profile",
        "controller",
        "n",
        "reference_mean",
        "diff_mean",
        "ci_low",
        "ci_high",
        "p_value",
        "p_holm",
        "margin_s",
        "eq_ci_low",
        "eq_ci_high",
        "tost_p",
    ]
    table = pd.DataFrame(rows, columns=columns)
    table["p_holm"] = statistics.holm(table["p_value"])
    return table


def _paired_columns(m: pd.Series, short: str) -> dict[str, Any]:
    """One measure's paired comparison (a tuner.stages.statistics row) as table columns."""
    return {
        f"{short}_typ": m["baseline_mean"],
        f"{short}_ql": m["challenger_mean"],
        f"{short}_imp_pct": m["improvement_pct"],
        f"{short}_diff_ci_low": m["ci_low"],
        f"{short}_diff_ci_high": m["ci_high"],
        f"{short}_p": m["p_value"],
        f"{short}_p_holm": m["p_holm"],
    }


def _sorted(out: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    """Rows in scenario order, then by `keys` (arrivals and streets in their order)."""
    order = {
        "scenario": scenario_order,
        "arrivals": lambda a: ARRIVALS_ORDER.get(a, 2),
        "street": lambda s: STREETS_ORDER.get(s, 2),
    }
    sort = pd.DataFrame({k: out[k].map(order[k]) if k in order else out[k] for k in keys})
    return out.loc[sort.sort_values(keys, kind="mergesort").index].reset_index(drop=True)


def scenario_table(results: pd.DataFrame, arrivals: str, source: str) -> pd.DataFrame:
    """Table 5 (random) or 6 (platoon): per perturbed scenario, each of the
    paper's measures for Typ and QL-B with % improvement, the 95 % CI of the
    paired difference (typical - ql) and its Wilcoxon p, beside the paper's."""
    df = results[
        (results["arrivals"] == arrivals)
        & (results["street"] == "overall")
        & (results["params_source"] == source)
        & ~results["scenario"].map(is_base)
    ]
    if df.empty:
        return pd.DataFrame()
    long = comparison_tables.comparison_table(
        df, pv.MEASURES, baseline=registry.BASELINE, challenger=registry.CHALLENGER
    )
    rows = []
    for (profile, scenario), sub in long.groupby(["profile", "scenario"], sort=False):
        key = paper_key(profile, scenario)
        first = sub.iloc[0]
        row: dict[str, Any] = {
            "profile": profile,
            "scenario": scenario,
            "paper_scenario": key or "",
            "demand": demand_label(first["major_scale"], first["minor_scale"]),
            "n": int(sub["n"].min()),
        }
        paper = pv.paper_row(arrivals, key) if key else None
        for measure in pv.MEASURES:
            m = sub[sub["measure"] == measure].iloc[0]
            short = SHORT[measure]
            row.update(_paired_columns(m, short))
            for part in ("_typ", "_ql", "_imp_pct"):  # the paper's Typ, QL-B and %Imp
                row[f"paper_{short}{part}"] = paper[f"{measure}{part}"] if paper else math.nan
        rows.append(row)
    return _sorted(pd.DataFrame(rows), ["scenario", "profile"])


def demand_text(major_scale: float, minor_scale: float) -> str:
    """ "base", or each street's change, e.g. "major +20 %, minor -20 %"."""
    if major_scale == 1 and minor_scale == 1:
        return "base"
    return f"major {(major_scale - 1) * 100:+.0f} %, minor {(minor_scale - 1) * 100:+.0f} %"


def demand_label(major_scale: float, minor_scale: float) -> str:
    """The same in the paper's demand column: "base", or major then minor street,
    e.g. "+20%-20%" (the robustness perturbation's, whatever it is)."""
    if major_scale == 1 and minor_scale == 1:
        return "base"
    return f"{(major_scale - 1) * 100:+.0f}%{(minor_scale - 1) * 100:+.0f}%"


def comparison(results: pd.DataFrame, source: str) -> pd.DataFrame:
    """QL-B against typical control (the baseline) at every demand level and arrival
    type: per scenario, the paper's measures for both with QL-B's % improvement,
    the 95 % CI of the paired difference (typical - ql) and its Wilcoxon p."""
    df = results[(results["street"] == "overall") & (results["params_source"] == source)]
    if df.empty:
        return pd.DataFrame()
    long = comparison_tables.comparison_table(
        df, pv.MEASURES, baseline=registry.BASELINE, challenger=registry.CHALLENGER
    )
    rows = []
    keys = ["profile", "scenario", "arrivals"]
    for group, sub in long.groupby(keys, sort=False):
        first = sub.iloc[0]
        row: dict[str, Any] = {
            **dict(zip(keys, group, strict=True)),
            "demand": demand_text(first["major_scale"], first["minor_scale"]),
            "n": int(sub["n"].min()),
        }
        for measure in pv.MEASURES:
            row.update(_paired_columns(sub[sub["measure"] == measure].iloc[0], SHORT[measure]))
        rows.append(row)
    return _sorted(pd.DataFrame(rows), ["profile", "scenario", "arrivals"])


def timing_sheet(
    studies: Sequence[Study], data_by_name: Mapping[str, StudyData], timing: Timing
) -> pd.DataFrame:
    """The recommended signal timing: per profile and controller, each tuned
    parameter with its unit and meaning (the registry's `ParameterSpec`), then the
    intersection's timing constants (tuner.site.intersection.Timing) that both
    controllers share. Values are text, as an engineer would key them in (whole
    numbers for whole parameters, e.g. seconds; others, like beta, to 0.01)."""
    rows = []
    for study in studies:
        data = data_by_name.get(study.name)
        if data is None:
            continue
        profile = profile_of(study).name
        for spec in registry.get(study.controller).parameters:
            value = float(data.best[spec.name])
            rows.append(
                {
                    "profile": profile,
                    "controller": study.controller,
                    "parameter": spec.name,
                    "value": f"{value:.0f}" if spec.integer else f"{value:.2f}",
                    "unit": spec.unit,
                    "meaning": spec.meaning,
                }
            )
        if study.controller == registry.CHALLENGER:  # QL-B's Eq. 1 reads UB too
            rows.append(
                {
                    "profile": profile,
                    "controller": registry.CHALLENGER,
                    "parameter": "ub",
                    "value": f"{timing.max_green_upper_bound_s:g}",
                    "unit": "s",
                    "meaning": "upper bound of the max green",
                }
            )
    shared = [
        ("gmin1", timing.min_green_s[0], "min green, major street"),
        ("gmin2", timing.min_green_s[1], "min green, minor street"),
        ("yellow", timing.yellow_s, "yellow"),
        ("all_red", timing.all_red_s, "all-red"),
        ("gap", timing.gap_s, "unit extension (gap-out)"),
    ]
    rows += [
        {
            "profile": "",
            "controller": "both",
            "parameter": name,
            "value": f"{value:g}",
            "unit": "s",
            "meaning": meaning,
        }
        for name, value, meaning in shared
    ]
    return pd.DataFrame(
        rows, columns=["profile", "controller", "parameter", "value", "unit", "meaning"]
    )


def table8(results: pd.DataFrame, source: str) -> pd.DataFrame:
    """Average improvements (mean of the per-scenario % improvements over P-1 .. P-4),
    overall, major and minor street, per arrival type; ours beside the paper's.
    One row per measure as in the paper."""
    df = results[(results["params_source"] == source) & ~results["scenario"].map(is_base)]
    if df.empty:
        return pd.DataFrame()
    avg = comparison_tables.average_improvements(
        df, pv.MEASURES, baseline=registry.BASELINE, challenger=registry.CHALLENGER
    )
    rows = []
    for measure in pv.MEASURES:
        row: dict[str, str | float] = {"measure": pv.MEASURE_LABELS[measure].split(" ")[0]}
        for arrivals in pv.ARRIVAL_TYPES:
            for street in pv.STREET_LABELS:
                hit = avg[
                    (avg["arrivals"] == arrivals)
                    & (avg["street"] == street)
                    & (avg["measure"] == measure)
                ]
                row[f"{arrivals}_{street}_pct"] = (
                    float(hit["improvement_pct"].iloc[0]) if len(hit) else math.nan
                )
                row[f"{arrivals}_{street}_n"] = int(hit["n_scenarios"].iloc[0]) if len(hit) else 0
        for arrivals in pv.ARRIVAL_TYPES:
            for street in pv.STREET_LABELS:
                row[f"paper_{arrivals}_{street}_pct"] = pv.TABLE8_AVERAGE[arrivals][measure][street]
        rows.append(row)
    return pd.DataFrame(rows)


def max_outs_table(results: pd.DataFrame, source: str) -> pd.DataFrame:
    """Mean max-outs per one-hour run for scenarios 1-1 and 3-1 (the paper quotes
    them in its text), per arrivals, street and controller, beside the paper's."""
    wanted = results[(results["params_source"] == source) & (results["street"] != "overall")]
    wanted = wanted[
        [paper_key(p, s) in FIGURE_SCENARIOS for p, s in zip(wanted["profile"], wanted["scenario"])]
    ]
    if wanted.empty:
        return pd.DataFrame()
    rows = []
    means = comparison_tables.max_outs(
        wanted, baseline=registry.BASELINE, challenger=registry.CHALLENGER
    )
    for r in means.itertuples(index=False):
        key = paper_key(r.profile, r.scenario)
        assert key is not None  # `wanted` holds the paper's scenarios only
        quoted = pv.TEXT_MAX_OUTS.get((key, r.arrivals), {}).get(r.street, math.nan)
        rows.append(
            {
                "profile": r.profile,
                "scenario": r.scenario,
                "arrivals": r.arrivals,
                "street": r.street,
                registry.BASELINE: r.baseline,
                registry.CHALLENGER: r.challenger,
                "n": int(r.n_baseline),
                "paper_typical": quoted,
            }
        )
    return _sorted(pd.DataFrame(rows), ["scenario", "arrivals", "street"])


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
            row.update(_paired_columns(m, short))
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


def grid_simulations(study: Study) -> int | None:
    """What a full grid over the study's stepped space on its training seeds would
    cost in simulations (None when a parameter has no step)."""
    if any(p.step is None for p in study.space):
        return None
    return int(np.prod([len(p.grid()) for p in study.space])) * len(study.training_seeds)


def stale_studies(
    data: Iterable[StudyData], results: pd.DataFrame, profiles: Collection[str]
) -> list[str]:
    """Tuned studies (`data`: tuner.report.inputs.StudyData) of these profiles whose
    robustness runs used parameters other than their current best (tuned further
    afterwards)."""
    stale: set[str] = set()
    for d in data:
        profile = profile_of(d.study).name
        if profile not in profiles:
            continue
        used = results[
            (results["profile"] == profile)
            & (results["controller"] == d.study.controller)
            & (results["params_source"] == "best")
        ]["params"].unique()
        for text in used:
            params = json.loads(text)
            if any(
                abs(float(params.get(k, math.nan)) - float(v)) > 1e-9 for k, v in d.best.items()
            ):
                stale.add(d.study.name)
    return sorted(stale)


def untuned_studies(
    studies: Iterable[Study], data: Iterable[StudyData], profiles: Collection[str]
) -> list[str]:
    """The experiment's studies of these profiles with no tuned data."""
    tuned = {d.study.name for d in data}
    return [s.name for s in studies if s.name not in tuned and profile_of(s).name in profiles]
