"""QL-B against typical control on the held-out seeds, paired by seed: the paper's
Tables 5 and 6 per perturbed scenario beside its values, the engineer's comparison at
every demand level, Table 8's average improvements and the max-outs of scenarios 1-1 and
3-1; with the rows' order and the demand labels the report shares."""

from __future__ import annotations

import math
from typing import Any

import pandas as pd

from tuner.controllers import registry
from tuner.report import paper_values as pv
from tuner.report.labels import FIGURE_SCENARIOS, SHORT, paper_key, scenario_order
from tuner.stages import comparison_tables
from tuner.vocabulary import is_base

ARRIVALS_ORDER = {"random": 0, "platoon": 1}
STREETS_ORDER = {"major": 0, "minor": 1}


def paired_columns(m: pd.Series, short: str) -> dict[str, Any]:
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
            row.update(paired_columns(m, short))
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
            row.update(paired_columns(sub[sub["measure"] == measure].iloc[0], SHORT[measure]))
        rows.append(row)
    return _sorted(pd.DataFrame(rows), ["profile", "scenario", "arrivals"])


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
