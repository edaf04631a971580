"""Paired statistics of the robustness stage: pure functions on DataFrames.

Input is a table like `tuner.stages.results.load_results`: one row per run and
street, with at least the columns scenario, arrivals, street, seed, the measure
and the column that names each run's arm (`controller` unless the caller says
otherwise); profile, major_scale, minor_scale and params_source are used as
grouping keys when present.

A comparison pits a challenger against a baseline, both named by the caller (the
paper's: QL-B against typical actuated control, `registry.CHALLENGER` against
`registry.BASELINE`). Both run on the same seeds, so the comparisons are paired by
seed: the difference of a seed is baseline - challenger (positive: the challenger
is better, for delay, stops and queues alike). A scenario's % improvement is the
paper's: (baseline mean - challenger mean) / baseline mean * 100, from the means
over the seeds both ran. Table 8's average improvement is the plain mean of the
per-scenario % improvements over the perturbed scenarios (P-1 ... P-4): with the
paper's Table 5 values this gives its 6 %, 9 % and 10 %.

The penetration sweep (`penetration_sweep`) pairs the same way: the challenger run
from connected-vehicle estimates at rate p against the baseline on the same
scenario and seeds, and against the challenger from true queues (the loss the
estimates cost).

Tests, all at level ALPHA:
- a difference: the two-sided Wilcoxon signed-rank test (`wilcoxon_p`), with
  Holm's adjustment (`holm`) over each table's tests, a family: `comparison_table`,
  `league_table` and `penetration_sweep` add it as p_holm;
- no difference: two one-sided t-tests (TOST, `equivalence`) against a margin
  the caller states.

Nothing here simulates, plots or reads files.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pandas as pd
from scipy import stats

from tuner.simulation.estimators import TRUE_QUEUES
from tuner.vocabulary import PAPER_MEASURES, is_base

_GROUP = (
    "profile",
    "scenario",
    "major_scale",
    "minor_scale",
    "arrivals",
    "params_source",
    "estimator",
    "penetration",
    "street",
)
_SWEEP_KEYS = ("profile", "scenario", "major_scale", "minor_scale", "arrivals", "params_source")
# The columns of `paired_comparison` after the group keys.
_COMPARISON = (
    "measure",
    "n",
    "baseline_mean",
    "challenger_mean",
    "improvement_pct",
    "diff_mean",
    "diff_sd",
    "ci_low",
    "ci_high",
    "p_value",
)
ALPHA = 0.05  # the level of every test
CONFIDENCE = 0.95  # of every t-interval of a mean; 1 - ALPHA


def _group_keys(df: pd.DataFrame, arm: str) -> list[str]:
    return [k for k in _GROUP if k in df.columns and k != arm]


def paired_differences(
    df: pd.DataFrame, measure: str, *, baseline: str, challenger: str, arm: str = "controller"
) -> pd.DataFrame:
    """One row per group and seed run by both arms (`baseline` and `challenger`, as
    column `arm` names them): the group keys, seed, then columns baseline and
    challenger (each arm's value of the measure) and diff (baseline - challenger).

    Seeds that only one arm ran are left out. Raises ValueError when a group holds
    the same seed and arm twice.
    """
    keys = _group_keys(df, arm)
    index = [*keys, "seed", arm]
    if df.duplicated(index).any():
        raise ValueError(f"duplicate runs for the same {', '.join(index)}")
    wide = df.set_index(index)[measure].unstack(arm)
    for name in (baseline, challenger):
        if name not in wide.columns:
            wide[name] = np.nan
    wide = wide[[baseline, challenger]].dropna().reset_index()
    wide.columns = [*keys, "seed", "baseline", "challenger"]
    wide["diff"] = wide["baseline"] - wide["challenger"]
    return wide


def improvement_pct(baseline_mean: float, challenger_mean: float) -> float:
    """The paper's % improvement: (baseline - challenger) / baseline * 100; 0 when
    both are 0, NaN when only the baseline is."""
    if baseline_mean == 0:
        return 0.0 if challenger_mean == 0 else math.nan
    return (baseline_mean - challenger_mean) / baseline_mean * 100.0


def mean_ci(diff: npt.ArrayLike, confidence: float = CONFIDENCE) -> tuple[float, float]:
    """t-interval of the mean of paired differences: mean +- t(n-1) * sd / sqrt(n),
    sd with ddof=1; (NaN, NaN) for n < 2."""
    values = np.asarray(diff, dtype=float)
    n = len(values)
    if n < 2:
        return math.nan, math.nan
    half = stats.t.ppf(0.5 + confidence / 2, n - 1) * values.std(ddof=1) / math.sqrt(n)
    return float(values.mean() - half), float(values.mean() + half)


def wilcoxon_p(diff: np.ndarray) -> float:
    """Two-sided Wilcoxon signed-rank p-value of paired differences.

    Pinned, not scipy's version-dependent default: zero differences are dropped
    (zero_method="wilcox", Wilcoxon's own rule: a seed on which both controllers
    did the same says nothing about which is better), then the exact null
    distribution of the n nonzero differences (method="exact": for our n of 4 to
    30 the normal approximation is poor at the small end, e.g. 0.068 for four
    positive differences against the exact 2 / 2^4 = 0.125, and exact is cheap).
    Tied |differences| get mid-ranks and the p-value is then conservative
    (scipy rounds the statistic toward the centre); measures in seconds, stops
    and metres rarely tie. NaN when fewer than 2 differences or every one is zero.
    """
    diff = np.asarray(diff, dtype=float)
    if len(diff) < 2 or not np.any(diff != 0):
        return math.nan
    return float(stats.wilcoxon(diff, zero_method="wilcox", method="exact").pvalue)


def holm(p_values: npt.ArrayLike) -> np.ndarray:
    """Holm's step-down adjustment of one family of p-values; NaN (no test) stays
    NaN and is not counted.

    Sorted ascending, the k-th smallest of m becomes max over j <= k of
    min(1, (m - j + 1) p_(j)). Rejecting where the adjusted p < ALPHA keeps the
    chance of any false rejection in the family at or below ALPHA whatever the
    tests' dependence (they share seeds and scenarios here), and rejects at least
    what Bonferroni does.
    """
    p = np.asarray(p_values, dtype=float)
    out = np.full(p.shape, np.nan)
    tested = np.flatnonzero(~np.isnan(p))
    order = tested[np.argsort(p[tested], kind="mergesort")]
    m = len(order)
    scaled = np.minimum(1.0, (m - np.arange(m)) * p[order])
    out[order] = np.maximum.accumulate(scaled)
    return out


@dataclass(frozen=True)
class Equivalence:
    """Two one-sided t-tests (TOST) of a mean paired difference against +-margin.

    `ci_low`, `ci_high` is the (1 - 2 ALPHA) t-interval of the mean: it lies
    inside (-margin, margin) exactly when both one-sided tests reject at ALPHA
    (`p_value`, the larger of their two p, < ALPHA). NaN for n < 2."""

    margin: float
    ci_low: float
    ci_high: float
    p_value: float

    @property
    def testable(self) -> bool:
        """Whether these seeds could show equivalence at all: the interval is
        narrower than the margin's band (2 x margin)."""
        return self.ci_high - self.ci_low < 2 * self.margin

    @property
    def equivalent(self) -> bool:
        """The difference is shown within +-margin (TOST)."""
        return -self.margin < self.ci_low and self.ci_high < self.margin

    @property
    def different(self) -> bool:
        """The difference is shown beyond the margin: the interval lies wholly
        above +margin or below -margin (the one-sided test at ALPHA)."""
        return self.ci_low > self.margin or self.ci_high < -self.margin

    @property
    def not_below(self) -> bool:
        """The difference is shown above -margin (the lower of the two tests alone:
        non-inferiority at ALPHA)."""
        return -self.margin < self.ci_low

    @property
    def below(self) -> bool:
        """The difference is shown below -margin."""
        return self.ci_high < -self.margin


def equivalence(diff_mean: float, diff_sd: float, n: int, margin: float) -> Equivalence:
    """TOST of paired differences (mean, sd with ddof=1, n) against +-margin (> 0):
    p = max(P(T >= (mean + margin) / se), P(T <= (mean - margin) / se)), T with
    n - 1 degrees of freedom, se = sd / sqrt(n)."""
    if n < 2 or math.isnan(diff_sd):
        return Equivalence(margin, math.nan, math.nan, math.nan)
    se = diff_sd / math.sqrt(n)
    half = stats.t.ppf(1 - ALPHA, n - 1) * se
    if se == 0:
        p = 0.0 if abs(diff_mean) < margin else 1.0
    else:
        above = stats.t.sf((diff_mean + margin) / se, n - 1)  # H0: mean <= -margin
        below = stats.t.cdf((diff_mean - margin) / se, n - 1)  # H0: mean >= margin
        p = float(max(above, below))
    return Equivalence(margin, float(diff_mean - half), float(diff_mean + half), p)


def paired_comparison(
    df: pd.DataFrame, measure: str, *, baseline: str, challenger: str, arm: str = "controller"
) -> pd.DataFrame:
    """The challenger against the baseline on one measure, per group (profile,
    scenario, major_scale, minor_scale, arrivals, params_source, street: those
    present), the arms as column `arm` names them.

    Columns: the group keys, then
    - measure: the measure's name;
    - n: seeds run by both arms (the pairs);
    - baseline_mean, challenger_mean: means over those seeds;
    - improvement_pct: (baseline_mean - challenger_mean) / baseline_mean * 100 (the
      paper's);
    - diff_mean: mean of baseline - challenger per seed (= baseline_mean -
      challenger_mean);
    - diff_sd: their standard deviation (ddof=1; NaN for n < 2), for `equivalence`;
    - ci_low, ci_high: 95 % t-interval of diff_mean (NaN for n < 2);
    - p_value: two-sided Wilcoxon signed-rank p of the differences (NaN for
      n < 2 or all differences zero).
    """
    pairs = paired_differences(df, measure, baseline=baseline, challenger=challenger, arm=arm)
    keys = _group_keys(df, arm)
    rows = []
    for group, sub in pairs.groupby(keys, sort=False, dropna=False):
        baseline_mean = float(sub["baseline"].mean())
        challenger_mean = float(sub["challenger"].mean())
        diff = sub["diff"].to_numpy()
        low, high = mean_ci(diff)
        rows.append(
            {
                **dict(zip(keys, group, strict=True)),
                "measure": measure,
                "n": len(sub),
                "baseline_mean": baseline_mean,
                "challenger_mean": challenger_mean,
                "improvement_pct": improvement_pct(baseline_mean, challenger_mean),
                "diff_mean": float(diff.mean()),
                "diff_sd": float(diff.std(ddof=1)) if len(diff) > 1 else math.nan,
                "ci_low": low,
                "ci_high": high,
                "p_value": wilcoxon_p(diff),
            }
        )
    return pd.DataFrame(rows, columns=[*keys, *_COMPARISON])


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
            *_COMPARISON,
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
    keys = _group_keys(df, arm)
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
    keys = _group_keys(df, "controller")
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
