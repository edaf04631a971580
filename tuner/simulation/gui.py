"""Watching a run in sumo-gui (`tuner evaluate --gui`): the same run, tuner's
controllers driving the lights, shown on a display.

The run goes through TraCI to the SUMO install's `sumo-gui` (`simulator.in_gui`),
so its greens and measures are those of the run without it, bit for bit. The
window opens framed on the lights tuner controls, starts at once and closes at the
run's end; the GUI's delay box slows it. A picture of the view can be saved one
second before the end (`--screenshot`), through sumo-gui's own snapshot setting.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from xml.sax.saxutils import quoteattr

from tuner.errors import InputError
from tuner.simulation import simulator
from tuner.site.signal import Signal

WINDOW_SIZE_PX = (1280, 960)
FRAME_MARGIN_M = 150.0  # shown beyond the controlled lights' stop lines on every side
SCREENSHOT_BEFORE_END_S = 1.0  # a snapshot at the end itself races the window's closing


def check() -> None:
    """An InputError naming --gui when sumo-gui cannot open a window here."""
    if not os.environ.get("DISPLAY"):
        raise InputError(
            "--gui: no display (DISPLAY is unset); run it on a desktop, or under "
            "xvfb-run for a --screenshot"
        )
    if not Path(simulator.binary("sumo-gui")).is_file():
        raise InputError(
            f"--gui: {simulator.binary('sumo-gui')} is missing; name a SUMO install that "
            f"has sumo-gui in {simulator.SUMO_HOME_VARIABLE}"
        )


def options(end_s: float | None, directory: Path) -> list[str]:
    """sumo-gui's options for a run ending at `end_s`: start at once, close at the end,
    and the snapshot setting when a screenshot was asked for (written to `directory`)."""
    width, height = WINDOW_SIZE_PX
    args = ["--start", "true", "--quit-on-end", "true", "--window-size", f"{width},{height}"]
    screenshot = simulator.gui_screenshot()
    if screenshot is not None and end_s is not None:
        settings = directory / "view.xml"
        at_s = end_s - SCREENSHOT_BEFORE_END_S
        settings.write_text(
            f'<viewsettings>\n  <snapshot file={quoteattr(str(screenshot))} time="{at_s:g}"/>\n'
            "</viewsettings>\n"
        )
        args += ["--gui-settings-file", str(settings)]
    return args


def frame(signals: Sequence[Signal]) -> None:
    """Frame the view on the stop lines of the lights tuner controls."""
    traci = simulator.client()
    points = [
        traci.lane.getShape(lane)[-1]
        for signal in signals
        for lane in traci.trafficlight.getControlledLanes(signal.tls_id)
    ]
    if not points:
        return
    xs, ys = [x for x, _ in points], [y for _, y in points]
    traci.gui.setBoundary(
        traci.gui.DEFAULT_VIEW,
        min(xs) - FRAME_MARGIN_M,
        min(ys) - FRAME_MARGIN_M,
        max(xs) + FRAME_MARGIN_M,
        max(ys) + FRAME_MARGIN_M,
    )
