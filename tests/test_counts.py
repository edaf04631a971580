"""Turning-movement counts read from a vendor's CSV into veh/h, and one-line errors."""

import pytest

from tuner.errors import InputError
from tuner.site.counts import Counts, clock, read_counts
from tuner.site.movements import conflict, exit_leg

HEADER = "start,approach,left,through,right\n"
TWO_INTERVALS = HEADER + (
    "07:00,north,10,50,5\n07:00,east,20,100,0\n07:15,north,12,60,6\n07:15,east,22,110,1\n"
)
SITE = ("north.l", "north.s", "north.r", "east.l", "east.s", "east.r")


def write(tmp_path, text, name="counts.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_counts_per_interval_become_veh_h_per_movement(tmp_path):
    counts = read_counts(write(tmp_path, TWO_INTERVALS), "veh/interval")
    assert counts.interval_s == 900 and counts.intervals == 2 and counts.duration_s == 1800
    assert counts.first_start_s == 7 * 3600
    assert counts.veh_h["north.l"] == (40, 48)
    assert counts.veh_h["east.s"] == (400, 440)
    assert counts.approaches == ("north", "east")
    assert "north.u" not in counts.veh_h  # no u_turn column


def test_hourly_counts_seconds_and_u_turns_in_any_row_order(tmp_path):
    text = (
        "# counted by a vendor\napproach,start,u_turn,left,through,right\n"
        "south,600,2,100,800,50\nsouth,0,0,90,700,40\n"
    )
    counts = read_counts(write(tmp_path, text), "veh/h", interval_s=600)
    assert counts.first_start_s == 0 and counts.intervals == 2
    assert counts.veh_h["south.s"] == (700, 800)
    assert counts.veh_h["south.u"] == (0, 2)


def test_flows_skip_empty_intervals_are_sorted_and_scaled_per_approach(tmp_path):
    counts = read_counts(write(tmp_path, TWO_INTERVALS), "veh/interval")
    flows = counts.flows({"east": 2.0})
    assert flows[0] == (0, 900, "north.l", 40)
    assert [f[0] for f in flows] == sorted(f[0] for f in flows)
    assert ("east.r" in [f[2] for f in flows if f[0] == 0]) is False  # a zero count
    assert (900, 1800, "east.r", 8.0) in flows  # 1 vehicle in 15 min, doubled
    total = sum(veh_h * (end - begin) / 3600 for begin, end, _, veh_h in counts.flows())
    assert total == pytest.approx(10 + 50 + 5 + 20 + 100 + 12 + 60 + 6 + 22 + 110 + 1)


def test_a_site_movement_check_keeps_zero_counts_of_movements_it_lacks(tmp_path):
    site = ("north.l", "north.s", "east.l", "east.s", "east.r")  # no north.r
    text = HEADER + "07:00,north,10,50,0\n07:00,east,20,100,3\n"
    counts = read_counts(write(tmp_path, text), "veh/interval", movements=site)
    assert counts.veh_h["north.r"] == (0,)


@pytest.mark.parametrize(
    "text, site, message",
    [
        (HEADER + "07:00,north,10,-5,5\n", None, r"^counts.csv:2: through: must be >= 0, got -5$"),
        (
            "start,approach,left,right\n07:00,north,1,2\n",
            None,
            r"^counts.csv: no column 'through'; the header needs start, approach, left",
        ),
        (
            HEADER + "07:00,north,1,2,3\n07:20,north,1,2,3\n",
            None,
            r"^counts.csv:3: start: 07:20 does not follow .*every 900 s from 07:00"
            r".*expected 07:15$",
        ),
        (HEADER + "07:00,north,1,2,3\n07:30,north,1,2,3\n", None, "expected 07:15$"),
        (
            HEADER + "07:00,nort,1,2,3\n",
            None,
            r"^counts.csv:2: approach: unknown 'nort'; did you mean north\?$",
        ),
        (
            HEADER + "07:00,west,1,2,3\n",
            SITE,
            r"^counts.csv:2: approach: the site has no west approach; it has north, east$",
        ),
        (
            HEADER + "07:00,north,1,2,3\n07:00,east,1,2,3\n",
            SITE[:5],
            r"^counts.csv:3: right: 3 vehicles, but no lane of east allows right",
        ),
        (HEADER + "07:00,north,1,2,3\n", SITE, r"^counts.csv: no row for east at 07:00;"),
        (
            HEADER + "07:00,north,1,2,3\n07:00,east,1,2,3\n07:15,north,1,2,3\n",
            None,
            r"^counts.csv: no row for east at 07:15;",
        ),
        (
            HEADER + "07:00,north,1,2,3\n07:00,North,1,2,3\n",
            None,
            r"^counts.csv:3: approach: a second row for north at 07:00",
        ),
        (
            HEADER + "7h15,north,1,2,3\n",
            None,
            r"^counts.csv:2: start: must be HH:MM, HH:MM:SS or seconds >= 0, got '7h15'$",
        ),
        (HEADER + "07:61,north,1,2,3\n", None, r"^counts.csv:2: start: '07:61' is no time"),
        (HEADER + "07:00,north,1,,3\n", None, r"^counts.csv:2: through: missing field"),
        ("start,approach,left,thru,right\n", None, r"^counts.csv: no counts"),
        (
            "start,approach,left,thru,right\n07:00,north,1,2,3\n",
            None,
            r"^counts.csv:1: thru: unknown column; did you mean through\?$",
        ),
    ],
)
def test_bad_counts_name_the_file_row_and_column(tmp_path, text, site, message):
    with pytest.raises(InputError, match=message):
        read_counts(write(tmp_path, text), "veh/interval", movements=site)


def test_an_unknown_unit_and_a_missing_file(tmp_path):
    with pytest.raises(InputError, match=r"unknown 'veh/hr'; did you mean veh/h\?"):
        read_counts(write(tmp_path, TWO_INTERVALS), "veh/hr")
    with pytest.raises(InputError, match="no such counts file"):
        read_counts(tmp_path / "absent.csv", "veh/h")


def test_the_model_refuses_ragged_or_negative_volumes():
    with pytest.raises(InputError, match="north.s has 1 intervals, others 2"):
        Counts(900, 0, {"north.l": (1, 2), "north.s": (1,)})
    with pytest.raises(InputError, match="north.l has a volume that is not >= 0"):
        Counts(900, 0, {"north.l": (1, -2)})
    with pytest.raises(InputError, match="'up.l' is no movement"):
        Counts(900, 0, {"up.l": (1,)})


def test_clock_times():
    assert clock(7 * 3600 + 15 * 60) == "07:15"
    assert clock(7 * 3600 + 30) == "07:00:30"


def test_movements_exits_and_conflicts():
    assert [exit_leg(f"north.{t}") for t in "ulsr"] == ["north", "east", "south", "west"]
    assert exit_leg("west.l") == "north"
    assert conflict("north.s", "east.s") and conflict("east.s", "north.s")  # crossing
    assert conflict("north.l", "south.s")  # a left across the opposing through
    assert conflict("north.r", "south.l")  # both into the west exit
    assert not conflict("north.s", "south.s")  # opposing throughs
    assert not conflict("north.l", "south.l")  # opposing lefts pass each other
    assert not conflict("north.l", "north.s")  # one approach diverges
    assert conflict("north.r", "east.s")  # both into the west exit
    assert not conflict("north.r", "south.s") and not conflict("north.l", "east.r")
    assert not conflict("north.u", "east.s")  # a u-turn stays on its leg


SPREADSHEET_COUNTS = "start,approach,left,through,right\n07:00,north,10,50,5\n07:00,east,20,100,0\n"


@pytest.mark.parametrize(
    "data",
    [
        b"\xef\xbb\xbf" + SPREADSHEET_COUNTS.encode(),  # Excel's "CSV UTF-8": a byte-order mark
        SPREADSHEET_COUNTS.replace(",", "\t").encode("utf-16"),  # Excel's "Unicode Text"
        SPREADSHEET_COUNTS.encode("utf-16"),
        SPREADSHEET_COUNTS.replace(",", ";").encode(),  # a locale with a decimal comma
        SPREADSHEET_COUNTS.replace("\n", "\r\n").encode(),  # Windows line ends
    ],
    ids=["utf-8-bom", "utf-16-tabs", "utf-16-commas", "semicolons", "crlf"],
)
def test_counts_as_spreadsheets_save_them(tmp_path, data):
    path = tmp_path / "counts.csv"
    path.write_bytes(data)
    counts = read_counts(path, "veh/interval")
    assert counts.veh_h["north.s"] == (200,) and counts.veh_h["east.l"] == (80,)


def test_a_decimal_comma_between_semicolons_is_a_decimal_point(tmp_path):
    path = write(tmp_path, "start;approach;left;through;right\n07:00;north;10,5;400;0,25\n")
    counts = read_counts(path, "veh/h")
    assert counts.veh_h["north.l"] == (10.5,) and counts.veh_h["north.r"] == (0.25,)


def test_a_file_in_another_encoding_is_one_line_naming_the_line_and_the_fix(tmp_path):
    path = tmp_path / "counts.csv"
    path.write_bytes(("# Stra\u00dfe\n" + SPREADSHEET_COUNTS).encode("latin-1"))
    with pytest.raises(InputError) as error:
        read_counts(path, "veh/interval")
    assert str(error.value) == (
        "counts.csv:1: not UTF-8 text (byte 0xdf); save it as CSV UTF-8 (or UTF-16)"
    )
