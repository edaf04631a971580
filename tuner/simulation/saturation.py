"""An intersection's stop-line saturation flow (veh/h per lane), measured once.

The calibration's record is used when this SUMO version measured it; otherwise
`simulation.measure_saturation_flow` measures it on `SEEDS` and the result is
cached beside the built scenarios (keyed by the intersection's settings and the
SUMO version), so the robustness stage, the estimator experiment and Webster's
plans all read one number and none re-simulates it.
"""

from __future__ import annotations

import dataclasses
import json
import os
import tempfile

from tuner.controllers import registry
from tuner.paths import digest
from tuner.simulation import network
from tuner.site.demand import Demand
from tuner.site.intersection import EvaluationSettings, Intersection
from tuner.site.network_site import NetworkSite

SEEDS = tuple(range(10))  # measure_saturation_flow's pooled seeds


def saturation_flow(intersection: Intersection) -> dict:
    """{"veh_h", "source" ("calibration" or "simulated"), "sumo"[, "seeds"]}."""
    version = network.sumo_version()
    calibrated = intersection.calibration.get("saturation_flow_veh_h")
    if calibrated is not None and intersection.calibration.get("sumo") == version:
        return {"veh_h": float(calibrated), "source": "calibration", "sumo": version}
    # the evaluation area changes what is measured of a run, not the stop line's discharge
    settings = dataclasses.replace(intersection, calibration={}, evaluation=EvaluationSettings())
    path = network.cache_dir() / "saturation" / f"{digest(settings.record(), version)}.json"
    if path.exists():
        return json.loads(path.read_text())
    from tuner.simulation.loop import measure_saturation_flow

    veh_h = measure_saturation_flow(intersection, seeds=SEEDS)
    record = {"veh_h": round(veh_h, 1), "source": "simulated", "sumo": version,
              "seeds": list(SEEDS)}  # fmt: skip
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=path.parent, delete=False) as tmp:
        json.dump(record, tmp)
    os.replace(tmp.name, path)
    return record


def saturation_flow_veh_h(intersection: Intersection) -> float:
    """The saturation flow's value alone."""
    return saturation_flow(intersection)["veh_h"]


def controller_context(
    intersection: Intersection, demand: Demand | None, controller: str
) -> registry.Context:
    """What building `controller` needs, the saturation flow included when its
    plan is computed from it (Webster's), measured once."""
    reads = registry.get(controller).reads_saturation_flow
    reads = reads and not isinstance(intersection, NetworkSite)  # none there: webster says why
    veh_h = saturation_flow_veh_h(intersection) if reads else None
    return registry.Context(intersection, demand, veh_h)
