"""Reading a SUMO network's traffic light into the signal model (sumolib): RESCO's two
real intersections, the paper's built network, and the one-line errors."""

import pytest

from tuner.errors import InputError
from tuner.simulation.network import SUBJECT_TLS, build_network, subject_signal
from tuner.simulation.sumo_net import DEFAULT_MIN_GREEN_S, read_signal
from tuner.site.intersection import SCENARIOS_DIR

NETWORKS = SCENARIOS_DIR / "networks"
COLOGNE1 = NETWORKS / "cologne1" / "cologne1.net.xml"
INGOLSTADT1 = NETWORKS / "ingolstadt1" / "ingolstadt1.net.xml"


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


def test_a_green_phase_with_a_letter_tuner_does_not_show_is_refused(tmp_path):
    path = tmp_path / "stop-arrow.net.xml"
    path.write_text(INGOLSTADT1.read_text().replace('state="GGGrrrrr"', 'state="GGGsrrrr"'))
    with pytest.raises(InputError, match="phase 2 shows 's'"):
        read_signal(path, "gneJ207")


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
