"""A study's search space (its `space` and `tie` tables): the parameters, each
[low, high] with an optional step, the registry's default ranges where the file gives
none (on a SUMO-network site, one per-phase parameter per green phase:
`registry.Controller.parameters_for`), the tied parameters left out; every corner of
the box must make a valid controller."""

from __future__ import annotations

import itertools
from dataclasses import dataclass

from tuner.config import Table
from tuner.controllers import registry
from tuner.controllers.lights import Share
from tuner.errors import InputError
from tuner.search.objective import Sampler


@dataclass(frozen=True)
class Parameter:
    """One dimension of a search space: [low, high] with an optional step."""

    name: str
    low: float
    high: float
    step: float | None
    integer: bool

    def grid(self) -> list[float]:
        """The stepped values (a grid study's parameters all have a step)."""
        assert self.step is not None, f"{self.name} has no step"
        n = int(round((self.high - self.low) / self.step))
        return [self.low + k * self.step for k in range(n + 1)]


def read_ties(table: Table, names: list[str]) -> tuple[tuple[str, str], ...]:
    """`tie = { gmax3 = "gmax1", ... }`: each key a parameter taking the value of the
    one it names, which is searched (not itself tied)."""
    ties = table.table("tie", None)
    if ties is None:
        return ()
    ties.allow(names, "parameter")
    pairs = []
    for tied in ties.data:
        source = ties.string(tied, choices=names)
        ties.check(
            source != tied and source not in ties.data,
            tied,
            f"{source} is not searched (tied itself)",
            "tie it to a searched one",
        )
        pairs.append((tied, source))
    return tuple(pairs)


def read_space(
    space: Table | None,
    controller: str,
    sampler: Sampler,
    context: registry.Context,
    where: str,
    ties: tuple[tuple[str, str], ...] = (),
    share: Share = "light",
) -> tuple[Parameter, ...]:
    """The search space (the registry's default ranges where the file gives none,
    `where` naming the study in errors, the parameters shared as `share` says), the
    tied parameters left out; its low and high bounds must each make a valid
    controller."""
    tied = dict(ties)
    all_specs = registry.get(controller).parameters_for(context.intersection, share)
    specs = [spec for spec in all_specs if spec.name not in tied]
    parameters = []
    if space is None:
        for spec in specs:
            low, high = map(float, spec.search_range)
            if sampler == "grid" and not spec.integer:
                raise InputError(
                    f"{where}: the grid sampler needs a step for "
                    f"{spec.name}; write space.{controller}.{spec.name} = "
                    "[low, high, step]"
                )
            parameters.append(
                Parameter(spec.name, low, high, 1.0 if sampler == "grid" else None, spec.integer)
            )
    else:
        for name in tied:
            space.check(
                name not in space,
                name,
                f"{name} is tied to {tied[name]}",
                "give its range to that one, or untie it",
            )
        space.allow([spec.name for spec in specs], "parameter")
        for spec in specs:
            name = spec.name
            low, high, step = space.interval(name, step=True, fixed=True)  # [v, v]: held at v
            if spec.integer:
                space.check(
                    low.is_integer() and high.is_integer(),
                    name,
                    f"{name} is whole-numbered ({spec.unit})",
                    "use whole-number bounds",
                )
                space.check(
                    step is None or step.is_integer(), name, f"step {step or 0:g} must be whole"
                )
            space.check(
                sampler != "grid" or step is not None,
                name,
                "the grid sampler needs a step",
                "write [low, high, step]",
            )
            parameters.append(Parameter(name, low, high, step, spec.integer))
    # Every corner: the parameters' constraints are linear (a step below a limit,
    # say), so a box whose corners are valid controllers holds no invalid point. They
    # bind one light's parameters together, never two lights': so the corners of each
    # light's own parameters with the shared ones, the other lights' at their lows.
    for corner in _corners(parameters):
        params = corner
        params |= {name: params[source] for name, source in ties}
        try:
            registry.get(controller).validate(params, context)
        except InputError as error:
            at = space.where(None) if space is not None else f"{where} (default space)"
            shown = ", ".join(f"{name} = {value:g}" for name, value in params.items())
            raise InputError(f"{at}: its corner {shown}: {error}") from None
    return tuple(parameters)


def _corners(parameters: list[Parameter]) -> list[dict[str, float]]:
    """The corners to check (`read_space`), in parameter order: of each light's
    parameters (named "<light>.<name>") with the shared ones, the others at their lows;
    every corner of the box where no parameter names a light."""
    groups: dict[str, list[Parameter]] = {}
    for p in parameters:
        light, _, _ = p.name.rpartition(".")
        groups.setdefault(light, []).append(p)
    shared = groups.pop("", [])
    corners = []
    for own in list(groups.values()) or [[]]:
        free = shared + own
        for values in itertools.product(*[(p.low, p.high) for p in free]):
            at = {p.name: v for p, v in zip(free, values)}
            corners.append({p.name: at.get(p.name, p.low) for p in parameters})
    return corners
