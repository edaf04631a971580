"""Assertions several test modules share."""

import dataclasses
import hashlib
from pathlib import Path

INTERRUPTED = "tuner: interrupted; finished work is saved, rerun the same command to resume"


def assert_one_line_error(code: int, err: str, *fragments: str) -> None:
    """Exit status 2 and one line, `tuner: error: ...`, holding every fragment."""
    assert code == 2, err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("tuner: error: "), err
    assert "Traceback" not in err
    for fragment in fragments:
        assert fragment in lines[0], err


def assert_interrupted(code: int, err: str) -> None:
    """What Ctrl-C leaves: exit status 130, and stderr ending in one line that says
    how to resume, no traceback (progress bars and earlier notes may come before)."""
    assert code == 130, err[-3000:]
    assert "Traceback" not in err, err[-3000:]
    assert err.endswith(INTERRUPTED + "\n"), err[-3000:]
    last = err.rstrip("\n").split("\n")[-1]
    assert "\r" not in last, err[-3000:]  # on a line of its own, not after a progress bar's


def fingerprint(path: Path) -> tuple:
    """A file's content and modification time: equal when it was not written to."""
    return hashlib.sha256(path.read_bytes()).hexdigest(), path.stat().st_mtime_ns


def retimed(site, **changes):
    """A one-light SUMO-network site with its light's timing changed (dataclasses.replace)."""
    (light,) = site.lights
    timing = dataclasses.replace(light.timing, **changes)
    return dataclasses.replace(site, lights=(dataclasses.replace(light, timing=timing),))
