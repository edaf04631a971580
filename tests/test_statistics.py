"""tuner.stages.statistics and the tables of tuner.stages.comparison_tables on a small
hand-made table, every expected value worked by hand."""

import math

import pandas as pd
import pytest

from tuner.stages import comparison_tables
from tuner.stages.comparison_tables import average_improvements, comparison_table, max_outs
from tuner.stages.statistics import (
    equivalence,
    holm,
    improvement_pct,
    paired_comparison,
    paired_differences,
    wilcoxon_p,
)

# The paper's comparison: QL-B (the challenger) against typical actuated control.
ARMS = {"baseline": "typical", "challenger": "ql"}


def rows(scenario, arrivals, typical, ql, street="overall", source="best", seeds=None):
    """Runs of both controllers on seeds 1, 2, ... (delay_s given; stops = delay / 10)."""
    seeds = seeds or range(1, max(len(typical), len(ql)) + 1)
    out = []
    for controller, values in (("typical", typical), ("ql", ql)):
        for seed, value in zip(seeds, values, strict=False):
            out.append(
                {
                    "profile": "profile1",
                    "scenario": scenario,
                    "arrivals": arrivals,
                    "params_source": source,
                    "street": street,
                    "controller": controller,
                    "seed": seed,
                    "delay_s": float(value),
                    "stops": value / 10.0,
                }
            )
    return out


@pytest.fixture
def table():
    data = []
    # 1-1 random: d = typ - ql = [1, 2, 3, 4], plus seed 5 run by typical only (left out).
    data += rows("1-1", "random", [10, 12, 14, 20, 1000], [9, 10, 11, 16])
    # 1-2 random: d = [1, -2, 3, 4, 5].
    data += rows("1-2", "random", [5, 6, 7, 8, 9], [4, 8, 4, 4, 4])
    # 1-3 random: identical results, d = [0, 0, 0].
    data += rows("1-3", "random", [3, 3, 3], [3, 3, 3])
    # 1-4 random: one seed only.
    data += rows("1-4", "random", [10], [8])
    # 1-0 random (base demand): 100 % better, must not enter Table 8's average;
    # and the paper's parameters at base demand (another params_source).
    data += rows("1-0", "random", [10, 10], [0, 0])
    data += rows("1-0", "random", [50, 50], [50, 50], source="paper")
    # 1-1 platoon: d = [-1, -2].
    data += rows("1-1", "platoon", [10, 10], [11, 12])
    return pd.DataFrame(data)


def get(result, **where):
    sub = result
    for column, value in where.items():
        sub = sub[sub[column] == value]
    assert len(sub) == 1, where
    return sub.iloc[0]


def test_paired_differences_by_hand(table):
    pairs = paired_differences(table, "delay_s", **ARMS)
    assert list(pairs.columns) == [
        "profile",
        "scenario",
        "arrivals",
        "params_source",
        "street",
        "seed",
        "baseline",
        "challenger",
        "diff",
    ]
    one = pairs[(pairs["scenario"] == "1-1") & (pairs["arrivals"] == "random")]
    # Seed 5 has no ql run: left out. d = typical - ql = [10 - 9, 12 - 10, 14 - 11, 20 - 16].
    assert list(one["seed"]) == [1, 2, 3, 4] and list(one["diff"]) == [1.0, 2.0, 3.0, 4.0]


def test_an_arm_that_never_ran_pairs_nothing_and_its_table_stays_numbers(table):
    # no sotl runs: no pairs, whichever arm it is, but the value columns are still float,
    # so the empty table joins another without turning its differences into objects
    ran = paired_differences(table, "delay_s", **ARMS)
    for arms in ({"baseline": "typical", "challenger": "sotl"}, {**ARMS, "baseline": "sotl"}):
        none = paired_differences(table, "delay_s", **arms)
        assert none.empty and list(none.columns) == list(ran.columns)
        assert list(none.dtypes[["baseline", "challenger", "diff"]]) == [float] * 3
        both = pd.concat([ran, none])
        assert both["diff"].dtype == float and both["diff"].sum() == ran["diff"].sum()


def test_paired_comparison_by_hand(table):
    result = paired_comparison(table, "delay_s", **ARMS)
    assert list(result.columns) == [
        "profile",
        "scenario",
        "arrivals",
        "params_source",
        "street",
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
    ]
    assert len(result) == 7

    r = get(result, scenario="1-1", arrivals="random")
    # Seed 5 has no ql run: n = 4. Means: typical (10+12+14+20)/4 = 14, ql (9+10+11+16)/4 = 11.5.
    assert r.n == 4 and r.baseline_mean == 14.0 and r.challenger_mean == 11.5
    # % improvement = (14 - 11.5) / 14 * 100 = 17.857142857...
    assert r.improvement_pct == pytest.approx(17.857142857142858)
    # d = [1, 2, 3, 4]: mean 2.5; sd = sqrt((1.5^2 + 0.5^2 + 0.5^2 + 1.5^2) / 3) = sqrt(5/3)
    # = 1.2909944; se = sd / 2 = 0.6454972; t(0.975, 3) = 3.1824463; half = t * se = 2.0542603;
    # CI = 2.5 -+ 2.0542603.
    assert r.diff_mean == 2.5
    assert r.ci_low == pytest.approx(0.4457397, abs=1e-6)
    assert r.ci_high == pytest.approx(4.5542603, abs=1e-6)
    # Wilcoxon: all four differences positive, ranks 1..4, W- = 0; exactly 1 of the 2^4
    # sign patterns has W- <= 0, two-sided p = 2 * 1/16 = 0.125.
    assert r.p_value == pytest.approx(0.125)

    r = get(result, scenario="1-2")
    # Means: typical 35/5 = 7, ql 24/5 = 4.8; % improvement = 2.2 / 7 * 100 = 31.4285714.
    assert (r.n, r.baseline_mean, r.challenger_mean) == (5, 7.0, 4.8)
    assert r.improvement_pct == pytest.approx(31.428571428571427)
    # d = [1, -2, 3, 4, 5]: mean 11/5 = 2.2; squared deviations 1.44 + 17.64 + 0.64 + 3.24
    # + 7.84 = 30.8, var = 30.8 / 4 = 7.7, sd = 2.7748874, se = sd / sqrt(5) = 1.2409674;
    # t(0.975, 4) = 2.7764451; half = t * se = 3.4454778; CI = 2.2 -+ 3.4454778.
    assert r.diff_mean == pytest.approx(2.2)
    assert r.ci_low == pytest.approx(-1.2454778, abs=1e-6)
    assert r.ci_high == pytest.approx(5.6454778, abs=1e-6)
    # Wilcoxon: |d| ranks 1..5, the only negative one has rank 2, W- = 2. Sign patterns
    # with W- <= 2: {}, {1}, {2} = 3 of 32; two-sided p = 2 * 3/32 = 0.1875.
    assert r.p_value == pytest.approx(0.1875)

    r = get(result, scenario="1-3")
    # All differences zero: improvement 0, CI [0, 0] (sd 0), no test (NaN).
    assert (r.n, r.improvement_pct, r.ci_low, r.ci_high) == (3, 0.0, 0.0, 0.0)
    assert math.isnan(r.p_value)

    r = get(result, scenario="1-4")
    # One pair: (10 - 8) / 10 = 20 %; no interval, no test.
    assert (r.n, r.improvement_pct) == (1, 20.0)
    assert math.isnan(r.ci_low) and math.isnan(r.ci_high) and math.isnan(r.p_value)

    r = get(result, scenario="1-1", arrivals="platoon")
    # Means 10 and 11.5: (10 - 11.5) / 10 = -15 %. d = [-1, -2]: mean -1.5, sd = 0.7071068,
    # se = 0.5, t(0.975, 1) = 12.7062047, half = 6.3531024. W+ = 0 of n = 2: p = 2 * 1/4.
    assert r.improvement_pct == pytest.approx(-15.0)
    assert r.ci_low == pytest.approx(-7.8531024, abs=1e-6)
    assert r.ci_high == pytest.approx(4.8531024, abs=1e-6)
    assert r.p_value == pytest.approx(0.5)

    # The base scenario keeps its two sources apart.
    assert get(result, scenario="1-0", params_source="best").improvement_pct == 100.0
    assert get(result, scenario="1-0", params_source="paper").improvement_pct == 0.0


def test_comparison_table_adjusts_its_p_values_as_one_family(table):
    """The delay tests of the fixture: 1-1 random p 0.125, 1-2 0.1875, 1-0 (best)
    d = [10, 10] and 1-1 platoon d = [-1, -2] p 0.5 each (n = 2, one sign:
    2 x 1/4); 1-3, 1-4 and 1-0 (paper) have no test. Holm over m = 4: 0.125 x 4
    = 0.5, 0.1875 x 3 = 0.5625, 0.5 x 2 = 1, then max(1, 0.5 x 1) = 1."""
    result = comparison_table(table, ("delay_s",), **ARMS)
    p = {(r.scenario, r.arrivals, r.params_source): r.p_holm for r in result.itertuples()}
    assert p[("1-1", "random", "best")] == pytest.approx(0.5)
    assert p[("1-2", "random", "best")] == pytest.approx(0.5625)
    assert p[("1-0", "random", "best")] == pytest.approx(1.0)
    assert p[("1-1", "platoon", "best")] == pytest.approx(1.0)
    assert math.isnan(p[("1-3", "random", "best")]) and math.isnan(p[("1-0", "random", "paper")])


def test_holm_by_hand():
    # Sorted: 0.005 x 4 = 0.02, 0.01 x 3 = 0.03, 0.03 x 2 = 0.06, 0.04 x 1 = 0.04 -> 0.06
    # (never below a smaller p's); the NaN is no test and not counted in m = 4.
    adjusted = holm([0.01, 0.04, 0.03, 0.005, math.nan])
    assert adjusted[:4] == pytest.approx([0.03, 0.06, 0.06, 0.02]) and math.isnan(adjusted[4])
    assert list(holm([0.5, 0.6])) == [1.0, 1.0]  # 0.5 x 2 = 1, capped; then max(1, 0.6)
    assert len(holm([])) == 0


def test_wilcoxon_is_exact_on_the_nonzero_differences():
    """Zeros are dropped and the exact distribution is used at every n, whatever
    scipy's default would do."""
    # 0, 0 and four positive differences: n = 4, W- = 0, 1 of 2^4 patterns: 2 / 16.
    assert wilcoxon_p([0.0, 0.0, 1.0, 2.0, 3.0, 4.0]) == pytest.approx(0.125)
    # One zero and 14 positive: exactly 2 / 2^14 = 1 / 8192. (The normal approximation
    # scipy's default falls back to from n = 14 with a zero gives 0.00098.)
    assert wilcoxon_p([0.0, *range(1, 15)]) == pytest.approx(1 / 8192, rel=1e-9)
    # Tied |d|: -1, 1 share rank 1.5, W- = 1.5 is rounded up to 2 (conservative):
    # P(W- <= 2) = 3/32 ({}, {1}, {2}), two-sided 6/32.
    assert wilcoxon_p([-1.0, 1.0, 2.0, 3.0, 4.0]) == pytest.approx(0.1875)


def test_equivalence_tost_by_hand():
    """d = [1, 2, 3]: mean 2, sd 1, se 1/sqrt(3). With 2 degrees of freedom the t
    CDF is F(t) = 1/2 + t / (2 sqrt(2 + t^2)), so with margin 4:
    P(T >= (2 + 4) / se = 6 sqrt(3)) = 1/2 - 3 sqrt(3) / sqrt(110) = 0.0045663,
    P(T <= (2 - 4) / se = -2 sqrt(3)) = 1/2 - sqrt(3/14) = 0.0370900: TOST p 0.03709.
    The 90 % interval: t(0.95, 2) = 0.9 / sqrt(0.095) = 2.9199856, half 1.6858545."""
    eq = equivalence(2.0, 1.0, 3, margin=4.0)
    assert eq.p_value == pytest.approx(0.5 - math.sqrt(3 / 14), abs=1e-9)
    assert (eq.ci_low, eq.ci_high) == pytest.approx((2 - 1.6858545, 2 + 1.6858545), abs=1e-6)
    assert eq.equivalent and eq.not_below and eq.testable
    # Margin 3: P(T <= -sqrt(3)) = 1/2 - sqrt(3) / (2 sqrt(5)) = 0.1127017; the interval
    # (width 3.37 < 6) reaches 3.69 > 3: testable, not shown equivalent, but above -3.
    eq = equivalence(2.0, 1.0, 3, margin=3.0)
    assert eq.p_value == pytest.approx(0.5 - math.sqrt(3) / (2 * math.sqrt(5)), abs=1e-9)
    assert eq.testable and not eq.equivalent and not eq.different and eq.not_below
    # Margin 0.2: the interval [0.31, 3.69] lies wholly above it: shown beyond the margin.
    eq = equivalence(2.0, 1.0, 3, margin=0.2)
    assert eq.different and not eq.below and not eq.equivalent
    # Margin 1.5: the interval is wider than the band (3.37 >= 3): not testable.
    assert not equivalence(2.0, 1.0, 3, margin=1.5).testable
    # No spread: shown exactly when the mean is inside; one pair: no test.
    assert equivalence(2.0, 0.0, 3, margin=3.0).p_value == 0.0
    assert equivalence(2.0, 0.0, 3, margin=1.0).p_value == 1.0
    assert math.isnan(equivalence(2.0, math.nan, 1, margin=1.0).p_value)


def test_average_improvements_table8(table):
    result = average_improvements(table, measures=("delay_s", "stops"), **ARMS)
    columns = [
        "arrivals",
        "street",
        "measure",
        "improvement_pct",
        "n_scenarios",
        "min_pct",
        "max_pct",
    ]
    assert list(result.columns) == columns
    r = get(result, arrivals="random", measure="delay_s")
    # Mean of the perturbed scenarios' improvements, base 1-0 (100 %) left out:
    # (17.857142857 + 31.428571429 + 0 + 20) / 4 = 69.285714286 / 4 = 17.321428571.
    assert r.n_scenarios == 4
    assert r.improvement_pct == pytest.approx(17.321428571428573)
    assert r.min_pct == 0.0
    assert r.max_pct == pytest.approx(31.428571428571427)
    # stops = delay / 10 in every row, so the same percentages.
    assert get(result, arrivals="random", measure="stops").improvement_pct == pytest.approx(
        17.321428571428573
    )
    r = get(result, arrivals="platoon", measure="delay_s")
    assert (r.n_scenarios, r.improvement_pct) == (1, pytest.approx(-15.0))

    # With the base scenario: only the perturbed scenarios' source ("best") counts,
    # (69.285714286 + 100) / 5 = 33.857142857.
    with_base = average_improvements(table, measures=("delay_s",), include_base=True, **ARMS)
    r = get(with_base, arrivals="random")
    assert (r.n_scenarios, r.improvement_pct) == (5, pytest.approx(33.857142857142854))


def test_paper_table5_averages_to_table8():
    """The paper's Table 5 (random) % improvements in delay average to Table 8's 6 %."""
    delay_imp = [45, 2, 0, 4, -1, 5, 10, 2, 0, 4, 2, 2]  # 1-1 ... 3-4
    assert round(sum(delay_imp) / 12) == 6  # 75 / 12 = 6.25


def test_max_outs_mean_per_run():
    df = pd.DataFrame(
        [
            {
                "scenario": "1-1",
                "arrivals": "random",
                "street": "minor",
                "controller": c,
                "seed": s,
                "max_outs": m,
            }
            for c, s, m in [("typical", 1, 30), ("typical", 2, 33), ("ql", 1, 10), ("ql", 2, 13)]
        ]
    )
    result = max_outs(df, **ARMS)
    r = get(result, street="minor")
    # typical (30 + 33) / 2 = 31.5, ql (10 + 13) / 2 = 11.5, two runs each.
    assert (r.baseline, r.challenger, r.n_baseline, r.n_challenger) == (31.5, 11.5, 2, 2)


def test_edge_cases():
    assert improvement_pct(0.0, 0.0) == 0.0
    assert math.isnan(improvement_pct(0.0, 1.0))
    assert math.isnan(wilcoxon_p([1.0]))
    assert math.isnan(wilcoxon_p([0.0, 0.0]))
    df = pd.DataFrame(rows("1-1", "random", [1, 2], [1, 2]) * 2)
    with pytest.raises(ValueError, match="duplicate"):
        paired_differences(df, "delay_s", **ARMS)


# --------------------------------------------------------------------------- penetration sweep


def sweep_tables():
    """Main stage and sweep of one scenario, worked by hand.

    Main (true queues), 1-1 random: typical [10, 12, 14, 40] on seeds 1-4, QL-B [9, 10, 11, 30];
    seed 4 has no sweep run, so it is left out everywhere. Scenario 1-2 is not swept (left
    out). The major street is in both tables but only "overall" is asked for.
    Sweep: QL-B from est2 at p = 0.5: [9.5, 11, 12]; at p = 1.0: [9, 10, 11] (= true).
    """
    main = []
    main += rows("1-1", "random", [10, 12, 14, 40], [9, 10, 11, 30])
    main += rows("1-1", "random", [20, 20, 20, 20], [1, 1, 1, 1], street="major")
    main += rows("1-2", "random", [5, 5, 5], [1, 1, 1])
    sweep = []
    for p, values in ((0.5, [9.5, 11, 12]), (1.0, [9, 10, 11])):
        for street in ("overall", "major"):
            for r in rows("1-1", "random", [], values, street=street):
                sweep.append({**r, "estimator": "est2", "penetration": p})
    return pd.DataFrame(main), pd.DataFrame(sweep)


def test_penetration_sweep_by_hand():
    from tuner.stages.comparison_tables import penetration_sweep

    main, sweep = sweep_tables()
    result = penetration_sweep(main, sweep, ("delay_s", "stops"), **ARMS)
    assert set(result["street"]) == {"overall"} and set(result["scenario"]) == {"1-1"}
    delay = result[result["measure"] == "delay_s"]
    # Rates ascending, the true-queue reference last.
    assert list(zip(delay["estimator"], delay["penetration"])) == [
        ("est2", 0.5),
        ("est2", 1.0),
        ("true", 1.0),
    ]
    assert list(result["measure"]) == ["delay_s"] * 3 + ["stops"] * 3

    r = get(delay, estimator="est2", penetration=0.5)
    # Typical on the sweep's seeds 1-3: mean 12; QL-B from est2: (9.5 + 11 + 12) / 3 = 10.8333.
    assert r.n == 3 and r.baseline_mean == 12.0 and r.challenger_mean == pytest.approx(32.5 / 3)
    # d = typ - ql = [0.5, 1, 2]: mean 7/6; % improvement (7/6) / 12 * 100 = 9.7222 %.
    assert r.diff_mean == pytest.approx(7 / 6)
    assert r.improvement_pct == pytest.approx(9.722222222)
    # sd = sqrt(((0.5 - 7/6)^2 + (1 - 7/6)^2 + (2 - 7/6)^2) / 2) = sqrt(7/12) = 0.7637626;
    # se = sd / sqrt(3) = 0.4409586; t(0.975, 2) = 4.3026527; half = 1.8972915.
    assert r.ci_low == pytest.approx(7 / 6 - 1.8972915, abs=1e-6)
    assert r.ci_high == pytest.approx(7 / 6 + 1.8972915, abs=1e-6)
    # As a % of typical's mean: the error bar of the 9.72 %.
    assert r.improvement_ci_low == pytest.approx((7 / 6 - 1.8972915) / 12 * 100, abs=1e-5)
    assert r.improvement_ci_high == pytest.approx((7 / 6 + 1.8972915) / 12 * 100, abs=1e-5)
    # All three differences positive: exact two-sided Wilcoxon p = 2 / 2^3 = 0.25.
    assert r.p_value == pytest.approx(0.25)
    # Against QL-B from true queues [9, 10, 11]: est - true = [0.5, 1, 1], mean 5/6.
    assert r.loss_n == 3 and r.loss_mean == pytest.approx(5 / 6)
    # sd = sqrt((1/9 + 1/36 + 1/36) / 2) = 0.2886751; se = 0.1666667; half = 0.7171088.
    assert r.loss_ci_low == pytest.approx(5 / 6 - 0.7171088, abs=1e-6)
    assert r.loss_ci_high == pytest.approx(5 / 6 + 0.7171088, abs=1e-6)
    assert r.loss_p == pytest.approx(0.25)
    assert r.loss_sd == pytest.approx(0.2886751, abs=1e-6) and r.true_queues_mean == 10.0
    # Two families: six improvement tests (delay and stops of three rows), each p 0.25:
    # 6 x 0.25 capped at 1; two loss tests (p = 1.0 has none): 2 x 0.25.
    assert list(result["p_holm"]) == [1.0] * 6
    assert r.loss_p_holm == pytest.approx(0.5)

    # p = 1.0 with est2 equal to true queues: the same improvement, no loss to test.
    one = get(delay, estimator="est2", penetration=1.0)
    ref = get(delay, estimator="true")
    # Reference: d = [1, 2, 3] on seeds 1-3 (seed 4 has no sweep run): 2 / 12 = 16.67 %.
    assert ref.n == 3 and ref.diff_mean == 2.0
    assert ref.improvement_pct == pytest.approx(100 / 6)
    for column in (
        "baseline_mean",
        "challenger_mean",
        "improvement_pct",
        "ci_low",
        "ci_high",
        "p_value",
    ):
        assert one[column] == pytest.approx(ref[column])
    assert one.loss_mean == 0 and one.loss_ci_low == 0 and one.loss_ci_high == 0
    assert math.isnan(one.loss_p)  # every difference zero: no test
    assert math.isnan(ref.loss_mean) and math.isnan(ref.loss_n)

    # Stops = delay / 10, so the % improvements are the delay ones.
    stops = get(result[result["measure"] == "stops"], estimator="est2", penetration=0.5)
    assert stops.improvement_pct == pytest.approx(r.improvement_pct)

    # Other streets on request; an empty sweep gives an empty table with the columns.
    assert set(penetration_sweep(main, sweep, ("delay_s",), ("major",), **ARMS)["street"]) == {
        "major"
    }
    empty = penetration_sweep(main, sweep.iloc[0:0], ("delay_s",), **ARMS)
    assert empty.empty and "improvement_ci_low" in empty.columns


def test_the_arms_may_be_named_by_another_column_and_either_be_the_baseline(table):
    """The controllers in a column of another name give the same tables; swapping the
    two arms negates every difference and keeps every test."""
    renamed = table.rename(columns={"controller": "policy"})
    arms = {**ARMS, "arm": "policy"}
    for compare in (paired_comparison, paired_differences):
        expected = compare(table, "delay_s", **ARMS)
        pd.testing.assert_frame_equal(compare(renamed, "delay_s", **arms), expected)
    measures = ("delay_s", "stops")
    expected = comparison_table(table, measures, **ARMS)
    pd.testing.assert_frame_equal(comparison_table(renamed, measures, **arms), expected)
    expected = average_improvements(table, measures, **ARMS)
    pd.testing.assert_frame_equal(average_improvements(renamed, measures, **arms), expected)
    counts = table.assign(max_outs=table["delay_s"] // 2)
    expected = max_outs(counts, **ARMS)
    renamed_counts = counts.rename(columns={"controller": "policy"})
    pd.testing.assert_frame_equal(max_outs(renamed_counts, **arms), expected)

    forward = paired_comparison(table, "delay_s", **ARMS)
    swapped = paired_comparison(table, "delay_s", baseline="ql", challenger="typical")
    assert list(swapped["baseline_mean"]) == list(forward["challenger_mean"])
    assert list(swapped["challenger_mean"]) == list(forward["baseline_mean"])
    assert list(swapped["diff_mean"]) == list(-forward["diff_mean"])
    pd.testing.assert_series_equal(swapped["p_value"], forward["p_value"])


def test_an_arm_column_among_the_group_keys_is_compared_not_grouped_on(table):
    """Typical control with the paper's parameters against the tuned ones at base
    demand: arms on params_source, which otherwise keeps them apart. 1-0 random:
    paper [50, 50], best [10, 10], d = [40, 40]: 80 % better; the scenarios run with
    one source only have no pairs."""
    typical = table[table["controller"] == "typical"]
    arms = {"baseline": "paper", "challenger": "best", "arm": "params_source"}
    result = paired_comparison(typical, "delay_s", **arms)
    assert "params_source" not in result.columns
    r = get(result, scenario="1-0")
    assert (r.n, r.baseline_mean, r.challenger_mean, r.diff_mean) == (2, 50.0, 10.0, 40.0)
    assert r.improvement_pct == 80.0 and len(result) == 1


def test_sweep_columns_do_not_change_the_main_comparison(table):
    """The main-stage table has no estimator / penetration columns: paired_comparison's
    groups and columns are as before."""
    result = paired_comparison(table, "delay_s", **ARMS)
    assert "estimator" not in result.columns and "penetration" not in result.columns


def test_league_table_by_hand():
    """Three controllers on three seeds; webster ran only seeds 1 and 2.
    typical: 10, 12, 14 (mean 12); ql: 9, 10, 11 (mean 10); webster: -, 15, 17.
    ql against typical: differences 1, 2, 3 -> mean 2, sd 1, t(2) = 4.303 ->
    2 +- 4.303 / sqrt(3) = [-0.484, 4.484]; improvement (12 - 10) / 12 = 16.7 %.
    webster against typical on seeds 1, 2: 12 - 15, 14 - 17 = -3, -3."""
    rows = []
    for controller, values in (
        ("typical", (10, 12, 14)),
        ("ql", (9, 10, 11)),
        ("webster", (None, 15, 17)),
    ):
        for seed, value in enumerate(values):
            if value is not None:
                rows.append(
                    {
                        "scenario": "1-1",
                        "arrivals": "random",
                        "street": "overall",
                        "controller": controller,
                        "seed": seed,
                        "delay_s": float(value),
                    }
                )
    league = comparison_tables.league_table(
        pd.DataFrame(rows), measures=("delay_s",), baseline="typical"
    )
    by = league.set_index("controller")
    assert by["rank"].to_dict() == {"typical": 2, "ql": 1, "webster": 3}
    assert by["n"].to_dict() == {"typical": 3, "ql": 3, "webster": 2}
    ql = by.loc["ql"]
    assert ql["mean"] == 10 and ql["diff_mean"] == 2 and ql["n_pairs"] == 3
    assert (ql["diff_ci_low"], ql["diff_ci_high"]) == pytest.approx((-0.484, 4.484), abs=1e-3)
    assert ql["improvement_pct"] == pytest.approx(100 * 2 / 12)
    assert (ql["ci_low"], ql["ci_high"]) == pytest.approx((10 - 2.484, 10 + 2.484), abs=1e-3)
    webster = by.loc["webster"]
    assert webster["n_pairs"] == 2 and webster["baseline_mean"] == 13
    assert webster["diff_mean"] == -3 and webster["improvement_pct"] == pytest.approx(-300 / 13)
    assert by.loc["typical", "diff_mean"] == 0 and math.isnan(by.loc["typical", "p_value"])
    # One family: ql p = 2 / 2^3 = 0.25, webster (n = 2, both negative) 2 / 4 = 0.5;
    # Holm: 0.25 x 2 = 0.5, then max(0.5, 0.5 x 1).
    assert ql["p_value"] == pytest.approx(0.25) and ql["p_holm"] == pytest.approx(0.5)
    assert webster["p_holm"] == pytest.approx(0.5) and math.isnan(by.loc["typical", "p_holm"])


# --------------------------------------------------------------------------- edges and contracts


def test_a_seed_run_twice_is_refused_naming_the_keys_even_with_different_values():
    df = pd.DataFrame(rows("1-1", "random", [1, 2], [1, 2]) + rows("1-1", "random", [5], [6]))
    message = (
        "duplicate runs for the same profile, scenario, arrivals, params_source, street, "
        "seed, controller"
    )
    with pytest.raises(ValueError) as paired:
        paired_differences(df, "delay_s", **ARMS)
    with pytest.raises(ValueError) as league:
        comparison_tables.league_table(df, measures=("delay_s",), baseline="typical")
    assert str(paired.value) == str(league.value) == message


def test_equivalence_with_one_degree_of_freedom_and_a_negative_mean():
    """d with mean 2, sd 1, n = 2: se = 1/sqrt(2), and with 1 degree of freedom the t
    CDF is F(t) = 1/2 + atan(t) / pi. Margin 4: P(T >= 6 sqrt(2)) = 0.0374, P(T <=
    -2 sqrt(2)) = 1/2 - atan(2 sqrt(2)) / pi = 0.1081734: TOST p 0.1081734. t(0.95, 1)
    = tan(0.45 pi) = 6.3137515, half 4.4644963."""
    eq = equivalence(2.0, 1.0, 2, margin=4.0)
    assert eq.p_value == pytest.approx(0.5 - math.atan(2 * math.sqrt(2)) / math.pi, abs=1e-9)
    half = math.tan(0.45 * math.pi) / math.sqrt(2)
    assert (eq.ci_low, eq.ci_high) == pytest.approx((2 - half, 2 + half), abs=1e-9)
    # The mirror image, mean -2 (n = 3 as in test_equivalence_tost_by_hand): now the
    # test against -margin is the larger, P(T >= (-2 + 4) / se = 2 sqrt(3)) = 0.0370900.
    eq = equivalence(-2.0, 1.0, 3, margin=4.0)
    assert eq.p_value == pytest.approx(0.5 - math.sqrt(3 / 14), abs=1e-9)
    assert eq.equivalent and not eq.below


def test_equivalence_of_one_pair_or_none_is_no_test_whatever_the_sd():
    for eq in (equivalence(2.0, 0.0, 1, margin=3.0), equivalence(2.0, math.nan, 4, margin=3.0)):
        assert eq.margin == 3.0
        assert math.isnan(eq.p_value) and math.isnan(eq.ci_low) and math.isnan(eq.ci_high)
        assert not (eq.testable or eq.equivalent or eq.different or eq.not_below or eq.below)


def test_equivalence_without_spread_on_the_margin_is_not_shown():
    """sd 0 and the mean exactly at the margin: the interval [3, 3] is not inside (-3, 3)."""
    eq = equivalence(3.0, 0.0, 3, margin=3.0)
    assert eq.p_value == 1.0 and not eq.equivalent and not eq.different


def test_paired_sd_by_hand(table):
    """diff_sd, ddof 1: sqrt(5/3) for d = [1, 2, 3, 4], sqrt(7.7) for [1, -2, 3, 4, 5],
    sqrt(0.5) for the two pairs [-1, -2]; NaN for one pair."""
    result = paired_comparison(table, "delay_s", **ARMS)
    assert get(result, scenario="1-1", arrivals="random").diff_sd == pytest.approx(math.sqrt(5 / 3))
    assert get(result, scenario="1-2").diff_sd == pytest.approx(math.sqrt(7.7))
    assert get(result, scenario="1-1", arrivals="platoon").diff_sd == pytest.approx(math.sqrt(0.5))
    assert math.isnan(get(result, scenario="1-4").diff_sd)


def test_one_pair_and_no_common_seed_give_nan_without_warnings(table, recwarn):
    """A group of one pair (1-4) and a controller that shares no seed with the baseline
    give NaN, not numpy's "Degrees of freedom <= 0" or "Mean of empty slice"."""
    paired_comparison(table, "delay_s", **ARMS)
    df = pd.DataFrame(
        [
            {
                "scenario": "1-1",
                "arrivals": "random",
                "street": "overall",
                "controller": c,
                "seed": s,
                "delay_s": v,
            }
            for c, s, v in (("typical", 1, 10.0), ("typical", 2, 12.0), ("webster", 3, 11.0))
        ]
    )
    webster = get(
        comparison_tables.league_table(df, measures=("delay_s",), baseline="typical"),
        controller="webster",
    )
    assert webster.n == 1 and webster.n_pairs == 0
    assert math.isnan(webster.baseline_mean) and math.isnan(webster.diff_mean)
    assert math.isnan(webster.improvement_pct) and math.isnan(webster.p_value)
    assert [str(w.message) for w in recwarn] == []


def test_a_group_key_left_empty_is_a_group_of_its_own():
    """Scenarios without a demand scale (major_scale NaN) are kept, not dropped by a groupby."""
    data = rows("1-1", "random", [10, 12], [9, 10]) + rows("1-2", "random", [5, 6], [4, 4])
    df = pd.DataFrame(data)
    df["major_scale"] = [1.2 if s == "1-1" else math.nan for s in df["scenario"]]
    df["max_outs"] = 3
    assert list(paired_comparison(df, "delay_s", **ARMS)["n"]) == [2, 2]
    assert len(max_outs(df, **ARMS)) == 2
    league = comparison_tables.league_table(df, measures=("delay_s",), baseline="typical")
    assert len(league) == 4 and list(league["rank"]) == [1, 2, 1, 2]  # ql, typical


def test_no_pairs_give_empty_tables_with_their_columns():
    """Only typical control ran: nothing to pair, compare or average."""
    df = pd.DataFrame(rows("1-1", "random", [10, 12], []))
    paired = paired_comparison(df, "delay_s", **ARMS)
    assert paired.empty and list(paired.columns)[-4:] == ["diff_sd", "ci_low", "ci_high", "p_value"]
    table = comparison_table(df, ("delay_s", "stops"), **ARMS)
    assert table.empty and list(table.columns) == [*paired.columns, "p_holm"]
    average = average_improvements(df, measures=("delay_s",), **ARMS)
    assert average.empty and list(average.columns) == [
        "arrivals",
        "street",
        "measure",
        "improvement_pct",
        "n_scenarios",
        "min_pct",
        "max_pct",
    ]
    league = comparison_tables.league_table(
        df.assign(controller="ql"), measures=("delay_s",), baseline="typical"
    )
    assert league.empty and list(league.columns) == [
        "profile",
        "scenario",
        "arrivals",
        "params_source",
        "street",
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


def test_comparison_table_rows_have_one_label_each(table):
    result = comparison_table(table, ("delay_s", "stops"), **ARMS)
    assert list(result.index) == list(range(14))


def test_average_improvements_keeps_the_measures_order_and_names_the_street(table):
    result = average_improvements(table, measures=("stops", "delay_s"), **ARMS)
    assert list(result["measure"]) == ["stops", "stops", "delay_s", "delay_s"]
    assert set(result["street"]) == {"overall"}


def test_average_improvements_refuses_two_sources_in_the_perturbed_scenarios(table):
    mixed = pd.concat([table, pd.DataFrame(rows("1-2", "random", [5], [4], source="paper"))])
    with pytest.raises(ValueError) as error:
        average_improvements(mixed, measures=("delay_s",), **ARMS)
    assert str(error.value) == (
        "several params_source values in perturbed scenarios: "
        "['best', 'paper']; filter the table to one"
    )


def test_max_outs_of_a_controller_that_did_not_run():
    """ql ran on the minor street only; typical nowhere: no mean, zero runs (integers)."""
    df = pd.DataFrame(
        [
            {
                "scenario": "1-1",
                "arrivals": "random",
                "street": street,
                "controller": "ql",
                "seed": 1,
                "max_outs": 7,
            }
            for street in ("minor", "major")
        ][:1]
    )
    result = max_outs(df, **ARMS)
    r = get(result, street="minor")
    assert math.isnan(r.baseline) and r.n_baseline == 0 and (r.challenger, r.n_challenger) == (7, 1)
    both = pd.concat([df, df.assign(street="major", controller="typical", max_outs=4)])
    result = max_outs(both, **ARMS)
    assert get(result, street="major").n_challenger == 0
    assert get(result, street="minor").n_baseline == 0
    assert result["n_challenger"].dtype.kind == result["n_baseline"].dtype.kind == "i"


def test_league_table_goes_on_past_a_controller_absent_from_a_group():
    """max_pressure (first in the controllers' order) ran in 1-1 only; 1-2 still ranks the
    other two. Ranks are integers."""
    data = []
    for scenario, controllers in (
        ("1-1", ("max_pressure", "ql", "typical")),
        ("1-2", ("ql", "typical")),
    ):
        for k, controller in enumerate(controllers):
            data += [
                {
                    "scenario": scenario,
                    "arrivals": "random",
                    "street": "overall",
                    "controller": controller,
                    "seed": s,
                    "delay_s": 10.0 + k + s,
                }
                for s in (1, 2)
            ]
    league = comparison_tables.league_table(
        pd.DataFrame(data), measures=("delay_s",), baseline="typical"
    )
    assert list(zip(league["scenario"], league["controller"], league["rank"])) == [
        ("1-1", "max_pressure", 1),
        ("1-1", "ql", 2),
        ("1-1", "typical", 3),
        ("1-2", "ql", 1),
        ("1-2", "typical", 2),
    ]
    assert league["rank"].dtype.kind == "i"


def test_penetration_sweep_columns_empty_or_not():
    from tuner.stages.comparison_tables import penetration_sweep

    main, sweep = sweep_tables()
    columns = [
        "profile",
        "scenario",
        "arrivals",
        "params_source",
        "estimator",
        "penetration",
        "street",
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
    assert list(penetration_sweep(main, sweep, ("delay_s",), **ARMS).columns) == columns
    assert list(penetration_sweep(main, sweep.iloc[0:0], ("delay_s",), **ARMS).columns) == columns


def test_penetration_sweep_pairs_on_the_keys_both_tables_have():
    """The main stage without params_source: the sweep's is ignored, the numbers stand."""
    from tuner.stages.comparison_tables import penetration_sweep

    main, sweep = sweep_tables()
    result = penetration_sweep(main.drop(columns="params_source"), sweep, ("delay_s",), **ARMS)
    assert "params_source" not in result.columns
    assert get(result, estimator="est2", penetration=0.5).diff_mean == pytest.approx(7 / 6)


def test_penetration_sweep_puts_the_reference_last_whatever_the_estimators_name():
    from tuner.stages.comparison_tables import penetration_sweep

    main, sweep = sweep_tables()
    result = penetration_sweep(main, sweep.assign(estimator="window"), ("delay_s",), **ARMS)
    assert list(zip(result["estimator"], result["penetration"])) == [
        ("window", 0.5),
        ("window", 1.0),
        ("true", 1.0),
    ]


def test_max_outs_of_arms_named_by_a_group_key():
    """Typical control with the paper's parameters against the tuned ones: arms on
    params_source, which is compared, not grouped on. paper (5 + 7) / 2 = 6, best 3."""
    df = pd.DataFrame(
        [
            {
                "scenario": "1-0",
                "arrivals": "random",
                "street": "minor",
                "controller": "typical",
                "params_source": source,
                "seed": seed,
                "max_outs": m,
            }
            for source, seed, m in (("paper", 1, 5), ("paper", 2, 7), ("best", 1, 3))
        ]
    )
    result = max_outs(df, baseline="paper", challenger="best", arm="params_source")
    assert "params_source" not in result.columns and len(result) == 1
    r = get(result, street="minor")
    assert (r.baseline, r.challenger, r.n_baseline, r.n_challenger) == (6.0, 3.0, 2, 1)


def test_max_outs_rows_in_the_order_the_groups_come():
    df = pd.DataFrame(
        [
            {
                "scenario": scenario,
                "arrivals": "random",
                "street": "minor",
                "controller": "typical",
                "seed": 1,
                "max_outs": m,
            }
            for scenario, m in (("1-2", 5), ("1-1", 9), ("1-0", 1))
        ]
    )
    assert list(max_outs(df, **ARMS)["scenario"]) == ["1-2", "1-1", "1-0"]
