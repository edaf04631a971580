"""Turning movements at a junction of up to four legs, as words (right-hand traffic).

An approach is named by the leg its vehicles arrive on: `north` is the traffic
arriving from the north, southbound. A movement is an approach and a turn,
written "north.l": u(-turn), l(eft), s(traight through) or r(ight), the order of
the lanes that serve them from the median to the curb.
"""

from __future__ import annotations

LEGS = ("north", "east", "south", "west")  # clockwise
TURNS = ("u", "l", "s", "r")  # from the median to the curb
TURN_NAMES = {"u": "u-turn", "l": "left", "s": "through", "r": "right"}
# Legs clockwise from the approach to the movement's exit: a southbound left goes east.
_CLOCKWISE_STEPS = {"u": 0, "l": 1, "s": 2, "r": 3}


def movement(approach: str, turn: str) -> str:
    """A movement's name, "north.l"."""
    return f"{approach}.{turn}"


def parts(name: str) -> tuple[str, str]:
    """(approach, turn) of a movement's name; ValueError for a name that is not one."""
    approach, dot, turn = name.partition(".")
    if not dot or approach not in LEGS or turn not in TURNS:
        raise ValueError(f"{name!r} is no movement; write <{'|'.join(LEGS)}>.<{'|'.join(TURNS)}>")
    return approach, turn


def exit_leg(name: str) -> str:
    """The leg a movement leaves by."""
    approach, turn = parts(name)
    return LEGS[(LEGS.index(approach) + _CLOCKWISE_STEPS[turn]) % len(LEGS)]


def _ends(name: str) -> tuple[int, int]:
    """Where a movement enters and leaves, on a circle around the junction: each
    leg's incoming half, then its outgoing half, clockwise (0 north in ... 7 west out)."""
    return 2 * LEGS.index(parts(name)[0]), 2 * LEGS.index(exit_leg(name)) + 1


def conflict(a: str, b: str) -> bool:
    """True when two movements' paths cross or merge into one exit; movements
    of one approach diverge and never conflict."""
    (a_in, a_out), (b_in, b_out) = _ends(a), _ends(b)
    if a_in == b_in:
        return False
    if a_out == b_out:
        return True
    span = (a_out - a_in) % 8

    def inside(point: int) -> bool:
        return 0 < (point - a_in) % 8 < span

    return inside(b_in) != inside(b_out)
