"""tuner.report.network_site.reference: a network site's reference.toml, read and checked."""

from __future__ import annotations

import pytest

from tuner.report.network_site.reference import read_reference


def test_a_reference_file_is_read_and_checked(tmp_path):
    assert read_reference(tmp_path / "mine.net.xml") is None  # none beside it
    (tmp_path / "reference.toml").write_text(
        'source = "field counts"\nsimulator = "VISSIM 2024"\nprogram = "as timed"\n'
        '[delay_s]\n"as timed" = 40.0\nadaptive = 30.0\n'
    )
    reference = read_reference(tmp_path / "mine.net.xml")
    assert reference.ratios == {"as timed": 1.0, "adaptive": 0.75}
    (tmp_path / "reference.toml").write_text(
        'source = "x"\nsimulator = "y"\nprogram = "fixed"\n[delay_s]\nother = 30.0\n'
    )
    from tuner.errors import InputError

    with pytest.raises(InputError, match='reference.toml: program: unknown "fixed"; choose other'):
        read_reference(tmp_path / "mine.net.xml")


def test_a_reference_without_the_networks_program_has_delays_and_no_ratios(tmp_path):
    (tmp_path / "reference.toml").write_text(
        'source = "RESCO"\nsimulator = "SUMO 1.9"\n[delay_s]\ngreedy = 34.32\nIDQN = 32.95\n'
    )
    reference = read_reference(tmp_path / "grid.net.xml")
    assert reference.program is None and reference.ratios == {}
    assert reference.delays_s == {"greedy": 34.32, "IDQN": 32.95}


@pytest.mark.parametrize(
    "name", ["cologne1", "ingolstadt1", "cologne8", "ingolstadt7", "ingolstadt21", "grid4x4"]
)
def test_every_shipped_network_has_a_reference_naming_its_simulator(name):
    from tuner.site.intersection import INTERSECTIONS_DIR

    reference = read_reference(INTERSECTIONS_DIR / ".." / "networks" / name / f"{name}.net.xml")
    assert reference is not None and reference.simulator == "SUMO 1.9"
    assert (reference.program is None) == (name == "grid4x4")


def test_seconds_compare_with_seconds_only_on_the_reference_s_own_simulator():
    from tuner.report.network_site.sections import same_simulator

    assert same_simulator("SUMO 1.9", "1.9.2") and same_simulator("SUMO 1.9.2", "1.9.2")
    assert not same_simulator("SUMO 1.9", "1.28.0") and not same_simulator("SUMO 1.9", "1.19.0")
