"""`tuner report`'s command line. Apart from the report's builder, which imports
matplotlib, so that `tuner --help` and the other commands start without it."""

from __future__ import annotations

import argparse
from pathlib import Path

from tuner.experiment.root import add_root_argument
from tuner.paths import shown


def add_parser(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "report",
        help="write reports/<name>/: the tuned timing, tables and figures",
        description="Rebuild the paper's Tables 4, 5, 6 and 8 and Figs. 7-10 from the tuned "
        "studies and the robustness results, each beside the paper's published values, with "
        "95 % confidence intervals and p-values; plus tuning figures and a summary of which "
        "conclusions hold. For profiles of your own (no paper values): a timing sheet and "
        "both controllers compared on held-out seeds instead. Writes report.md, one CSV per "
        "table and PNG figures.",
        epilog="examples:\n  tuner report studies/smoke.toml\n"
        "  tuner report studies/paper.toml --storage sqlite:///elsewhere.db",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("experiment", type=Path, help="experiment file, e.g. studies/quick.toml")
    parser.add_argument(
        "--storage",
        metavar="URL",
        help="the Optuna storage URL the studies were tuned in (default: "
        "sqlite:///ROOT/studies/<name>.db)",
    )
    add_root_argument(parser)
    parser.set_defaults(func=_command)


def _command(args: argparse.Namespace) -> None:
    from tuner.experiment.file import load_experiment
    from tuner.report.build import build_report

    experiment = load_experiment(args.experiment, args.root)
    path = build_report(experiment, args.storage)
    print(f"report {experiment.name} -> {shown(path)}")
