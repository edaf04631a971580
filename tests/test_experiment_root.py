"""tuner.experiment.root: outputs go under the current directory or `--root`, never
beside the experiment file, and the root is no part of any identity."""

from __future__ import annotations

import pytest

from tuner.cli import main
from tuner.errors import InputError
from tuner.experiment.file import load_experiment
from tuner.stages import results, robustness_plan, tuning


@pytest.fixture(autouse=True)
def in_tmp_path(tmp_path, monkeypatch):
    """Each test runs in its tmp_path, the default root of its experiments' outputs."""
    monkeypatch.chdir(tmp_path)


def test_outputs_go_under_the_current_directory_by_default(tmp_path, write_experiment):
    experiment = load_experiment(write_experiment(name="mine"))
    assert experiment.root == tmp_path
    assert experiment.storage_url == f"sqlite:///{tmp_path / 'studies' / 'mine.db'}"
    assert experiment.results_dir == tmp_path / "results" / "mine"
    assert experiment.report_dir == tmp_path / "reports" / "mine"
    assert experiment.estimation_dir == tmp_path / "reports" / "estimation"
    assert results.results_path(experiment) == tmp_path / "results" / "mine" / "robustness.db"


def test_an_explicit_root_owns_the_outputs_not_the_files_folder(tmp_path, write_experiment):
    """`tuner run ~/mine.toml` used to write to ~/../results/; now the root decides."""
    path = write_experiment(name="mine")
    (tmp_path / "out").mkdir()
    experiment = load_experiment(path, root=tmp_path / "out")
    assert experiment.storage_path == tmp_path / "out" / "studies" / "mine.db"
    assert experiment.results_dir == tmp_path / "out" / "results" / "mine"
    assert experiment.report_dir == tmp_path / "out" / "reports" / "mine"
    assert experiment.estimation_dir == tmp_path / "out" / "reports" / "estimation"
    with pytest.raises(InputError, match=r"--root: .*nowhere is not a directory"):
        load_experiment(path, root=tmp_path / "nowhere")


def test_the_root_is_no_part_of_any_identity(tmp_path, write_experiment):
    path = write_experiment()
    (tmp_path / "elsewhere").mkdir()
    here, there = load_experiment(path), load_experiment(path, root=tmp_path / "elsewhere")
    assert robustness_plan.config(here) == robustness_plan.config(there)
    for a, b in zip(here.studies, there.studies):
        config = tuning.ControllerSearch(here, a).config()
        assert config == tuning.ControllerSearch(there, b).config()


@pytest.mark.sumo
def test_tune_with_root_writes_its_studies_there(tmp_path, write_experiment, capsys):
    path = write_experiment(trials=1)
    (tmp_path / "out").mkdir()
    assert main(["tune", str(path), "--root", "out", "--trials", "1", "--jobs", "1"]) == 0
    assert (tmp_path / "out" / "studies" / "exp.db").is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["exp.toml", "out"]
