"""Hand-worked tests for tuner.simulation.estimators (paper section 2.2, Eqs. 4-9, Tables 1-2)."""

import dataclasses
import math
import re

import pytest

from tuner.errors import InputError
from tuner.simulation.estimators import (
    ESTIMATORS,
    CVObservation,
    QueueSource,
    akcelik_overflow_queue_veh,
    est1_known,
    est2,
    est3,
    est_overflow,
    estimate_queue_veh,
    get_estimator,
    is_connected,
    validate_penetration,
)


def obs(l_pos, t, m, red):
    return CVObservation(
        last_cv_position_veh=l_pos, last_cv_join_time_s=t, cvs_in_queue=m, red_s=red
    )


BASE = obs(6, 30.0, 3, 45.0)  # l=6, t=30, m=3, R=45
EMPTY = obs(0, 0.0, 0, 45.0)  # no CV in the queue


def est3_long_form(l_pos, t, m, red):
    """Table 2, Est. 3 row, transcribed literally: l + (1 - p2) * lambda2 * (R - t)."""
    p2 = m * t / (m * t + (l_pos - m) * red)
    lam2 = (l_pos - m) / t + m / red
    return l_pos + (1 - p2) * lam2 * (red - t)


# ---------------------------------------------------------------- Est. 1 (Eq. 4)


def test_est1_base_case():
    # 6 + (1 - 0.5) * 0.2 * (45 - 30) = 6 + 0.5 * 0.2 * 15 = 6 + 1.5 = 7.5
    assert est1_known(BASE, 0.5, 0.2) == pytest.approx(7.5)


def test_est1_second_case():
    # l=4, m=1, t=20, R=40, p=0.25, lambda=0.4: 4 + 0.75 * 0.4 * 20 = 4 + 6 = 10.0
    assert est1_known(obs(4, 20.0, 1, 40.0), 0.25, 0.4) == pytest.approx(10.0)


def test_est1_full_penetration_returns_l():
    # p = 1: 6 + 0 * 0.2 * 15 = 6.0
    assert est1_known(BASE, 1.0, 0.2) == pytest.approx(6.0)


def test_est1_last_cv_at_end_of_red_returns_l():
    # t = R = 45: 6 + 0.5 * 0.2 * 0 = 6.0
    assert est1_known(obs(6, 45.0, 3, 45.0), 0.5, 0.2) == pytest.approx(6.0)


def test_est1_no_cv_returns_unobserved_arrivals_over_whole_red():
    # l = 0: (1 - 0.5) * 0.2 * 45 = 4.5
    assert est1_known(EMPTY, 0.5, 0.2) == pytest.approx(4.5)


def test_est1_no_cv_ignores_t():
    # l = 0 with t = 20 recorded: still (1 - 0.5) * 0.2 * 45 = 4.5, not 0.5 * 0.2 * 25 = 2.5
    assert est1_known(obs(0, 20.0, 0, 45.0), 0.5, 0.2) == pytest.approx(4.5)


@pytest.mark.parametrize("bad_rate", [-0.1, math.nan, math.inf])
def test_est1_rejects_bad_arrival_rate(bad_rate):
    with pytest.raises(ValueError, match="arrival_rate_veh_s"):
        est1_known(BASE, 0.5, bad_rate)


def test_est1_bad_arrival_rate_says_what_to_pass():
    expected = (
        "arrival_rate_veh_s must be a finite number >= 0, got -0.1: pass the arrival rate in veh/s"
    )
    with pytest.raises(ValueError, match=f"^{re.escape(expected)}$"):
        est1_known(BASE, 0.5, -0.1)


def test_est1_rejects_bad_penetration():
    with pytest.raises(ValueError, match=re.escape("penetration must be in (0, 1]")):
        est1_known(BASE, 0.0, 0.2)


# ---------------------------------------------------------------- Est. 2 (Eq. 8)


def test_est2_base_case():
    # 6 + (6 - 3) * (1 - 30/45) = 6 + 3 * (1/3) = 7.0
    assert est2(BASE) == pytest.approx(7.0)


def test_est2_second_case():
    # l=10, m=2, t=20, R=40: 10 + 8 * (1 - 0.5) = 14.0
    assert est2(obs(10, 20.0, 2, 40.0)) == pytest.approx(14.0)


def test_est2_equals_eq5_with_p1_lambda1():
    # Eq. 5 with p1 = 3/6 = 0.5, lambda1 = 6/45: 6 + 0.5 * (6/45) * 15 = 6 + 1 = 7.0
    p1, lam1 = 3 / 6, 6 / 45
    assert 6 + (1 - p1) * lam1 * (45 - 30) == pytest.approx(7.0)
    assert est2(BASE) == pytest.approx(6 + (1 - p1) * lam1 * (45 - 30))


def test_est2_no_cv_returns_zero():
    # l = 0: nothing to scale -> 0.0 (lower bound)
    assert est2(EMPTY) == 0.0


def test_est2_and_est3_with_one_cv_queued():
    # l = m = 1 (the only queued vehicle seen is a CV): est2 = 1 + 0 * (1 - 10/45) = 1.0,
    # est3 = 1 + 45 * 0 / 10 = 1.0; l = 1 is an observed queue, not the l = 0 lower bound
    one = obs(1, 10.0, 1, 45.0)
    assert est2(one) == 1.0 and est3(one) == 1.0


def test_est2_at_t_zero():
    # l=6, m=3, t=0: 6 + 3 * (1 - 0) = 9.0
    assert est2(obs(6, 0.0, 3, 45.0)) == pytest.approx(9.0)


# ---------------------------------------------------------------- Est. 3 (Eq. 9)


def test_est3_base_case():
    # m + R (l - m) / t = 3 + 45 * 3 / 30 = 3 + 4.5 = 7.5
    assert est3(BASE) == pytest.approx(7.5)


@pytest.mark.parametrize(
    ("l_pos", "t", "m", "red", "expected"),
    [
        # p2 = 90/(90+135) = 0.4, lambda2 = 0.1 + 3/45; 6 + 0.6*(1/6)*15 = 7.5 = 3 + 45*3/30
        (6, 30.0, 3, 45.0, 7.5),
        # p2 = 40/(40+320) = 1/9, lambda2 = 0.4 + 0.05 = 0.45; 10 + (8/9)*0.45*20 = 18
        # simplified: 2 + 40*8/20 = 2 + 16 = 18
        (10, 20.0, 2, 40.0, 18.0),
        # l = m: p2 = 60/60 = 1 -> 5 + 0 = 5; simplified 5 + 30*0/12 = 5
        (5, 12.0, 5, 30.0, 5.0),
        # t = R: p2 = 45/(45+135) = 0.25, (R - t) = 0 -> 4; simplified 1 + 45*3/45 = 4
        (4, 45.0, 1, 45.0, 4.0),
        # p2 = 20/270 = 2/27, lambda2 = 0.5 + 0.04 = 0.54; 7 + (25/27)*0.54*40 = 7 + 20 = 27
        # simplified: 2 + 50*5/10 = 27
        (7, 10.0, 2, 50.0, 27.0),
    ],
)
def test_est3_long_form_equals_simplified_form(l_pos, t, m, red, expected):
    assert est3_long_form(l_pos, t, m, red) == pytest.approx(expected)
    assert est3(obs(l_pos, t, m, red)) == pytest.approx(expected)


def test_est3_no_cv_returns_zero():
    # l = 0: nothing to scale -> 0.0 (lower bound), with and without a recorded t
    assert est3(EMPTY) == 0.0
    assert est3(obs(0, 10.0, 0, 45.0)) == 0.0


def test_est3_t_zero_falls_back_to_est2_at_t_zero():
    # t = 0, l=6, m=3: lambda2 undefined -> float(l) + (l - m) = 6 + 3 = 9.0 (= est2 at t=0)
    at_zero = obs(6, 0.0, 3, 45.0)
    assert est3(at_zero) == pytest.approx(9.0)
    assert est3(at_zero) == pytest.approx(est2(at_zero))


def test_est3_t_zero_all_queued_are_cvs():
    # t = 0, l = m = 4: 4 + (4 - 4) = 4.0, the same value est3 gives for any t > 0 when l = m
    assert est3(obs(4, 0.0, 4, 45.0)) == pytest.approx(4.0)
    assert est3(obs(4, 9.0, 4, 45.0)) == pytest.approx(4.0)  # 4 + 45*0/9 = 4


def test_estimators_differ_on_base_case():
    # 7.0 (est2) vs 7.5 (est3): the tests can tell the formulas apart
    assert est2(BASE) != pytest.approx(est3(BASE))


# ---------------------------------------------------------------- CVObservation


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"l_pos": -1, "t": 0.0, "m": 0, "red": 45.0}, "last_cv_position_veh"),
        ({"l_pos": 2.5, "t": 0.0, "m": 1, "red": 45.0}, "last_cv_position_veh"),
        ({"l_pos": 3, "t": 10.0, "m": -1, "red": 45.0}, "cvs_in_queue"),
        ({"l_pos": 3, "t": -1.0, "m": 1, "red": 45.0}, "last_cv_join_time_s"),
        ({"l_pos": 3, "t": math.nan, "m": 1, "red": 45.0}, "last_cv_join_time_s"),
        ({"l_pos": 3, "t": 0.0, "m": 1, "red": 0.0}, "red_s"),
        ({"l_pos": 3, "t": 0.0, "m": 1, "red": -5.0}, "red_s"),
        ({"l_pos": 3, "t": 50.0, "m": 1, "red": 45.0}, "last_cv_join_time_s must be <= red_s"),
        ({"l_pos": 3, "t": 10.0, "m": 4, "red": 45.0}, "cvs_in_queue must be <= last_cv_position"),
        ({"l_pos": 3, "t": 10.0, "m": 0, "red": 45.0}, "cvs_in_queue must be >= 1"),
        ({"l_pos": 0, "t": 0.0, "m": 1, "red": 45.0}, "cvs_in_queue must be 0"),
    ],
)
def test_observation_validation_names_the_field(kwargs, field):
    with pytest.raises(ValueError, match=re.escape(field)):
        obs(**kwargs)


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (
            (-1, 0.0, 0, 45.0),
            "last_cv_position_veh must be an int >= 0, got -1: pass the last "
            "CV's queue position counted from the stop line, or 0 if no CV is queued",
        ),
        (
            (3, 10.0, 1.5, 45.0),
            "cvs_in_queue must be an int >= 0, got 1.5: pass the number of CVs in the queue",
        ),
        (
            (3, 0.0, 1, "60"),
            "red_s must be a finite number > 0, got '60': pass the red duration in seconds",
        ),
        (
            (3, 0.0, 1, True),
            "red_s must be a finite number > 0, got True: pass the red duration in seconds",
        ),
        (
            (3, -1.0, 1, 45.0),
            "last_cv_join_time_s must be a finite number >= 0, got -1.0: pass "
            "the seconds after the start of red at which the last CV queued",
        ),
        (
            (3, 50.0, 1, 45.0),
            "last_cv_join_time_s must be <= red_s (45.0), got 50.0: the last "
            "CV must join the queue during the red",
        ),
        (
            (0, 0.0, 1, 45.0),
            "cvs_in_queue must be 0 when last_cv_position_veh is 0, got 1: set "
            "last_cv_position_veh to the last CV's queue position",
        ),
        (
            (3, 10.0, 4, 45.0),
            "cvs_in_queue must be <= last_cv_position_veh (3), got 4: no CV "
            "can be queued behind the last CV",
        ),
        (
            (1, 10.0, 0, 45.0),
            "cvs_in_queue must be >= 1 when last_cv_position_veh >= 1 (got "
            "l=1, m=0): the last CV is itself in the queue",
        ),
    ],
)
def test_observation_errors_say_what_to_pass(args, expected):
    with pytest.raises(ValueError, match=f"^{re.escape(expected)}$"):
        obs(*args)


def test_observation_valid_edges_construct():
    assert EMPTY.last_cv_position_veh == 0
    assert obs(3, 45.0, 3, 45.0).last_cv_join_time_s == 45.0  # t = R and m = l allowed
    assert obs(1, 0.5, 1, 0.5).red_s == 0.5  # a red shorter than a second


def test_observation_is_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        BASE.red_s = 30.0


# ---------------------------------------------------------------- Akcelik overflow queue


def test_akcelik_paper_capacity():
    # X=24, i=1, rho=1.55: rho0 = 0.67 + 24/600 = 0.71
    # sqrt(0.55^2 + 12*0.84/24) = sqrt(0.3025 + 0.42) = sqrt(0.7225) = 0.85
    # (24/4) * (0.55 + 0.85) = 6 * 1.4 = 8.4
    assert akcelik_overflow_queue_veh(1.55, 24, 1) == pytest.approx(8.4)


def test_akcelik_second_cycle():
    # X=24, i=2 (Xi=48), rho=1.28: sqrt(0.28^2 + 12*0.57/48) = sqrt(0.0784 + 0.1425)
    # = sqrt(0.2209) = 0.47; 12 * (0.28 + 0.47) = 12 * 0.75 = 9.0
    assert akcelik_overflow_queue_veh(1.28, 24, 2) == pytest.approx(9.0)


def test_akcelik_positive_between_rho0_and_one():
    # X=24, i=2, rho=0.95: sqrt(0.05^2 + 12*0.24/48) = sqrt(0.0025 + 0.06) = sqrt(0.0625) = 0.25
    # 12 * (-0.05 + 0.25) = 12 * 0.2 = 2.4 (the paper's printed form gives -0.15)
    assert akcelik_overflow_queue_veh(0.95, 24, 2) == pytest.approx(2.4)


def test_akcelik_at_saturation():
    # X=6, i=4 (Xi=24), rho=1.0: rho0 = 0.67 + 6/600 = 0.68
    # sqrt(0 + 12*0.32/24) = sqrt(0.16) = 0.4; 6 * (0 + 0.4) = 2.4
    assert akcelik_overflow_queue_veh(1.0, 6, 4) == pytest.approx(2.4)


def test_akcelik_tends_to_the_steady_state_below_saturation():
    # rho=0.95, X=24: 3 (0.95 - 0.71) / (2 * 0.05) = 7.2, approached from below as i grows
    values = [akcelik_overflow_queue_veh(0.95, 24, i) for i in (1, 10, 100, 100_000)]
    assert values == sorted(values) and values[-1] == pytest.approx(7.2, abs=0.01)


@pytest.mark.parametrize("rho", [0.0, 0.5, 0.7, 0.71, 0.67 + 24 / 600])
def test_akcelik_zero_at_or_below_rho0(rho):
    # rho0 = 0.67 + 24/600 = 0.71; rho <= rho0 -> 0
    assert akcelik_overflow_queue_veh(rho, 24, 1) == 0.0


@pytest.mark.parametrize(
    ("args", "field"),
    [
        ((-0.1, 24, 1), "degree_of_saturation"),
        ((1.2, 0, 1), "capacity_veh_per_cycle"),
        ((1.2, 24, 0), "cycle_index"),
        ((1.2, 24, 1.5), "cycle_index"),
    ],
)
def test_akcelik_validation(args, field):
    with pytest.raises(ValueError, match=field):
        akcelik_overflow_queue_veh(*args)


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (
            (-0.1, 24, 1),
            "degree_of_saturation must be a finite number >= 0, got -0.1: "
            "pass rho_hat = lambda_hat * C / X",
        ),
        (
            (1.2, math.inf, 1),
            "capacity_veh_per_cycle must be a finite number > 0, got inf: "
            "pass X, the capacity in vehicles per cycle (the paper uses 24)",
        ),
    ],
)
def test_akcelik_errors_say_what_to_pass(args, expected):
    with pytest.raises(ValueError, match=f"^{re.escape(expected)}$"):
        akcelik_overflow_queue_veh(*args)


def test_akcelik_accepts_a_capacity_of_one_vehicle_per_cycle():
    # X = 1, i = 1, rho = 1: rho0 = 0.67 + 1/600; (1/4) sqrt(12 (1 - rho0)) = 0.4962
    assert akcelik_overflow_queue_veh(1.0, 1, 1) == pytest.approx(0.25 * math.sqrt(3.94))


def test_akcelik_is_zero_at_rho0_even_when_rho0_is_above_one():
    # X = 300: rho0 = 0.67 + 0.5 = 1.17; at rho = rho0 the queue is 0 (the formula past
    # rho0 would give 300/4 * 2 * 0.17 = 25.5 there)
    assert akcelik_overflow_queue_veh(0.67 + 300 / 600, 300, 1) == 0.0


# ---------------------------------------------------------------- Eq. 6 overflow estimator


def test_est_overflow_no_cv_adds_the_unseen_overflow_queue():
    # l=0, p=0.5, lambda=0.2, E(Q)=8.4, R=45: (1 - 0.5) * (8.4 + 0.2*45) = 0.5 * 17.4 = 8.7
    assert est_overflow(EMPTY, 0.5, 0.2, 8.4) == pytest.approx(8.7)
    # without an overflow queue it is Est. 1's unobserved arrivals: 0.5 * 9 = 4.5
    assert est_overflow(EMPTY, 0.5, 0.2, 0.0) == pytest.approx(4.5) == est1_known(EMPTY, 0.5, 0.2)


def test_est_overflow_last_cv_in_new_arrivals():
    # l=6, t=30, p=0.5, lambda=0.2: theta = 0.1, delta = 45 - 30 = 15: 6 + 0.1*15 = 7.5
    assert est_overflow(BASE, 0.5, 0.2, 8.4) == pytest.approx(7.5)


def test_est_overflow_with_one_cv_queued_is_est1():
    # l = 1, t = 30, p = 0.5, lambda = 0.2: 1 + 0.1 * 15 = 2.5, not the l = 0 term 8.7
    assert est_overflow(obs(1, 30.0, 1, 45.0), 0.5, 0.2, 8.4) == pytest.approx(2.5)


def test_est_overflow_last_cv_in_overflow_queue():
    # l=6, t=0 (queued as the red began), p=0.5, lambda=0.2, R=45: 6 + 0.1*(C - t') + 0.1*45
    # with C - t' taken as 0: 6 + 4.5 = 10.5; E(Q) is not used when a CV is seen
    assert est_overflow(obs(6, 0.0, 3, 45.0), 0.5, 0.2, 8.4) == pytest.approx(10.5)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((EMPTY, 0.5, 0.2, -0.15), "overflow_queue_veh must be a finite number >= 0"),
        ((EMPTY, 0.5, -0.2, 1.0), "arrival_rate_veh_s must be a finite number >= 0"),
        ((EMPTY, 0.0, 0.2, 1.0), "penetration must be in"),
    ],
)
def test_est_overflow_validation(args, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        est_overflow(*args)


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (
            (EMPTY, 0.5, 0.2, -0.15),
            "overflow_queue_veh must be a finite number >= 0, got -0.15: "
            "pass E(Q_i), e.g. akcelik_overflow_queue_veh",
        ),
        (
            (EMPTY, 0.5, -0.2, 1.0),
            "arrival_rate_veh_s must be a finite number >= 0, got -0.2: "
            "pass the arrival rate in veh/s",
        ),
    ],
)
def test_est_overflow_errors_say_what_to_pass(args, expected):
    with pytest.raises(ValueError, match=f"^{re.escape(expected)}$"):
        est_overflow(*args)


# ---------------------------------------------------------------- registry and penetration


def test_registry_contents():
    assert ESTIMATORS == {"est1": est1_known, "est2": est2, "est3": est3}
    assert get_estimator("est2") is est2
    assert get_estimator("est3")(BASE) == pytest.approx(7.5)  # 3 + 45*3/30


def test_estimate_queue_veh_gives_est1_the_true_p_and_lambda_and_the_others_the_cvs():
    # BASE (l=6, t=30, m=3, R=45) at p = 0.5, lambda = 0.4: est1 = 6 + 0.5 * 0.4 * 15 = 9.0;
    # est2 = 6 + 3 * (1 - 30/45) = 7.0 and est3 = 3 + 45 * 3 / 30 = 7.5 whatever p and lambda
    assert estimate_queue_veh("est1", BASE, 0.5, 0.4) == pytest.approx(9.0)
    assert estimate_queue_veh("est2", BASE, 0.5, 0.4) == pytest.approx(7.0)
    assert estimate_queue_veh("est3", BASE, 0.5, 0.4) == pytest.approx(7.5)
    with pytest.raises(ValueError, match="unknown estimator 'true'"):
        estimate_queue_veh("true", BASE, 0.5, 0.4)


@pytest.mark.parametrize("name", ["x", "est4", "EST1", ""])
def test_unknown_estimator(name):
    expected = f"unknown estimator '{name}': choose one of est1, est2, est3"
    with pytest.raises(ValueError, match=f"^{re.escape(expected)}$"):
        get_estimator(name)


def test_queue_source_is_true_counts_or_an_estimator_at_a_penetration():
    assert (QueueSource().estimator, QueueSource().penetration) == ("true", 1.0)
    assert QueueSource("est2", 0.5).penetration == 0.5
    with pytest.raises(InputError, match="^unknown estimator 'bogus': choose one of est1, est2"):
        QueueSource("bogus")
    expected = (
        "penetration: true queues need no CVs; choose an estimator (est1, est2, est3) "
        "to control from CVs at p < 1"
    )
    with pytest.raises(InputError, match=f"^{re.escape(expected)}$"):
        QueueSource("true", 0.5)
    with pytest.raises(InputError, match=re.escape("penetration must be in (0, 1], got 0")):
        QueueSource("est2", 0)


@pytest.mark.parametrize("p", [0.0, -0.1, 1.01, 2, math.nan])
def test_penetration_outside_range(p):
    with pytest.raises(ValueError, match=re.escape("penetration must be in (0, 1], got ")):
        validate_penetration(p)


@pytest.mark.parametrize("p", [1e-9, 0.3, 1, 1.0])
def test_penetration_inside_range(p):
    assert validate_penetration(p) == pytest.approx(float(p))


def test_a_vehicle_is_connected_exactly_when_its_draw_is_below_p():
    """The draw of vehicle major.0.1 with seed 7 is its blake2b digest 0x2396a793f35e435a
    as a fraction of 2^64, 0.13901755678249922: a CV at any p above it, not at p equal to
    it (draws below p, so the share of CVs is p)."""
    draw = 0x2396A793F35E435A / 2.0**64
    assert not is_connected(7, "major.0.1", draw)
    assert is_connected(7, "major.0.1", math.nextafter(draw, 1.0))
