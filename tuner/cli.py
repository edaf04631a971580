"""The `tuner` command line. Each stage module adds its own subcommand."""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

from tuner.errors import (
    InputError,
    WorkerError,
    deliver_swallowed_interrupts,
    quiet_pool_tracker,
    sigterm_as_ctrl_c,
)
from tuner.simulation import simulator

if TYPE_CHECKING:
    from tuner.controllers.registry import Controller

EPILOG = """examples:
  tuner run studies/quick.toml          # tune, robustness, report (make run)
  tuner evaluate --profile profile1 --controller typical --params gmax1=75,gmax2=15 --seed 1
  tuner COMMAND --help                  # each command's options and an example
"""


def _parameters_text(controllers: Mapping[str, Controller]) -> str:
    """Each controller's parameters with their units, one line each, for the help."""
    width = max(map(len, controllers)) + 2
    lines = [
        f"  {name + ':':{width}}"
        + (", ".join(p.label for p in c.parameters) or "none: omit --params")
        for name, c in controllers.items()
    ]
    return "\n".join(["parameters of each controller (--params name=value,...):", *lines])


def _add_evaluate(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    from tuner.controllers.registry import CONTROLLERS

    parser = subparsers.add_parser(
        "evaluate",
        help="simulate one controller on one demand and seed, and print its measures",
        description="Simulate one hour (or the profile's length) of the paper's intersection "
        "under one controller and print delay, stops, queue and max-outs, overall and per street; "
        "or the period of a SUMO-network site (cologne1, ingolstadt1; main-and-5th, a four-leg "
        "junction built from its counts) with its route files, overall and the queue per green "
        "phase (its longest lane's).",
        epilog=_parameters_text(CONTROLLERS) + "\n\nexamples:\n  tuner evaluate --profile "
        "profile1 --controller ql --params beta=2.5,lb1=55,lb2=10 --seed 3 --arrivals platoon "
        "--json run.json\n  tuner evaluate --profile profile1 --controller webster --seed 1\n"
        "  tuner evaluate --profile profile1 --controller ql --params beta=2.5,lb1=55,lb2=10 "
        "--seed 1 --gui   (watch it in sumo-gui)\n"
        "  tuner evaluate --intersection cologne1 --controller fixed --seed 1   (its own "
        "program)\n  tuner evaluate --intersection cologne1 --controller typical --params "
        "gmax1=30,gmax2=10,gmax3=30,gmax4=10 --seed 1   (one max green per phase)\n"
        "  tuner evaluate --intersection cologne1 --controller ql --params "
        "beta=2.5,lb1=20,lb2=6,lb3=20,lb4=6 --seed 1   (one lower bound per phase)",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "--profile",
        help="a profile name from scenarios/profiles/ or a path to a profile .toml file "
        "(required but on a SUMO-network site, whose demand is its route files or a four-leg "
        "junction's counts)",
    )
    parser.add_argument(
        "--controller",
        required=True,
        help="a controller of tuner.controllers.registry: " + ", ".join(CONTROLLERS),
    )
    parser.add_argument(
        "--params",
        default="",
        help="the controller's parameters as name=value pairs separated by commas (each "
        "controller's are listed below); none for a controller without parameters",
    )
    parser.add_argument("--seed", type=int, required=True, help="SUMO's random seed")
    parser.add_argument("--arrivals", help="random (default) or platoon")
    parser.add_argument("--major-scale", type=float, help="major volume factor (default 1)")
    parser.add_argument("--minor-scale", type=float, help="minor volume factor (default 1)")
    parser.add_argument("--horizon", type=float, help="simulated seconds (default: the profile)")
    parser.add_argument(
        "--intersection",
        metavar="NAME|PATH",
        help="an intersection name from scenarios/intersections/ (calibrated, the default; "
        "hcm; cologne1, a SUMO-network site; main-and-5th, a four-leg junction) or a path to "
        "an intersection .toml file",
    )
    parser.add_argument(
        "--queue-source",
        default="true",
        help="QL's end-of-red queues: true (default) or a CV estimator est1, est2, est3",
    )
    parser.add_argument(
        "--penetration",
        type=float,
        default=1.0,
        help="CV penetration rate p in (0, 1] for --queue-source est1/est2/est3",
    )
    parser.add_argument("--json", type=Path, help="also write every measure to this JSON file")
    parser.add_argument(
        "--gui",
        action="store_true",
        help="show the run in sumo-gui, tuner's controller driving the lights (the same "
        "run: its measures are those without --gui)",
    )
    parser.add_argument(
        "--screenshot",
        type=Path,
        metavar="PNG",
        help="with --gui: save the view one second before the run's end to this picture",
    )
    parser.set_defaults(func=_evaluate)


def _evaluate(args: argparse.Namespace) -> None:
    if args.screenshot is not None and not args.gui:
        raise InputError("--screenshot: it saves sumo-gui's view; add --gui")
    if args.gui:  # before the loop is imported, which binds the simulator's client
        from tuner.simulation import gui

        simulator.show_in_gui(args.screenshot)
        gui.check()
    from tuner.controllers.base import parse_params
    from tuner.controllers.registry import load_profile
    from tuner.simulation.estimators import QueueSource
    from tuner.simulation.evaluation import evaluate
    from tuner.simulation.sites import load_site
    from tuner.site.demand import Demand
    from tuner.site.intersection import INTERSECTION_FILE

    try:
        intersection = load_site(args.intersection or INTERSECTION_FILE)
    except InputError as error:
        raise InputError(f"--intersection: {error}") from None
    demand = None
    if intersection.own_demand:
        given = [
            f"--{name.replace('_', '-')}"
            for name in ("profile", "arrivals", "major_scale", "minor_scale", "horizon")
            if getattr(args, name) is not None
        ]
        if given:
            raise InputError(
                f"{given[0]}: a SUMO-network site's demand is its route files (a "
                "four-leg junction's, its counts); leave it out"
            )
    else:
        if args.profile is None:
            raise InputError("--profile: required; give a profile name or file")
        try:
            profile = load_profile(args.profile)
        except InputError as error:
            raise InputError(f"--profile: {error}") from None
        major_scale, minor_scale = (
            1.0 if scale is None else scale for scale in (args.major_scale, args.minor_scale)
        )
        demand = Demand(profile, args.arrivals or "random", major_scale, minor_scale, args.horizon)
    source = QueueSource(args.queue_source, args.penetration)
    params = parse_params(args.params)
    result = evaluate(intersection, demand, args.controller, params, args.seed, source)
    print(result.summary())
    if args.json:
        try:
            args.json.write_text(json.dumps(result.to_dict(), indent=1) + "\n")
        except OSError as error:
            raise InputError(f"--json: cannot write {args.json} ({error.strerror})") from None


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="tuner",
        description="Tune actuated traffic-signal controllers with Optuna in SUMO, "
        "reproducing Comert, Cetin and Begashaw's queue-length-based control study.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    subparsers = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    _add_evaluate(subparsers)
    from tuner import pipeline
    from tuner.report import command as report
    from tuner.stages import calibration, estimation, robustness_command, tuning

    for stage in (calibration, tuning, robustness_command, report, pipeline, estimation):
        stage.add_parser(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    try:
        return _main(argv)
    except BrokenPipeError:  # the reader left (`tuner ... | head`): no traceback
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1


def _main(argv: list[str] | None) -> int:
    quiet_pool_tracker()
    deliver_swallowed_interrupts()
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        simulator.check()
        with sigterm_as_ctrl_c():
            args.func(args)
    except InputError as error:
        print(f"tuner: error: {error}", file=sys.stderr)
        return 2
    except WorkerError as error:
        print(f"tuner: error: {error}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(
            "tuner: interrupted; finished work is saved, rerun the same command to resume",
            file=sys.stderr,
        )
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
