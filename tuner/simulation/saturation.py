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
from tuner.controllers.fixed_time import LaneDemand
from tuner.simulation import network
from tuner.simulation.cache import cache_dir, cache_key
from tuner.site.demand import Demand
from tuner.site.intersection import EvaluationSettings, Intersection
from tuner.site.network_site import NetworkSite
from tuner.site.site import Site

SEEDS = tuple(range(10))  # measure_saturation_flow's pooled seeds
# A SUMO-network site's saturation flow per lane for Webster's plan, not measured: a
# common design value, HCM's base 1,900 veh/h/ln less typical adjustments (its lanes'
# widths, turns and grades vary, and the net does not say how its vehicles discharge).
LANE_SATURATION_FLOW_VEH_H = 1800.0
SITE_INTERVAL_S = 900.0  # Webster replans every 15 minutes, as on the paper's profiles


def saturation_flow(intersection: Intersection) -> dict:
    """{"veh_h", "source" ("calibration" or "simulated"), "sumo"[, "seeds"]}."""
    version = network.sumo_version()
    calibrated = intersection.calibration.get("saturation_flow_veh_h")
    if calibrated is not None and intersection.calibration.get("sumo") == version:
        return {"veh_h": float(calibrated), "source": "calibration", "sumo": version}
    # the evaluation area changes what is measured of a run, not the stop line's discharge
    settings = dataclasses.replace(intersection, calibration={}, evaluation=EvaluationSettings())
    path = cache_dir() / "saturation" / f"{cache_key(__name__, settings.record(), version)}.json"
    if path.exists():
        return json.loads(path.read_text())
    from tuner.simulation.probes import measure_saturation_flow

    veh_h = measure_saturation_flow(intersection, seeds=SEEDS)
    record = {
        "veh_h": round(veh_h, 1),
        "source": "simulated",
        "sumo": version,
        "seeds": list(SEEDS),
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=path.parent, delete=False) as tmp:
        json.dump(record, tmp)
    os.replace(tmp.name, path)
    return record


def saturation_flow_veh_h(intersection: Intersection) -> float:
    """The saturation flow's value alone."""
    return saturation_flow(intersection)["veh_h"]


def controller_context(
    intersection: Site, demand: Demand | None, controller: str
) -> registry.Context:
    """What building `controller` needs, the saturation flow included when its
    plan is computed from it (Webster's): the paper's intersection's measured once;
    on a SUMO-network site `LANE_SATURATION_FLOW_VEH_H` and the demand per lane of
    its design route files (`NetworkSite.design_routes`), in 15-minute intervals."""
    if not registry.get(controller).reads_saturation_flow:
        return registry.Context(intersection, demand)
    if not isinstance(intersection, NetworkSite):
        assert isinstance(intersection, Intersection), "a saturation flow of its stop line"
        return registry.Context(intersection, demand, saturation_flow_veh_h(intersection))
    from tuner.simulation.approaches import lane_volumes_veh_h, link_movements

    design = dataclasses.replace(intersection, route_files=intersection.design_routes)
    links = link_movements(intersection)
    light = intersection.one_light("a plan designed on the demand per lane (Webster's)")
    phases = network.light_signal(intersection.net_file, light).phases
    lane_demand = LaneDemand(
        tuple(lane_volumes_veh_h(design, SITE_INTERVAL_S)),
        tuple(frozenset(links[k] for k in p.protected_links) for p in phases),
        tuple(frozenset(links[k] for k in p.permitted_links) for p in phases),
        SITE_INTERVAL_S,
    )
    return registry.Context(intersection, demand, LANE_SATURATION_FLOW_VEH_H, lane_demand)
