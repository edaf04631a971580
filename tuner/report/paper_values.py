"""The paper's published numbers, as data, so the report can print them beside ours.

Transcribed exactly from /work/shared/paper/queue-length-signal-control.tex,
typos included (they are listed in ERRATA and flagged in the report, never
silently corrected). Table 4, the optimum parameters, is not repeated here: it
lives in each profile file, scenarios/profiles/*.toml, under `[paper_optimum]`.

Table numbers follow this project's convention (Table 3 the queue estimators,
4 optimum, 5 random arrivals, 6 platoon arrivals, 8 average improvements). The
LaTeX labels are tab_woQ, tab_par, tab_random, tab_platoon and tab_all; the
paper's own text calls the random-arrivals table "Table 7".

Scenario names are "P-S": profile P (1-3) and demand scenario S, numbered as
the paper numbers them (1 = major +20 % / minor +20 %, 2 = +20/-20, 3 = -20/+20,
4 = -20/-20); scenario 0, the base demand, has no row in the paper's tables.
"""

from __future__ import annotations

from tuner.vocabulary import PAPER_MEASURES

MEASURES = PAPER_MEASURES
MEASURE_LABELS = {"delay_s": "AvgDelay (s)", "stops": "NStops", "queue_m": "AvgQueue (m)"}
STREET_LABELS = {"overall": "Overall", "major": "Major St.", "minor": "Minor St."}
ARRIVAL_TYPES = ("random", "platoon")

# Scenario number -> (major street change, minor street change), as the paper prints it:
# each street's demand +-PERTURBATION.
PERTURBATION = 0.2
DEMAND_CHANGES = {
    1: ("+20%", "+20%"),
    2: ("+20%", "-20%"),
    3: ("-20%", "+20%"),
    4: ("-20%", "-20%"),
}

# One row per scenario: (AvgDelay Typ, QL-B, %Imp), (NStops ...), (AvgQueue ...).
# %Imp is printed as a whole percent; here it is a number of percent.
_Row = tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float]]

# Table 5 (tab_random): performance measures per demand scenario, random arrivals.
TABLE5_RANDOM: dict[str, _Row] = {
    "1-1": ((39.94, 21.98, 45), (3.84, 1.80, 53), (66.96, 20.76, 69)),
    "1-2": ((15.88, 15.59, 2), (1.11, 1.12, -1), (12.59, 10.94, 13)),
    # Printed "1.17": surely 12.17, since the %Imp column says 0 % ((12.20 -
    # 12.17) / 12.20 = 0.2 %); transcribed as printed. See ERRATA.
    "1-3": ((12.20, 1.17, 0), (0.75, 0.75, 0), (8.85, 8.76, 1)),
    "1-4": ((9.80, 9.45, 4), (0.62, 0.59, 5), (5.47, 5.22, 5)),
    "2-1": ((15.34, 15.45, -1), (1.21, 1.12, 7), (12.04, 12.82, -6)),
    "2-2": ((12.18, 11.52, 5), (0.88, 0.79, 10), (7.68, 7.35, 4)),
    "2-3": ((9.45, 8.52, 10), (0.61, 0.55, 10), (5.71, 4.80, 16)),
    "2-4": ((7.24, 7.07, 2), (0.47, 0.45, 4), (3.66, 3.46, 5)),
    "3-1": ((16.48, 16.43, 0), (1.27, 1.27, 0), (11.42, 11.88, -4)),
    "3-2": ((12.83, 12.32, 4), (1.00, 0.89, 11), (7.23, 6.73, 7)),
    "3-3": ((11.14, 10.95, 2), (0.71, 0.70, 1), (6.50, 6.40, 2)),
    "3-4": ((8.74, 8.55, 2), (0.58, 0.56, 3), (4.03, 3.83, 5)),
}

# Table 6 (tab_platoon): the same for platoon arrivals on the major street.
TABLE6_PLATOON: dict[str, _Row] = {
    "1-1": ((39.18, 32.07, 18), (4.89, 4.09, 17), (25.54, 13.14, 49)),
    "1-2": ((29.83, 29.17, 2), (4.14, 4.13, 0), (7.71, 6.80, 12)),
    "1-3": ((14.38, 13.90, 3), (1.04, 0.99, 5), (6.43, 5.97, 7)),
    "1-4": ((12.90, 12.71, 1), (0.97, 0.94, 3), (3.89, 3.69, 5)),
    "2-1": ((37.38, 36.94, 1), (5.98, 5.98, 0), (7.02, 6.46, 8)),
    "2-2": ((36.35, 36.05, 1), (6.16, 6.14, 0), (4.04, 3.79, 6)),
    "2-3": ((14.55, 14.26, 2), (1.18, 1.16, 2), (3.95, 3.69, 7)),
    "2-4": ((13.44, 13.30, 1), (1.13, 1.12, 1), (2.55, 2.44, 4)),
    "3-1": ((27.09, 26.80, 1), (3.55, 3.55, 0), (7.99, 7.55, 5)),
    "3-2": ((25.53, 25.04, 2), (3.66, 3.62, 1), (4.49, 4.07, 9)),
    "3-3": ((13.23, 12.95, 2), (1.01, 0.99, 2), (4.41, 4.16, 6)),
    "3-4": ((12.06, 11.73, 3), (0.97, 0.94, 3), (2.71, 2.48, 9)),
}

TABLES_BY_ARRIVALS = {"random": TABLE5_RANDOM, "platoon": TABLE6_PLATOON}
# What the printed typos surely are: (arrivals, scenario, paper_row key) -> value. The
# tables above keep the printed value; the report marks it "(sic)" with this one.
CORRECTIONS = {("random", "1-3", "delay_s_ql"): 12.17}

# Table 3 (tab_woQ; this project calls it Table 3, the estimators' table): the
# end-of-red queue estimators at p = 50 %, a single approach under a fixed-time
# signal (45 s red, capacity about 1,000 veh/h), per degree of saturation rho.
# Per rho: (true mean QL in veh, (Est. 1, Est. 2, Est. 3) means in veh,
# (RMSE 1, RMSE 2, RMSE 3) in veh, (%RMSE 1, %RMSE 2, %RMSE 3) printed as whole
# percents). The paper's column heads are "%sqrt(CV_i)/EN_i"; the printed values
# are RMSE_i / true mean QL (checked in the tests: 1.30 / 5.65 = 23 %).
ESTIMATORS = ("est1", "est2", "est3")
_Table3Row = tuple[
    float, tuple[float, float, float], tuple[float, float, float], tuple[float, float, float]
]
TABLE3_ESTIMATORS: dict[float, _Table3Row] = {
    0.50: (5.65, (5.83, 5.98, 6.36), (1.30, 0.72, 1.33), (23, 13, 24)),
    0.60: (7.18, (7.08, 7.32, 7.59), (1.43, 1.04, 1.28), (20, 15, 18)),
    0.70: (8.39, (8.27, 8.58, 8.87), (1.73, 1.02, 1.19), (21, 12, 14)),
    0.80: (10.31, (10.29, 10.67, 10.93), (1.56, 1.39, 1.67), (15, 14, 16)),
    0.88: (12.52, (12.73, 12.99, 13.14), (2.06, 1.60, 1.72), (16, 13, 14)),
    0.985: (18.01, (18.81, 19.15, 19.26), (3.45, 3.37, 3.45), (19, 19, 19)),
}
TABLE3_PENETRATION = 0.5

# Table 8 (tab_all): average % improvement of QL-B over typical actuated control,
# arrivals -> measure -> street -> percent. The "overall" columns equal the mean
# of the twelve scenario %Imp values of Tables 5 and 6, rounded (checked in the
# tests), so that is how the paper averages.
TABLE8_AVERAGE: dict[str, dict[str, dict[str, float]]] = {
    "random": {
        "delay_s": {"overall": 6, "major": 3, "minor": 7},
        "stops": {"overall": 9, "major": 6, "minor": 3},
        "queue_m": {"overall": 10, "major": 6, "minor": 8},
    },
    "platoon": {
        "delay_s": {"overall": 3, "major": 1, "minor": 5},
        "stops": {"overall": 3, "major": 2, "minor": 3},
        "queue_m": {"overall": 11, "major": 9, "minor": 7},
    },
}

# Numbers the paper quotes in its text (section 4), per scenario and arrivals:
# max-outs in the one-hour run under typical actuated control (street -> count).
TEXT_MAX_OUTS = {
    ("1-1", "random"): {"major": 17, "minor": 30},
    ("1-1", "platoon"): {"major": 1, "minor": 33},
    # "there are 11 max outs for scenario 3-1 as opposed to 30 for scenario 1-1"
    # (minor street; the arrival type is not stated, the figures are platoon).
    ("3-1", "platoon"): {"minor": 11},
}
# The minor street's average queue under typical control read off Figs. 7-8.
TEXT_TYPICAL_MINOR_QUEUE_M = {"1-1": 300.0, "3-1": 65.0}

# The paper's statement that estimation errors can be ignored in control from this
# CV penetration rate on (section 2.2: "when queue length estimation errors are
# ignored with p >= 50 %").
CV_IGNORABLE_PENETRATION = 0.5

# Not the paper's: the margin of the claims of no difference (optimum, beta_same,
# cv_ignorable), as a % of the reference's mean delay (the paper's parameters', or
# QL-B's from true queues). Two delays closer than this count as the same, if the
# held-out seeds show it (two one-sided tests, TOST, at 5 %). A third of the paper's
# average delay gain with random arrivals (6 %), under its platoon gain (3 %).
EQUIVALENCE_MARGIN_PCT = 2.0

# The paper's claims, each checked against our numbers in the report's summary: the
# paper's words as templates, their numbers filled in from the tables above (and from
# the profiles' [paper_optimum], its Table 4) by tuner.report.claims.
CLAIMS = {
    "abstract": "QL-B improves delay, stops and queue on average ({arrivals} arrivals; paper "
    "{delay_s:.0f} %, {stops:.0f} %, {queue_m:.0f} %)",
    "all_better": "QL-B performs better at all profiles, scenarios and measures (the paper's "
    "own tables: not better in {not_better} of {pairs}, worse in {worse})",
    "largest": "the largest delay improvement is in scenario {scenario}, {demand} "
    "({arrivals}: {delay_pct:.0f} %)",
    "minor_street": "the delay savings are mostly on the minor street (paper: major "
    "{random_major:.0f} % / minor {random_minor:.0f} % random, {platoon_major:.0f} % / "
    "{platoon_minor:.0f} % platoon)",
    "platoon_smaller": "improvements are smaller with platoon arrivals (paper: delay "
    "{random:.0f} % random, {platoon:.0f} % platoon)",
    "optimum": "the paper's Table 4 parameters are the optimum (here: in every study, the "
    "tuned optimum's held-out delay at base demand is shown to be no lower than theirs by "
    "more than {margin_pct:g} % of it: the lower one-sided test of TOST)",
    "beta_same": "beta is the same ({beta}) for every profile (here: the paper's parameters, "
    "with that beta in every profile, are shown to be as good as each profile's tuned QL-B "
    "parameters on held-out seeds, within {margin_pct:g} % of their delay)",
    "gmax_close_lb": "gmax1 is close to LB1 and gmax2 to LB2 (the paper's largest gap: "
    "{gap_s:.0f} s; here: typical control with QL-B's LBs as its max greens ties with its "
    "tuned max greens on held-out seeds)",
    "max_outs_minor": "in scenario {scenario} typical control maxes out mostly on the minor "
    "street (paper, per hour: major {random_major} / minor {random_minor} random, "
    "{platoon_major} / {platoon_minor} platoon)",
    "queue_growth": "under typical control the minor-street queue grows far larger in "
    "{large} than in {small} (paper, Figs. 7-8: about {large_m:.0f} m against {small_m:.0f} m; "
    "here 'far larger' means at least twice)",
    "est2_best": "Est. 2 has the lowest RMSE of the three estimators at every rho (Table 3, "
    "p = {p_pct:.0f} %)",
    "est2_rmse": "Est. 2's RMSE is {low:.0f} % to {high:.0f} % of the true mean queue (text "
    "before Table 3)",
    "cv_ignorable": "at p >= {p_pct:.0f} % the estimation errors can be ignored in control "
    "(section 2.2): QL-B's delay from CV estimates is shown to be within +-{margin_pct:g} % "
    "of its delay from true queues (TOST)",
}

# The paper's own inconsistencies, kept as printed and listed here for the report.
ERRATA = (
    "Table 5, row 1-3: QL-B AvgDelay is printed 1.17 s; with Typ 12.20 s and "
    "%Imp 0 % it is surely 12.17 s.",
    "The text after Table 6 says scenario 1-1 (random arrivals) improves average "
    "delay by 53 % and stops by 45 %; Table 5 prints delay 45 % and stops 53 %.",
    "The text before Table 3 lists five demand levels (600, 700, 800, 900 and 985 veh/h) "
    "for the table's six rows (rho 0.50 ... 0.985; rho = 0.88 is 880 veh/h at the stated "
    "capacity of about 1,000 veh/h).",
)
# Not errors: three %Imp values differ by under one point from what the printed
# (rounded) means give, because the paper rounds %Imp from unrounded means:
# Table 6 1-1 NStops 17 % (16.4 % from 4.89/4.09), 3-1 AvgQueue 5 % (5.5 %),
# 3-4 AvgQueue 9 % (8.5 %). The tests allow for this.


def paper_row(arrivals: str, scenario: str) -> dict[str, float] | None:
    """One scenario of Table 5 (random) or 6 (platoon) as a flat dict, or None.

    Keys: `<measure>_typ`, `<measure>_ql`, `<measure>_imp_pct` for each of
    MEASURES.
    """
    row = TABLES_BY_ARRIVALS[arrivals].get(scenario)
    if row is None:
        return None
    out: dict[str, float] = {}
    for measure, (typ, ql, imp) in zip(MEASURES, row):
        out[f"{measure}_typ"] = typ
        out[f"{measure}_ql"] = ql
        out[f"{measure}_imp_pct"] = imp
    return out


def table3_row(rho: float) -> dict[str, float] | None:
    """One rho of Table 3 as a flat dict with tuner.stages.estimation's column names
    (true_mean_veh, est1_mean_veh, est1_rmse_veh, est1_rmse_pct, ...), or None
    when the paper has no row for that rho."""
    for paper_rho, row in TABLE3_ESTIMATORS.items():
        if abs(float(rho) - paper_rho) < 1e-6:
            return _table3_columns(row)
    return None


def table3_rows() -> list[dict[str, float]]:
    """Every rho of Table 3, in its order, each as `table3_row` gives it."""
    return [_table3_columns(row) for row in TABLE3_ESTIMATORS.values()]


def _table3_columns(row: _Table3Row) -> dict[str, float]:
    true, means, rmses, pcts = row
    out = {"true_mean_veh": true}
    for name, mean, rmse, pct in zip(ESTIMATORS, means, rmses, pcts, strict=True):
        out[f"{name}_mean_veh"] = mean
        out[f"{name}_rmse_veh"] = rmse
        out[f"{name}_rmse_pct"] = pct
    return out


def demand_change(scenario: str) -> str:
    """The paper's demand column, e.g. "+20%+20%" for scenario "1-1"; "base" for P-0."""
    number = int(str(scenario).rsplit("-", 1)[1])
    if number == 0:
        return "base"
    major, minor = DEMAND_CHANGES[number]
    return f"{major}{minor}"
