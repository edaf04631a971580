"""What each controller did at a network site's own demand, from its runs' details on
the held-out seeds: the timing per green phase (the phase sheet), and delay, stops and
queue per approach and movement."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from tuner.controllers import registry
from tuner.experiment.file import Experiment
from tuner.experiment.study import SITE_DEMAND
from tuner.simulation.measures import ApproachMeasures
from tuner.simulation.outcome import Evaluation
from tuner.stages import results
from tuner.vocabulary import SITE_SCENARIO


def own_demand_runs(experiment: Experiment, controllers: list[str]) -> dict[str, list[Evaluation]]:
    """Each controller's run details (`Evaluation.to_dict`) on the held-out seeds at
    the site's own demand."""
    return {
        controller: [
            results.load_run(
                experiment, experiment.demands[0], SITE_SCENARIO, SITE_DEMAND, controller, seed
            )
            for seed in experiment.robustness.seeds
        ]
        for controller in controllers
    }


def phase_sheet(details: Mapping[str, Sequence[Evaluation]]) -> pd.DataFrame:
    """The timing each controller ran at the site's own demand, per light and green
    phase, over the held-out seeds' complete cycles: the light's mean cycle length, the
    share of cycles that served the phase, its mean green when served, the share of
    those greens that maxed out, and the phase's mean queue (its longest lane's, m);
    `details` as `own_demand_runs` gives them (light "" on a site of one light)."""
    rows = []
    for controller, runs in details.items():
        for light in runs[0].light_cycles or [""]:
            cycles = [
                c
                for run in runs
                for c in (run.light_cycles[light] if light else run.cycles)
                if c.complete
            ]
            prefix = f"{light} " if light else ""
            for key in runs[0].phases:
                if not key.startswith(prefix):
                    continue
                phase = key[len(prefix) :]
                served = [g for g in (c.green(phase) for c in cycles) if g.green_s > 0]
                rows.append(
                    {
                        "controller": controller,
                        "label": registry.label(controller),
                        "light": light,
                        "phase": phase,
                        "cycles": len(cycles),
                        "cycle_s": _mean([c.length_s for c in cycles]),
                        "served_share": len(served) / len(cycles) if cycles else float("nan"),
                        "green_s": _mean([g.green_s for g in served]),
                        "max_out_share": _mean([g.max_out for g in served]),
                        "queue_m": sum(run.phases[key].queue_m for run in runs) / len(runs),
                    }
                )
    return pd.DataFrame(rows)


def approach_table(
    details: Mapping[str, Sequence[Evaluation]],
    names: Mapping[str, str],
    groups: Mapping[str, tuple[str, ...]],
) -> pd.DataFrame:
    """Per controller, approach (an incoming edge) and movement ("all": the whole
    approach), over the held-out seeds at the site's own demand: the mean over seeds
    of the vehicles per run and of their mean delay and stops, and the approach's
    mean queue (its longest lane's, m); with each approach's street name and street
    group. A seed in which no vehicle made a movement leaves that movement's delay out
    of the mean. `details` as `own_demand_runs` gives them; empty for runs saved
    before tuner measured approaches."""
    if not all(run.approaches for runs in details.values() for run in runs):
        return pd.DataFrame()
    group_of = {edge: group for group, edges in groups.items() for edge in edges}
    rows = []
    for controller, runs in details.items():
        for approach in runs[0].approaches:
            turns = dict.fromkeys(t for run in runs for t in run.movements.get(approach, {}))
            for movement in ["all", *turns]:
                cells = [
                    run.approaches[approach]
                    if movement == "all"
                    else run.movements.get(approach, {}).get(movement)
                    for run in runs
                ]
                seen = [c for c in cells if c and c.vehicles]
                rows.append(
                    {
                        "controller": controller,
                        "label": registry.label(controller),
                        "approach": approach,
                        "name": names.get(approach, ""),
                        "group": group_of.get(approach, ""),
                        "movement": movement or "ends here",
                        "vehicles": sum(c.vehicles for c in cells if c) / len(runs),
                        "delay_s": _mean_of(seen, "delay_s"),
                        "stops": _mean_of(seen, "stops"),
                        "queue_m": _mean_of(cells, "queue_m")
                        if movement == "all"
                        else float("nan"),
                    }
                )
    return pd.DataFrame(rows)


def _mean_of(cells: Sequence[ApproachMeasures | None], measure: str) -> float:
    values = [getattr(c, measure) for c in cells if c and getattr(c, measure) is not None]
    return sum(values) / len(values) if values else float("nan")


def _mean(values: Sequence[float]) -> float:
    return float(np.mean(values)) if values else float("nan")
