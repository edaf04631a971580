"""The signal model: its state strings and its validation (no SUMO)."""

import dataclasses

import pytest

from tuner.errors import InputError
from tuner.site.signal import GreenPhase, ProgramStep, Signal

# A four-link signal: phase "through" protects links 0 and 2 and lets link 1 (a left
# turn) go permitted; phase "left" protects links 1 and 3.
THROUGH = GreenPhase("through", (0, 2), (1,), ("n_0", "n_1", "s_0"), 10.0)
LEFT = GreenPhase("left", (1, 3), (), ("n_1", "s_1"), 5.0)
SIGNAL = Signal("J", 4, (THROUGH, LEFT), (ProgramStep("GgGr", 30.0), ProgramStep("yyyr", 3.0)))


def test_a_green_shows_protected_links_g_upper_and_permitted_ones_g_lower():
    assert SIGNAL.state(0, "G") == "GgGr"
    assert SIGNAL.state(1, "G") == "rGrG"


def test_a_yellow_is_on_the_phases_green_links_only():
    assert SIGNAL.state(0, "y") == "yyyr"
    assert SIGNAL.state(1, "y") == "ryry"


def test_a_link_green_in_the_next_phase_too_keeps_its_letter_through_the_change():
    # through -> left: link 1, permitted in through and protected in left, stays g
    assert SIGNAL.state(0, "y", upcoming=1) == "ygyr"
    assert SIGNAL.state(0, "r", upcoming=1) == "rgrr"
    # left -> through: link 1, protected in left, stays G; link 3 stops
    assert SIGNAL.state(1, "y", upcoming=0) == "rGry"
    assert SIGNAL.state(1, "r", upcoming=0) == "rGrr"
    assert SIGNAL.state(1, "G", upcoming=0) == "rGrG"  # a green is its own phase's


def test_a_red_is_red_on_every_link():
    assert SIGNAL.state(0, "r") == SIGNAL.state(1, "r") == "rrrr"


def test_an_unknown_interval_is_refused():
    with pytest.raises(ValueError, match="interval 'g'"):
        SIGNAL.state(0, "g")


def test_green_links_are_the_protected_and_permitted_ones_in_order():
    assert THROUGH.green_links == (0, 1, 2)


@pytest.mark.parametrize(
    "change, message",
    [
        ({"phases": ()}, "no green phase"),
        ({"phases": (THROUGH, dataclasses.replace(LEFT, name="through"))}, "names repeat"),
        ({"phases": (dataclasses.replace(LEFT, protected_links=()),)}, "shows no link green"),
        ({"phases": (dataclasses.replace(THROUGH, permitted_links=(0,)),)}, "both G and g"),
        ({"phases": (dataclasses.replace(LEFT, protected_links=(1, 4)),)}, "outside its links 0-3"),
        ({"phases": (dataclasses.replace(LEFT, protected_links=(-1,)),)}, "outside its links 0-3"),
        ({"phases": (dataclasses.replace(LEFT, min_green_s=0.0),)}, "min green must be > 0"),
        ({"program": (ProgramStep("GGr", 30.0),)}, "needs 4 letters"),
        ({"program": (ProgramStep("GgGr", 0.0),)}, "duration > 0"),
    ],
)
def test_invalid_data_is_refused_naming_the_signal(change, message):
    with pytest.raises(InputError, match=message) as error:
        dataclasses.replace(SIGNAL, **change)
    assert str(error.value).startswith("signal 'J': ")
