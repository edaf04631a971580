"""The tuned programs for sumo-gui: an additional file per frozen controller that SUMO
can run itself."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from tuner.controllers import registry
from tuner.controllers.lights import light_params
from tuner.controllers.sumo_programs import SumoProgram, actuated_with_max_greens, make_program
from tuner.experiment.file import Experiment
from tuner.report.network_site.held_out import site_of
from tuner.simulation.network import program_additional, site_signals


def write_programs(experiment: Experiment, df: pd.DataFrame, out: Path) -> list[str]:
    """For sumo-gui: an additional file per frozen controller that SUMO can run itself,
    `program-<controller>.add.xml`, each light's tlLogic with a programID of its own (the
    last program loaded is the one SUMO runs). SUMO's own programs as they ran;
    typical actuated control as SUMO's `actuated` type with its max greens as maxDur
    and its gap as max-gap (the differences: sumo_programs' docstring). Their names."""
    site = site_of(experiment)
    signals = site_signals(site)
    written = []
    for r in df.to_dict("records"):
        controller, params = r["controller"], json.loads(r["params"])
        spec = registry.get(controller)
        program_id = f"tuner-{controller}"
        if spec.sumo_program is None and controller != registry.BASELINE:
            continue  # no SUMO program of its own
        programs: dict[str, SumoProgram] = {}
        for light in site.lights:
            own = light_params(params, spec.parameters, light) if len(site.lights) > 1 else params
            programs[light.tls_id] = (
                make_program(spec.sumo_program, own, light.timing, program_id)
                if spec.sumo_program is not None
                else actuated_with_max_greens(own, light.timing, program_id)
            )
        name = f"program-{controller}.add.xml"
        (out / name).write_text(program_additional(programs, signals))
        written.append(name)
    return written
