"""Progress of one search on stderr: a tqdm bar on a terminal, else one line per
finished trial."""

from __future__ import annotations

import dataclasses
import os
import sys


@dataclasses.dataclass
class Snapshot:
    """A study's trial counts at one moment, and its best value so far."""

    complete: int
    pruned: int
    failed: int
    simulations: int
    best: float | None


def _terminal_width() -> int:
    """Columns of the terminal on stderr; 0 when it is not one (or reports no size)."""
    try:
        if not sys.stderr.isatty():
            return 0
        size = os.get_terminal_size(sys.stderr.fileno())
    except (OSError, ValueError, AttributeError):
        return 0
    return size.columns if size.lines > 0 else 0  # tqdm draws nothing with 0 lines


class Progress:
    """A tqdm bar on a terminal, else one stderr line per finished trial."""

    def __init__(self, name: str, target: int, start: Snapshot, unit: str):
        self.name = name
        self.unit = unit
        self.target = target
        self.last = start
        self.bar = None
        if _terminal_width() >= 40:
            from tqdm import tqdm

            self.bar = tqdm(
                total=target,
                initial=min(start.complete, target),
                desc=name,
                unit="trial",
                file=sys.stderr,
                dynamic_ncols=True,
            )
            self.bar.set_postfix_str(self._postfix(start))

    def _postfix(self, s: Snapshot) -> str:
        best = f"{s.best:.2f}" if s.best is not None else "-"
        return f"best {best} {self.unit}, pruned {s.pruned}, sims {s.simulations}"

    def update(self, s: Snapshot) -> None:
        if s == self.last:
            return
        if self.bar is not None:
            self.bar.update(min(s.complete, self.target) - self.bar.n)
            self.bar.set_postfix_str(self._postfix(s))
        elif s.complete != self.last.complete:
            best = f"{s.best:.4g} {self.unit}" if s.best is not None else "-"
            print(
                f"{self.name}: {s.complete}/{self.target} trials, best {best}, "
                f"pruned {s.pruned}, failed {s.failed}, simulations {s.simulations}",
                file=sys.stderr,
                flush=True,
            )
        self.last = s

    def note(self, text: str) -> None:
        if self.bar is not None:
            self.bar.write(f"{self.name}: {text}", file=sys.stderr)
        else:
            print(f"{self.name}: {text}", file=sys.stderr, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
