"""`tuner run`: tune, robustness, the estimator experiment and the report in
order, skipping finished work.

Each stage resumes by itself (studies top up to their trial budget, the
robustness stage runs only the runs it has not stored), so a rerun after an
interruption finishes the job and a rerun of a finished job only rebuilds the
report. Everything is written under the experiment's root (`--root`), the
studies in `--storage` when given.

On many machines (README, "Running on many machines") the studies live in one
PostgreSQL database that every machine's `tuner tune` or `tuner run` tops up,
and the robustness stage can run on a Dask cluster (`--cluster`). Before that
stage, `tuner run` waits until every study is complete, trials still running
on other machines included, and retries the trials of any machine that died.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from tuner.experiment.file import Experiment, load_experiment
from tuner.experiment.root import add_root_argument
from tuner.experiment.study import Study
from tuner.stages import robustness, robustness_command


def run_experiment(
    path: Path,
    jobs: int | None = None,
    root: Path | None = None,
    storage: str | None = None,
    cluster: str | None = None,
) -> Path:
    """Run every stage of an experiment file, the studies in `storage` (default:
    the experiment's) and the robustness stage on the Dask scheduler at `cluster`
    (default: local processes); return the report's path."""
    from tuner.report.build import build_report
    from tuner.stages import estimation, tuning

    experiment = load_experiment(path, root)
    jobs = jobs or os.cpu_count() or 1
    settings = experiment.estimation
    stages = 4 if settings else 3
    pending = _incomplete(experiment, storage)
    if pending:
        print(
            f"[1/{stages}] tuning {len(pending)} of {len(experiment.studies)} studies", flush=True
        )
    else:
        print(f"[1/{stages}] tuning: every study is complete", flush=True)
    while pending:  # until complete, trials running on other machines included
        for study in pending:
            tuning.tune(experiment, only=study.name, jobs=jobs, storage=storage)
        pending = _incomplete(experiment, storage)
        if pending:
            names = ", ".join(s.name for s in pending)
            print(f"[1/{stages}] waiting for trials of {names} running elsewhere", flush=True)
    if robustness.is_complete(experiment, "best", storage):
        print(f"[2/{stages}] robustness: every run is stored", flush=True)
    else:
        print(f"[2/{stages}] robustness stage" + (f" on {cluster}" if cluster else ""), flush=True)
        robustness.run_robustness(experiment, "best", jobs=jobs, storage=storage, cluster=cluster)
    if settings:
        intersection = experiment.template  # only the template has [estimation]
        out_dir = experiment.estimation_dir
        if estimation.is_current(out_dir, intersection, settings.seeds, settings.horizon_s):
            print("[3/4] queue-estimator experiment: its tables are current", flush=True)
        else:
            print("[3/4] queue-estimator experiment, for the report", flush=True)
            estimation.run_estimation(
                intersection, out_dir, settings.seeds, settings.horizon_s, jobs
            )
    print(f"[{stages}/{stages}] report", flush=True)
    report_path = build_report(experiment, storage)
    print(f"report: {report_path}")
    return report_path


def _incomplete(experiment: Experiment, storage: str | None) -> list[Study]:
    """The studies short of their trial target."""
    from tuner.stages import tuning

    return [s for s in experiment.studies if not tuning.is_complete(experiment, s, storage)]


def add_parser(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "run",
        help="tune, robustness and report in order, skipping whatever is complete",
        description="Run a whole experiment: tune every study, run the robustness stage "
        "with the tuned parameters (and the paper's at base demand), the queue-estimator "
        "experiment if the file has an [estimation] table, then write the report, all under "
        "ROOT. Interrupt it at any time; rerunning the same command finishes the job without "
        "redoing finished work.",
        epilog="examples:\n  tuner run studies/quick.toml --jobs 2\n"
        "  tuner run studies/paper.toml --storage postgresql://tuner@db/tuner "
        "--cluster tcp://head:8786",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("experiment", type=Path, help="an experiment file, e.g. studies/quick.toml")
    parser.add_argument("--jobs", type=int, help="worker processes (default: all cores)")
    robustness_command.add_storage_argument(parser)
    robustness_command.add_cluster_argument(parser)
    add_root_argument(parser)
    parser.set_defaults(
        func=lambda args: run_experiment(
            args.experiment, args.jobs, args.root, args.storage, args.cluster
        )
    )
