"""tuner.simulation.simulator: the SUMO a user names (TUNER_SUMO_HOME) driven through
TraCI. On the wheel's own SUMO, TraCI and libsumo give the same run bit for bit; on
RESCO's SUMO 1.9.2 (`make sumo-1.9.2`, which `make test` installs) the network's own
program on cologne1 scores what RESCO recorded there; a setting that is not a SUMO
install is one line and exit 2."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import sumo

from tuner.simulation import simulator
from tuner.simulation.cache import cache_dir

REPO = Path(__file__).resolve().parents[1]
SUMO_192 = REPO / ".sumo" / "1.9.2" / "sumo"
needs_192 = pytest.mark.skipif(
    not (SUMO_192 / "bin" / "sumo").exists(),
    reason="SUMO 1.9.2 is not installed: `make sumo-1.9.2` (make test does it) puts it in .sumo/",
)


def evaluate(tmp_path: Path, home: Path | None, *args: str) -> dict:
    """`tuner evaluate ... --json`, through TraCI on `home`'s SUMO (None: libsumo); its
    output is tuner's summary alone (SUMO 1.9 prints its progress, kept out)."""
    env = {k: v for k, v in os.environ.items() if k != simulator.SUMO_HOME_VARIABLE}
    if home is not None:
        env[simulator.SUMO_HOME_VARIABLE] = str(home)
    out = tmp_path / f"run-{len(list(tmp_path.iterdir()))}.json"
    done = subprocess.run(
        [sys.executable, "-m", "tuner.cli", "evaluate", *args, "--json", str(out)],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    assert "Loading configuration" not in done.stdout, done.stdout
    return json.loads(out.read_text())


@pytest.mark.sumo
@pytest.mark.parametrize(
    "args",
    [
        [
            "--profile",
            "profile1",
            "--controller",
            "ql",
            "--params",
            "beta=2,lb1=40,lb2=10",
            "--arrivals",
            "platoon",
            "--horizon",
            "900",
            "--seed",
            "3",
        ],  # fmt: skip
        [
            "--intersection",
            "cologne1",
            "--controller",
            "max-pressure",
            "--params",
            "interval_s=5,margin_veh=1",
            "--seed",
            "2",
        ],  # fmt: skip
    ],
    ids=["paper-site", "cologne1"],
)
def test_traci_on_the_wheels_sumo_gives_libsumo_s_run_bit_for_bit(tmp_path, args):
    through_libsumo = evaluate(tmp_path, None, *args)
    through_traci = evaluate(tmp_path, Path(sumo.SUMO_HOME), *args)
    assert through_traci == through_libsumo
    assert through_libsumo["overall"]["vehicles"] > 100


@pytest.mark.sumo
@needs_192
def test_the_network_s_program_on_cologne1_on_sumo_1_9_2_scores_resco_s_figure(tmp_path):
    run = evaluate(tmp_path, SUMO_192, "--intersection", "cologne1", "--controller", "fixed",
                   "--seed", "1")  # fmt: skip
    # RESCO recorded 56.6 s/veh (its mean over episodes); bare sumo 1.9.2 gives 57.60 on
    # seed 1 with RESCO's options, and tuner's loop the same
    assert run["overall"]["delay_s"] == pytest.approx(57.60, abs=0.005)
    assert run["overall"]["vehicles"] == 2015  # every trip of the route file
    files = list(cache_dir().glob("site-*/signals_detectors.add.xml"))
    assert any('freq="86400"' in f.read_text() for f in files)  # SUMO 1.9's attribute


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda home: None, "not a SUMO install (no bin/sumo or tools/traci/__init__.py"),
        (
            lambda home: (
                _script(home / "bin" / "sumo", "echo hello")
                or _script(home / "tools" / "traci" / "__init__.py", "")
            ),
            "its bin/sumo is not SUMO (its --version printed 'hello",
        ),
    ],
    ids=["no install", "not SUMO"],
)
def test_a_setting_that_is_not_a_sumo_install_is_one_line_and_exit_2(tmp_path, make, message):
    make(tmp_path)
    env = {**os.environ, simulator.SUMO_HOME_VARIABLE: str(tmp_path)}
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "tuner.cli",
            "evaluate",
            "--profile",
            "profile1",
            "--controller",
            "fixed",
            "--seed",
            "1",
        ],  # fmt: skip
        capture_output=True,
        text=True,
        env=env,
        timeout=60,
    )
    assert done.returncode == 2, done.stderr
    assert done.stderr.count("\n") == 1 and "Traceback" not in done.stderr, done.stderr
    assert done.stderr.startswith(f"tuner: error: {simulator.SUMO_HOME_VARIABLE}=")
    assert message in done.stderr, done.stderr


def _script(path: Path, body: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"#!/bin/sh\n{body}\n" if path.name == "sumo" else body)
    path.chmod(0o755)


@pytest.mark.sumo
@needs_192
def test_a_study_tuned_on_one_sumo_is_not_resumed_on_another(tmp_path, write_experiment):
    path = write_experiment(seeds=1, trials=1, horizon_s=120.0, defaults='pruner = "none"')
    env = {k: v for k, v in os.environ.items() if k != simulator.SUMO_HOME_VARIABLE}
    tune = [sys.executable, "-m", "tuner.cli", "tune", str(path), "--root", str(tmp_path)]
    assert subprocess.run(tune, capture_output=True, env=env, timeout=300).returncode == 0
    env[simulator.SUMO_HOME_VARIABLE] = str(SUMO_192)
    again = subprocess.run(tune, capture_output=True, text=True, env=env, timeout=300)
    assert again.returncode == 2, again.stderr
    assert "was tuned with different settings (sumo)" in again.stderr, again.stderr
