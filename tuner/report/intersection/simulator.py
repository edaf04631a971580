"""The report's simulator section: how the intersection is simulated, beside the
paper's VISSIM set-up for the paper's profiles."""

from __future__ import annotations

from tuner.report import markdown as md
from tuner.report.inputs import Inputs
from tuner.simulation.network import QUEUE_SPEED_M_S
from tuner.simulation.simulator import through_traci

# The intersection's [evaluation] area, for the simulator table.
AREA_TEXT = {
    "subject": "`subject`: delay and stops at the subject intersection; with platoon arrivals a "
    "major vehicle counts from its entry to the subject approach",
    "route": "`route`: delay and stops over each vehicle's whole route, through the upstream "
    "signal with platoon arrivals; queues at the subject approaches",
}


def simulator(inputs: Inputs, paper: bool) -> str:
    """How the intersection is simulated; `paper`: beside the paper's VISSIM set-up."""
    experiment = inputs.experiment
    intersection = experiment.template
    sim = intersection.simulation
    up = intersection.upstream_signal
    geo = intersection.geometry
    flow = inputs.saturation_flow_veh_h
    saturation = (
        "not measured: the intersection file stores none (`tuner calibrate` measures it)"
        if flow is None
        else f"{flow:,.0f} veh/h per lane, measured (queue discharge at the stop line)"
    )
    samplers = ", ".join(sorted({s.sampler for s in experiment.studies}))
    pruners = ", ".join(sorted({s.pruner for s in experiment.studies}))
    training = sorted({len(s.training_seeds) for s in experiment.studies})
    rows = [
        [
            "Simulator",
            f"{inputs.sumo_version}, driven through " + ("TraCI" if through_traci() else "libsumo"),
            "VISSIM; version not stated",
        ],
        [
            "Intersection",
            f"`{experiment.intersection_file.name}`"
            + (" (calibrated: see below)" if intersection.calibration else ""),
            "VISSIM network of the paper's Fig. 5",
        ],
        ["Step length", f"{sim.step_length_s:g} s", "not stated"],
        [
            "Car following",
            f"{sim.car_following_model}, SUMO's defaults"
            + "".join(f", {k} {v:g}" for k, v in sim.vehicle.items()),
            "not stated (VISSIM's urban default is Wiedemann 74)",
        ],
        ["Saturation flow", saturation, "not stated"],
        [
            "Queued vehicle",
            f"at or below {QUEUE_SPEED_M_S * 3.6:.0f} km/h, one threshold to enter and leave",
            "10 km/h stated; VISSIM's default queue counter enters below 5 km/h and leaves "
            "above 10 km/h",
        ],
        [
            "Stop",
            "speed drops to 0.1 m/s or below (SUMO's `waitingCount`, no hysteresis)",
            "VISSIM's stop count",
        ],
        [
            "Delay",
            "SUMO's timeLoss + departDelay, over every demanded vehicle, including those "
            "still queued or not yet inserted at the end",
            "VISSIM's node delay (actual minus ideal travel time)",
        ],
        [
            "Evaluation area",
            AREA_TEXT[intersection.evaluation.area],
            'a VISSIM node evaluation "such that ... the QLs never extend beyond the evaluation '
            'area"; whether it takes in the upstream signal is not stated',
        ],
        [
            "Platoon arrivals",
            f"fixed-time signal {geo.upstream_distance_m:g} m upstream, {up.cycle_s:g} s cycle, "
            f"{up.major_green_s:g} s major green; two lanes for {geo.upstream_two_lane_m:g} m "
            "after it, then one",
            "the same signal and distance; two lanes at the upstream signal narrowing to one, "
            "where is not stated",
        ],
        [
            "Parameter search",
            f"Optuna, sampler {samplers}, pruner {pruners}, "
            f"{'/'.join(str(n) for n in training)} training seeds per trial",
            "grid search with fixed increments",
        ],
        [
            "Robustness seeds",
            "held out: disjoint from the training seeds",
            "30 seeds; whether they differ from the tuning runs is not stated",
        ],
    ]
    if not paper:
        return "\n".join(["## Simulator", "", md.table(["", "Here"], [r[:2] for r in rows], "ll")])
    return "\n".join(
        [
            "## Simulator",
            "",
            md.table(["", "Here", "Paper"], rows, "lll"),
            "",
            "So absolute numbers should not be expected to match: SUMO's Krauss drivers "
            "discharge a queue at a different rate from VISSIM's drivers, SUMO counts "
            "stop-and-go creeping in a long queue as extra stops, and this delay includes "
            "vehicles still queued when the run ends. What should carry over is the comparison "
            "between the controllers: the sign and rough size of each % improvement.",
        ]
    )
