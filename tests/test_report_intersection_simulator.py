"""tuner.report.intersection.simulator: the simulator section."""

from __future__ import annotations

from tuner.report.intersection.simulator import simulator


def test_simulator_section_has_the_papers_column_only_for_the_paper():
    from types import SimpleNamespace

    from tuner.experiment.file import load_experiment
    from tuner.site.intersection import SCENARIOS_DIR

    experiment = load_experiment(SCENARIOS_DIR.parent / "studies" / "smoke.toml")
    inputs = SimpleNamespace(
        experiment=experiment, saturation_flow_veh_h=None, sumo_version="SUMO x"
    )
    paper = simulator(inputs, paper=True)
    assert "| | Here | Paper |".replace("| |", "|  |") in paper and "VISSIM" in paper
    own = simulator(inputs, paper=False)
    assert "VISSIM" not in own and "| Simulator | SUMO x, driven through libsumo |" in own
    assert "| Saturation flow | not measured" in own
    assert "| Evaluation area | `subject`: delay and stops at the subject intersection;" in own
