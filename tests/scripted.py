"""A scripted `tuner.controllers.base.Observation`, a driver and the timing the
controller tests share, for controller tests without SUMO."""

from collections.abc import Callable, Sequence
from dataclasses import dataclass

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

    def queue_veh(self, phase: int) -> float:
        return self.queues_veh[phase]

    def approaching_veh(self, phase: int, within_m: float) -> int:
        return sum(distance_m <= within_m for distance_m in self.distances_m[phase])


def play(controller, seconds: int, script: Callable[[int], Scripted] = lambda t: Scripted()):
    """Step once a second with `script(t)`; the signal shown from each second on."""
    shown = {0: controller.signal()}
    for t in range(1, seconds + 1):
        shown[t] = controller.step(float(t), script(t))
    return shown


def intervals(shown: dict, phase: int) -> list[tuple]:
    """[(state, start, end)] of one phase's signal."""
    out = []
    for t in sorted(shown):
        state = shown[t][phase]
        if out and out[-1][0] == state:
            out[-1][2] = t + 1
        else:
            out.append([state, t, t + 1])
    return [tuple(x) for x in out]

