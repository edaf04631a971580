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
over the seeds both ran (`paired_comparison`). The tables built from these
comparisons are in `tuner.stages.comparison_tables`.

Tests, all at level ALPHA:
- a difference: the two-sided Wilcoxon signed-rank test (`wilcoxon_p`), with
  Holm's adjustment (`holm`) over each table's tests, a family;
- no difference: two one-sided t-tests (TOST, `equivalence`) against a margin
  the caller states.

Nothing here simulates, plots or reads files.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pandas as pd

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
# The columns of `paired_comparison` after the group keys.
COMPARISON_COLUMNS = (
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


def group_keys(df: pd.DataFrame, arm: str) -> list[str]:
    """The grouping keys among `df`'s columns, the arm's own column left out."""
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
    keys = group_keys(df, arm)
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
    from scipy import stats  # lazily: scipy.stats takes 1-2 s to import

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
    from scipy import stats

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
    from scipy import stats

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
    keys = group_keys(df, arm)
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
    return pd.DataFrame(rows, columns=[*keys, *COMPARISON_COLUMNS])
