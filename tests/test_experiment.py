"""tuner.experiment: loading experiment files, every check made on loading (so
every command refuses a bad file the same way): the file, its studies and their
spaces, and on a SUMO-network site. Outputs under a root: test_experiment_root.py;
the robustness table's checks: test_experiment_robustness.py."""

from __future__ import annotations

import hashlib
import re

import pytest

from tests.checks import assert_one_line_error
from tuner.cli import main
from tuner.controllers import registry
from tuner.errors import InputError
from tuner.experiment.file import Estimation, load_experiment
from tuner.site.intersection import INTERSECTIONS_DIR
from tuner.stages import robustness_plan, tuning

STUDIES = "\n".join(
    f'[[study]]\nprofile = "profile1"\ncontroller = "{c}"\n' for c in ("typical", "ql")
)


@pytest.fixture(autouse=True)
def in_tmp_path(tmp_path, monkeypatch):
    """Each test runs in its tmp_path, the default root of its experiments' outputs."""
    monkeypatch.chdir(tmp_path)


# ---------------------------------------------------------------- loading


def test_the_quick_experiment_loads_with_its_defaults():
    experiment = load_experiment(INTERSECTIONS_DIR.parents[1] / "studies" / "quick.toml")
    assert experiment.name == "quick" and experiment.horizon_s is None
    assert experiment.intersection_file == INTERSECTIONS_DIR / "calibrated.toml"
    assert experiment.profiles == ("profile1", "profile2", "profile3")
    assert [s.name for s in experiment.studies[:2]] == ["profile1-typical", "profile1-ql"]
    ql = experiment.studies[1]
    assert (ql.trials, ql.sampler, ql.sampler_seed, ql.pruner, ql.p_threshold) == (
        12,
        "tpe",
        0,
        "wilcoxon",
        0.1,
    )
    assert ql.training_seeds == tuple(range(10)) and ql.arrivals == "random" and ql.enqueue_paper
    assert [(p.name, p.low, p.high, p.step, p.integer) for p in ql.space] == [
        ("beta", 0.5, 8.0, None, False),
        ("lb1", 10, 120, 1, True),
        ("lb2", 5, 60, 1, True),
    ]
    assert ql.paper_params == {"beta": 2.5, "lb1": 55, "lb2": 10}
    rob = experiment.robustness
    assert rob.seeds == (10000, 10001, 10002, 10003) and rob.perturbation == 0.2
    assert rob.arrivals == ("random", "platoon") and rob.penetration_rates == (0.1, 0.3, 0.5, 1.0)
    assert (rob.sweep_scenarios, rob.estimator) == (("1-1", "3-1"), "est2")
    assert experiment.estimation == Estimation(seeds=5, horizon_s=3600.0)


def test_an_intersection_path_is_taken_from_the_files_folder(tmp_path, write_experiment):
    (tmp_path / "sites").mkdir()
    (tmp_path / "sites" / "mine.toml").write_text((INTERSECTIONS_DIR / "hcm.toml").read_text())
    path = write_experiment()
    path.write_text(
        path.read_text().replace(str(INTERSECTIONS_DIR / "hcm.toml"), "sites/mine.toml")
    )
    experiment = load_experiment(path)
    assert experiment.intersection_file == tmp_path / "sites" / "mine.toml"
    assert experiment.intersection.simulation.step_length_s == 1.0


def test_an_error_is_located_where_the_value_is_written(write_experiment):
    """A value from [defaults] is wrong there; a study's own value in its [[study]]."""
    path = write_experiment(studies=STUDIES)
    bad(
        path,
        "trials = 6",
        'trials = 6\narrivals = "uniform"',
        'exp.toml: defaults.arrivals: unknown "uniform"; choose random, platoon',
    )
    path = write_experiment(studies=STUDIES)
    bad(
        path,
        'controller = "ql"',
        'controller = "ql"\nspace = { beta = [1, 2], lb1 = [10, 60, 1], lb2 = [50, 5, 1] }',
        "exp.toml: study[1].space.lb2: low 50 must be below high 5",
    )


def test_defaults_apply_and_a_study_overrides_them(write_experiment):
    studies = STUDIES.replace(
        'controller = "ql"\n',
        'controller = "ql"\nname = "mine"\ntrials = 3\nsampler = "random"\nenqueue_paper = false\n',
    )
    typical, ql = load_experiment(write_experiment(studies=studies)).studies
    assert (typical.name, typical.trials, typical.sampler, typical.enqueue_paper) == (
        "profile1-typical",
        6,
        "tpe",
        True,
    )
    assert (ql.name, ql.trials, ql.sampler, ql.enqueue_paper) == ("mine", 3, "random", False)


# ---------------------------------------------------------------- refused files


def bad(path, old: str, new: str, needle: str) -> str:
    """Load `path` with `old` replaced by `new`; the error, which must hold `needle`."""
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, 1))
    with pytest.raises(InputError) as caught:
        load_experiment(path)
    message = str(caught.value)
    assert needle in message, message
    assert message.startswith(f"{path.name}: ") and "\n" not in message
    return message


@pytest.mark.parametrize(
    "old, new, needle",
    [
        (
            "horizon_s = 600.0",
            "horizon_s = true",
            "exp.toml: horizon_s: must be a number > 0, got true",
        ),
        ("horizon_s = 600.0", "horizon_s = 0", "horizon_s: must be > 0, got 0"),
        ("horizon_s = 600.0", 'horizon_s = "600"', 'horizon_s: must be a number > 0, got "600"'),
        ("horizon_s = 600.0", "horizon_s = inf", "horizon_s: must be a number > 0, got inf"),
        (
            "horizon_s = 600.0",
            "horizon_s = 600.0\nhorizon = 1",
            "horizon: unknown field; did you mean horizon_s?",
        ),
        ('name = "exp"', 'name = "../up"', "name: '../up' cannot name files"),
        ('name = "exp"', "name = 3", "name: must be a string, got 3"),
        ("[robustness]", "[robustnes]", "robustnes: unknown field; did you mean robustness?"),
        ("[robustness]\nseeds", "[x]\nseeds", "x: unknown field; known: name, intersection"),
        (
            "intersection = ",
            "intersection = 'nowhere'\n#",
            "intersection: unknown intersection "
            "'nowhere'; choose one of calibrated, cologne1, cologne8, grid4x4, hcm, ingolstadt1",
        ),
        ("training_seeds = { count = 6 }", "", "training_seeds: missing field; add it"),
        ("count = 6", "count = 0", "training_seeds.count: must be >= 1, got 0"),
        ("count = 6", "count = 6.0", "training_seeds.count: must be a whole number >= 1, got 6.0"),
        (
            "count = 6",
            "count = true",
            "training_seeds.count: must be a whole number >= 1, got true",
        ),
        ("count = 6", "count = 6, first = -1", "training_seeds.first: must be >= 0, got -1"),
        (
            "count = 6",
            "count = 6, last = 9",
            "training_seeds.last: unknown field; known: first, count",
        ),
        (
            "count = 6",
            "count = 6, frist = 0",
            "training_seeds.frist: unknown field; did you mean first?",
        ),
        ("[[study]]", "[[studies]]", "studies: unknown field; did you mean study?"),
        (
            "trials = 6",
            "trials = 6\ntrails = 1",
            "defaults.trails: unknown field; did you mean trials?",
        ),
        (
            'controller = "typical"',
            'controller = "typical"\ncontoller = "ql"',
            "study[0].contoller: unknown field; did you mean controller?",
        ),
        (
            'profile = "profile1"',
            'profile = "profile9"',
            "study[0].profile: unknown profile "
            "'profile9'; choose one of profile1, profile2, profile3",
        ),
        (
            'controller = "typical"',
            'controller = "fancy"',
            'study[0].controller: unknown "fancy"; choose typical, ql',
        ),
        (
            'controller = "typical"',
            'controller = "typical"\nsampler = "tpee"',
            'study[0].sampler: unknown "tpee"; did you mean tpe?',
        ),
        (
            'controller = "typical"',
            'controller = "typical"\nsampler = "cma"',
            'study[0].sampler: unknown "cma"; choose tpe, grid, random',
        ),
        (
            'controller = "typical"',
            'controller = "typical"\npruner = "median"',
            'study[0].pruner: unknown "median"; choose wilcoxon, none',
        ),
        (
            "count = 6",
            "count = 3",
            "study[0].pruner: wilcoxon needs at least 6 training seeds "
            '(got 3); raise training_seeds.count or set pruner = "none"',
        ),
        ("trials = 6", "trials = 0", "defaults.trials: must be >= 1, got 0"),
        (
            "trials = 6",
            "trials = 6\np_threshold = 1.5",
            "defaults.p_threshold: must be in (0, 1), got 1.5",
        ),
        (
            'controller = "typical"',
            'controller = "typical"\narrivals = "uniform"',
            'study[0].arrivals: unknown "uniform"; choose random, platoon',
        ),
        (
            'controller = "typical"',
            'controller = "typical"\nenqueue_paper = "yes"',
            'study[0].enqueue_paper: must be true or false, got "yes"',
        ),
        (
            'controller = "typical"',
            'controller = "typical"\nsampler_seed = 1.5',
            "study[0].sampler_seed: must be a whole number, got 1.5",
        ),
        (
            "gmax1 = [20, 120, 1]",
            "gmax1 = [120, 20, 1]",
            "defaults.space.typical.gmax1: low 120 "
            "must be below high 20 (inverted range); write [low, high] or [low, high, step]",
        ),
        (
            "gmax1 = [20, 120, 1]",
            "gmax1 = 20",
            "space.typical.gmax1: got 20; write [low, high] or [low, high, step]",
        ),
        (
            "gmax1 = [20, 120, 1]",
            'gmax1 = [20, "x"]',
            'space.typical.gmax1: must be a number, got "x"',
        ),
        (
            "gmax1 = [20, 120, 1]",
            "gmax1 = [20, 120, 7]",
            "space.typical.gmax1: step 7 must be > 0 and divide high - low",
        ),
        (
            "gmax1 = [20, 120, 1]",
            "gmax1 = [20.5, 120]",
            "space.typical.gmax1: gmax1 is whole-numbered (s); use whole-number bounds",
        ),
        (
            "gmax1 = [20, 120, 1]",
            "gmax1 = [20, 120, 0.5]",
            "space.typical.gmax1: step 0.5 must be whole",
        ),
        (
            "gmax1 = [20, 120, 1]",
            "gmax = [20, 120, 1]",
            "space.typical.gmax: unknown parameter; did you mean gmax",
        ),
        ("gmax1 = [20, 120, 1], ", "", "space.typical.gmax1: missing field"),
        (
            "gmax2 = [5, 60, 1]",
            "gmax2 = [2, 60, 1]",
            "space.typical: its corner gmax1 = 20, "
            "gmax2 = 2: params.gmax2: 2 s is below the min green of 5 s",
        ),
        (
            "gmax1 = [20, 120, 1]",
            "gmax1 = [20, 400, 1]",
            "space.typical: its corner gmax1 = "
            "400, gmax2 = 5: params.gmax1: 400 s is above the upper bound",
        ),
        (
            'controller = "typical"',
            'controller = "ql"\nsampler = "grid"',
            "defaults.space.ql.beta: the grid sampler needs a step; write [low, high, step]",
        ),
        (
            'controller = "typical"\n',
            'controller = "typical"\n[[study]]\nprofile = "profile1"\ncontroller = "typical"\n',
            "study: study names must be unique, got profile1-typical, profile1-typical",
        ),
    ],
)
def test_a_bad_experiment_names_the_field_and_the_fix(write_experiment, old, new, needle):
    bad(write_experiment(), old, new, needle)


@pytest.mark.parametrize(
    "table, needle",
    [
        ("[estimation]\nseeds = 0", "estimation.seeds: must be >= 1, got 0"),
        ("[estimation]\nhorizon_s = true", "estimation.horizon_s: must be a number > 0, got true"),
        ("[estimation]\nrhos = [0.5]", "estimation.rhos: unknown field; known: seeds, horizon_s"),
        ("estimation = 3", "estimation: must be a table, got 3"),
    ],
)
def test_a_bad_estimation_table_names_the_field(write_experiment, table, needle):
    bad(write_experiment(), "[defaults]", f"{table}\n[defaults]", needle)


def test_syntax_errors_and_missing_files_name_the_file(tmp_path, write_experiment):
    message = bad(write_experiment(), "trials = 6", "trials = = 6", "not valid TOML")
    assert message.startswith("exp.toml: line 7, column ")
    assert message.endswith("; fix the syntax there")
    with pytest.raises(InputError, match=r"gone\.toml: no such experiment file; check the path"):
        load_experiment(tmp_path / "gone.toml")


def test_a_profiles_bad_paper_optimum_is_refused_on_loading(tmp_path, write_experiment):
    profile = tmp_path / "mine.toml"
    profile.write_text(
        "interval_s = 900\nmajor_veh_h = [800]\nminor_veh_h = [200]\n"
        "[paper_optimum]\ntypical = { gmax1 = 75, gmax2 = 2 }\n"
    )
    path = write_experiment(name="exp")
    bad(
        path,
        'profile = "profile1"',
        f'profile = "{profile}"',
        "study[0].profile: its paper_optimum.typical: params.gmax2: 2 s is below the min green",
    )


@pytest.mark.parametrize(
    "table", ["fancy = { gmax1 = 75, gmax2 = 15 }", "typical = 75", "sotl = { theta = 60 }"]
)
def test_a_profiles_paper_optimum_names_one_of_the_papers_controllers(
    tmp_path, write_experiment, table
):
    profile = tmp_path / "mine.toml"
    profile.write_text(
        f"interval_s = 900\nmajor_veh_h = [800]\nminor_veh_h = [200]\n[paper_optimum]\n{table}\n"
    )
    key = table.split(" ")[0]
    expected = (
        f"mine.toml: paper_optimum.{key}: not a controller's table; use tables named typical or ql"
    )
    with pytest.raises(InputError, match=f"^{re.escape(expected)}$"):
        registry.load_profile(str(profile))
    path = write_experiment(name="exp")
    message = bad(path, 'profile = "profile1"', f'profile = "{profile}"', expected)
    assert message == f"exp.toml: study[0].profile: {expected}"


@pytest.mark.parametrize("command", ["tune", "robustness", "report", "run", "estimation"])
def test_every_command_refuses_a_bad_file_on_loading(tmp_path, capsys, write_experiment, command):
    """tuning.validate's checks used to run only when tuning started."""
    path = write_experiment(studies=STUDIES)
    path.write_text(path.read_text().replace("gmax2 = [5, 60, 1]", "gmax2 = [2, 60, 1]"))
    code = main([command, str(path)])
    err = capsys.readouterr().err
    assert_one_line_error(code, err, "tuner: error: exp.toml: defaults.space.typical: its corner ")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["exp.toml"]  # nothing written


# --------------------------------------------------------------------------- the registry


def test_a_peer_without_a_space_takes_the_registrys_default_ranges(write_experiment):
    studies = '[[study]]\nprofile = "profile1"\ncontroller = "sotl"\n'
    study = load_experiment(write_experiment(studies=studies)).studies[0]
    assert [(p.name, p.low, p.high, p.integer) for p in study.space] == [
        ("theta", 10.0, 600.0, False),
        ("omega", 0.0, 150.0, True),
        ("mu", 0.0, 10.0, True),
    ]


def test_a_range_of_one_value_holds_the_parameter_there(write_experiment):
    # the corridor's coordinated light keeps the upstream light's 92 s cycle
    studies = (
        '[[study]]\nprofile = "profile1"\ncontroller = "coordinated-actuated"\n'
        "space = { cycle_s = [92, 92, 1], offset_pct = [0, 100], floating = [0, 1, 1] }\n"
    )
    study = load_experiment(write_experiment(studies=studies)).studies[0]
    assert [(p.name, p.low, p.high) for p in study.space] == [
        ("cycle_s", 92.0, 92.0),
        ("offset_pct", 0.0, 100.0),
        ("floating", 0.0, 1.0),
    ]


@pytest.mark.parametrize(
    "study, message",
    [
        ('controller = "greedy"', 'study[0].controller: unknown "greedy"'),
        (
            'controller = "webster"',
            "study[0].controller: webster is computed, not tuned; drop "
            "the study and list webster in robustness.controllers",
        ),
        (
            'controller = "dynamic-max"\nspace = { gmax1 = [20, 60], gmax2 = [5, 20], '
            "limit1 = [30, 90], limit2 = [6, 30], step = [1, 8] }",
            "space: its corner gmax1 = 20, gmax2 = 5, limit1 = 30, limit2 = 6, step = 8: "
            "params.step: 8 s is above limit2 = 6 s",
        ),
        (
            'controller = "max-pressure"\nspace = { interval_s = [0, 10], margin_veh = [0, 4] }',
            "params.interval_s",
        ),
        (
            'controller = "typical"\nstop = "converged"\nparallel = "async"',
            'study[0].stop: converged needs parallel = "batches"; drop parallel = "async"',
        ),
        ('controller = "typical"\nstop = "never"', 'study[0].stop: unknown "never"'),
    ],
)
def test_bad_controllers_and_spaces_name_the_field(write_experiment, study, message):
    path = write_experiment(studies=f'[[study]]\nprofile = "profile1"\n{study}\n')
    with pytest.raises(InputError, match=re.escape(message)):
        load_experiment(path)


# ---------------------------------------------------------------- a SUMO-network site

NETWORK_SITE = 'intersection = "cologne1"\ntraining_seeds = { count = 6 }\n'


HELD_OUT = "[robustness]\nseeds = { first = 10000, count = 2 }\n"


def network_site_file(tmp_path, lines: str):
    """An experiment on cologne1 with `lines`, each study tuned for 2 trials."""
    path = tmp_path / "c1.toml"
    path.write_text(NETWORK_SITE + lines.replace("[[study]]\n", "[[study]]\ntrials = 2\n"))
    return path


def test_a_network_site_experiment_tunes_one_parameter_per_green_phase(tmp_path):
    path = network_site_file(
        tmp_path,
        '[[study]]\ncontroller = "typical"\n\n[[study]]\n'
        'controller = "ql"\nspace = { beta = [1, 20], lb1 = [5, 60, 1], '
        "lb2 = [5, 30, 1], lb3 = [5, 60, 1], lb4 = [5, 30, 1] }\n" + HELD_OUT,
    )
    experiment = load_experiment(path)
    assert experiment.intersection_file == INTERSECTIONS_DIR / "cologne1.toml"
    assert experiment.robustness.controllers == ("typical", "ql") and experiment.estimation is None
    assert experiment.profiles == ()
    typical, ql = experiment.studies
    assert (typical.name, ql.name) == ("cologne1-typical", "cologne1-ql")
    assert typical.profile is None and typical.paper_params is None
    assert (typical.demand, typical.arrivals) == ("cologne1", "site")
    assert [(p.name, p.low, p.high) for p in typical.space] == [
        (f"gmax{k}", 5, 120) for k in (1, 2, 3, 4)
    ]
    assert [(p.name, p.low, p.high) for p in ql.space][-2:] == [("lb3", 5, 60), ("lb4", 5, 30)]
    site = tuning.ControllerSearch(experiment, typical).config()["intersection"]
    route_file = INTERSECTIONS_DIR.parent / "networks" / "cologne1" / "cologne1.rou.xml"
    assert site["route_files"] == [hashlib.sha256(route_file.read_bytes()).hexdigest()]
    assert site["tls_id"] == "GS_cluster_357187_359543"  # the study's identity: the files' content


@pytest.mark.parametrize(
    "lines, fragments",
    [
        (
            '[[study]]\nprofile = "profile1"\ncontroller = "typical"\n',
            ("study[0].profile: a SUMO-network site's demand is its own", "leave it out"),
        ),
        ('[[study]]\ncontroller = "typical"\narrivals = "platoon"\n', ("study[0].arrivals: ",)),
        ('horizon_s = 900.0\n[[study]]\ncontroller = "typical"\n', ("horizon_s: ", "begin_s")),
        (
            '[[study]]\ncontroller = "fixed"\n',
            ("study[0].controller: fixed runs the network's own program here: nothing to tune",),
        ),
        (
            '[[study]]\ncontroller = "typical"\nspace = { gmax1 = [5, 60], gmax5 = [5, 60] }\n',
            ("gmax5",),
        ),
        (
            '[[study]]\ncontroller = "typical"\n'
            "[robustness]\nseeds = { first = 10000, count = 2 }\n"
            'arrivals = ["random"]\n',
            ("robustness.arrivals: unknown field", "runs its own demand, scaled per street group"),
        ),
        (
            '[[study]]\ncontroller = "typical"\n'
            "[robustness]\nseeds = { first = 10000, count = 2 }\n"
            'controllers = ["typical", "sotl"]\n',
            ("robustness.controllers: sotl has no study",),
        ),
        (
            '[[study]]\ncontroller = "typical"\n[robustness]\nseeds = { first = 1, count = 2 }\n',
            ("robustness.seeds: overlaps the training seeds",),
        ),
    ],
)
def test_a_network_site_experiment_refuses_what_it_cannot_run(tmp_path, capsys, lines, fragments):
    path = network_site_file(tmp_path, lines)
    code = main(["tune", str(path), "--root", str(tmp_path)])
    assert_one_line_error(code, capsys.readouterr().err, *fragments)


def test_the_estimator_experiment_refuses_a_network_site_in_one_line(tmp_path, capsys):
    path = network_site_file(tmp_path, '[[study]]\ncontroller = "sotl"\n' + HELD_OUT)
    code = main(["estimation", str(path), "--root", str(tmp_path)])
    assert_one_line_error(
        code,
        capsys.readouterr().err,
        "c1.toml: the queue-estimator experiment runs on the paper's one-lane approaches",
        "SUMO-network site",
    )


def test_a_network_site_stage_runs_its_held_out_seeds_at_its_own_demand(tmp_path):
    path = network_site_file(
        tmp_path,
        '[[study]]\ncontroller = "typical"\n[robustness]\n'
        "seeds = { first = 500, count = 3 }\n"
        'controllers = ["typical", "fixed"]\n',
    )
    experiment = load_experiment(path)
    rob = experiment.robustness
    assert rob.seeds == (500, 501, 502) and rob.controllers == ("typical", "fixed")
    assert rob.arrivals == ("site",) and rob.penetration_rates == ()
    assert experiment.demands == ("cologne1",) and experiment.profile("cologne1") is None
    frozen = {"cologne1": {"best": {"typical": {"gmax1": 30}, "fixed": {}}}}
    runs = robustness_plan.plan(experiment, frozen=frozen)
    assert [(r.profile, r.scenario, r.arrivals, r.controller, r.seed) for r in runs] == [
        ("cologne1", "own", "site", controller, seed)
        for seed in (500, 501, 502)
        for controller in ("typical", "fixed")
    ]

    path.write_text(
        path.read_text().replace("[robustness]\n", "[robustness]\nperturbation = 0.25\n")
    )
    runs = robustness_plan.plan(load_experiment(path), frozen=frozen, seeds=1)
    assert [(r.scenario, r.major_scale, r.minor_scale) for r in runs[::2]] == [
        ("own", 1.0, 1.0),
        ("own-1", 1.25, 1.25),
        ("own-2", 1.25, 0.75),
        ("own-3", 0.75, 1.25),
        ("own-4", 0.75, 0.75),
    ]  # major: the first group, north-south


def test_a_perturbation_needs_two_street_groups(tmp_path, capsys):
    site = tmp_path / "site.toml"
    text = (INTERSECTIONS_DIR / "ingolstadt1.toml").read_text()
    networks = str(INTERSECTIONS_DIR.parent / "networks")
    site.write_text(text[: text.index("[groups]")].replace("../networks", networks))
    path = network_site_file(
        tmp_path, '[[study]]\ncontroller = "typical"\n[robustness]\nperturbation = 0.2\n'
    )
    path.write_text(path.read_text().replace('"cologne1"', f'"{site}"'))
    code = main(["tune", str(path), "--root", str(tmp_path)])
    assert_one_line_error(
        code,
        capsys.readouterr().err,
        "robustness.perturbation: the +-0.2 "
        "design scales two street groups, and the site names 0 (none)",
        "[groups]",
    )


def test_tied_phases_are_searched_once(tmp_path):
    path = network_site_file(
        tmp_path,
        '[[study]]\ncontroller = "typical"\n'
        'tie = { gmax3 = "gmax1", gmax4 = "gmax2" }\n'
        "space = { gmax1 = [10, 60], gmax2 = [5, 20] }\n" + HELD_OUT,
    )
    study = load_experiment(path).studies[0]
    assert [(p.name, p.low, p.high) for p in study.space] == [("gmax1", 10, 60), ("gmax2", 5, 20)]
    assert study.with_ties({"gmax1": 40, "gmax2": 9}) == {
        "gmax1": 40,
        "gmax2": 9,
        "gmax3": 40,
        "gmax4": 9,
    }
    config = tuning.ControllerSearch(load_experiment(path), study).config()
    assert config["ties"] == {"gmax3": "gmax1", "gmax4": "gmax2"}


@pytest.mark.parametrize(
    "tie, space, fragments",
    [
        ('{ gmax5 = "gmax1" }', "", ("study[0].tie.gmax5: unknown parameter",)),
        ('{ gmax3 = "gmax9" }', "", ("study[0].tie.gmax3: unknown",)),
        (
            '{ gmax3 = "gmax1", gmax1 = "gmax2" }',
            "",
            ("study[0].tie.gmax3: gmax1 is not searched",),
        ),
        (
            '{ gmax3 = "gmax1" }',
            "space = { gmax1 = [10, 60], gmax2 = [5, 20], gmax3 = [5, 9], gmax4 = [5, 20] }\n",
            ("gmax3: gmax3 is tied to gmax1", "untie it"),
        ),
    ],
)
def test_a_bad_tie_is_refused_in_one_line(tmp_path, capsys, tie, space, fragments):
    path = network_site_file(
        tmp_path, f'[[study]]\ncontroller = "typical"\ntie = {tie}\n{space}' + HELD_OUT
    )
    code = main(["tune", str(path), "--root", str(tmp_path)])
    assert_one_line_error(code, capsys.readouterr().err, *fragments)
