"""The tuned programs for sumo-gui: an additional file per frozen controller that SUMO
can run itself."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from tuner.controllers import registry
from tuner.controllers.sumo_programs import actuated_with_max_greens, make_program
from tuner.experiment.file import Experiment
from tuner.report.network_site.held_out import site_of
from tuner.simulation.network import program_additional, site_signal


def write_programs(experiment: Experiment, df: pd.DataFrame, out: Path) -> list[str]:
    """For sumo-gui: an additional file per frozen controller that SUMO can run itself,
    `program-<controller>.add.xml`, the light's tlLogic with a programID of its own (the
    last program loaded is the one SUMO runs). SUMO's own programs as they ran;
    typical actuated control as SUMO's `actuated` type with its max greens as maxDur
    and its gap as max-gap (the differences: sumo_programs' docstring). Their names."""
    site = site_of(experiment)
    signal = site_signal(site)
    written = []
    for r in df.to_dict("records"):
        controller, params = r["controller"], json.loads(r["params"])
        program_id = f"tuner-{controller}"
        sumo_program = registry.get(controller).sumo_program
        if sumo_program is not None:
            program = make_program(sumo_program, params, site.timing, program_id)
        elif controller == registry.BASELINE:
            program = actuated_with_max_greens(params, site.timing, program_id)
        else:
            continue
        name = f"program-{controller}.add.xml"
        (out / name).write_text(program_additional(program, signal))
        written.append(name)
    return written
