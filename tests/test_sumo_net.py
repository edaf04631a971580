"""Reading a SUMO network's traffic light into the signal model (sumolib): RESCO's two
real intersections, the paper's built network, and the one-line errors."""

import re

import pytest
import sumolib

from tuner.cli import main
from tuner.errors import InputError
from tuner.simulation.network import SUBJECT_TLS, build_network, subject_signal
from tuner.simulation.sumo_net import DEFAULT_MIN_GREEN_S, read_signal
from tuner.site.intersection import SCENARIOS_DIR

NETWORKS = SCENARIOS_DIR / "networks"
COLOGNE1 = NETWORKS / "cologne1" / "cologne1.net.xml"
INGOLSTADT1 = NETWORKS / "ingolstadt1" / "ingolstadt1.net.xml"
GRID4X4 = NETWORKS / "grid4x4" / "grid4x4.net.xml"


def test_cologne1_has_four_green_phases_with_protected_permitted_lefts():
    signal = read_signal(COLOGNE1, "GS_cluster_357187_359543")
    assert signal.link_count == 20
    assert [p.name for p in signal.phases] == ["phase 0", "phase 2", "phase 4", "phase 6"]
    through, left = signal.phases[:2]
    assert through.protected_links == (5, 6, 7, 15, 16, 17)
    assert through.permitted_links == (8, 9, 18, 19)  # the lefts, yielding
    assert left.protected_links == (8, 9, 18, 19) and left.permitted_links == ()
    assert left.lanes == ("23429231#1_1", "27115123#3_1")  # the left-turn lanes
    assert through.lanes == ("23429231#1_0", "23429231#1_1", "27115123#3_0", "27115123#3_1")
    assert [p.min_green_s for p in signal.phases] == [5.0] * 4  # minDur in the file
    assert signal.state(0, "G") == "rrrrrGGGggrrrrrGGGgg"  # the program's own phase 0
    assert signal.state(0, "y") == "rrrrryyyyyrrrrryyyyy"
    assert signal.state(3, "G") == "rrrGGrrrrrrrrGGrrrrr"


def test_cologne1_keeps_its_own_fixed_program():
    program = read_signal(COLOGNE1, "GS_cluster_357187_359543").program
    assert [p.duration_s for p in program] == [29, 5, 6, 5, 29, 5, 6, 5]
    assert sum(p.duration_s for p in program) == 90
    assert program[0].state == "rrrrrGGGggrrrrrGGGgg"
    assert program[1].state == "rrrrryyyggrrrrryyygg"  # the lefts stay green into phase 2
    assert (program[0].min_duration_s, program[0].max_duration_s) == (5.0, 50.0)
    assert (program[1].min_duration_s, program[1].max_duration_s) == (None, None)


def test_ingolstadt1_has_three_green_phases_and_its_fixed_program():
    signal = read_signal(INGOLSTADT1, "gneJ207")
    assert signal.link_count == 8
    assert [p.name for p in signal.phases] == ["phase 0", "phase 2", "phase 4"]
    assert [signal.state(k, "G") for k in range(3)] == ["GGgGrGGG", "GGGrrrrr", "rrrGGGrr"]
    assert signal.phases[2].lanes == ("164051413_1", "164051413_2", "104010354_1")
    # no minDur in the file: netconvert's default
    assert [p.min_green_s for p in signal.phases] == [DEFAULT_MIN_GREEN_S] * 3
    assert [p.duration_s for p in signal.program] == [38, 3, 6, 3, 37, 3]


@pytest.mark.sumo
def test_the_papers_built_network_reads_as_two_phases_each_serving_one_link(intersection):
    signal = read_signal(build_network(intersection), SUBJECT_TLS)
    assert signal.link_count == 2
    assert [(p.protected_links, p.permitted_links) for p in signal.phases] == [
        ((0,), ()),
        ((1,), ()),
    ]
    assert [p.lanes for p in signal.phases] == [("minor_approach_0",), ("major_approach_0",)]
    assert [signal.state(k, "G") for k in range(2)] == ["Gr", "rG"]

    paper = subject_signal(intersection)  # phases in the streets' order, the site's min greens
    assert [p.name for p in paper.phases] == ["major", "minor"]
    assert [p.min_green_s for p in paper.phases] == list(intersection.timing.min_green_s)
    assert [paper.state(0, i) for i in "Gyr"] == ["rG", "ry", "rr"]
    assert [paper.state(1, i) for i in "Gyr"] == ["Gr", "yr", "rr"]


def test_a_traffic_light_not_in_the_net_names_the_ones_there():
    with pytest.raises(InputError, match=r"no traffic light 'C'; the network's are gneJ207$"):
        read_signal(INGOLSTADT1, "C")


def test_a_missing_net_file_is_one_line(tmp_path):
    with pytest.raises(InputError, match="no such network file"):
        read_signal(tmp_path / "absent.net.xml", "C")


def test_a_file_that_is_not_a_network_is_one_line(tmp_path):
    path = tmp_path / "broken.net.xml"
    path.write_text("<net><edge")
    with pytest.raises(InputError, match="not a SUMO network"):
        read_signal(path, "C")


def test_a_signal_with_no_green_phase_is_refused(tmp_path):
    text = INGOLSTADT1.read_text()
    for green in ("GGgGrGGG", "GGGrrrrr", "rrrGGGrr"):
        text = text.replace(f'state="{green}"', 'state="rrrrrrrr"')
    path = tmp_path / "dark.net.xml"
    path.write_text(text)
    with pytest.raises(InputError, match="'gneJ207' has no green phase"):
        read_signal(path, "gneJ207")


def ingolstadt1_with(tmp_path, **states: str):
    """ingolstadt1's net with some of its light's phase states replaced (old=new)."""
    text = INGOLSTADT1.read_text()
    for old, new in states.items():
        assert f'state="{old}"' in text
        text = text.replace(f'state="{old}"', f'state="{new}"')
    path = tmp_path / "changed.net.xml"
    path.write_text(text)
    return path


def test_grid4x4_reads_every_light_each_green_phase_as_the_program_shows_it():
    net = sumolib.net.readNet(str(GRID4X4), withPrograms=True)
    ids = sorted(tls.getID() for tls in net.getTrafficLights())
    assert len(ids) == 16
    for tls_id in ids:
        signal = read_signal(GRID4X4, tls_id)
        steps = [step.state for step in signal.program]
        greens = [k for k, state in enumerate(steps) if "y" not in state]
        assert len(signal.phases) == len(greens) == 8
        # every green phase tuner shows is the program's own, right turns on red and all
        assert [signal.state(k, "G") for k in range(8)] == [steps[k] for k in greens]
        # and so is every change to the next green phase (here a yellow and no all-red)
        assert [signal.state(k, "y", (k + 1) % 8) for k in range(8)] == [
            steps[k + 1] for k in greens
        ]
        # a link the program shows s may turn on red in tuner's all-reds too
        turns_on_red = {link for state in steps for link, c in enumerate(state) if c == "s"}
        assert len(turns_on_red) == 12  # three lanes' right turns on each of four legs
        assert {link for link, c in enumerate(signal.red_state) if c == "s"} == turns_on_red
        for k in range(8):
            assert signal.state(k, "r") == signal.red_state  # tuner's all-red
            kept = set(signal.phases[k].green_links) & set(signal.phases[(k + 1) % 8].green_links)
            all_red = signal.state(k, "r", (k + 1) % 8)  # before the next phase: kept links green
            assert {link for link, c in enumerate(all_red) if c == "s"} == turns_on_red - kept
        assert signal.state(0, "r") == "sssrrrrrrsssrrrrrrsssrrrrrrsssrrrrrr"


def test_a_link_a_phase_shows_s_turns_on_red_in_every_other_interval(tmp_path):
    path = ingolstadt1_with(tmp_path, GGGrrrrr="GGGsrrrr")  # link 3, G in phases 0 and 4
    signal = read_signal(path, "gneJ207")
    assert signal.red_state == "rrrsrrrr"
    assert [signal.state(k, "G") for k in range(3)] == ["GGgGrGGG", "GGGsrrrr", "rrrGGGrr"]
    assert signal.state(0, "y") == "yyyyryyy"  # its own yellow
    assert signal.state(1, "r") == signal.state(0, "r") == "rrrsrrrr"


def test_a_link_off_in_every_phase_is_unsignalised_and_keeps_its_letter(tmp_path):
    # link 7 off (O, keeping its priority) in every phase, changes included
    changes = {"yygyryyy": "yygyryyO", "yyyrrrrr": "yyyrrrrO", "rrryyyrr": "rrryyyrO"}
    greens = {"GGgGrGGG": "GGgGrGGO", "GGGrrrrr": "GGGrrrrO", "rrrGGGrr": "rrrGGGrO"}
    signal = read_signal(ingolstadt1_with(tmp_path, **greens, **changes), "gneJ207")
    assert signal.red_state == "rrrrrrrO"
    assert signal.phases[0].protected_links == (0, 1, 3, 5, 6)
    for k in range(3):
        assert [signal.state(k, i)[7] for i in "Gyr"] == ["O", "O", "O"]


def test_a_phase_with_red_yellow_is_a_change_not_a_green(tmp_path):
    path = ingolstadt1_with(tmp_path, yygyryyy="yyGuryyy")  # link 3 red-yellow before green
    signal = read_signal(path, "gneJ207")
    assert [p.name for p in signal.phases] == ["phase 0", "phase 2", "phase 4"]
    assert signal.program[1].state == "yyGuryyy"


@pytest.mark.parametrize(
    "states, message",
    [
        (  # link 4: r in phase 0, s in phase 2
            {"GGGrrrrr": "GGGrsrrr"},
            "phase 2 shows link 4 's' (stop, then go) where phase 0 shows it 'r' (red); "
            "tuner shows a link one letter wherever it is not green: give link 4",
        ),
        (  # link 3: green in phases 0 and 4, off in phase 2
            {"GGGrrrrr": "GGGOrrrr"},
            "phase 2 shows link 3 'O' (signal off) where phase 0 shows it 'G'; tuner keeps "
            "a link off only when it is off in every phase: show link 3 'O' in every phase",
        ),
        (  # link 7: off and yielding in phase 0, red in phase 2
            {"GGgGrGGG": "GGgGrGGo"},
            "phase 2 shows link 7 'r' (red) where phase 0 shows it 'o' (signal off, yield)",
        ),
        ({"GGGrrrrr": "GGGxrrrr"}, "phase 2 shows 'x', none of SUMO's signal letters"),
    ],
)
def test_a_program_tuner_cannot_show_as_it_is_is_refused_naming_phase_and_letter(
    tmp_path, states, message
):
    with pytest.raises(InputError, match=re.escape(message)) as error:
        read_signal(ingolstadt1_with(tmp_path, **states), "gneJ207")
    assert str(error.value).startswith(f"{tmp_path / 'changed.net.xml'}: traffic light 'gneJ207' ")
    assert "\n" not in str(error.value)


def test_a_light_with_several_programs_reads_the_one_named(tmp_path):
    text = INGOLSTADT1.read_text()
    start = text.index('<tlLogic id="gneJ207"')
    end = text.index("</tlLogic>", start) + len("</tlLogic>")
    second = text[start:end].replace('programID="0"', 'programID="evening"')
    second = second.replace('duration="38"', 'duration="50"')
    path = tmp_path / "two-programs.net.xml"
    path.write_text(text[:end] + "\n" + second + text[end:])
    with pytest.raises(InputError, match="has programs 0, evening; name the one to read"):
        read_signal(path, "gneJ207")
    assert read_signal(path, "gneJ207", program_id="evening").program[0].duration_s == 50
    assert read_signal(path, "gneJ207", program_id="0").program[0].duration_s == 38


@pytest.mark.sumo
@pytest.mark.parametrize(
    "controller, params",
    [("fixed", []), ("typical", ["--params", ",".join(f"gmax{k}=10" for k in range(1, 9))])],
)
def test_a_light_of_grid4x4_runs_under_tuner_as_a_single_light_site(
    tmp_path, capsys, controller, params
):
    site = tmp_path / "grid4x4-b1.toml"
    site.write_text(
        "[network]\n"
        f'net_file = "{GRID4X4}"\n'
        'tls_id = "B1"\n'
        f'route_files = ["{GRID4X4.parent / "grid4x4_1.rou.xml"}"]\n'
        "begin_s = 0\n"
        "end_s = 600\n"
        "[timing]\n"
        f"min_green_s = [{', '.join(['5.0'] * 8)}]\n"
        "yellow_s = 3.0\n"
        "all_red_s = 0.0\n"
        "gap_s = 3.0\n"
        "max_green_upper_bound_s = 60.0\n"
    )
    args = ["evaluate", "--intersection", str(site), "--controller", controller, *params]
    assert main([*args, "--seed", "1"]) == 0
    lines = capsys.readouterr().out.splitlines()
    overall = next(line.split() for line in lines if line.startswith("overall"))
    assert float(overall[1]) > 0 and int(overall[5]) > 100  # delay s/veh, vehicles
    assert [line.split()[1] for line in lines if line.startswith("phase ")] == [
        str(2 * k) for k in range(8)
    ]


def test_a_phase_green_only_to_links_no_lane_enters_is_left_out():
    # ingolstadt21's cluster_1427494838_273472399: program phase 4 shows G on links 0
    # and 1 only, which no connection uses (no lane enters them)
    from tuner.site.intersection import INTERSECTIONS_DIR

    net = INTERSECTIONS_DIR / ".." / "networks" / "ingolstadt21" / "ingolstadt21.net.xml"
    signal = read_signal(net, "cluster_1427494838_273472399")
    assert [p.name for p in signal.phases] == ["phase 0", "phase 2", "phase 6"]
    assert all(p.lanes for p in signal.phases)
    assert signal.red_state[:2] == "rr" and len(signal.program) == 8  # the program as it is
