"""A scripted `tuner.controllers.base.Observation`, a driver and the timing the
controller tests share, for controller tests without SUMO."""

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from tuner.site.intersection import Timing

NEVER_S = 1e9  # time since detection of a detector that has seen nothing
# The paper's timing constants: min greens 10 s / 5 s, 2 s yellow, 1 s all-red, 3 s gap.
TIMING = Timing(
    min_green_s=(10.0, 5.0), yellow_s=2.0, all_red_s=1.0, gap_s=3.0, max_green_upper_bound_s=300.0
)


@dataclass
class Scripted:
    """Readings a test sets: each phase's time since detection, its queue, and the
    distance to the stop line of each vehicle on its approach."""

    time_since_detection_s: Sequence[float] = (NEVER_S, NEVER_S)
    queues_veh: Sequence[float] = (0.0, 0.0)
    distances_m: Sequence[Sequence[float]] = ((), ())
    detection_in_s: Sequence[float] | None = None  # the time to each loop's next detection

    def earliest_detection_s(self, phase: int) -> float:
        return 0.0 if self.detection_in_s is None else self.detection_in_s[phase]

    def queue_veh(self, phase: int) -> float:
        return self.queues_veh[phase]

    def approaching_veh(self, phase: int, within_m: float) -> int:
        return sum(distance_m <= within_m for distance_m in self.distances_m[phase])

    def approaching_red_veh(self, green: int, within_m: float) -> int:
        others = (p for p in range(len(self.distances_m)) if p != green)
        return sum(self.approaching_veh(p, within_m) for p in others)


def detected(*times_s: Sequence[float], queues: Callable[[float], Sequence[float]] | None = None):
    """A script for `play`: phase k's stop-bar loop sees a vehicle at each time in
    `times_s[k]` (its time since detection is 0 then); `queues(t)` are the queues."""

    def since_s(times: Sequence[float], t: float) -> float:
        seen = [time_s for time_s in times if time_s <= t]
        return t - max(seen) if seen else NEVER_S

    def script(t: float) -> Scripted:
        gaps_s = tuple(since_s(times, t) for times in times_s)
        return Scripted(gaps_s, queues(t) if queues else (0.0,) * len(times_s))

    return script


def play(
    controller,
    seconds: float,
    script: Callable[[float], Scripted] = lambda t: Scripted(),
    step_s: float = 1.0,
):
    """Step every `step_s` seconds with `script(t)`; the signal shown from each step on."""
    shown = {0.0: controller.signal()}
    for k in range(1, round(seconds / step_s) + 1):
        shown[k * step_s] = controller.step(k * step_s, script(k * step_s))
    return shown


def intervals(shown: dict, phase: int) -> list[tuple]:
    """[(state, start, end)] of one phase's signal; the last one ends a step past the last step."""
    times = sorted(shown)
    step_s = times[1] - times[0]
    out = []
    for t in times:
        state = shown[t][phase]
        if out and out[-1][0] == state:
            out[-1][2] = t + step_s
        else:
            out.append([state, t, t + step_s])
    return [tuple(x) for x in out]


def random_world(seed: int, n_phases: int, seconds: float):
    """A script for `play` of busy random traffic: each phase's loop sees vehicles at
    Poisson times (about one every 4 to 12 s; every other one on the half-second grid,
    where a decision a step early or late shows), its queue and the distances of its
    approaching vehicles change every second; each loop's next detection is known
    exactly (the tightest bound a simulation could give)."""
    rng = np.random.default_rng(seed)
    times_s = []
    for _ in range(n_phases):
        times = np.cumsum(rng.exponential(rng.uniform(4, 12), int(seconds)))
        times[::2] = np.round(times[::2] * 2) / 2
        times_s.append(np.sort(times))
    queues = rng.integers(0, 15, size=(int(seconds) + 2, n_phases)).astype(float)
    distances_m = rng.uniform(0, 300, size=(int(seconds) + 2, n_phases, 4))

    def script(t: float) -> Scripted:
        gaps_s, next_s = [], []
        for times in times_s:
            k = np.searchsorted(times, t, side="right")
            gaps_s.append(t - times[k - 1] if k else NEVER_S)
            next_s.append(times[k] - t if k < len(times) else NEVER_S)
        second = int(t)
        distances = tuple(map(tuple, distances_m[second]))
        return Scripted(tuple(gaps_s), tuple(queues[second]), distances, tuple(next_s))

    return script


def play_skipping(
    controller, seconds: float, script: Callable[[float], Scripted], step_s: float = 1.0
):
    """As `play`, but stepping the controller only at the steps `next_decision_s` asks
    for, as the simulation loop does (the signal held in between); the steps it asked."""
    shown = {0.0: controller.signal()}
    asked, decision_step = [], 1
    for k in range(1, round(seconds / step_s) + 1):
        if k < decision_step:
            shown[k * step_s] = shown[(k - 1) * step_s]
            continue
        observation = script(k * step_s)
        shown[k * step_s] = controller.step(k * step_s, observation)
        asked.append(k)
        decision_s = controller.next_decision_s(k * step_s, observation)
        decision_step = max(k + 1, math.floor(decision_s / step_s + 1e-9))
    return shown, asked
