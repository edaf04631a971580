"""A site of several lights, light by light, at its own demand: each controller's delay
at each light over the held-out seeds and what it saves there against the network's own
program (paired by seed), the best tuned controller, and the net's geometry that the
network picture is drawn on (`tuner.report.plots.network`)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from tuner.controllers import registry
from tuner.report.network_site.held_out import PROGRAM
from tuner.simulation.approaches import read_net
from tuner.simulation.outcome import Evaluation

Point = tuple[float, float]


def light_table(details: Mapping[str, Sequence[Evaluation]]) -> pd.DataFrame:
    """One row per controller and light, over the held-out seeds at the site's own
    demand (`details` as `details.own_demand_runs` gives them): the mean per run of
    the vehicles that left the light's incoming edges, of its delay there (time lost
    on them per vehicle that left them: `measures.LightMeasures`), its max-outs, its
    mean queue, its complete cycles and their mean length; and `saved_s`, the mean over
    the seeds of the network's own program's delay there less the controller's
    (positive: less delay; NaN without the program's runs). A seed in which no vehicle
    left the light's edges leaves its delay out. Empty for runs saved before tuner
    measured lights (or on a site of one light)."""
    if not details or not all(run.lights for runs in details.values() for run in runs):
        return pd.DataFrame()
    program = {run.seed: run for run in details.get(PROGRAM, ())}
    rows = []
    for controller, runs in details.items():
        for light in runs[0].lights:
            mine = [run.lights[light] for run in runs]
            savings = []
            for run in runs:
                theirs = program[run.seed].lights[light].delay_s if run.seed in program else None
                ours = run.lights[light].delay_s
                if theirs is not None and ours is not None:
                    savings.append(theirs - ours)
            rows.append(
                {
                    "controller": controller,
                    "label": registry.label(controller),
                    "light": light,
                    "vehicles": _mean([m.vehicles for m in mine]),
                    "delay_s": _mean([m.delay_s for m in mine if m.delay_s is not None]),
                    "saved_s": _mean(savings),
                    "max_outs": _mean([m.max_outs for m in mine]),
                    "queue_m": _mean([m.queue_m for m in mine]),
                    "cycles": _mean([m.cycles for m in mine]),
                    "cycle_s": _mean([m.cycle_s for m in mine if m.cycle_s is not None]),
                }
            )
    return pd.DataFrame(rows)


def best_tuned(site_results: pd.DataFrame) -> str | None:
    """The tuned controller (one with a study) of least mean delay on the held-out
    seeds, from `held_out.site_table`'s rows (best first); None where none was tuned."""
    tuned = site_results[site_results["trials"].notna()]
    return None if tuned.empty else str(tuned["controller"].iloc[0])


def light_positions(net_file: Path, lights: Sequence[str]) -> dict[str, Point]:
    """Each light's position in the net's coordinates (m): its junction's, the mean of
    the junctions its incoming edges end at where it controls several (a joined
    light)."""
    net = read_net(net_file)
    out = {}
    for light in lights:
        nodes = {c[0].getEdge().getToNode() for c in net.getTLS(light).getConnections()}
        xs, ys = zip(*(node.getCoord()[:2] for node in nodes))
        out[light] = (float(np.mean(xs)), float(np.mean(ys)))
    return out


def edge_lines(net_file: Path) -> list[list[Point]]:
    """Every edge of the net (internal ones aside) as its shape's points, in the net's
    coordinates (m)."""
    return [[(x, y) for x, y, *_ in edge.getShape()] for edge in read_net(net_file).getEdges()]


def _mean(values: Sequence[float]) -> float:
    return float(np.mean(values)) if len(values) else float("nan")
