"""End-of-red queue-length estimators from connected vehicles (CVs).

Implements section 2.2 "Queue Length Estimation" of the reference paper
(/work/shared/paper/queue-length-signal-control.tex) for one approach and
one red interval, at CV penetration rate ``p``.  Equation numbers follow the
paper's numbered equations: Eq. 3 (split N = N' + N''), Eq. 4 (known p and
lambda), Eq. 5 (same form with estimated p_hat, lambda_hat), Eq. 6 (overflow
case), Eq. 8 (Est. 2) and Eq. 9 (Est. 3).  Table 1 gives the p/lambda
estimators, Table 2 the three estimator combinations.

Observation (Table 1 "Information"): ``l`` = queue position (vehicles from
the stop line) of the last CV in the queue, ``t`` = time after the start of
red at which it joined the queue, ``m`` = number of CVs in the queue,
``R`` = red duration.

Edge cases (every choice is explicit; no division by zero anywhere):

* No CV in the queue (``l = 0``): ``est2`` and ``est3`` have no observed
  vehicles to scale and return ``0.0``.  This is only a lower bound: the
  queue may hold unobserved non-CV vehicles.  ``est1_known`` returns
  ``(1 - p) * lambda * R``, the expected number of unobserved arrivals over
  the whole red.  ``t`` is ignored when ``l = 0`` (there is no last CV).
* ``t = 0`` in ``est3`` (the last CV joined at the very start of red, so all
  ``l`` vehicles were already queued): lambda_2 = (l - m)/t + m/R is
  undefined and the simplified form m + R(l - m)/t diverges as t -> 0+ when
  l > m.  ``est3`` then falls back to Est. 2 evaluated at t = 0, i.e.
  ``l + (l - m)`` (see ``est3``).
* All estimators are lower bounds in the paper's sense: CVs that already left
  the stop line are not seen (section 2.2.1).

Overflow case: ``est_overflow`` implements Eq. 6 with known p and lambda, and
``akcelik_overflow_queue_veh`` the cycle-by-cycle overflow queue E(Q_i) in
Akcelik's (1980) published form (the paper's printed form is garbled).
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TypeGuard

from tuner.errors import InputError

__all__ = [
    "ESTIMATORS",
    "CVObservation",
    "akcelik_overflow_queue_veh",
    "est1_known",
    "est2",
    "est3",
    "est_overflow",
    "estimate_queue_veh",
    "get_estimator",
    "is_connected",
    "QueueSource",
    "TRUE_QUEUES",
    "validate_penetration",
]


def _is_int(value: object) -> TypeGuard[int]:
    return isinstance(value, int) and not isinstance(value, bool)


def _is_real(value: object) -> TypeGuard[float]:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _require_non_negative_finite(name: str, value: object, fix: str) -> float:
    if not _is_real(value) or not math.isfinite(value) or value < 0:
        raise ValueError(f"{name} must be a finite number >= 0, got {value!r}: {fix}")
    return float(value)


@dataclass(frozen=True)
class CVObservation:
    """CV information scanned at the end of red (Table 1: L, T, M and R).

    Attributes:
        last_cv_position_veh: l, queue position (vehicles counted from the stop
            line) of the last CV in the queue; 0 when no CV is in the queue.
        last_cv_join_time_s: t, seconds after the start of red at which that
            CV joined the queue (0 <= t <= R).  Ignored when l = 0.
        cvs_in_queue: m, number of CVs in the queue (m <= l; m >= 1 when
            l >= 1 because the last CV is itself queued; m = 0 when l = 0).
        red_s: R, red duration in seconds (> 0).
    """

    last_cv_position_veh: int
    last_cv_join_time_s: float
    cvs_in_queue: int
    red_s: float

    def __post_init__(self) -> None:
        l_pos = self.last_cv_position_veh
        m = self.cvs_in_queue
        if not _is_int(l_pos) or l_pos < 0:
            raise ValueError(
                f"last_cv_position_veh must be an int >= 0, got {l_pos!r}: pass the "
                "last CV's queue position counted from the stop line, or 0 if no CV "
                "is queued"
            )
        if not _is_int(m) or m < 0:
            raise ValueError(
                f"cvs_in_queue must be an int >= 0, got {m!r}: pass the number of CVs in the queue"
            )
        red = self.red_s
        if not _is_real(red) or not math.isfinite(red) or red <= 0:
            raise ValueError(
                f"red_s must be a finite number > 0, got {red!r}: pass the red duration in seconds"
            )
        t = _require_non_negative_finite(
            "last_cv_join_time_s",
            self.last_cv_join_time_s,
            "pass the seconds after the start of red at which the last CV queued",
        )
        if t > red:
            raise ValueError(
                f"last_cv_join_time_s must be <= red_s ({red!r}), got {t!r}: the "
                "last CV must join the queue during the red"
            )
        if l_pos == 0 and m != 0:
            raise ValueError(
                f"cvs_in_queue must be 0 when last_cv_position_veh is 0, got {m}: "
                "set last_cv_position_veh to the last CV's queue position"
            )
        if m > l_pos:
            raise ValueError(
                f"cvs_in_queue must be <= last_cv_position_veh ({l_pos}), got {m}: "
                "no CV can be queued behind the last CV"
            )
        if l_pos >= 1 and m < 1:
            raise ValueError(
                f"cvs_in_queue must be >= 1 when last_cv_position_veh >= 1 (got "
                f"l={l_pos}, m={m}): the last CV is itself in the queue"
            )


def validate_penetration(p: float) -> float:
    """Return ``p`` as a float if it is a CV penetration rate in (0, 1].

    Raises:
        InputError: "penetration must be in (0, 1], got ..." otherwise
            (including NaN and non-numbers).
    """
    if not _is_real(p) or not (0.0 < p <= 1.0):
        raise InputError(f"penetration must be in (0, 1], got {p!r}")
    return float(p)


def est1_known(obs: CVObservation, penetration: float, arrival_rate_veh_s: float) -> float:
    """Est. 1 (Table 2): known p and lambda, Eq. 4 (= Eq. 5 with p_hat=p, lambda_hat=lambda).

    E(N | l, t, m, Q=0) = l + (1 - p) * lambda * (R - t).

    The second term is the expected number of non-CV arrivals after the last
    CV joined.  Edge case l = 0 (no CV queued): returns (1 - p) * lambda * R,
    the expected unobserved arrivals over the whole red; t is ignored.

    Args:
        obs: the end-of-red CV observation.
        penetration: p in (0, 1].
        arrival_rate_veh_s: lambda, arrival rate in vehicles per second (>= 0).
    """
    p = validate_penetration(penetration)
    lam = _require_non_negative_finite(
        "arrival_rate_veh_s", arrival_rate_veh_s, "pass the arrival rate in veh/s"
    )
    if obs.last_cv_position_veh == 0:
        return (1.0 - p) * lam * obs.red_s
    return obs.last_cv_position_veh + (1.0 - p) * lam * (obs.red_s - obs.last_cv_join_time_s)


def est2(obs: CVObservation) -> float:
    """Est. 2 (Table 2, Eq. 8): p_hat_1 = m/l, lambda_hat_1 = l/R plugged into Eq. 5.

    E(N | l, t, m, Q=0) = l + (1 - m/l)(l/R)(R - t) = l + (l - m)(1 - t/R).

    (The paper prints "(l - m/l)" in Eq. 8; the factor is 1 - p_hat_1 = 1 - m/l,
    which is what gives the printed right-hand side.)  Edge case l = 0 (no CV
    queued): p_hat_1 is undefined and there is nothing to scale, so returns 0.0,
    a lower bound on the queue.
    """
    l_pos = obs.last_cv_position_veh
    if l_pos == 0:
        return 0.0
    m = obs.cvs_in_queue
    return l_pos + (l_pos - m) * (1.0 - obs.last_cv_join_time_s / obs.red_s)


def est3(obs: CVObservation) -> float:
    """Est. 3 (Table 2, Eq. 9): p_hat_2 and lambda_hat_2 plugged into Eq. 5.

    With p_hat_2 = mt / (mt + (l - m)R) and lambda_hat_2 = (l - m)/t + m/R the
    long form l + (1 - p_hat_2) * lambda_hat_2 * (R - t) equals the simplified
    form m + R(l - m)/t for t > 0 (1 - p_hat_2 = (l - m)R / (mt + (l - m)R) and
    lambda_hat_2 = (mt + (l - m)R) / (tR), so their product is (l - m)/t).
    The simplified form is implemented.

    Edge cases:
        * l = 0 (no CV queued): nothing to scale, returns 0.0 (a lower bound).
        * t = 0 (last CV joined at the start of red, so all l vehicles were
          already queued): lambda_hat_2 is undefined and m + R(l - m)/t diverges
          as t -> 0+ when l > m.  Choice: return Est. 2 at t = 0, i.e.
          float(l) + (l - m).  Why: Est. 2's p_hat_1 = m/l and lambda_hat_1 =
          l/R stay defined at t = 0, the value is finite, and when l = m it
          equals l, the value est3 itself gives for every t > 0 in that case.
        * Small t > 0 is not capped: R(l - m)/t can be large.
    """
    l_pos = obs.last_cv_position_veh
    if l_pos == 0:
        return 0.0
    m = obs.cvs_in_queue
    t = obs.last_cv_join_time_s
    if t == 0:
        return float(l_pos) + (l_pos - m)
    return m + obs.red_s * (l_pos - m) / t


ESTIMATORS: dict[str, Callable[..., float]] = {
    "est1": est1_known,
    "est2": est2,
    "est3": est3,
}
"""Name -> estimator.  est1 needs (obs, penetration, arrival_rate_veh_s);
est2 and est3 need only (obs)."""


def get_estimator(name: str) -> Callable[..., float]:
    """Return the estimator registered under ``name`` in ``ESTIMATORS``.

    Raises:
        InputError: "unknown estimator 'x': choose one of est1, est2, est3".
    """
    if not isinstance(name, str) or name not in ESTIMATORS:
        choices = ", ".join(sorted(ESTIMATORS))
        raise InputError(f"unknown estimator '{name}': choose one of {choices}")
    return ESTIMATORS[name]


def estimate_queue_veh(
    name: str, obs: CVObservation, penetration: float, arrival_rate_veh_s: float
) -> float:
    """The end-of-red queue by estimator `name`; est1 is given the true p and lambda."""
    if name == "est1":
        return est1_known(obs, penetration, arrival_rate_veh_s)
    return get_estimator(name)(obs)


def is_connected(seed: int, vehicle_id: str, penetration: float) -> bool:
    """Whether a vehicle is a CV: a uniform draw from a stream of its own.

    The draw hashes (seed, vehicle id), so it uses none of SUMO's random
    streams: changing p changes nothing else about a run. It is also coupled
    across p: a vehicle connected at p is connected at every p' > p.
    """
    digest = hashlib.blake2b(f"{seed}/{vehicle_id}".encode(), digest_size=8).digest()
    return int.from_bytes(digest, "big") / 2.0**64 < penetration


def akcelik_overflow_queue_veh(
    degree_of_saturation: float, capacity_veh_per_cycle: float, cycle_index: int
) -> float:
    """Cycle-by-cycle overflow queue E(Q_i), Akcelik (1980), with the paper's symbols.

    E(Q_i) = (X i / 4) [ (rho - 1) + sqrt((rho - 1)^2 + 12 (rho - rho0)/(X i)) ]
    for rho > rho0 = 0.67 + X/600, else 0: Akcelik's
    N0 = (Q T / 4)[(x - 1) + sqrt((x - 1)^2 + 12 (x - x0)/(Q T))] with Q T = X i,
    the capacity of the i cycles since the start of the flow period, and x = rho.
    It is >= 0 and increases with rho and i; as i grows it tends, for rho < 1, to
    the steady state 3 (rho - rho0) / (2 (1 - rho)).

    The paper prints X i (rho - 1)/4 * sqrt(...) (after Eq. 6): without the
    leading (rho - 1) in the bracket, that is 0 at rho = 1 and negative for
    rho0 < rho < 1, so the published form is used.

    Args:
        degree_of_saturation: rho_hat = lambda_hat * C / X (>= 0).
        capacity_veh_per_cycle: X, capacity in vehicles per cycle (> 0; the paper's 24).
        cycle_index: i = 1, 2, 3, ... (int >= 1).
    """
    rho = _require_non_negative_finite(
        "degree_of_saturation", degree_of_saturation, "pass rho_hat = lambda_hat * C / X"
    )
    cap = capacity_veh_per_cycle
    if not _is_real(cap) or not math.isfinite(cap) or cap <= 0:
        raise ValueError(
            f"capacity_veh_per_cycle must be a finite number > 0, got {cap!r}: pass "
            "X, the capacity in vehicles per cycle (the paper uses 24)"
        )
    if not _is_int(cycle_index) or cycle_index < 1:
        raise ValueError(
            f"cycle_index must be an int >= 1, got {cycle_index!r}: pass i = 1, 2, 3, ..."
        )
    rho0 = 0.67 + cap / 600.0
    if rho <= rho0:
        return 0.0
    xi = float(cap) * cycle_index
    z = rho - 1.0
    return xi / 4.0 * (z + math.sqrt(z * z + 12.0 * (rho - rho0) / xi))


def est_overflow(
    obs: CVObservation, penetration: float, arrival_rate_veh_s: float, overflow_queue_veh: float
) -> float:
    """End-of-red queue when an overflow queue may be present, Eq. 6, with known
    p and lambda (as Est. 1):

    E(N_i | l, t, Q_i >= 0) = I(l in Q)[l + theta (C - t') + theta R]
                            + I(l in A)[l + theta delta]
                            + I(l = 0)[(1 - p)(E(Q_i) + theta R)]

    The observation picks the term (they are disjoint). l = 0: no CV queued,
    (1 - p)(E(Q_i) + lambda R), with E(Q_i) = `overflow_queue_veh` (e.g.
    `akcelik_overflow_queue_veh`). l >= 1: the last CV is in the overflow queue
    when it was queued as the red began (t = 0), else among the new arrivals,
    with delta = R - t. The paper defines neither theta nor t': theta is taken
    as (1 - p) lambda, the rate of the non-CV arrivals behind the last CV (as in
    Eq. 4), and t' (when that CV joined, in an earlier cycle) is not in the
    observation (l, t, m, R), so theta (C - t') is taken as 0, a lower bound.
    For l >= 1 this is then Est. 1: l + (1 - p) lambda (R - t).
    """
    p = validate_penetration(penetration)
    lam = _require_non_negative_finite(
        "arrival_rate_veh_s", arrival_rate_veh_s, "pass the arrival rate in veh/s"
    )
    if obs.last_cv_position_veh >= 1:
        return est1_known(obs, p, lam)
    queue = _require_non_negative_finite(
        "overflow_queue_veh", overflow_queue_veh, "pass E(Q_i), e.g. akcelik_overflow_queue_veh"
    )
    return (1.0 - p) * (queue + lam * obs.red_s)


@dataclass(frozen=True)
class QueueSource:
    """Where the QL controller's end-of-red queue counts come from: the true
    count of vehicles at or below 10 km/h (`true`), or an estimator applied to
    the CVs in the queue at penetration rate `penetration`."""

    estimator: str = "true"
    penetration: float = 1.0

    def __post_init__(self) -> None:
        if self.estimator != "true":
            get_estimator(self.estimator)
        validate_penetration(self.penetration)
        if self.estimator == "true" and self.penetration != 1.0:
            raise InputError(
                "penetration: true queues need no CVs; choose an estimator (est1, est2, est3) "
                "to control from CVs at p < 1"
            )


TRUE_QUEUES = QueueSource()
