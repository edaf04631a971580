"""The simulations that are not evaluations: the stop line's saturation flow
(`measure_saturation_flow`, read by `tuner.simulation.saturation` and the
calibration) and the paper's estimator experiment (`observe_fixed_time_queues`,
read by `tuner.stages.estimation`)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from tuner.controllers.base import GREEN, RED
from tuner.errors import InputError
from tuner.simulation.loop import running
from tuner.simulation.network import APPROACH, QUEUE_DETECTOR, VEHICLE_TYPE, ScenarioFiles
from tuner.simulation.sensing import ConnectedQueue, Lane
from tuner.simulation.simulator import traci
from tuner.site.intersection import Intersection
from tuner.vocabulary import STREETS


def measure_saturation_flow(
    intersection: Intersection,
    seeds: Iterable[int] = range(10),
    red_s: float = 150.0,
    first: int = 5,
    last: int = 35,
) -> float:
    """Stop-line saturation flow (veh/h/lane), pooled over seeds.

    The minor approach is held red for `red_s` under 1,500 veh/h (a queue of
    about 60), then given a long green; the flow is 3,600 over the mean
    discharge headway at the exit detector between the `first`-th and `last`-th
    queued vehicles (past the start-up loss). Crossing times are whole steps, so
    the window is long and pooled over seeds. Fewer than `last` crossings is an
    InputError: the intersection's vehicles discharge implausibly slowly.
    """
    from tuner.simulation.network import SERVED_DETECTOR, build_scenario
    from tuner.site.demand import Demand
    from tuner.site.profile import Profile

    profile = Profile("saturation", "", red_s + 200.0, (0.0,), (1500.0,))
    demand = Demand(profile)
    files = build_scenario(intersection, demand)
    red = files.signal.state(STREETS.index("major"), GREEN)  # the minor approach's red
    green = files.signal.state(STREETS.index("minor"), GREEN)
    spans_s = []
    for seed in seeds:
        with running(files, seed):
            traci.trafficlight.setRedYellowGreenState(files.signal.tls_id, red)
            crossings: dict[str, float] = {}
            while traci.simulation.getTime() < demand.end_s:
                if traci.simulation.getTime() >= red_s:
                    traci.trafficlight.setRedYellowGreenState(files.signal.tls_id, green)
                traci.simulationStep()
                for vid in traci.inductionloop.getLastStepVehicleIDs(SERVED_DETECTOR["minor"]):
                    crossings.setdefault(vid, traci.simulation.getTime())
        times = sorted(crossings.values())
        if len(times) < last:
            green_s = demand.end_s - red_s
            raise InputError(
                f"saturation flow: only {len(times)} vehicles crossed the minor stop line in "
                f"a {green_s:g} s green (seed {seed}); the measurement needs {last}: check the "
                "intersection's [simulation] vehicle settings"
            )
        spans_s.append(times[last - 1] - times[first - 1])
    return 3600.0 * (last - first) / float(np.mean(spans_s))


def observe_fixed_time_queues(
    files: ScenarioFiles,
    seed: int,
    green_s: float,
    red_s: float,
    end_s: float,
    penetrations: Sequence[float],
) -> list[dict[str, Any]]:
    """The paper's estimator experiment: the minor approach alone under a
    fixed-time signal (green, then red). At the end of every red, the true queue
    (vehicles at or below 10 km/h, plus any waiting to enter) and, for each
    penetration rate, the CV observation (l, t, m, R). CV draws are coupled
    across rates and independent of the arrivals, so one run serves every p.
    """
    rows = []
    minor = STREETS.index("minor")
    minor_green, all_red = files.signal.state(minor, GREEN), files.signal.state(minor, RED)
    with running(files, seed):
        length_m = traci.vehicletype.getLength(VEHICLE_TYPE)
        approach = Lane(f"{APPROACH['minor']}_0", QUEUE_DETECTOR["minor"], lambda _: length_m)
        cv_queues = {p: ConnectedQueue(approach, seed, p) for p in penetrations}
        cycle_s = green_s + red_s
        in_red = False
        for k in range(int(round(end_s / traci.simulation.getDeltaT()))):
            time_s = traci.simulation.getTime()
            red_now = time_s % cycle_s >= green_s
            if red_now and not in_red:
                traci.trafficlight.setRedYellowGreenState(files.signal.tls_id, all_red)
                for cv_queue in cv_queues.values():
                    cv_queue.start_red(time_s)
            elif not red_now and (in_red or k == 0):
                if in_red:
                    rows.append(
                        {
                            "seed": seed,
                            "end_of_red_s": time_s,
                            "true_veh": approach.queue_veh(),
                            "observations": {p: q.observe(time_s) for p, q in cv_queues.items()},
                        }
                    )
                traci.trafficlight.setRedYellowGreenState(files.signal.tls_id, minor_green)
            in_red = red_now
            traci.simulationStep()
            if in_red:
                for cv_queue in cv_queues.values():
                    cv_queue.update(traci.simulation.getTime())
    return rows
