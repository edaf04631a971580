"""Which SUMO runs tuner's simulations, how tuner talks to it, and what differs
between its versions.

By default it is libsumo, the SUMO of the installed wheels, inside tuner's own
processes. With the environment variable TUNER_SUMO_HOME naming another SUMO install
(a directory holding `bin/sumo` and `tools/traci`: a system install's SUMO_HOME, or
the side environment `make sumo-1.9.2` installs, RESCO's simulator), tuner starts
that install's `sumo` for each run and drives it through TraCI, SUMO's socket
protocol, with the install's own `traci` client and the same calls: `traci` below
is one module or the other. Set it before tuner starts; worker processes, and the
builds of the scenario files (`netconvert`), inherit it, and the files are cached
per SUMO version. `tuner evaluate --gui` sets TUNER_SUMO_GUI (`show_in_gui`): runs
then go through TraCI to the install's `sumo-gui` (`tuner.simulation.gui`).
"""

from __future__ import annotations

import functools
import importlib.metadata
import importlib.util
import os
import re
import subprocess
import sys
import time
from pathlib import Path
from types import ModuleType
from typing import Any

import sumo

from tuner.errors import InputError, WorkerError

SUMO_HOME_VARIABLE = "TUNER_SUMO_HOME"
GUI_VARIABLE = "TUNER_SUMO_GUI"  # "1", or the path of a screenshot to save
# SUMO 1.9's detectors take `freq`; later versions call it `period` (`freq` an alias)
PERIOD_ATTRIBUTE_SINCE = (1, 14)
# SUMO 1.9.1 added tripinfo's write-undeparted, and 1.9.2 takes it as a synonym of
# write-unfinished that writes both (measured: ingolstadt7 seed 1, 3,031 trips of which
# 150 unfinished, 17 never inserted, against 3,014 with write-unfinished alone); 1.28
# takes them as two options. A version between is taken to be as 1.28 is.
SEPARATE_UNDEPARTED_SINCE = (1, 10)
CONNECT_TIMEOUT_S = 120.0  # for a TraCI connection to a starting `sumo` (a big net loads)


def given_home() -> Path | None:
    """The SUMO install TUNER_SUMO_HOME names, None when unset (libsumo)."""
    text = os.environ.get(SUMO_HOME_VARIABLE, "")
    return Path(text).expanduser() if text else None


def home() -> Path:
    """The SUMO install whose programs tuner runs."""
    given = given_home()
    return Path(sumo.SUMO_HOME) if given is None else given


def show_in_gui(screenshot: Path | None = None) -> None:
    """Have this process's runs, and its workers', open in sumo-gui, saving
    `screenshot` before each run's end when given."""
    os.environ[GUI_VARIABLE] = "1" if screenshot is None else str(screenshot.resolve())


def in_gui() -> bool:
    """Whether runs open in sumo-gui (`show_in_gui`)."""
    return bool(os.environ.get(GUI_VARIABLE))


def gui_screenshot() -> Path | None:
    """The screenshot a run in sumo-gui saves, None for none."""
    text = os.environ.get(GUI_VARIABLE, "")
    return Path(text) if text not in ("", "1") else None


def through_traci() -> bool:
    """Whether runs drive a SUMO process through TraCI (TUNER_SUMO_HOME set, or
    runs shown in sumo-gui)."""
    return given_home() is not None or in_gui()


def check() -> None:
    """An InputError naming the setting when TUNER_SUMO_HOME is not a SUMO install."""
    given = given_home()
    if given is None:
        return
    missing = [p for p in ("bin/sumo", "tools/traci/__init__.py") if not (given / p).is_file()]
    if missing:
        raise InputError(
            f"{SUMO_HOME_VARIABLE}={given}: not a SUMO install (no {' or '.join(missing)} "
            "in it); name the directory that holds bin/ and tools/ (`make sumo-1.9.2` "
            f"installs one under .sumo/), or unset {SUMO_HOME_VARIABLE} for the wheel's libsumo"
        )
    version()  # runs it: "not SUMO at all" fails here


def binary(name: str) -> str:
    """Path of one of the install's programs (sumo, netconvert, sumo-gui)."""
    return str(home() / "bin" / name)


@functools.cache
def version_line() -> str:
    """The first line `sumo --version` prints ("Eclipse SUMO sumo 1.28.0")."""
    try:
        done = subprocess.run(
            [binary("sumo"), "--version"], capture_output=True, text=True, timeout=60
        )
    except OSError as error:
        raise InputError(
            f"{SUMO_HOME_VARIABLE}={given_home()}: cannot run its bin/sumo ({error}); "
            "name a SUMO install"
        ) from None
    out = done.stdout or done.stderr
    return out.splitlines()[0] if out else ""


@functools.cache
def version() -> str:
    """The install's SUMO version ("1.28.0"); the wheel's without running it."""
    if given_home() is None:
        return wheel_version()
    line = version_line()
    found = re.search(r"sumo (?:Version )?v?(\d\S*)", line)
    if found is None:
        raise InputError(
            f"{SUMO_HOME_VARIABLE}={given_home()}: its bin/sumo is not SUMO (its --version "
            f"printed {line[:60]!r}); name a SUMO install"
        )
    return found.group(1)


def wheel_version() -> str:
    """The eclipse-sumo wheel's version (its `sumo.__version__` reads "0.0.0")."""
    return importlib.metadata.version("eclipse-sumo")


def version_tuple() -> tuple[int, ...]:
    """`version()` as numbers, (1, 28, 0)."""
    return tuple(int(part) for part in re.findall(r"\d+", version())[:3])


def identity_settings() -> dict[str, str]:
    """The SUMO a study, a results database or an estimator experiment was simulated
    on, for its identity: nothing for the wheel's (so those made before this setting
    stay valid), `{"sumo": version}` for another, so that resuming one on another SUMO
    is refused, naming the setting."""
    return {"sumo": version()} if through_traci() and version() != wheel_version() else {}


def period_attribute() -> str:
    """The detectors' attribute for their aggregation period in this SUMO."""
    return "period" if version_tuple() >= PERIOD_ATTRIBUTE_SINCE else "freq"


def tripinfo_options() -> list[str]:
    """The options that have SUMO's tripinfo cover every vehicle demanded: those still
    on the network at the end and those never inserted."""
    if version_tuple() >= SEPARATE_UNDEPARTED_SINCE:
        return [
            "--tripinfo-output.write-unfinished",
            "true",
            "--tripinfo-output.write-undeparted",
            "true",
        ]
    return ["--tripinfo-output.write-undeparted", "true"]


def start(args: list[str]) -> None:
    """Start a simulation: libsumo in this process, or the install's `sumo` (args[0];
    `sumo-gui` in its place when shown) on a free port, connected to through TraCI
    (quietly: TraCI's own `start` prints each retry and waits a second before the
    first)."""
    traci = client()
    if not through_traci():
        traci.start(args)
        return
    import socket

    if in_gui():
        args = [binary("sumo-gui"), *args[1:]]

    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        port = probe.getsockname()[1]
    # its stdout is progress ("Loading configuration ... done.", SUMO 1.9); errors go to stderr
    process = subprocess.Popen([*args, "--remote-port", str(port)], stdout=subprocess.DEVNULL)
    deadline = time.monotonic() + CONNECT_TIMEOUT_S
    while True:
        try:
            traci.init(port, numRetries=0, proc=process)
            return
        except traci.exceptions.TraCIException:  # the process ended: SUMO said why
            raise WorkerError(
                f"{args[0]} ended with status {process.wait()}; see its message above"
            ) from None
        except traci.exceptions.FatalTraCIError:  # not listening yet
            if time.monotonic() > deadline:
                process.kill()
                raise WorkerError(
                    f"{args[0]} did not accept a TraCI connection in {CONNECT_TIMEOUT_S:g} s"
                ) from None
            time.sleep(0.02)


def _load_traci() -> ModuleType:
    """libsumo, or the TraCI client of the install whose programs run (loaded from
    its tools/ under the name `traci`; SUMO's own `sumolib` stays the wheel's)."""
    if not through_traci():
        import libsumo

        return libsumo
    given = home()
    package = given / "tools" / "traci"
    spec = importlib.util.spec_from_file_location(
        "traci", package / "__init__.py", submodule_search_locations=[str(package)]
    )
    if spec is None or spec.loader is None or not package.is_dir():
        check()  # says what is missing
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["traci"] = module
    spec.loader.exec_module(module)
    # the install's programs find their XML schemas there (SUMO 1.9 looks them up on
    # the web otherwise)
    os.environ["SUMO_HOME"] = str(given)
    return module


@functools.cache
def client() -> Any:
    """libsumo or the install's TraCI client (Any: neither is typed), loaded once."""
    return _load_traci()


def __getattr__(name: str) -> Any:
    """`traci` (`from tuner.simulation.simulator import traci`): `client()`, loaded on
    first use, so that the command line's start and `check` import no simulator."""
    if name != "traci":
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return client()
