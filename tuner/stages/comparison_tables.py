"""The robustness stage's tables, built from the paired comparisons and tests of
`tuner.stages.statistics`: pure functions on DataFrames, with the input described
there.

- `comparison_table`: the paired comparison of several measures (Table 5), its
  p-values adjusted by Holm over the whole table;
- `penetration_sweep`: the challenger run from connected-vehicle estimates at rate p
  against the baseline on the same scenario and seeds, and against the challenger
  from true queues (the loss the estimates cost);
- `max_outs`: the mean max-outs per run of both arms;
- `average_improvements`: Table 8's average improvement, the plain mean of the
  per-scenario % improvements over the perturbed scenarios (P-1 ... P-4): with the
  paper's Table 5 values this gives its 6 %, 9 % and 10 %;
- `league_table`: every controller against the baseline, ranked.

`comparison_table`, `league_table` and `penetration_sweep` each add p_holm, the
adjustment over the table's tests (one family). Nothing here simulates, plots or
reads files.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from tuner.simulation.estimators import TRUE_QUEUES
from tuner.stages.statistics import (
    COMPARISON_COLUMNS,
    group_keys,
    holm,
    improvement_pct,
    mean_ci,
    paired_comparison,
    wilcoxon_p,
)
from tuner.vocabulary import PAPER_MEASURES, is_base

_SWEEP_KEYS = ("profile", "scenario", "major_scale", "minor_scale", "arrivals", "params_source")


def comparison_table(
    df: pd.DataFrame,
    measures: Sequence[str] = PAPER_MEASURES,
    *,
    baseline: str,
    challenger: str,
    arm: str = "controller",
) -> pd.DataFrame:
    """`paired_comparison` for several measures, stacked (long format), plus p_holm:
    every row's p_value adjusted by `holm` over the whole table, one family (so pass
    one table's runs: Table 5 is the perturbed scenarios' random arrivals, street
    "overall"; pivot on measure)."""
    arms = {"baseline": baseline, "challenger": challenger, "arm": arm}
    table = pd.concat([paired_comparison(df, m, **arms) for m in measures], ignore_index=True)
    table["p_holm"] = holm(table["p_value"])
    return table


def penetration_sweep(
    results: pd.DataFrame,
    sweep: pd.DataFrame,
    measures: Sequence[str] = PAPER_MEASURES,
    streets: Sequence[str] = ("overall",),
    *,
    baseline: str,
    challenger: str,
) -> pd.DataFrame:
    """The challenger's improvement over the baseline against the CV penetration rate.

    `results` is the main stage (`tuner.stages.results.load_results`: true queues):
    it gives the baseline and the challenger from true queues. `sweep` is
    `tuner.stages.results.load_sweep`: the challenger from an estimator (column
    estimator) at rate p (column penetration). Only the sweep's scenarios (profile,
    scenario, arrivals, params_source, as present) and seeds are used, and the streets
    in `streets`.

    One row per scenario, arrivals, params source, street, measure and queue
    source: each (estimator, penetration) of the sweep, and the true-queue
    reference (estimator "true", penetration 1.0). Columns: the group keys,
    estimator, penetration, street, then those of `comparison_table` (n,
    baseline_mean, challenger_mean, improvement_pct, diff_mean, diff_sd, ci_low,
    ci_high: the 95 % t-interval of the mean paired difference baseline -
    challenger, p_value: Wilcoxon, p_holm: adjusted over the whole table), and
    - improvement_ci_low, improvement_ci_high: that interval as a % of
      baseline_mean (baseline_mean taken as fixed), the error bar of
      improvement_pct;
    - loss_n, loss_mean, loss_sd, loss_ci_low, loss_ci_high, loss_p,
      loss_p_holm (a family of its own: every loss test of the table): the
      challenger from estimates minus the challenger from true queues, paired by
      seed (positive: the estimates cost that much), and true_queues_mean, the
      challenger from true queues on those seeds; NaN on the reference rows.

    Rows are sorted by the group keys, measure (in the order given), then the
    sweep's rates ascending, the reference last.
    """
    keys = [k for k in _SWEEP_KEYS if k in sweep.columns and k in results.columns]
    sweep = sweep[sweep["street"].isin(streets)]
    if sweep.empty:
        columns = [
            *keys,
            "estimator",
            "penetration",
            "street",
            *COMPARISON_COLUMNS,
            "p_holm",
            "improvement_ci_low",
            "improvement_ci_high",
            "loss_n",
            "loss_mean",
            "loss_sd",
            "loss_ci_low",
            "loss_ci_high",
            "loss_p",
            "loss_p_holm",
            "true_queues_mean",
        ]
        return pd.DataFrame(columns=columns)
    wanted = sweep[[*keys, "seed"]].drop_duplicates()
    base = results[results["street"].isin(streets)].merge(wanted, on=[*keys, "seed"])
    baseline_runs = base[base["controller"] == baseline]
    reference = {"estimator": TRUE_QUEUES.estimator, "penetration": TRUE_QUEUES.penetration}
    true_queues = base[base["controller"] == challenger].assign(**reference)
    columns = [*keys, "estimator", "penetration", "street", "seed", "controller", *measures]
    frames = [baseline_runs.assign(**reference), true_queues]
    losses = []
    for (estimator, p), rows in sweep.groupby(["estimator", "penetration"], sort=True):
        rows = rows.assign(controller=challenger)
        frames += [baseline_runs.assign(estimator=estimator, penetration=p), rows]
        # The loss: estimates against true queues on this rate's seeds, the two queue
        # sources named by their own column.
        pair = pd.concat([true_queues.assign(penetration=p), rows])[columns]
        arms = {"baseline": TRUE_QUEUES.estimator, "challenger": estimator, "arm": "estimator"}
        losses += [paired_comparison(pair, m, **arms).assign(estimator=estimator) for m in measures]
    table = comparison_table(
        pd.concat(frames, ignore_index=True)[columns],
        measures,
        baseline=baseline,
        challenger=challenger,
    )
    table["improvement_ci_low"] = table["ci_low"] / table["baseline_mean"] * 100.0
    table["improvement_ci_high"] = table["ci_high"] / table["baseline_mean"] * 100.0
    loss = pd.concat(losses, ignore_index=True)
    group = [*keys, "estimator", "penetration", "street", "measure"]
    loss = pd.DataFrame(
        {
            **{k: loss[k] for k in group},
            "loss_n": loss["n"],
            "loss_mean": -loss["diff_mean"],
            "loss_sd": loss["diff_sd"],
            "loss_ci_low": -loss["ci_high"],
            "loss_ci_high": -loss["ci_low"],
            "loss_p": loss["p_value"],
            "loss_p_holm": holm(loss["p_value"]),
            "true_queues_mean": loss["baseline_mean"],
        }
    )
    table = table.merge(loss, on=group, how="left")
    order = {m: k for k, m in enumerate(measures)}
    table["_m"] = table["measure"].map(order)
    table["_ref"] = table["estimator"] == TRUE_QUEUES.estimator
    table = table.sort_values(
        [*keys, "street", "_m", "_ref", "estimator", "penetration"], kind="mergesort"
    )
    return table.drop(columns=["_m", "_ref"]).reset_index(drop=True)


def max_outs(
    df: pd.DataFrame, *, baseline: str, challenger: str, arm: str = "controller"
) -> pd.DataFrame:
    """Mean max-outs per run of the baseline and the challenger (as column `arm`
    names them), per group (as `paired_comparison`).

    Columns: the group keys, then baseline, challenger (mean max-outs per one run)
    and n_baseline, n_challenger (runs averaged). The street "overall" sums both
    phases.
    """
    keys = group_keys(df, arm)
    grouped = df.groupby([*keys, arm], sort=False, dropna=False)["max_outs"]
    table = grouped.agg(["mean", "count"]).unstack(arm)
    out = pd.DataFrame(index=table.index)
    for role, name in (("baseline", baseline), ("challenger", challenger)):
        present = ("mean", name) in table.columns
        out[role] = table[("mean", name)] if present else np.nan
        out[f"n_{role}"] = table[("count", name)].fillna(0).astype(int) if present else 0
    return out.reset_index()


def average_improvements(
    df: pd.DataFrame,
    measures: Sequence[str] = PAPER_MEASURES,
    include_base: bool = False,
    *,
    baseline: str,
    challenger: str,
    arm: str = "controller",
) -> pd.DataFrame:
    """Table 8: the mean of the per-scenario % improvements of the challenger over
    the baseline (as `comparison_table`), per arrival type, street and measure, over
    the perturbed scenarios (labels P-1 ... P-4; with ``include_base`` also P-0) of
    every profile.

    Columns: arrivals, street, measure, improvement_pct (the mean), n_scenarios
    (how many scenario improvements were averaged), min_pct, max_pct.
    For the paper's layout: ``.pivot(index="measure", columns=["arrivals",
    "street"], values="improvement_pct")``.

    When params_source is present, only the source of the perturbed scenarios is
    used (the base-demand "paper" runs of a ``--params best`` stage are left out).
    """
    if "params_source" in df.columns:
        perturbed_sources = df.loc[~df["scenario"].map(is_base), "params_source"].unique()
        if len(perturbed_sources) > 1:
            raise ValueError(
                f"several params_source values in perturbed scenarios: {list(perturbed_sources)}; "
                "filter the table to one"
            )
        if len(perturbed_sources) == 1:
            df = df[df["params_source"] == perturbed_sources[0]]
    if not include_base:
        df = df[~df["scenario"].map(is_base)]
    table = comparison_table(df, measures, baseline=baseline, challenger=challenger, arm=arm)
    rows = []
    for (arrivals, street, measure), sub in table.groupby(
        ["arrivals", "street", "measure"], sort=False
    ):
        values = sub["improvement_pct"].dropna()
        rows.append(
            {
                "arrivals": arrivals,
                "street": street,
                "measure": measure,
                "improvement_pct": float(values.mean()),
                "n_scenarios": len(values),
                "min_pct": float(values.min()),
                "max_pct": float(values.max()),
            }
        )
    columns = [
        "arrivals",
        "street",
        "measure",
        "improvement_pct",
        "n_scenarios",
        "min_pct",
        "max_pct",
    ]
    return pd.DataFrame(rows, columns=columns)


def league_table(
    df: pd.DataFrame, measures: Sequence[str] = PAPER_MEASURES, *, baseline: str
) -> pd.DataFrame:
    """Every controller against `baseline`, paired by seed, per group (as
    `paired_comparison`), controller and measure.

    Columns: the group keys, measure, controller, n (its seeds), mean, ci_low,
    ci_high (t-interval of its mean over seeds), rank (1 = the lowest mean of the
    group and measure), then against the baseline on the seeds both ran:
    n_pairs, baseline_mean, diff_mean (baseline - controller: positive is
    better), diff_ci_low, diff_ci_high, p_value (Wilcoxon), p_holm (adjusted over
    every test of the table, one family) and improvement_pct. The baseline's own
    row compares it with itself (diff 0, p NaN).
    """
    keys = group_keys(df, "controller")
    index = [*keys, "seed", "controller"]
    if df.duplicated(index).any():
        raise ValueError(f"duplicate runs for the same {', '.join(index)}")
    rows = []
    for measure in measures:
        wide = df.set_index(index)[measure].unstack("controller")
        if baseline not in wide.columns:
            continue
        for group, sub in wide.groupby(level=list(range(len(keys))), sort=False, dropna=False):
            for controller in sub.columns:
                values = sub[controller].dropna().to_numpy(dtype=float)
                if not len(values):
                    continue
                pairs = sub[[baseline, controller]].dropna().to_numpy(dtype=float)
                diff = pairs[:, 0] - pairs[:, 1]
                low, high = mean_ci(values)
                diff_low, diff_high = mean_ci(diff)
                base_mean = float(pairs[:, 0].mean()) if len(pairs) else math.nan
                own_mean = float(pairs[:, 1].mean()) if len(pairs) else math.nan
                rows.append(
                    {
                        **dict(zip(keys, group, strict=True)),
                        "measure": measure,
                        "controller": controller,
                        "n": len(values),
                        "mean": float(values.mean()),
                        "ci_low": low,
                        "ci_high": high,
                        "n_pairs": len(pairs),
                        "baseline_mean": base_mean,
                        "diff_mean": float(diff.mean()) if len(diff) else math.nan,
                        "diff_ci_low": diff_low,
                        "diff_ci_high": diff_high,
                        "p_value": wilcoxon_p(diff),
                        "improvement_pct": improvement_pct(base_mean, own_mean),
                    }
                )
    columns = [
        *keys,
        "measure",
        "controller",
        "n",
        "mean",
        "ci_low",
        "ci_high",
        "rank",
        "n_pairs",
        "baseline_mean",
        "diff_mean",
        "diff_ci_low",
        "diff_ci_high",
        "p_value",
        "p_holm",
        "improvement_pct",
    ]
    table = pd.DataFrame(rows)
    if table.empty:
        return pd.DataFrame(columns=columns)
    table["p_holm"] = holm(table["p_value"])
    table["rank"] = table.groupby([*keys, "measure"], dropna=False)["mean"].rank(method="min")
    table["rank"] = table["rank"].astype(int)
    return table[columns]
