"""tuner.experiment.robustness: the [robustness] table's checks, each naming its field
(a SUMO-network site's stage: tests/test_experiment.py)."""

from __future__ import annotations

import pytest

from tests.checks import assert_one_line_error
from tuner.cli import main
from tuner.errors import InputError
from tuner.experiment.file import load_experiment

SEEDS = "seeds = { first = 10000, count = 2 }\n"


@pytest.mark.parametrize(
    "lines, needle",
    [
        ("", "robustness.seeds: missing field"),
        (
            "seeds = { first = 5, count = 2 }",
            "robustness.seeds: overlaps the training seeds "
            "(5...); held-out seeds must be disjoint: raise robustness.seeds.first",
        ),
        (SEEDS + "perturbation = 1", "robustness.perturbation: must be in (0, 1), got 1"),
        (
            SEEDS + "arrivals = ['random', 'platoons']",
            'robustness.arrivals[1]: unknown "platoons"; did you mean platoon?',
        ),
        (
            SEEDS + "arrivals = ['random', 'random']",
            'robustness.arrivals: ["random", "random"] names one twice; give each once',
        ),
        (
            SEEDS + "penetration_rates = [0.0, 1.0]",
            "robustness.penetration_rates[0]: must be in (0, 1], got 0",
        ),
        (
            SEEDS + "penetration_rates = [0.5, true]",
            "robustness.penetration_rates[1]: must be a number in (0, 1], got true",
        ),
        (
            SEEDS + "penetration_rates = [0.5, 0.5]",
            "robustness.penetration_rates: a rate is given twice",
        ),
        (
            SEEDS + "sweep_scenarios = ['one']",
            "robustness.sweep_scenarios[0]: 'one' is not a scenario label; write one like '1-1'",
        ),
        (SEEDS + "estimator = 'est9'", 'robustness.estimator: unknown "est9"; did you mean est'),
        (
            SEEDS + "estimator = 'kalman'",
            'robustness.estimator: unknown "kalman"; choose est1, est2, est3',
        ),
        (SEEDS + "seed = 3", "robustness.seed: unknown field; did you mean seeds?"),
    ],
)
def test_a_bad_robustness_table_names_the_field(write_experiment, lines, needle):
    path = write_experiment(robustness=lines)
    with pytest.raises(InputError) as caught:
        load_experiment(path)
    assert str(caught.value).startswith("exp.toml: ") and needle in str(caught.value)


def test_a_listed_tuned_controller_needs_a_study(write_experiment):
    path = write_experiment()
    path.write_text(
        path.read_text().replace("[robustness]", '[robustness]\ncontrollers = ["typical", "sotl"]')
    )
    with pytest.raises(InputError, match="robustness.controllers: sotl has no study"):
        load_experiment(path)


def test_webster_above_saturation_is_refused_on_load_in_one_line(
    tmp_path, write_experiment, capsys
):
    """2,000 + 1,000 veh/h against 1,964 veh/h per lane (hcm): Y >= 1, no plan."""
    (tmp_path / "jam.toml").write_text(
        'description = "over capacity"\ninterval_s = 900.0\n'
        "major_veh_h = [2000]\nminor_veh_h = [1000]\n"
    )
    studies = f'[[study]]\nprofile = "{tmp_path / "jam.toml"}"\ncontroller = "typical"\n'
    path = write_experiment(
        studies=studies,
        robustness='seeds = { first = 10000, count = 2 }\ncontrollers = ["typical", "webster"]',
    )
    code = main(["robustness", str(path), "--root", str(tmp_path)])
    assert_one_line_error(
        code, capsys.readouterr().err, "robustness.controllers: webster on jam: ", "Y = "
    )
