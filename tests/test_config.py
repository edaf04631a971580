"""tuner.config: typed fields with defaults, ranges, unknown keys with a "did you
mean", dataclasses from tables, CSV rows, and the one error wording
`<file>: <table>.<field>: <problem>; <fix>`."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import pytest

from tuner.config import Table, as_written, read_csv, read_toml
from tuner.errors import InputError


def table(**data) -> Table:
    return Table(data, "f.toml", "t")


def fails(call, *args, **kwargs) -> str:
    with pytest.raises(InputError) as caught:
        call(*args, **kwargs)
    return str(caught.value)


def test_errors_name_the_file_the_table_and_the_field():
    assert table().where("x") == "f.toml: t.x"
    assert Table({}, "f.toml").where("x") == "f.toml: x"
    assert Table({}, "f.toml").where() == "f.toml"
    assert str(table().error("x", "is odd", "make it even")) == "f.toml: t.x: is odd; make it even"
    nested = table(a={"b": {"c": 1}}).table("a").table("b")
    assert nested.where("c") == "f.toml: t.a.b.c"
    study = Table({"study": [{}, {"x": 1}]}, "f.toml").tables("study")[1]
    assert study.where("x") == "f.toml: study[1].x"


def test_a_bool_is_never_a_number():
    assert fails(table(n=True).number, "n") == "f.toml: t.n: must be a number, got true"
    assert fails(table(n=False).integer, "n") == "f.toml: t.n: must be a whole number, got false"
    assert fails(table(n=True).number, "n", gt=0) == "f.toml: t.n: must be a number > 0, got true"
    assert fails(table(n=[1, True]).numbers, "n") == "f.toml: t.n[1]: must be a number, got true"


def test_numbers_are_finite_and_in_range():
    assert table(n=3).number("n") == 3.0 and isinstance(table(n=3).number("n"), float)
    assert table().number("n", None) is None and table().number("n", 2.5) == 2.5
    for value in (math.inf, math.nan, "3"):
        assert "must be a number" in fails(table(n=value).number, "n")
    assert fails(table(n=0).number, "n", gt=0) == "f.toml: t.n: must be > 0, got 0"
    assert fails(table(n=0).integer, "n", ge=1) == "f.toml: t.n: must be >= 1, got 0"
    assert fails(table(n=1).number, "n", gt=0, lt=1) == "f.toml: t.n: must be in (0, 1), got 1"
    assert fails(table(n=2).number, "n", gt=0, le=1) == "f.toml: t.n: must be in (0, 1], got 2"
    assert fails(table(n=2).number, "n", le=1) == "f.toml: t.n: must be <= 1, got 2"
    assert table(n=1).number("n", gt=0, le=1) == 1.0
    assert fails(table(n=2.0).integer, "n") == "f.toml: t.n: must be a whole number, got 2.0"
    assert fails(table().number, "n") == "f.toml: t.n: missing field; add it"


def test_strings_booleans_and_choices():
    assert table(s="tpe").string("s", choices=("tpe", "grid")) == "tpe"
    assert table().string("s", "grid") == "grid"
    assert fails(table(s=3).string, "s") == "f.toml: t.s: must be a string, got 3"
    assert fails(table(s="tpee").string, "s", choices=("tpe", "grid")) == (
        'f.toml: t.s: unknown "tpee"; did you mean tpe?'
    )
    assert fails(table(s="cma").string, "s", choices=("tpe", "grid")) == (
        'f.toml: t.s: unknown "cma"; choose tpe, grid'
    )
    assert table(b=False).boolean("b", True) is False and table().boolean("b", True) is True
    assert fails(table(b="yes").boolean, "b") == 'f.toml: t.b: must be true or false, got "yes"'


def test_a_choice_is_one_of_a_literals_values_or_its_default():
    samplers = ("tpe", "grid")
    picked = table(s="grid").choice("s", samplers, "tpe")
    assert picked == "grid" and picked is samplers[1]
    assert table().choice("s", samplers, "tpe") == "tpe"
    assert fails(table(s="tpee").choice, "s", samplers) == (
        'f.toml: t.s: unknown "tpee"; did you mean tpe?'
    )
    assert fails(table(s=3).choice, "s", samplers) == "f.toml: t.s: must be a string, got 3"
    assert "t.s: missing" in fails(table().choice, "s", samplers)


def test_lists_of_numbers_and_of_strings():
    assert table(v=[1, 2.5]).numbers("v", ge=0) == (1.0, 2.5)
    assert table().numbers("v", ()) == ()
    assert fails(table(v=3).numbers, "v") == "f.toml: t.v: must be a list of numbers, got 3"
    assert fails(table(v=[1, -1]).numbers, "v", ge=0) == "f.toml: t.v[1]: must be >= 0, got -1"
    assert table(v=["a", "b"]).strings("v", choices=("a", "b")) == ("a", "b")
    assert fails(table(v=["a", "c"]).strings, "v", choices=("a", "b")) == (
        'f.toml: t.v[1]: unknown "c"; choose a, b'
    )
    assert fails(table(v=["a", "a"]).strings, "v") == (
        'f.toml: t.v: ["a", "a"] names one twice; give each once'
    )


def test_unknown_keys_get_a_suggestion_or_the_known_ones():
    table(trials=1).allow(("trials", "pruner"))
    assert fails(table(trails=1).allow, ("trials", "pruner")) == (
        "f.toml: t.trails: unknown field; did you mean trials?"
    )
    assert fails(table(colour=1).allow, ("trials", "pruner")) == (
        "f.toml: t.colour: unknown field; known: trials, pruner"
    )


def test_tables_and_arrays_of_tables():
    assert table().table("sub", None) is None
    assert fails(table(sub=3).table, "sub") == "f.toml: t.sub: must be a table, got 3"
    assert [t.data for t in table(s=[{"a": 1}]).tables("s")] == [{"a": 1}]
    for value in (None, [], {"a": 1}, [1]):
        data = {} if value is None else {"s": value}
        message = fails(Table(data, "f.toml").tables, "s")
        assert message == "f.toml: s: give at least one [[s]] table"


def test_seeds_tables():
    assert table(s={"count": 3}).seeds("s") == (0, 1, 2)
    assert table(s={"count": 2}).seeds("s", 100) == (100, 101)
    assert table(s={"count": 2, "first": 7}).seeds("s", 100) == (7, 8)
    assert fails(table(s={"count": 0}).seeds, "s") == "f.toml: t.s.count: must be >= 1, got 0"
    assert fails(table(s={"first": 1}).seeds, "s") == "f.toml: t.s.count: missing field; add it"
    assert "t.s.cuont: unknown field; did you mean count?" in fails(
        table(s={"cuont": 2}).seeds, "s"
    )


def test_fields_absent_from_a_table_come_from_its_defaults():
    defaults = Table({"trials": 0, "space": {"x": [1, 2]}, "pruner": "none"}, "f.toml", "defaults")
    study = Table({"pruner": "median"}, "f.toml", "study[2]", defaults=defaults)
    assert "trials" in study and "sampler" not in study
    assert study.table("space").interval("x") == (1.0, 2.0, None)
    assert fails(study.integer, "trials", ge=1) == "f.toml: defaults.trials: must be >= 1, got 0"
    assert study.table("space").where("x") == "f.toml: defaults.space.x"
    assert fails(study.string, "pruner", choices=("none",)) == (
        'f.toml: study[2].pruner: unknown "median"; choose none'
    )
    assert study.where("sampler") == "f.toml: study[2].sampler"


def test_intervals():
    assert table(r=[1, 3]).interval("r") == (1.0, 3.0, None)
    assert table(r=[0, 10, 2.5]).interval("r", step=True) == (0.0, 10.0, 2.5)
    assert fails(table(r=[0, 10, 2]).interval, "r") == (
        "f.toml: t.r: got [0, 10, 2]; write [low, high]"
    )
    assert fails(table(r=[3, 1]).interval, "r") == (
        "f.toml: t.r: low 3 must be below high 1 (inverted range); write [low, high]"
    )
    assert fails(table(r=[0, 10, 3]).interval, "r", step=True) == (
        "f.toml: t.r: step 3 must be > 0 and divide high - low"
    )
    assert fails(table(r=[0, True]).interval, "r") == "f.toml: t.r: must be a number, got true"


@dataclass(frozen=True)
class Inner:
    rate: float


@dataclass(frozen=True)
class Outer:
    name: str
    levels: tuple[float, ...]
    inner: Inner
    extra: dict = field(default_factory=dict)


def test_a_dataclass_from_a_table():
    outer = table(name="x", levels=[1, 2], inner={"rate": 0.5}).to(Outer)
    assert outer == Outer("x", (1.0, 2.0), Inner(0.5), {})
    full = table(name="x", levels=[], inner={"rate": 1}, extra={"k": 1}).to(Outer)
    assert full.extra == {"k": 1} and full.levels == ()
    assert fails(table(name="x", levels=[1]).to, Outer) == "f.toml: t.inner: missing field; add it"
    assert fails(table(name="x", levels=[1], inner={"rate": True}).to, Outer) == (
        "f.toml: t.inner.rate: must be a number, got true"
    )
    assert fails(table(name="x", levels=[1], inner={}, colour=1).to, Outer) == (
        "f.toml: t.colour: unknown field; known: name, levels, inner, extra"
    )


def test_read_toml_names_the_file_and_the_line(tmp_path):
    path = tmp_path / "a.toml"
    path.write_text('x = 1\n[t]\ny = "two"\n')
    read = read_toml(path, "test")
    assert read.data == {"x": 1, "t": {"y": "two"}} and read.file == "a.toml"
    path.write_text("x = 1\ny = \n")
    assert fails(read_toml, path, "test") == (
        "a.toml: line 2, column 5: not valid TOML (Invalid value); fix the syntax there"
    )
    assert fails(read_toml, tmp_path / "b.toml", "test") == (
        f"{tmp_path / 'b.toml'}: no such test file; check the path"
    )


def test_csv_rows_are_text_tables_located_by_line(tmp_path):
    path = tmp_path / "rows.csv"
    path.write_text("# a comment\n\nname,value,weight\nfirst,1.5,\n# another\nsecond, 2 ,0\n")
    first, second = read_csv(path, ("name", "value", "weight"), "rows")
    assert (first.file, second.file) == ("rows.csv:4", "rows.csv:6")
    assert first.string("name") == "first" and first.number("value") == 1.5
    assert first.number("weight", 1.0) == 1.0  # an empty cell is a missing field
    assert second.number("value") == 2.0 and second.integer("weight") == 0
    assert "weight" not in first and "weight" in second
    assert fails(Table({"v": "x"}, "rows.csv:4", text=True).number, "v") == (
        "rows.csv:4: v: must be a number, got 'x'"
    )
    path.write_text("name,valeu\nfirst,1\n")
    assert fails(read_csv, path, ("name", "value"), "rows") == (
        "rows.csv:1: valeu: unknown column; did you mean value?"
    )
    path.write_text("name,value\nfirst,1,2\n")
    assert fails(read_csv, path, ("name", "value"), "rows") == (
        "rows.csv:2: 3 values under a header of 2 columns; quote a value that holds a comma"
    )
    path.write_text("# nothing\nname,value\n")
    assert fails(read_csv, path, ("name", "value"), "rows") == (
        "rows.csv: no rows; give a header line and at least one row"
    )


def test_located_prefixes_a_loaders_error():
    def load(name):
        raise InputError(f"unknown profile {name!r}")

    message = fails(table().located, "profile", load, "p9")
    assert message == "f.toml: t.profile: unknown profile 'p9'"
    assert table().located("x", len, "abc") == 3


def test_values_are_shown_as_written():
    assert [as_written(v) for v in (True, False, "a", [1, "b"], 2.5)] == [
        "true",
        "false",
        '"a"',
        '[1, "b"]',
        "2.5",
    ]
