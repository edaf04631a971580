"""A network site's reference: delays recorded elsewhere for the same network, perhaps
on another simulator, read from `reference.toml` beside its net file."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from tuner.config import read_toml

REFERENCE_FILE = "reference.toml"


@dataclass(frozen=True)
class Reference:
    """Delays recorded elsewhere for the same network: `delays_s` by controller
    label, `program` the label of the network's own program among them (None: the
    reference recorded none, as RESCO on grid4x4)."""

    source: str
    simulator: str
    program: str | None
    delays_s: dict[str, float]

    @property
    def ratios(self) -> dict[str, float]:
        """Each delay over the program's (none without the program's)."""
        if self.program is None:
            return {}
        return {label: d / self.delays_s[self.program] for label, d in self.delays_s.items()}


def read_reference(net_file: Path) -> Reference | None:
    """The reference beside `net_file`, or None."""
    path = net_file.parent / REFERENCE_FILE
    if not path.is_file():
        return None
    table = read_toml(path, "reference")
    table.allow(("source", "simulator", "program", "delay_s"))
    delays = table.table("delay_s")
    delays_s = {label: delays.number(label, gt=0) for label in delays.data}
    program = table.string("program", None, choices=delays_s)
    return Reference(table.string("source"), table.string("simulator"), program, delays_s)
