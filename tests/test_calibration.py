"""tuner.stages.calibration_file and tuner.stages.calibration: calibration files, bad input,
and a smoke calibration."""

from __future__ import annotations

import csv
import re
import shutil
from pathlib import Path
from types import SimpleNamespace

import optuna
import pytest

from tests.checks import assert_one_line_error
from tests.processes import run_tuner
from tuner import cli
from tuner.errors import InputError
from tuner.paths import digest
from tuner.site.intersection import INTERSECTIONS_DIR, load_intersection
from tuner.stages import calibration_scores
from tuner.stages.calibration import CalibrationSearch
from tuner.stages.calibration_file import Calibration, load_calibration
from tuner.stages.calibration_targets import TARGET_COLUMNS

HEADER = ",".join(TARGET_COLUMNS[:11])
DELAY_ROW = '1-1,profile1,1.2,1.2,random,typical,"gmax1=75,gmax2=15",overall,delay_s,39.94,1'
SATURATION_ROW = "sat,,,,,,,,saturation_flow_veh_h,2400,0.5"
VALIDATION_ROW = '1-1 QL,profile1,1.2,1.2,random,ql,"beta=2.5,lb1=55,lb2=10",minor,delay_s,30.0,'


def write_calibration(
    tmp_path: Path,
    *,
    rows=(DELAY_ROW, SATURATION_ROW),
    space=None,
    extra: str = "",
    trials: int = 2,
    swap=("", ""),
) -> Path:
    """A calibration file in tmp_path; `swap` (old, new) edits its text."""
    (tmp_path / "targets.csv").write_text("\n".join([HEADER, *rows]) + "\n")
    (tmp_path / "validation.csv").write_text("\n".join([HEADER, VALIDATION_ROW]) + "\n")
    space = space or "step_length_s = [0.5, 1.0]\ntau = [1.0, 1.3]\nstartupDelay = [0.0, 1.0]"
    path = tmp_path / "cal.toml"
    path.write_text(
        'name = "mini"\nbase = "hcm"\ntargets = "targets.csv"\nvalidation = "validation.csv"\n'
        f'output = "mini.toml"\ntrials = {trials}\npruner = "none"\n'
        "training_seeds = { count = 1 }\nheldout_seeds = { first = 100, count = 2 }\n"
        f"horizon_s = 300\n{extra}\n[space]\n{space}\n".replace(*swap)
    )
    return path


def test_a_calibration_file_loads_its_targets_and_validation(tmp_path):
    c = load_calibration(write_calibration(tmp_path))
    assert [t.measure for t in c.targets] == ["delay_s", "saturation_flow_veh_h"]
    assert c.validation[0].weight == 1.0 and c.validation[0].street == "minor"
    assert c.output == (tmp_path / "mini.toml").resolve()
    assert c.training_seeds == (0,) and c.heldout_seeds == (100, 101)
    assert [d.name for d in c.dimensions] == ["step_length_s", "tau", "startupDelay"]
    assert (c.objective, c.pruner, c.horizon_s, c.start) == ("rms", "none", 300.0, ())


def test_outputs_go_under_root_when_given_else_where_the_file_says(tmp_path):
    path = write_calibration(tmp_path)
    root = tmp_path / "out"
    root.mkdir()
    c = load_calibration(path, root=root)
    assert c.output == root.resolve() / "scenarios" / "intersections" / "mini.toml"
    assert c.storage_url == f"sqlite:///{root.resolve() / 'scenarios' / 'calibration' / 'cal.db'}"
    assert load_calibration(path).storage_url == f"sqlite:///{path.resolve().parent / 'cal.db'}"
    shipped = load_calibration("scenarios/calibration/paper.toml")  # make calibrate's
    assert shipped.output == (INTERSECTIONS_DIR / "calibrated.toml").resolve()
    assert shipped.storage_url.endswith("/scenarios/calibration/paper.db")
    # a copy of the shipped files elsewhere (a clone beside the installed package)
    # writes into its own tree, never into the package's scenarios/intersections/
    clone = tmp_path / "clone" / "scenarios"
    shutil.copytree(Path("scenarios/calibration"), clone / "calibration")
    shutil.copytree(INTERSECTIONS_DIR, clone / "intersections")
    copied = load_calibration(clone / "calibration" / "paper.toml")
    assert copied.output == (clone / "intersections" / "calibrated.toml").resolve()
    assert copied.base == shipped.base
    with pytest.raises(InputError, match=r"^--root: .*nowhere is not a directory"):
        load_calibration(path, root=tmp_path / "nowhere")
    subparsers = next(a for a in cli.build_parser()._actions if a.dest == "command")
    text = " ".join(subparsers.choices["calibrate"].format_help().split())
    assert "--root DIR" in text and "ROOT/scenarios/intersections/" in text


@pytest.mark.sumo
def test_a_calibration_under_a_root_writes_nothing_beside_its_file(tmp_path):
    path = write_calibration(tmp_path, trials=1)
    root = tmp_path / "out"
    root.mkdir()
    out = run_tuner("calibrate", path, "--root", root, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    written = sorted(str(p.relative_to(root)) for p in root.rglob("*") if p.is_file())
    assert written == [
        "scenarios/calibration/cal.db",
        "scenarios/intersections/mini.journal.jsonl",
        "scenarios/intersections/mini.scores.csv",
        "scenarios/intersections/mini.toml",
    ]
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "cal.toml",
        "out",
        "targets.csv",
        "validation.csv",
    ]
    calibrated = load_intersection(root / "scenarios" / "intersections" / "mini.toml")
    assert calibrated.calibration["trials"] == 1


def test_settings_apply_step_and_vtype_attributes():
    c = SimpleNamespace(base=load_intersection("hcm"))
    intersection = Calibration.settings(c, {"step_length_s": 0.5, "tau": 0.8, "minGap": 2.0})
    assert intersection.simulation.step_length_s == 0.5
    assert intersection.simulation.vehicle == {"sigma": 0.3, "tau": 0.8, "minGap": 2.0}
    assert intersection.geometry == c.base.geometry


def test_a_study_s_identity_holds_its_base_s_settings_not_the_base_s_record(tmp_path):
    text = (INTERSECTIONS_DIR / "calibrated.toml").read_text()
    base = tmp_path / "base.toml"
    path = write_calibration(tmp_path, swap=('base = "hcm"', 'base = "base.toml"'))

    def config(base_text):
        base.write_text(base_text)
        return CalibrationSearch(load_calibration(path)).config()

    first = config(text)
    assert config(re.sub(r"(?m)^objective_value = .*$", "objective_value = 0.5", text)) == first
    changed = config(re.sub(r"(?m)^tau = .*$", "tau = 0.95", text))
    assert [key for key in first if changed[key] != first[key]] == ["base"]
    # A base without a record (hcm) keeps the digest its studies were made with.
    (tmp_path / "hcm").mkdir()
    hcm = CalibrationSearch(load_calibration(write_calibration(tmp_path / "hcm")))
    assert hcm.config()["base"] == digest(load_intersection("hcm").record())


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"space": "tau = [1.0, 1.3]\nspeed = [1, 2]"}, r"space\.speed: unknown vType attribute"),
        ({"space": "tau = [1.3, 1.0]"}, r"space\.tau: low 1\.3 must be below high 1"),
        ({"space": "tau = [-1.0, 1.3]"}, r"space\.tau: a vType attribute is >= 0"),
        (
            {"space": "step_length_s = [0.5, 1.0]\ntau = [0.6, 1.2]"},
            r"space\.tau: 0\.6 s can fall below the step length 1 s",
        ),
        ({"space": "step_length_s = []"}, r"space\.step_length_s: give the step lengths"),
        ({"rows": [DELAY_ROW.replace("delay_s", "delay")]}, r"targets\.csv:2: measure: unknown"),
        ({"rows": []}, r"targets\.csv: no targets"),
        ({"extra": "colour = 1"}, r"cal\.toml: colour: unknown field"),
        ({"extra": "trails = 1"}, r"cal\.toml: trails: unknown field; did you mean trials\?"),
        ({"extra": 'objective = "max"'}, r'cal\.toml: objective: unknown "max"; choose rms'),
        ({"extra": "start = { tau = 5.0 }"}, r"cal\.toml: start\.tau: 5\.0 is outside"),
        ({"extra": "start = { sigma = 0.1 }"}, r"cal\.toml: start\.sigma: unknown setting"),
        (
            {"swap": ("horizon_s = 300", "horizon_s = true")},
            r"cal\.toml: horizon_s: must be a number > 0, got true",
        ),
        (
            {"swap": ("first = 100", "first = 0")},
            r"cal\.toml: heldout_seeds: overlaps the training",
        ),
        (
            {"swap": ('targets = "targets.csv"', 'targets = "gone.csv"')},
            r"cal\.toml: targets: .*gone\.csv does not exist",
        ),
        (
            {"swap": ('output = "mini.toml"', 'output = "mini"')},
            r'cal\.toml: output: "mini" is not a \.toml file; give .*relative to this file',
        ),
        ({"swap": ("= 2\n", "= 2\n[")}, r"cal\.toml: line \d+, column \d+: not valid TOML"),
    ],
)
def test_bad_calibration_input_names_the_field(tmp_path, change, message):
    with pytest.raises(InputError, match=message):
        load_calibration(write_calibration(tmp_path, **change))


def test_bad_input_via_cli_is_one_line_exit_2(tmp_path):
    path = write_calibration(tmp_path, space="sigma = [0.5, 0.1]")
    out = run_tuner("calibrate", path)
    assert_one_line_error(out.returncode, out.stderr, "space.sigma")


def test_intersection_file_rejects_tau_below_the_step(tmp_path):
    text = (INTERSECTIONS_DIR / "hcm.toml").read_text()
    path = tmp_path / "bad.toml"
    path.write_text(text.replace("step_length_s = 1.0", "step_length_s = 1.5"))
    with pytest.raises(InputError, match=r"vehicle\.tau: 1 s is below the step length 1\.5 s"):
        load_intersection(path)


@pytest.mark.sumo
def test_smoke_calibration_writes_a_usable_intersection_and_resumes(tmp_path):
    path = write_calibration(tmp_path, extra="start = { step_length_s = 0.5, tau = 1.0 }")
    out = run_tuner("calibrate", path, "--jobs", "2", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    calibrated = load_intersection(tmp_path / "mini.toml")
    provenance = calibrated.calibration
    assert provenance["source"] == "cal.toml" and provenance["trials"] == 2
    assert 1500 < provenance["saturation_flow_veh_h"] < 3000
    assert calibrated.geometry == load_intersection("hcm").geometry
    study = optuna.load_study(study_name="mini", storage=f"sqlite:///{tmp_path / 'cal.db'}")
    first = study.trials[0]
    assert first.user_attrs["start"] and first.params["tau"] == 1.0  # the [start] point
    best = study.best_trial.params
    assert calibrated.simulation.step_length_s == best["step_length_s"]
    assert calibrated.simulation.vehicle["tau"] == pytest.approx(best["tau"], abs=5e-4)
    with open(tmp_path / "mini.scores.csv") as handle:
        scores = list(csv.DictReader(handle))
    assert [(r["role"], r["measure"]) for r in scores] == [
        ("calibration", "delay_s"),
        ("calibration", "saturation_flow_veh_h"),
        ("validation", "delay_s"),
    ]
    assert all(r["seeds"] == "2" for r in scores)
    journal = tmp_path / "mini.journal.jsonl"
    runs = len(journal.read_text().splitlines())
    assert runs == 3 * 2  # three simulations (two targets' runs and the validation's) x 2 seeds

    # Resume to 3 trials: one more trial; scores of unchanged settings come from the journal.
    out = run_tuner("calibrate", path, "--trials", "3", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    study = optuna.load_study(study_name="mini", storage=f"sqlite:///{tmp_path / 'cal.db'}")
    assert len(study.trials) == 3
    assert load_intersection(tmp_path / "mini.toml").calibration["trials"] == 3
    same = study.best_trial.number != 2
    assert (len(journal.read_text().splitlines()) == runs) == same


PLATOON_ROW = '1-1 P,profile1,1.2,1.2,platoon,typical,"gmax1=75,gmax2=15",overall,delay_s,39.18,'


def write_calibrated(tmp_path: Path, heldout_seeds=(100, 101)) -> Path:
    """A calibration file whose output, mini.toml, is written (the hcm site, as if calibrated)."""
    path = write_calibration(tmp_path, rows=(DELAY_ROW,))
    (tmp_path / "validation.csv").write_text("\n".join([HEADER, PLATOON_ROW]) + "\n")
    (tmp_path / "mini.toml").write_text(
        (INTERSECTIONS_DIR / "hcm.toml").read_text()
        + f"\n[calibration]\nheldout_seeds = {list(heldout_seeds)}"
        '\nscores = "mini.scores.csv"\n'
    )
    return path


def test_scoring_in_an_area_needs_the_written_intersection_and_its_seeds(tmp_path, capsys):
    path = write_calibration(tmp_path)
    with pytest.raises(InputError, match=r"mini\.toml: not written yet; run `tuner calibrate "):
        calibration_scores.score_area(load_calibration(path), "route")
    path = write_calibrated(tmp_path, heldout_seeds=(100, 109))
    with pytest.raises(
        InputError,
        match=r"mini\.toml: records held-out seeds \[100, 109\], "
        r"cal\.toml gives \[100, 101\]",
    ):
        calibration_scores.score_area(load_calibration(path), "route")
    with pytest.raises(InputError, match="^--score-area: unknown 'all'; choose subject, route$"):
        calibration_scores.score_area(load_calibration(path), "all")
    assert cli.main(["calibrate", str(path), "--score-area", "route", "--trials", "3"]) == 2
    assert capsys.readouterr().err == (
        "tuner: error: --trials: --score-area runs no search; leave it out\n"
    )


@pytest.mark.sumo
def test_scores_in_each_area_differ_only_where_platoons_pass_the_upstream_signal(tmp_path):
    path = write_calibrated(tmp_path)
    for area in ("subject", "route"):
        out = run_tuner("calibrate", path, "--score-area", area, "--jobs", "2", cwd=tmp_path)
        assert out.returncode == 0, out.stderr
    with open(tmp_path / "mini.scores.csv") as handle:
        subject = list(csv.DictReader(handle))
    with open(tmp_path / "mini.route.scores.csv") as handle:
        route = list(csv.DictReader(handle))
    assert [(r["role"], r["arrivals"]) for r in route] == [
        ("calibration", "random"),
        ("validation", "platoon"),
    ]
    assert {r["area"] for r in subject} == {"subject"} and {r["area"] for r in route} == {"route"}
    assert route[0] | {"area": "subject"} == subject[0]  # random arrivals: the same in both
    assert float(route[1]["simulated"]) > float(subject[1]["simulated"])
    assert load_intersection(tmp_path / "mini.toml").evaluation.area == "subject"  # untouched
