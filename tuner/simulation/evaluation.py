"""One evaluation: a controller with given parameters, one demand, one seed, and
every measure of it (`tuner.simulation.outcome.Evaluation`).

Everything downstream (tuning, robustness, report) calls `evaluate`. The seed
fixes SUMO's random streams, so two controllers evaluated on the same seed and
demand see the same vehicles with the same desired arrival times and speed
factors (common random numbers).
"""

from __future__ import annotations

from collections.abc import Mapping

from tuner.controllers import registry
from tuner.controllers.base import SignalController
from tuner.controllers.sumo_programs import NetworkProgram, SumoProgram
from tuner.errors import InputError
from tuner.simulation import loop, measures
from tuner.simulation.estimators import TRUE_QUEUES, QueueSource
from tuner.simulation.network import ScenarioFiles, build_scenario
from tuner.simulation.outcome import ROUTE_FILES, Evaluation
from tuner.simulation.recording import RawRun, light_edges, phase_key
from tuner.simulation.saturation import controller_context
from tuner.site.demand import Demand
from tuner.site.site import Site


def evaluate(
    intersection: Site,
    demand: Demand | None,
    controller: str,
    params: Mapping[str, float],
    seed: int,
    queue_source: QueueSource = TRUE_QUEUES,
) -> Evaluation:
    """Simulate one run of a registered controller (`tuner.controllers.registry`) and compute
    every measure.

    `queue_source` says where a queue-reading controller's queues come from: true
    counts (the paper's experiments) or CV-based estimates at rate p. SUMO's own
    programs are run by SUMO. The intersection's evaluation area says where the
    delay and stops are measured (`measured_from_entry`). A site of its own demand
    (demand None: its route files) runs on true queues.
    """
    spec = registry.get(controller)
    if queue_source != TRUE_QUEUES and not spec.reads_queues:
        raise InputError(f"queue_source: {controller} reads no queues; use true queues")
    if queue_source != TRUE_QUEUES and not intersection.paper_template:
        raise InputError(
            "queue_source: the CV estimators read the paper's one-lane "
            "approaches; use true queues on a SUMO-network site"
        )
    end_s = demand.end_s if demand is not None else intersection.duration_s
    if end_s is None:
        raise InputError("demand: the paper's intersection needs a demand profile")
    built = spec.build_lights(params, controller_context(intersection, demand, controller))
    files = build_scenario(intersection, demand)
    from_entry = measured_from_entry(intersection, demand)
    programs = [b for b in built if isinstance(b, SumoProgram | NetworkProgram)]
    if programs:
        raw = loop.run_sumo_program(files, programs, seed, end_s, from_entry)
    else:
        raw = loop.run(
            files,
            [b for b in built if isinstance(b, SignalController)],
            seed,
            end_s,
            from_entry=from_entry,
            queue_source=queue_source,
            arrival_rate_veh_s=None if demand is None else demand.rate_veh_s,
        )
    return _evaluation(raw, files, demand, controller, params, seed, queue_source)


def measured_from_entry(intersection: Site, demand: Demand | None) -> bool:
    """Whether major vehicles are measured from their entry to the subject approach:
    with platoon arrivals in the `subject` evaluation area; in the `route` area
    they are measured over their whole route, through the upstream signal."""
    platoons = demand is not None and demand.arrivals == "platoon"
    return platoons and intersection.platoons_from_entry


def _evaluation(
    raw: RawRun,
    files: ScenarioFiles,
    demand: Demand | None,
    controller: str,
    params: Mapping[str, float],
    seed: int,
    queue_source: QueueSource,
) -> Evaluation:
    """Every measure of a finished run (a SUMO-network site, demand None, measures
    its phases' queues, not streets; on a site of several lights, each light's
    cycles and measures apart)."""
    greens = raw.all_greens
    if demand is None:
        queues = {name: measures.queue_measures(queue_m) for name, queue_m in raw.queue_m.items()}
        light_cycles = {
            signal.tls_id: measures.cycles(
                raw.greens[signal.tls_id], raw.end_s, [p.name for p in signal.phases]
            )
            for signal in files.signals
        }
        several = len(files.signals) > 1
        lights = {
            signal.tls_id: measures.light_measures(
                [raw.edges[edge] for edge in light_edges(signal) if edge in raw.edges],
                raw.greens[signal.tls_id],
                [queues[phase_key(files, signal.tls_id, p.name)] for p in signal.phases],
                light_cycles[signal.tls_id],
            )
            for signal in files.signals
            if several
        }
        return Evaluation(
            controller=controller,
            params=dict(params),
            seed=seed,
            arrivals=ROUTE_FILES,
            major_scale=1.0,
            minor_scale=1.0,
            queue_source=queue_source,
            overall=measures.overall_measures({}, raw.trips, greens, queues.values()),
            streets={},
            cycles=[] if several else light_cycles[files.signal.tls_id],
            time_series=[],
            phases=queues,
            approaches=measures.approach_measures(raw.trips, raw.approach_queue_m),
            movements=measures.movement_measures(raw.trips),
            light_cycles=light_cycles if several else {},
            lights=lights,
        )
    phases = tuple(phase.name for phase in files.signal.phases)
    streets = {
        street: measures.street_measures(
            [t for t in raw.trips if t.street == street],
            raw.queue_m[street],
            raw.served[street],
            greens,
            phase,
        )
        for phase, street in enumerate(raw.queue_m)  # the streets measured
    }
    return Evaluation(
        controller=controller,
        params=dict(params),
        seed=seed,
        arrivals=demand.arrivals,
        major_scale=demand.major_scale,
        minor_scale=demand.minor_scale,
        queue_source=queue_source,
        overall=measures.overall_measures(streets, raw.trips, greens),
        streets=streets,
        cycles=measures.cycles(greens, raw.end_s, phases),
        time_series=measures.time_series(raw.trips, raw.queue_m, raw.queue_sample_s, raw.end_s),
    )
