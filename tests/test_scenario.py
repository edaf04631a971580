"""Scenario and profile files: the paper's data, and one-line errors on bad input."""

import pytest

from tuner.errors import InputError
from tuner.site.demand import Demand
from tuner.site.intersection import load_intersection
from tuner.site.profile import load_profile


def write(tmp_path, text, name="mine.toml"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_paper_profiles_match_table_2():
    assert load_profile("profile1").major_veh_h == (800, 1350, 1350, 800)
    assert load_profile("profile2").minor_veh_h == (100, 200, 300, 100)
    assert load_profile("profile3").major_veh_h == (800, 1500, 900, 500)
    assert load_profile("profile1").duration_s == 3600.0
    assert load_profile("profile2").paper_optimum["ql"] == {"beta": 2.5, "lb1": 75, "lb2": 10}


def test_paper_intersection_timings(intersection):
    t = intersection.timing
    assert (t.min_green_s, t.yellow_s, t.all_red_s, t.gap_s) == ((10, 5), 2, 1, 3)
    assert t.max_green_upper_bound_s == 300
    u = intersection.upstream_signal
    assert (u.cycle_s, u.major_green_s) == (92, 60)
    assert intersection.geometry.upstream_distance_m == 650


def test_the_template_is_its_subject_light_and_a_fixed_time_light_upstream(intersection):
    assert [light.tls_id for light in intersection.lights] == ["C"]
    (upstream,) = intersection.fixed_lights
    assert upstream.tls_id == "U" and upstream.offset_s == 0
    assert upstream.phases == ((60, "GG"), (2, "yy"), (30, "rr"))
    assert upstream.cycle_s == 92


def test_a_profile_file_by_path(tmp_path):
    text = "interval_s = 600\nmajor_veh_h = [900, 1000]\nminor_veh_h = [200, 250]\n"
    path = write(tmp_path, text)
    profile = load_profile(path)
    assert profile.name == "mine" and profile.duration_s == 1200.0


@pytest.mark.parametrize(
    "text, message",
    [
        (
            "interval_s = 900\nmajor_veh_h = [800, -5]\nminor_veh_h = [1, 2]\n",
            r"major_veh_h\[1\]: volumes must be >= 0",
        ),
        (
            "interval_s = 900\nmajor_veh_h = [800, 900]\nminor_veh_h = [300]\n",
            "minor_veh_h: has 1 intervals but major_veh_h has 2",
        ),
        ("interval_s = 900\nmajor_veh_h = [800]\n", "minor_veh_h: missing field"),
        (
            "interval_s = 900\nmajor_veh_h = [800]\nminor_veh_h = [1]\nspeed = 3\n",
            "speed: unknown field",
        ),
        ("interval_s = 900\nmajor_veh_h = ['a']\nminor_veh_h = [1]\n", "must be a number"),
        ("interval_s = 0\nmajor_veh_h = [800]\nminor_veh_h = [1]\n", "interval_s: must be > 0"),
        ("interval_s = = 3\n", "not valid TOML"),
    ],
)
def test_bad_profiles_name_the_field(tmp_path, text, message):
    with pytest.raises(InputError, match=message):
        load_profile(write(tmp_path, text))


def test_unknown_profile_lists_the_known_ones():
    with pytest.raises(InputError, match="choose one of profile1, profile2, profile3"):
        load_profile("profile9")


def test_bad_intersection_names_the_field(tmp_path):
    from tuner.site.intersection import INTERSECTION_FILE

    text = INTERSECTION_FILE.read_text().replace("gap_s = 3.0", "gap_s = -3.0")
    with pytest.raises(InputError, match=r"timing\.gap_s: must be > 0"):
        load_intersection(write(tmp_path, text))


def with_evaluation(tmp_path, table: str, name="mine.toml") -> str:
    """The calibrated intersection file with an [evaluation] table."""
    from tuner.site.intersection import INTERSECTION_FILE

    return write(tmp_path, f"{INTERSECTION_FILE.read_text()}\n[evaluation]\n{table}\n", name)


def test_the_evaluation_area_is_read_and_recorded_only_away_from_its_default(tmp_path):
    default = load_intersection()
    assert default.evaluation.area == "subject" and "evaluation" not in default.record()
    subject = load_intersection(with_evaluation(tmp_path, 'area = "subject"'))
    assert subject == default and subject.record() == default.record()
    route = load_intersection(with_evaluation(tmp_path, 'area = "route"', "route.toml"))
    assert route.evaluation.area == "route" and route != default
    assert route.record() == {**default.record(), "evaluation": {"area": "route"}}


@pytest.mark.parametrize(
    "table, message",
    [
        (
            'area = "everywhere"',
            'mine.toml: evaluation.area: unknown "everywhere"; choose subject, route',
        ),
        ('area = "routes"', 'mine.toml: evaluation.area: unknown "routes"; did you mean route?'),
        ("area = 1", "mine.toml: evaluation.area: must be a string, got 1"),
        ('region = "route"', "mine.toml: evaluation.region: unknown field; known: area"),
    ],
)
def test_a_bad_evaluation_area_is_one_line_naming_the_field(tmp_path, table, message):
    with pytest.raises(InputError) as error:
        load_intersection(with_evaluation(tmp_path, table))
    assert str(error.value) == message


def test_queue_index_is_latest_unless_the_file_says_paper(tmp_path, intersection):
    from tuner.site.intersection import INTERSECTION_FILE

    assert intersection.timing.queue_index == "latest"
    text = INTERSECTION_FILE.read_text()

    def with_index(value: str) -> str:
        return write(tmp_path, text.replace("gap_s = 3.0", f'gap_s = 3.0\nqueue_index = "{value}"'))

    assert load_intersection(with_index("paper")).timing.queue_index == "paper"
    refused = r'timing\.queue_index: unknown "papr"; did you mean paper'
    with pytest.raises(InputError, match=refused):
        load_intersection(with_index("papr"))


def test_demand_scales_and_sorts_flows(profile1):
    flows = Demand(profile1, major_scale=1.2, minor_scale=0.8).flows()
    assert [f[0] for f in flows] == sorted(f[0] for f in flows)  # SUMO needs sorted flows
    assert flows[0] == (0.0, 900.0, "major", pytest.approx(960.0))
    assert flows[1] == (0.0, 900.0, "minor", pytest.approx(240.0))
    short = Demand(profile1, horizon_s=1000.0).flows()
    assert max(f[1] for f in short) == 1000.0 and len(short) == 4
    with pytest.raises(InputError, match="minor_scale: must be >= 0"):
        Demand(profile1, minor_scale=-0.2)
    with pytest.raises(InputError, match="arrivals"):
        Demand(profile1, arrivals="uniform")
