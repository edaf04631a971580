"""The signal model: its state strings and its validation (no SUMO)."""

import dataclasses
import re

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


# A six-link signal with SUMO's other letters: links 1 and 3, right turns, may turn on
# red (s) wherever they are not green; link 4 is a slip lane the signal is off for (O:
# it keeps its priority) and link 5 one it blinks yellow for (o: it yields).
NORTH = GreenPhase("north", (0, 1), (), ("n_0", "n_1"), 5.0)
EAST = GreenPhase("east", (2, 3), (), ("e_0", "e_1"), 5.0)
LETTERS = Signal("K", 6, (NORTH, EAST), red_state="rsrsOo")


def test_a_link_that_may_turn_on_red_shows_s_wherever_tuner_shows_it_no_green_or_yellow():
    assert LETTERS.state(0, "G") == "GGrsOo"  # link 3 turns on red in north's green
    assert LETTERS.state(1, "G") == "rsGGOo"
    assert LETTERS.state(0, "y") == "yyrsOo"  # its own yellow is yellow
    assert LETTERS.state(0, "r") == LETTERS.state(1, "r") == "rsrsOo"  # the all-red keeps s


def test_an_unsignalised_link_keeps_its_letter_in_every_interval():
    for phase in (0, 1):
        for interval in ("G", "y", "r"):
            for upcoming in (None, 1 - phase):
                assert LETTERS.state(phase, interval, upcoming)[4:] == "Oo"


def test_a_change_keeps_a_link_green_in_the_next_phase_and_s_on_the_others():
    both = dataclasses.replace(
        LETTERS, phases=(NORTH, dataclasses.replace(EAST, protected_links=(1, 2, 3)))
    )
    assert both.state(0, "y", upcoming=1) == "yGrsOo"  # link 1 green in both
    assert both.state(0, "r", upcoming=1) == "rGrsOo"
    assert both.state(0, "r") == "rsrsOo"


def test_a_red_state_defaults_to_red_on_every_link():
    assert SIGNAL.red_state == "rrrr"
    assert SIGNAL == dataclasses.replace(SIGNAL, red_state="rrrr")


@pytest.mark.parametrize(
    "red_state, message",
    [
        ("rsrs", "red state 'rsrs' needs 6 letters, each one of r, s, o, O"),
        ("rsrsOy", "red state 'rsrsOy' needs 6 letters"),
        ("rsrsGo", "needs 6 letters"),
        ("Osrsrr", "phase 'north' shows link 0 green, which is 'O' (signal off)"),
        ("rsrorr", "phase 'east' shows link 3 green, which is 'o' (signal off)"),
    ],
)
def test_a_bad_red_state_is_refused_naming_the_signal(red_state, message):
    with pytest.raises(InputError, match=re.escape(message)) as error:
        dataclasses.replace(LETTERS, red_state=red_state)
    assert str(error.value).startswith("signal 'K': ")
