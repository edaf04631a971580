"""Reading configuration files: every loader's one validation path.

Intersection, profile, experiment and calibration files (TOML) and calibration
targets (CSV) are read into a `Table`, whose accessors check each field's type,
range and choices, apply defaults and reject unknown keys with a "did you
mean". Every error is one `tuner.errors.InputError` line,
`<file>: <table>.<field>: <problem>; <fix>`. A TOML `true` is never a number.
"""

from __future__ import annotations

import codecs
import csv
import dataclasses
import difflib
import enum
import json
import math
import re
import sys
import typing
from collections.abc import Callable, Collection, Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final, TypeVar

from tuner.errors import InputError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

if TYPE_CHECKING:
    from _typeshed import DataclassInstance


class _Missing(enum.Enum):
    """The default of a field that must be given."""

    MISSING = enum.auto()


MISSING: Final = _Missing.MISSING
Default = TypeVar("Default")  # what an accessor returns for an absent field
Choice = TypeVar("Choice", bound=str)  # a Literal of the values a field may take
Loaded = TypeVar("Loaded")
Record = TypeVar("Record", bound="DataclassInstance")


def read_toml(path: Path, what: str) -> Table:
    """A TOML file as a Table; `what` (e.g. "experiment") names it in errors."""
    path = Path(path)
    try:
        with open(path, "rb") as handle:
            return Table(tomllib.load(handle), path.name)
    except FileNotFoundError:
        raise InputError(f"{path}: no such {what} file; check the path") from None
    except tomllib.TOMLDecodeError as error:
        reason = str(error)
        found = re.search(r"\s*\(at (.+)\)$", reason)  # "(at line 3, column 7)"
        place = found[1] if found else "somewhere"
        reason = reason[: found.start()] if found else reason
        raise InputError(
            f"{path.name}: {place}: not valid TOML ({reason}); fix the syntax there"
        ) from None


def read_csv(path: Path, columns: tuple[str, ...], what: str) -> list[Table]:
    """The rows of a CSV file with a header line, one Table per row located at
    `<file>:<line>`. Lines starting with # and blank lines are skipped; an empty
    cell is a missing field. It reads the files spreadsheets write (`_csv_text`): UTF-8
    with or without a byte-order mark, UTF-16 (Excel's "Unicode Text"), and values
    separated by commas, semicolons (with a decimal comma) or tabs, whichever the
    header line is split by."""
    path = Path(path)
    lines = _csv_text(path, what).splitlines(keepends=True)
    numbered = [
        (n, line)
        for n, line in enumerate(lines, start=1)
        if line.strip() and not line.startswith("#")
    ]
    if len(numbered) < 2:
        raise InputError(f"{path.name}: no {what}; give a header line and at least one row")
    delimiter = max(CSV_DELIMITERS, key=numbered[0][1].count)
    header, *rows = csv.reader((line for _, line in numbered), delimiter=delimiter)
    header = [name.strip() for name in header]
    if delimiter != ",":  # a locale whose list separator is not the comma writes 12,5
        rows = [[DECIMAL_COMMA.sub(r"\1.\2", value) for value in values] for values in rows]
    head = Table(dict.fromkeys(header, ""), f"{path.name}:{numbered[0][0]}")
    head.allow(columns, "column")
    tables = []
    for (line, _), values in zip(numbered[1:], rows):
        row = Table(
            dict(zip(header, (v.strip() for v in values))), f"{path.name}:{line}", text=True
        )
        row.check(
            len(values) == len(header),
            None,
            f"{len(values)} values under a header of {len(header)} columns",
            "quote a value that holds a comma",
        )
        tables.append(row)
    return tables


CSV_DELIMITERS = (",", ";", "\t")
DECIMAL_COMMA = re.compile(r"^\s*(-?\d+),(\d+)\s*$")
BYTE_ORDER_MARKS = ((codecs.BOM_UTF8, "utf-8-sig"), (codecs.BOM_UTF16_LE, "utf-16"),
                    (codecs.BOM_UTF16_BE, "utf-16"))  # fmt: skip


def _csv_text(path: Path, what: str) -> str:
    """A CSV file's text: UTF-16 or UTF-8 by its byte-order mark, UTF-8 without one."""
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputError(f"{path}: no such {what} file; check the path") from None
    except OSError as error:
        raise InputError(f"{path}: cannot read it ({error.strerror})") from None
    encoding = next((name for bom, name in BYTE_ORDER_MARKS if data.startswith(bom)), "utf-8")
    try:
        return data.decode(encoding)
    except UnicodeDecodeError as error:
        line = data[: error.start].decode(encoding, errors="replace").count("\n") + 1
        raise InputError(
            f"{path.name}:{line}: not {encoding.upper().replace('-SIG', '')} text (byte "
            f"{error.object[error.start]:#04x}); save it as CSV UTF-8 (or UTF-16)"
        ) from None


def as_written(value: object) -> str:
    """A value as it is written in the file: true, "text", [1, 2]."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list):
        return "[" + ", ".join(as_written(v) for v in value) + "]"
    return repr(value)


def did_you_mean(word: str, options: Iterable[str], otherwise: str) -> str:
    """The fix for an unknown word: "did you mean X?" for a near miss, else
    `otherwise` ("choose", "known:") and the options."""
    options = [str(o) for o in options]
    close = difflib.get_close_matches(str(word), options, n=1)
    return f"did you mean {close[0]}?" if close else f"{otherwise} {', '.join(options)}"


def _bounds(
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
) -> str:
    """A range in words: "> 0", ">= 1", "in (0, 1]"."""
    low = f"({gt:g}" if gt is not None else f"[{ge:g}" if ge is not None else ""
    high = f"{lt:g})" if lt is not None else f"{le:g}]" if le is not None else ""
    if low and high:
        return f"in {low}, {high}"
    one = ((">", gt), (">=", ge), ("<", lt), ("<=", le))
    return next((f"{op} {bound:g}" for op, bound in one if bound is not None), "")


class Table:
    """One table of a configuration file (or one row of a CSV file).

    `file` names the file in errors (`cal.toml`, `targets.csv:7`) and `name` the
    table's path inside it (`study[0].space`). With `text`, values are strings
    to parse (CSV) and an empty one counts as missing. Fields absent here are
    looked up in `defaults` (a table such as an experiment's [defaults]), and
    errors in them are located there.
    """

    def __init__(
        self,
        data: dict[str, Any],
        file: str,
        name: str = "",
        text: bool = False,
        defaults: Table | None = None,
    ) -> None:
        self.data = data
        self.file = file
        self.name = name
        self.text = text
        self.defaults = defaults

    # ------------------------------------------------------------ errors

    def _home(self, key: str | None) -> Table:
        """The table the field's value comes from: this one or its defaults."""
        if key is None or self.defaults is None or key not in self.defaults:
            return self
        here = key in self.data and not (self.text and self.data[key] == "")
        return self if here else self.defaults

    def _path(self, key: str | None) -> str:
        return ".".join(part for part in (self.name, key) if part)

    def where(self, key: str | None = None) -> str:
        """`<file>: <table>.<field>` (or less, without a table or a field)."""
        home = self._home(key)
        path = home._path(key)
        return f"{home.file}: {path}" if path else home.file

    def error(self, key: str | None, problem: str, fix: str | None = None) -> InputError:
        message = f"{self.where(key)}: {problem}"
        return InputError(f"{message}; {fix}" if fix else message)

    def check(self, ok: bool, key: str | None, problem: str, fix: str | None = None) -> None:
        if not ok:
            raise self.error(key, problem, fix)

    def located(self, key: str | None, load: Callable[..., Loaded], *args: Any) -> Loaded:
        """`load(*args)`, an InputError it raises located at this table's `key`
        (a file the field names, say)."""
        try:
            return load(*args)
        except InputError as error:
            raise self.error(key, str(error)) from None

    def allow(self, known: Iterable[str], kind: str = "field") -> None:
        """Reject any key not in `known`, suggesting the closest one."""
        known = list(known)
        for key in self.data:
            if key not in known:
                raise self.error(key, f"unknown {kind}", did_you_mean(key, known, "known:"))

    # ------------------------------------------------------------ fields

    def __contains__(self, key: str) -> bool:
        here = key in self.data and not (self.text and self.data[key] == "")
        return here or (self.defaults is not None and key in self.defaults)

    def _value(self, key: str) -> Any:
        """The field's value, here or in the defaults; an error when absent."""
        if key in self:
            return self._home(key).data[key]
        raise self.error(key, "missing field", "add it")

    def _number(
        self, key: str, value: Any, bounds: Mapping[str, float | None], integer: bool = False
    ) -> float:
        kind = "a whole number" if integer else "a number"
        range_text = _bounds(**bounds)
        expected = f"must be {kind}{' ' + range_text if range_text else ''}"
        if isinstance(value, str) and self.text:
            try:
                value = int(value) if integer else float(value)
            except ValueError:
                raise self.error(key, f"{expected}, got {value!r}") from None
        ok = isinstance(value, int if integer else (int, float)) and not isinstance(value, bool)
        self.check(ok and math.isfinite(value), key, f"{expected}, got {as_written(value)}")
        gt, ge, lt, le = (bounds.get(k) for k in ("gt", "ge", "lt", "le"))
        inside = (
            (gt is None or value > gt)
            and (ge is None or value >= ge)
            and (lt is None or value < lt)
            and (le is None or value <= le)
        )
        self.check(inside, key, f"must be {range_text}, got {value:g}")
        return value

    def number(
        self, key: str, default: Default | _Missing = MISSING, **bounds: float | None
    ) -> float | Default:
        """A finite number (int or float, never a bool), within `bounds` (gt, ge,
        lt, le), as a float; `default` when absent."""
        if key not in self and default is not MISSING:
            return default
        return float(self._number(key, self._value(key), bounds))

    def integer(
        self, key: str, default: Default | _Missing = MISSING, **bounds: float | None
    ) -> int | Default:
        """A whole number (never a bool or a float), within `bounds`."""
        if key not in self and default is not MISSING:
            return default
        return int(self._number(key, self._value(key), bounds, True))

    def _string(self, key: str, value: Any, choices: Collection[str] | None) -> str:
        self.check(isinstance(value, str), key, f"must be a string, got {as_written(value)}")
        if choices is not None and value not in choices:
            fix = did_you_mean(value, choices, "choose")
            raise self.error(key, f"unknown {as_written(value)}", fix)
        return value

    def string(
        self,
        key: str,
        default: Default | _Missing = MISSING,
        choices: Collection[str] | None = None,
    ) -> str | Default:
        """A string, one of `choices` when given."""
        if key not in self and default is not MISSING:
            return default
        return self._string(key, self._value(key), choices)

    def choice(
        self, key: str, choices: Sequence[Choice], default: Choice | _Missing = MISSING
    ) -> Choice:
        """One of `choices` (a Literal's values), typed as they are."""
        if key not in self and default is not MISSING:
            return default
        value = self._string(key, self._value(key), choices)
        return next(choice for choice in choices if choice == value)

    def boolean(self, key: str, default: Default | _Missing = MISSING) -> bool | Default:
        if key not in self and default is not MISSING:
            return default
        value = self._value(key)
        self.check(isinstance(value, bool), key, f"must be true or false, got {as_written(value)}")
        return value

    def _list(self, key: str, what: str) -> list[Any]:
        value = self._value(key)
        written = as_written(value)
        self.check(isinstance(value, list), key, f"must be a list of {what}, got {written}")
        return value

    def numbers(
        self, key: str, default: Default | _Missing = MISSING, **bounds: float | None
    ) -> tuple[float, ...] | Default:
        """A list of numbers, each within `bounds` (errors name `key[i]`)."""
        if key not in self and default is not MISSING:
            return default
        values = self._list(key, "numbers")
        return tuple(float(self._number(f"{key}[{i}]", v, bounds)) for i, v in enumerate(values))

    def strings(
        self,
        key: str,
        default: Default | _Missing = MISSING,
        choices: Collection[str] | None = None,
    ) -> tuple[str, ...] | Default:
        """A list of distinct strings, each one of `choices` when given."""
        if key not in self and default is not MISSING:
            return default
        values = self._list(key, "strings")
        out = tuple(self._string(f"{key}[{i}]", v, choices) for i, v in enumerate(values))
        self.check(
            len(set(out)) == len(out),
            key,
            f"{as_written(values)} names one twice",
            "give each once",
        )
        return out

    def table(self, key: str, default: Default | _Missing = MISSING) -> Table | Default:
        """A sub-table (errors name `table.key.field`); `default` when absent."""
        if key not in self and default is not MISSING:
            return default
        value = self._value(key)
        self.check(isinstance(value, dict), key, f"must be a table, got {as_written(value)}")
        home = self._home(key)
        return Table(value, home.file, home._path(key), self.text)

    def tables(self, key: str) -> list[Table]:
        """An array of tables ([[key]]), at least one."""
        values = self.data.get(key, [])
        ok = isinstance(values, list) and bool(values) and all(isinstance(v, dict) for v in values)
        self.check(ok, key, f"give at least one [[{key}]] table")
        return [Table(v, self.file, f"{self._path(key)}[{i}]") for i, v in enumerate(values)]

    def seeds(self, key: str, first: int = 0) -> tuple[int, ...]:
        """A seeds table `{ first = F, count = N }` (F defaults to `first`): F ... F+N-1."""
        table = self.table(key)
        table.allow(("first", "count"))
        count = table.integer("count", ge=1)
        start = table.integer("first", first, ge=0)
        return tuple(range(start, start + count))

    def interval(
        self, key: str, step: bool = False, fixed: bool = False
    ) -> tuple[float, float, float | None]:
        """`[low, high]` (or, with `step`, also `[low, high, step]`), low < high (with
        `fixed`, low = high too: one value), the step > 0 and dividing high - low:
        (low, high, step or None)."""
        spec = self._value(key)
        form = "[low, high] or [low, high, step]" if step else "[low, high]"
        lengths = (2, 3) if step else (2,)
        self.check(
            isinstance(spec, list) and len(spec) in lengths,
            key,
            f"got {as_written(spec)}",
            f"write {form}",
        )
        low, high, *rest = (float(self._number(key, v, {})) for v in spec)
        self.check(
            low < high or (fixed and low == high),
            key,
            f"low {low:g} must be below high {high:g} (inverted range)",
            f"write {form}",
        )
        if not rest:
            return low, high, None
        divides = rest[0] > 0 and float((high - low) / rest[0]).is_integer()
        self.check(divides, key, f"step {rest[0]:g} must be > 0 and divide high - low")
        return low, high, rest[0]

    def to(self, cls: type[Record]) -> Record:
        """A dataclass from this table, field by field from its type hints (float,
        str, dict, tuple of floats, a nested dataclass); fields with defaults are
        optional, others required, unknown keys refused."""
        hints = typing.get_type_hints(cls)
        fields = {f.name: f for f in dataclasses.fields(cls)}
        self.allow(fields)
        values: dict[str, Any] = {}
        for name, f in fields.items():
            optional = (
                f.default is not dataclasses.MISSING or f.default_factory is not dataclasses.MISSING
            )
            if name not in self and optional:
                continue
            hint = hints[name]
            if isinstance(hint, type) and dataclasses.is_dataclass(hint):
                values[name] = self.table(name).to(hint)
            elif typing.get_origin(hint) is tuple:
                values[name] = self.numbers(name)
            elif hint is float:
                values[name] = self.number(name)
            elif hint is str:
                values[name] = self.string(name)
            elif hint is dict:
                values[name] = self.table(name).data
            else:  # pragma: no cover - a programming error
                raise TypeError(hint)
        return cls(**values)
