"""A calibration file (`scenarios/calibration/*.toml`, `tuner calibrate`'s input), read
and checked: the base intersection it calibrates, its targets and validation rows
(`tuner.stages.calibration_targets`), the search space over the step length and SUMO
vType attributes, the budget and seeds of the search, and where its outputs go.
`Calibration.settings` is the base intersection at one point of that space.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

from tuner.config import Table, as_written, read_toml
from tuner.experiment.root import output_root
from tuner.search.engine import search_budget, search_mode
from tuner.search.objective import Parallel, Pruner, Sampler, Stop
from tuner.site.intersection import (
    Intersection,
    check_vtype_attribute,
    intersection_path,
    load_intersection,
)
from tuner.stages.calibration_targets import Target, groups, load_targets

ROOT_HELP = (
    "the directory for outputs: ROOT/scenarios/intersections/<output>.toml with its "
    "scores, and the study in ROOT/scenarios/calibration/<file>.db (default: the "
    "output the file names, relative to it, and the study beside the file)"
)
STEP = "step_length_s"
TAU_DEFAULT_S = 1.0  # SUMO's default tau
OBJECTIVES = {
    "rms": "weighted RMS relative error over the targets",
    "mean_abs": "weighted mean absolute relative error over the targets",
}
FIELDS = (
    "name",
    "description",
    "base",
    "targets",
    "validation",
    "output",
    "objective",
    "trials",
    "sampler_seed",
    "pruner",
    "p_threshold",
    "parallel",
    "batch_size",
    "stop",
    "training_seeds",
    "heldout_seeds",
    "horizon_s",
    "space",
    "start",
)


@dataclass(frozen=True)
class Dimension:
    """One setting searched: the step length (choices) or a vType attribute [low, high]."""

    name: str
    choices: tuple[float, ...] = ()
    low: float = 0.0
    high: float = 0.0


@dataclass(frozen=True)
class Calibration:
    """A calibration file, resolved and validated. Its fields named as an
    experiment's `Study` are the ones the trial engine reads."""

    name: str
    path: Path
    description: str
    base: Intersection
    base_name: str
    targets: tuple[Target, ...]
    validation: tuple[Target, ...]
    output: Path
    objective: str
    trials: int
    sampler_seed: int
    pruner: Pruner
    p_threshold: float
    parallel: Parallel  # "batches" (the same trials whatever the workers) or "async"
    batch_size: int
    training_seeds: tuple[int, ...]
    heldout_seeds: tuple[int, ...]
    horizon_s: float | None
    dimensions: tuple[Dimension, ...]
    start: tuple[tuple[str, float], ...]
    storage_path: Path  # the default storage's SQLite file
    sampler: Sampler = "tpe"
    stop: Stop = "trials"  # or "converged" (`tuner.search.stopping`), `trials` the cap

    @property
    def storage_url(self) -> str:
        return f"sqlite:///{self.storage_path}"

    @property
    def scores_path(self) -> Path:
        """Held-out scores of every target and validation row, beside the output."""
        return self.output.with_suffix(".scores.csv")

    def settings(self, params: dict[str, float]) -> Intersection:
        """The base intersection with a trial's step length and vType attributes."""
        sim = self.base.simulation
        vehicle = {**sim.vehicle, **{k: v for k, v in params.items() if k != STEP}}
        simulation = dataclasses.replace(
            sim, step_length_s=params.get(STEP, sim.step_length_s), vehicle=vehicle
        )
        return dataclasses.replace(self.base, simulation=simulation, calibration={})


def _dimensions(space: Table, base: Intersection) -> tuple[Dimension, ...]:
    space.check(bool(space.data), None, "give at least one setting to calibrate")
    dims = []
    for name in space.data:
        if name == STEP:
            steps = space.numbers(name, gt=0)
            space.check(bool(steps), name, "give the step lengths to choose from, e.g. [0.5, 1.0]")
            dims.append(Dimension(name, choices=tuple(sorted(steps))))
            continue
        check_vtype_attribute(space, name)
        low, high, _ = space.interval(name)
        space.check(low >= 0, name, f"a vType attribute is >= 0, got low {low:g}")
        dims.append(Dimension(name, low=low, high=high))
    steps = next((d.choices for d in dims if d.name == STEP), (base.simulation.step_length_s,))
    tau = next((d for d in dims if d.name == "tau"), None)
    lowest_tau_s = tau.low if tau else base.simulation.vehicle.get("tau", TAU_DEFAULT_S)
    space.check(
        lowest_tau_s >= max(steps),
        "tau",
        f"{lowest_tau_s:g} s can fall below the step length {max(steps):g} s, where "
        "SUMO's vehicles collide",
        "raise tau's low bound or drop the longer steps",
    )
    return tuple(dims)


def _start(start: Table | None, dims: tuple[Dimension, ...]) -> tuple[tuple[str, float], ...]:
    if start is None:
        return ()
    known = {d.name: d for d in dims}
    start.allow(known, "setting of [space]")
    points = []
    for name in start.data:
        d, value = known[name], start.number(name)
        inside = value in d.choices if d.choices else d.low <= value <= d.high
        start.check(inside, name, f"{value!r} is outside its [space] range")
        points.append((name, value))
    return tuple(points)


def _input(table: Table, key: str, folder: Path) -> Path:
    """A file the calibration file names, relative to its folder."""
    path = _path(table.string(key), folder)
    table.check(
        path.is_file(),
        key,
        f"{path} does not exist",
        "give a path relative to the calibration file",
    )
    return path


def _path(value: str, folder: Path) -> Path:
    path = Path(value)
    return path if path.is_absolute() else folder / path


def load_calibration(path: Path | str, root: Path | str | None = None) -> Calibration:
    """Read and validate a calibration file and its targets. Its outputs go where
    the file says, the study beside it; with a `root`, under ROOT/scenarios/ (`ROOT_HELP`)."""
    path = Path(path)
    table = read_toml(path, "calibration")
    table.allow(FIELDS)
    base_name = table.string("base")
    base = table.located("base", load_intersection, intersection_path(base_name, path.parent))
    targets = load_targets(_input(table, "targets", path.parent), base)
    validation: tuple[Target, ...] = ()
    if "validation" in table:
        validation = load_targets(_input(table, "validation", path.parent), base)
    output_text = table.string("output")
    table.check(
        output_text.endswith(".toml"),
        "output",
        f"{as_written(output_text)} is not a .toml file",
        "give the calibrated intersection's path, relative to this file, e.g. "
        '"../intersections/calibrated.toml"',
    )
    if root is None:
        output = _path(output_text, path.parent)
        storage = path.with_suffix(".db")
    else:
        scenarios = output_root(root) / "scenarios"
        output = scenarios / "intersections" / f"{Path(output_text).stem}.toml"
        storage = scenarios / "calibration" / f"{path.stem}.db"
    training_seeds = table.seeds("training_seeds")
    heldout_seeds = table.seeds("heldout_seeds", 10_000)
    table.check(
        not set(training_seeds) & set(heldout_seeds),
        "heldout_seeds",
        "overlaps the training seeds",
        "raise heldout_seeds.first",
    )
    steps = len(groups(targets)) * len(training_seeds)
    parallel, batch_size, stop = search_mode(table)
    trials, pruner, p_threshold = search_budget(
        table, steps, "simulations per trial", "add training seeds"
    )
    dims = _dimensions(table.table("space"), base)
    return Calibration(
        name=table.string("name", path.stem),
        path=path.resolve(),
        description=table.string("description", ""),
        base=base,
        base_name=base_name,
        targets=targets,
        validation=validation,
        output=output.resolve(),
        objective=table.string("objective", "rms", choices=OBJECTIVES),
        trials=trials,
        sampler_seed=table.integer("sampler_seed", 0),
        pruner=pruner,
        p_threshold=p_threshold,
        parallel=parallel,
        batch_size=batch_size,
        training_seeds=training_seeds,
        heldout_seeds=heldout_seeds,
        horizon_s=table.number("horizon_s", None, gt=0),
        dimensions=dims,
        start=_start(table.table("start", None), dims),
        storage_path=storage.resolve(),
        stop=stop,
    )
