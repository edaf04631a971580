"""Where outputs go: under a root directory, the current one unless `--root` says
otherwise, never beside the file that asks for them."""

from __future__ import annotations

import argparse
from pathlib import Path

from tuner.errors import InputError

ROOT_HELP = (
    "the directory for outputs: ROOT/studies/<name>.db, ROOT/results/<name>/ and "
    "ROOT/reports/<name>/ (default: the current directory)"
)


def add_root_argument(parser: argparse.ArgumentParser, help: str = ROOT_HELP) -> None:
    """The `--root DIR` option of every command that reads or writes outputs."""
    parser.add_argument("--root", type=Path, metavar="DIR", help=help)


def output_root(root: Path | str | None) -> Path:
    """Where outputs go: `root`, an existing directory, or the current one."""
    root = Path.cwd() if root is None else Path(root)
    if not root.is_dir():
        raise InputError(f"--root: {root} is not a directory; create it or give another")
    return root.resolve()
