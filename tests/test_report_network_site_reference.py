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
