"""A four-leg junction read from TOML: the example, a T, and one-line errors."""

import pytest

from tuner.errors import InputError
from tuner.site.four_leg import load_four_leg
from tuner.site.intersection import INTERSECTIONS_DIR

EXAMPLE = INTERSECTIONS_DIR / "main-and-5th.toml"

# A T: Main (east-west) with 5th arriving from the south only.
T_SITE = """
[east]
lanes = ["l", "s"]
exit_lanes = 2
length_m = 300
speed_limit_m_s = 13.89

[south]
lanes = ["l", "r"]
exit_lanes = 1
length_m = 200
speed_limit_m_s = 11.11

[west]
lanes = ["s", "sr"]
exit_lanes = 2
length_m = 300
speed_limit_m_s = 13.89

[timing]
yellow_s = 3
all_red_s = 0
gap_s = 3
max_green_upper_bound_s = 50

[[phase]]
name = "Main"
protected = ["east.s", "west.s", "west.r"]
permitted = ["east.l"]
min_green_s = 10
green_s = 30

[[phase]]
name = "Side"
protected = ["south.l", "south.r"]
min_green_s = 5
green_s = 15

[groups]
main = ["east", "west"]
side = ["south"]

[counts]
file = "t.csv"
unit = "veh/h"
interval_s = 900
"""
T_COUNTS = """start,approach,left,through,right
0,east,50,650,0
0,south,90,0,70
0,west,0,600,80
"""


def write(tmp_path, text, counts=T_COUNTS):
    (tmp_path / "t.csv").write_text(counts)
    path = tmp_path / "t.toml"
    path.write_text(text)
    return path


def test_the_example_has_four_legs_four_phases_and_an_hour_of_counts():
    site = load_four_leg(EXAMPLE)
    assert site.name == "main-and-5th" and list(site.legs) == ["north", "east", "south", "west"]
    assert site.legs["east"].lanes == ("l", "s", "sr") and site.legs["north"].exit_lanes == 1
    assert [p.name for p in site.phases] == [
        "Main lefts",
        "Main through",
        "5th lefts",
        "5th through",
    ]
    assert site.phases[1].permitted == ("east.l", "west.l")
    assert len(site.movements) == 12
    assert site.counts.intervals == 4 and site.counts.first_start_s == 7 * 3600
    assert site.counts.veh_h["west.s"] == (740, 828, 940, 852)  # 185 veh in 15 min = 740 veh/h
    assert site.approach_scale({"main": 1.2}) == {
        "east": 1.2,
        "west": 1.2,
        "north": 1.0,
        "south": 1.0,
    }


def test_a_t_junction_has_three_legs(tmp_path):
    site = load_four_leg(write(tmp_path, T_SITE))
    assert list(site.legs) == ["east", "south", "west"]
    assert site.movements == ("east.l", "east.s", "south.l", "south.r", "west.s", "west.r")
    assert site.legs["west"].turns == ("s", "r") and site.timing.all_red_s == 0


def test_lanes_are_put_in_turn_order(tmp_path):
    site = load_four_leg(write(tmp_path, T_SITE.replace('["s", "sr"]', '["s", "rs"]')))
    assert site.legs["west"].lanes == ("s", "sr")


@pytest.mark.parametrize(
    "old, new, message",
    [
        (
            'protected = ["south.l", "south.r"]',
            'protected = ["south.l", "south.s"]',
            r"^t.toml: phase\[1\].protected\[1\]: no lane of south allows through \(south.s\); "
            "serve one of south.l, south.r$",
        ),
        (
            'protected = ["south.l", "south.r"]',
            'protected = ["south.l"]',
            "^t.toml: phase: no phase serves south.r; add it to a phase's protected or permitted$",
        ),
        (
            'permitted = ["east.l"]',
            'permitted = ["east.l", "north.s"]',
            r"phase\[0\].permitted\[1\]: no lane of north allows through "
            r".*the site has no north leg",
        ),
        (
            'permitted = ["east.l"]',
            'permitted = ["east.x"]',
            r"phase\[0\].permitted\[0\]: 'east.x' is no movement",
        ),
        (
            'protected = ["east.s", "west.s"',
            'protected = ["east.l", "east.s", "west.s"',
            "phase.0..permitted: east.l also protected; give each once",
        ),
        (
            'protected = ["south.l", "south.r"]',
            'protected = ["south.l", "south.r", "west.s"]',
            r"phase\[1\].protected: south.l and west.s cross or merge, and neither yields",
        ),
        (
            'lanes = ["l", "r"]',
            'lanes = ["r", "l"]',
            r"south.lanes\[1\]: 'l' has a turn left of lane 0's 'r'; "
            r"list the lanes from the median",
        ),
        ('lanes = ["l", "r"]', 'lanes = ["l", "x"]', r"south.lanes\[1\]: 'x' is no set of turns"),
        (
            'lanes = ["l", "s"]',
            'lanes = ["l", "s", "r"]',
            r"east.lanes\[2\]: its right turn leaves by the north leg, which has no exit lane; "
            r"give \[north\] exit_lanes or take 'r' off the lane$",
        ),
        (
            "exit_lanes = 1",
            "exit_lanes = 0",
            r"east.lanes\[0\]: its left turn leaves by the south leg, which has no exit lane",
        ),
        ("green_s = 15", "green_s = 4", r"phase\[1\].green_s: 4 s is below the min green 5 s"),
        (
            "max_green_upper_bound_s = 50",
            "max_green_upper_bound_s = 8",
            "timing.max_green_upper_bound_s: must be at least the longest min green, 10 s",
        ),
        ('side = ["south"]', "", "groups: the south approach is in no group; add it to one"),
        ('side = ["south"]', 'side = ["south", "east"]', "groups.side: east is also in group main"),
        ('side = ["south"]', 'side = ["north"]', r'groups.side\[0\]: unknown "north"'),
        ('name = "Side"', 'name = "Main"', r"phase: names repeat \(Main, Main\)"),
        ('unit = "veh/h"', 'unit = "veh/hour"', r'counts.unit: unknown "veh/hour"; did you mean'),
        ('file = "t.csv"', 'file = "none.csv"', "counts.file: .*none.csv: no such counts file"),
        ("[east]", "[eats]", "eats: unknown field; did you mean east"),
        ("gap_s = 3", "gap_s = 0", "timing.gap_s: must be > 0, got 0"),
    ],
)
def test_bad_sites_name_the_file_and_field(tmp_path, old, new, message):
    assert old in T_SITE
    with pytest.raises(InputError, match=message):
        load_four_leg(write(tmp_path, T_SITE.replace(old, new, 1)))


def test_counts_for_a_movement_the_site_lacks_are_refused_where_they_are(tmp_path):
    counts = T_COUNTS.replace("0,south,90,0,70", "0,south,90,5,70")
    with pytest.raises(
        InputError,
        match=r"^t.toml: counts.file: t.csv:3: through: 5 vehicles, "
        "but no lane of south allows through",
    ):
        load_four_leg(write(tmp_path, T_SITE, counts))


def test_a_site_of_two_legs_is_refused(tmp_path):
    text = (
        T_SITE.split("[west]")[0].replace("[south]", "[north]")
        + "[timing]"
        + T_SITE.split("[timing]")[1]
    )
    with pytest.raises(InputError, match="t.toml: 2 legs; describe three or four of"):
        load_four_leg(write(tmp_path, text))
