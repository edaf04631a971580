"""Experiment files for the tests, and checks on the robustness stage's results
database. `write_experiment` is the one writer: by default the robustness-stage
tests' file (two studies per profile, typical and QL-B, in ROOT/studies/, outputs
under ROOT); conftest's `write_experiment` fixture and report_fakes write theirs
with it."""

import json
import sqlite3
from pathlib import Path

from tuner import cli
from tuner.experiment import file as experiment_file
from tuner.stages import results
from tuner.stages.robustness_plan import plan

TYPICAL_SPACE = "{ gmax1 = [20, 120, 1], gmax2 = [5, 60, 1] }"
QL_SPACE = "{ beta = [0.5, 8.0], lb1 = [10, 120, 1], lb2 = [5, 60, 1] }"


def write_experiment(
    root: Path,
    name="rob",
    *,
    folder="studies",
    profiles=("profile1",),
    studies=None,
    intersection="calibrated",
    horizon_s=600.0,
    training_seeds=6,
    trials=2,
    pruner="none",
    typical_space=TYPICAL_SPACE,
    seeds=2,
    first=10_000,
    arrivals=("random",),
    perturbation=0.2,
    sweep="",
    robustness=None,
    extra="",
    tail="",
    defaults="",
) -> Path:
    """ROOT/FOLDER/NAME.toml. `studies`: [[study]] tables in place of a typical and a
    QL-B study per profile; `robustness`: the lines of that table in place of seeds,
    perturbation and arrivals; `sweep`: more lines of it, e.g. 'penetration_rates =
    [0.3, 1.0]'; `extra`: lines at the top; `defaults`: more lines of [defaults];
    `tail`: tables at the end. None leaves a setting out (its default)."""
    if studies is None:
        studies = "".join(
            f'[[study]]\nprofile = "{p}"\ncontroller = "{c}"\n\n'
            for p in profiles
            for c in ("typical", "ql")
        )
    if robustness is None:
        robustness = "\n".join(
            [
                f"seeds = {{ first = {first}, count = {seeds} }}",
                f"perturbation = {perturbation}",
                f"arrivals = {json.dumps(list(arrivals))}",
            ]
        )
    top = [f'name = "{name}"']
    top += [f'intersection = "{intersection}"'] if intersection else []
    top += [f"horizon_s = {horizon_s}"] if horizon_s else []
    top += [f"training_seeds = {{ count = {training_seeds} }}", extra]
    lines = [f"trials = {trials}"] + ([f'pruner = "{pruner}"'] if pruner else [])
    lines += [f"space.typical = {typical_space}", f"space.ql = {QL_SPACE}", defaults]
    text = "\n".join(
        [*top, "[defaults]", *lines, "", studies, "[robustness]", robustness, sweep, tail, ""]
    )
    path = root / folder / f"{name}.toml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def load_experiment(path: Path):
    """Experiment files here live in ROOT/studies/ and keep their outputs in ROOT."""
    return experiment_file.load_experiment(path, root=path.parents[1])


def robustness_cli(capsys, path: Path, *argv) -> tuple[int, str]:
    """`tuner robustness PATH ARGV` in this process, its outputs under the file's
    root: the exit status and stderr."""
    code = cli.main(["robustness", str(path), "--root", str(path.parents[1]), *map(str, argv)])
    return code, capsys.readouterr().err


# --------------------------------------------------------------------------- the results database


def keys_in_db(path: Path) -> tuple[list, list]:
    """The run keys of the `runs` rows (with their street) and of `run_details`."""
    conn = sqlite3.connect(path)
    try:
        key = ", ".join(results.KEY)  # ..., params_source, estimator, penetration, seed
        runs = conn.execute(f"SELECT {key}, street FROM runs").fetchall()
        details = conn.execute(f"SELECT {key} FROM run_details").fetchall()
    finally:
        conn.close()
    return runs, details


def saved_runs(path: Path) -> int:
    """How many runs the database at `path` holds; 0 while the stage is still
    creating it."""
    try:
        return len(keys_in_db(path)[1])
    except sqlite3.OperationalError:  # no file or no table yet, or a writer's lock
        return 0


def stored_rows(path: Path) -> dict[str, set]:
    """Every row of the `runs` and `run_details` tables, as tuples."""
    conn = sqlite3.connect(path)
    try:
        return {
            table: set(conn.execute(f"SELECT * FROM {table}")) for table in ("runs", "run_details")
        }
    finally:
        conn.close()


def assert_exactly_once(experiment, params="paper") -> None:
    """Every planned run is stored once, with its three street rows, and nothing else."""
    expected = {r.key for r in plan(experiment, params)}
    runs, details = keys_in_db(results.results_path(experiment))
    assert len(details) == len(set(details)) == len(expected)
    assert set(details) == expected
    assert len(runs) == len(set(runs)) == 3 * len(expected)
    assert {r[:-1] for r in runs} == expected
