"""The command line: one-line errors with exit status 2, and a JSON file."""

import json
import os
import subprocess
import sys

import pytest

from tests.checks import assert_one_line_error
from tests.processes import run_tuner

EVALUATE = ["evaluate", "--seed", "1"]


@pytest.mark.parametrize(
    "args, field",
    [
        (
            ["--profile", "nope", "--controller", "typical", "--params", "gmax1=75,gmax2=15"],
            "profile",
        ),
        (["--profile", "profile1", "--controller", "greedy", "--params", "gmax1=75"], "controller"),
        (["--profile", "profile1", "--controller", "typical", "--params", "gmax1:75"], "--params"),
        (
            ["--profile", "profile1", "--controller", "ql", "--params", "beta=2,lb1=301,lb2=10"],
            "params.lb1",
        ),
        (
            [
                "--profile",
                "profile1",
                "--controller",
                "typical",
                "--params",
                "gmax1=75,gmax2=15",
                "--major-scale",
                "-0.2",
            ],
            "major_scale",
        ),
        (
            [
                "--profile",
                "profile1",
                "--controller",
                "ql",
                "--params",
                "beta=2,lb1=50,lb2=10",
                "--queue-source",
                "est2",
                "--penetration",
                "1.5",
            ],
            "penetration",
        ),
        (
            [
                "--profile",
                "profile1",
                "--controller",
                "ql",
                "--params",
                "beta=2,lb1=50,lb2=10",
                "--queue-source",
                "est9",
                "--penetration",
                "0.5",
            ],
            "unknown estimator",
        ),
        (["--profile", "profile1", "--controller", "sotl"], "sotl takes exactly theta, omega, mu"),
    ],
)
def test_bad_input_is_one_line_exit_2(args, field):
    result = run_tuner(*EVALUATE, *args)
    assert_one_line_error(result.returncode, result.stderr, field)


def test_bad_profile_file_is_one_line(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("interval_s = 900\nmajor_veh_h = [800, 900]\nminor_veh_h = [300, -1]\n")
    result = run_tuner(
        *EVALUATE, "--profile", path, "--controller", "typical", "--params", "gmax1=75,gmax2=15"
    )
    assert_one_line_error(result.returncode, result.stderr, "minor_veh_h[1]")


@pytest.mark.sumo
def test_evaluate_writes_json_twice_identically(tmp_path):
    args = [
        "--profile",
        "profile1",
        "--controller",
        "ql",
        "--params",
        "beta=2.5,lb1=55,lb2=10",
        "--horizon",
        "600",
    ]
    texts = []
    for name in ("a.json", "b.json"):
        result = run_tuner(*EVALUATE, *args, "--json", tmp_path / name)
        assert result.returncode == 0, result.stderr
        assert "delay s/veh" in result.stdout
        texts.append((tmp_path / name).read_text())
    assert texts[0] == texts[1]
    data = json.loads(texts[0])
    for street in ("overall", "major", "minor"):
        assert {"delay_s", "stops", "queue_m", "vehicles"} <= set(data[street])
    assert "max_outs" in data["major"] and "max_outs" in data["minor"]
    cycle = data["cycles"][0]
    assert {"start_s", "length_s", "complete", "greens"} == set(cycle)
    assert [green["phase"] for green in cycle["greens"]] == ["major", "minor"]
    assert {"green_s", "max_green_s", "max_out", "queue_at_red_end_veh"} < set(cycle["greens"][0])


@pytest.mark.sumo
@pytest.mark.parametrize("params", [[], ["--params", ""]])
def test_a_controller_without_parameters_needs_no_params(params):
    result = run_tuner(
        *EVALUATE, "--profile", "profile1", "--controller", "webster", *params, "--horizon", "600"
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("webster (), seed 1") and "delay s/veh" in result.stdout


def test_evaluate_help_lists_every_controller_parameter_with_its_unit(monkeypatch):
    from tuner.cli import build_parser
    from tuner.controllers import registry
    from tuner.controllers.base import ParameterSpec

    added = registry.Controller(
        "greedy",
        "Greedy",
        (ParameterSpec("reach_m", "m", True, (10, 100), "how far it looks"),),
        "a test's",
        lambda params, context: None,
    )
    monkeypatch.setitem(registry.CONTROLLERS, "greedy", added)
    subparsers = next(a for a in build_parser()._actions if a.dest == "command")
    text = " ".join(subparsers.choices["evaluate"].format_help().split())
    for name, controller in registry.CONTROLLERS.items():
        listed = ", ".join(f"{p.name} ({p.unit})" for p in controller.parameters) or "none"
        assert f"{name}: {listed}" in text, name
    assert "sotl: theta (veh*s), omega (m), mu (veh)" in text


def test_every_subcommand_has_help_with_an_example():
    from tuner.cli import build_parser

    parser = build_parser()
    subparsers = next(a for a in parser._actions if a.dest == "command")
    assert subparsers.choices
    for name, sub in subparsers.choices.items():
        text = sub.format_help()
        assert "example" in text and f"tuner {name}" in text, name


def test_every_command_with_outputs_takes_a_root():
    from tuner.cli import build_parser

    subparsers = next(a for a in build_parser()._actions if a.dest == "command")
    for name in ("run", "tune", "robustness", "report", "estimation"):
        text = " ".join(subparsers.choices[name].format_help().split())
        assert "--root DIR" in text and "ROOT/results/<name>/" in text, name
        assert "(default: the current directory)" in text, name


def test_pool_tasks_ignore_ctrl_c_only_in_worker_processes(default_ctrl_c):
    import signal

    from joblib import Parallel, delayed

    from tuner.errors import ignore_ctrl_c_in_worker

    def handler_after_task(_):
        ignore_ctrl_c_in_worker()
        return signal.getsignal(signal.SIGINT) == signal.SIG_IGN

    assert Parallel(n_jobs=2)(delayed(handler_after_task)(i) for i in range(2)) == [True, True]
    # one job runs the task here, in the main process: Ctrl-C must still work
    assert Parallel(n_jobs=1)(delayed(handler_after_task)(i) for i in range(1)) == [False]
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_a_worker_error_in_tuner_run_is_one_line_exit_1(monkeypatch, capsys):
    from tuner import cli, pipeline
    from tuner.errors import WorkerError

    def failing(*args):
        raise WorkerError("profile1-ql: a worker exited with status 1 (see above)")

    monkeypatch.setattr(pipeline, "run_experiment", failing)
    assert cli.main(["run", "studies/quick.toml"]) == 1
    err = capsys.readouterr().err
    assert err == "tuner: error: profile1-ql: a worker exited with status 1 (see above)\n"


def test_the_pool_tracker_s_cleanup_warnings_are_filtered_in_its_processes(monkeypatch):
    """After a Ctrl-C, loky's resource tracker warns of semaphores it then removes; the
    filter reaches it (a process of its own) by the environment, once, beside others."""
    import subprocess
    import sys

    from tuner.errors import POOL_TRACKER_WARNINGS, quiet_pool_tracker

    monkeypatch.setenv("PYTHONWARNINGS", "default")
    quiet_pool_tracker()
    quiet_pool_tracker()
    assert os.environ["PYTHONWARNINGS"] == f"default,{POOL_TRACKER_WARNINGS}"
    code = (
        "import warnings; warnings.warn('resource_tracker: There appear to be 1 leaked "
        "semlock objects'); warnings.warn('another warning')"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert "leaked" not in out.stderr and "another warning" in out.stderr


SWALLOWED_CTRL_C = """
import signal, sys, time
from tuner.errors import deliver_swallowed_interrupts
# Ctrl-C handled as an interactive shell leaves it, even when the tests run as a
# background job (SIGINT ignored, where interrupt_main does nothing)
signal.signal(signal.SIGINT, signal.default_int_handler)
if sys.argv[1] == "hook":
    deliver_swallowed_interrupts()
    deliver_swallowed_interrupts()  # a second call adds nothing


class Finalized:
    def __del__(self):
        raise KeyboardInterrupt  # as a Ctrl-C landing in a finalizer


try:
    Finalized()
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline:
        time.sleep(0.001)
    print("running on")
except KeyboardInterrupt:
    print("interrupted")
"""


@pytest.mark.parametrize(
    "mode, printed, ignored", [("hook", "interrupted", False), ("default", "running on", True)]
)
def test_a_ctrl_c_swallowed_by_a_finalizer_still_stops_the_command(mode, printed, ignored):
    import subprocess
    import sys

    out = subprocess.run(
        [sys.executable, "-c", SWALLOWED_CTRL_C, mode], capture_output=True, text=True, timeout=60
    )
    assert out.stdout.strip() == printed
    assert ("Exception ignored" in out.stderr) is ignored


def test_a_reader_that_leaves_early_gets_no_traceback():
    """`tuner evaluate ... | head -1`: the pipe closes before tuner writes."""
    args = ["--profile", "profile1", "--controller", "typical", "--params", "gmax1=75,gmax2=15"]
    process = subprocess.Popen(
        [sys.executable, "-m", "tuner.cli", "evaluate", *args, "--seed", "1", "--horizon", "60"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert process.stdout is not None and process.stderr is not None
    process.stdout.close()
    assert process.stderr.read() == ""
    assert process.wait(timeout=60) == 1
