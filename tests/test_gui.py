"""tuner.simulation.gui: `tuner evaluate --gui` shows the run in sumo-gui on a virtual
display (Xvfb, which `make test` installs): the same run as without it, bit for bit,
QL-B on the paper's site and a SUMO-network site (whose runs go through a fresh
process); a screenshot that shows the junction; one line and exit 2 without a
display, for a screenshot without --gui, and when the window is closed mid-run."""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import psutil
import pytest
from matplotlib import image

from tuner.simulation import simulator

needs_xvfb = pytest.mark.skipif(
    shutil.which("xvfb-run") is None,
    reason="Xvfb is missing: `make test` installs it (Debian's xvfb)",
)
SCREEN = ["xvfb-run", "--auto-servernum", "--server-args=-screen 0 1280x1024x24"]
PAPER_QL = [
    "--profile", "profile1", "--controller", "ql", "--params", "beta=2,lb1=40,lb2=10",
    "--arrivals", "platoon", "--horizon", "600", "--seed", "3",
]  # fmt: skip


def tuner(*args: str, screen: bool = False, display: bool = True) -> subprocess.Popen[str]:
    """`tuner ...` started, on a virtual display when `screen`."""
    env = {k: v for k, v in os.environ.items() if k != simulator.SUMO_HOME_VARIABLE}
    if not display:
        env.pop("DISPLAY", None)
    command = [sys.executable, "-m", "tuner.cli", *args]
    return subprocess.Popen(
        [*SCREEN, *command] if screen else command,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )


def evaluate(tmp_path: Path, *args: str, screen: bool = False) -> dict:
    """Every measure of `tuner evaluate ...`."""
    out = tmp_path / f"run-{len(list(tmp_path.iterdir()))}.json"
    process = tuner("evaluate", *args, "--json", str(out), screen=screen)
    _, err = process.communicate(timeout=300)
    assert process.returncode == 0, err
    return json.loads(out.read_text())


def drawn_share(png: Path) -> float:
    """The share of the picture's pixels that are not its background colour."""
    pixels = image.imread(png)[..., :3].reshape(-1, 3)
    colours, counts = np.unique(pixels, axis=0, return_counts=True)
    return 1.0 - counts.max() / len(pixels) if len(colours) > 1 else 0.0


@pytest.mark.sumo
@needs_xvfb
@pytest.mark.parametrize(
    "args",
    [
        PAPER_QL,
        [
            "--intersection",
            "ingolstadt1",
            "--controller",
            "typical",
            "--params",
            "gmax1=30,gmax2=10,gmax3=30",
            "--seed",
            "1",
        ],
    ],  # fmt: skip
    ids=["paper-site-ql", "ingolstadt1-typical"],
)
def test_a_run_shown_in_sumo_gui_is_the_run_without_it_and_its_screenshot_shows_it(tmp_path, args):
    png = tmp_path / "view.png"
    shown = evaluate(tmp_path, *args, "--gui", "--screenshot", str(png), screen=True)
    assert shown == evaluate(tmp_path, *args)
    assert shown["overall"]["vehicles"] > 100
    # the lanes, the vehicles and the signal heads on a plain background
    assert 0.005 < drawn_share(png) < 0.9


def test_gui_without_a_display_is_one_line_and_exit_2():
    process = tuner("evaluate", *PAPER_QL, "--gui", display=False)
    _, err = process.communicate(timeout=120)
    assert process.returncode == 2
    assert err.strip().splitlines() == [
        "tuner: error: --gui: no display (DISPLAY is unset); run it on a desktop, "
        "or under xvfb-run for a --screenshot"
    ]


def test_a_screenshot_without_gui_is_one_line_and_exit_2(tmp_path):
    process = tuner("evaluate", *PAPER_QL, "--screenshot", str(tmp_path / "v.png"))
    _, err = process.communicate(timeout=120)
    assert process.returncode == 2
    assert err.strip() == "tuner: error: --screenshot: it saves sumo-gui's view; add --gui"


@pytest.mark.sumo
@needs_xvfb
def test_closing_sumo_gui_mid_run_is_one_line_and_exit_2():
    long_run = [a if a != "600" else "3600" for a in PAPER_QL]
    process = tuner("evaluate", *long_run, "--gui", screen=True)
    gui = _connected_sumo_gui(process.pid)
    gui.terminate()
    _, err = process.communicate(timeout=120)
    assert process.returncode == 2, err
    assert err.strip().splitlines()[-1] == (
        "tuner: error: --gui: sumo-gui was closed before the run's end"
    )


def _connected_sumo_gui(pid: int, timeout_s: float = 60.0) -> psutil.Process:
    """The sumo-gui that process `pid` started, once tuner is connected to it and the
    run under way (two seconds on: the hour takes sumo-gui longer than ten)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        for child in psutil.Process(pid).children(recursive=True):
            with contextlib.suppress(psutil.NoSuchProcess):
                if child.name() == "sumo-gui" and any(
                    c.status == psutil.CONN_ESTABLISHED for c in child.net_connections()
                ):
                    time.sleep(2.0)
                    return child
        time.sleep(0.1)
    raise AssertionError("sumo-gui did not start and connect")
