"""The cache of built SUMO inputs: where it lives, how an entry is keyed and written.

Every file tuner builds for SUMO (networks, detectors, route files) is written once
into a directory named by `cache_key` and reused. The key of an entry is its
settings, SUMO's version, the source of the module that writes it and of every
tuner module that one imports, directly or not (found from their import statements
and read once per process), and the values of those modules' UPPER_CASE constants
(read on every call: well under a millisecond). The dependencies are found, not
listed, so a constant or a module added later is in the key without anyone
remembering to add it; a constant whose value cannot be read as plain data stops the
build (`_plain`) rather than being left out.
"""

from __future__ import annotations

import ast
import dataclasses
import enum
import functools
import hashlib
import importlib
import importlib.util
import inspect
import os
import re
import shutil
import struct
import tempfile
from collections.abc import Callable
from pathlib import Path, PurePath
from types import FunctionType, ModuleType

from tuner.paths import digest
from tuner.simulation import simulator


def cache_key(writer: str, *settings: object) -> str:
    """The key of a cache entry that module `writer` builds from `settings`: their
    digest with SUMO's version, the source of `writer` and of every tuner module it
    imports, directly or not, and the values of those modules' constants."""
    return digest(*settings, simulator.version(), _sources(writer), _constants(writer))


@functools.cache
def _sources(writer: str) -> dict[str, str]:
    """The SHA-256 of the source of `writer` and of every tuner module it imports,
    directly or not, by module name; read once per process."""
    found: dict[str, str] = {}
    todo = [writer]
    while todo:
        name = todo.pop()
        if name not in found:
            source = Path(inspect.getfile(importlib.import_module(name))).read_bytes()
            found[name] = hashlib.sha256(source).hexdigest()
            todo += _tuner_imports(ast.parse(source))
    return found


def _tuner_imports(tree: ast.Module) -> set[str]:
    """The tuner modules a module's source imports: at its top, inside a function or
    for type checking alone."""
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            names |= {node.module, *(f"{node.module}.{alias.name}" for alias in node.names)}
    return {name for name in names if name.startswith("tuner.") and _is_module(name)}


def _is_module(name: str) -> bool:
    """Whether `name` is a module (`tuner.site.signal`) rather than a name in one
    (`tuner.site.signal.Signal`)."""
    try:
        return importlib.util.find_spec(name) is not None
    except ModuleNotFoundError:  # a name inside a module that is not a package
        return False


_CONSTANT = re.compile(r"_?[A-Z][A-Z0-9_]*")


def _constants(writer: str) -> dict[str, dict[str, object]]:
    """The values of the constants (UPPER_CASE names, defined there or imported) of
    the modules `_sources` hashes, by module; read on every call, so a changed value
    builds new files."""
    return {
        module: {
            name: _plain(value, f"{module}.{name}")
            for name, value in vars(importlib.import_module(module)).items()
            if _CONSTANT.fullmatch(name)
        }
        for module in _sources(writer)
    }


def _plain(value: object, name: str) -> object:
    """A constant's value as JSON for the cache key: data as itself, a dataclass as
    its fields, an enum member by its name and value, bytes in hex, a path, a regular expression
    or a struct as its text, a module, function or class, or an object without attributes (a
    sentinel such as dataclasses.MISSING) by name. Any other value is refused, so no
    constant escapes the key unseen."""
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    if isinstance(value, bytes):
        return value.hex()
    if isinstance(value, (tuple, list)):
        return [_plain(item, name) for item in value]
    if isinstance(value, dict):
        return [[_plain(key, name), _plain(item, name)] for key, item in value.items()]
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        fields = dataclasses.fields(value)
        return {field.name: _plain(getattr(value, field.name), name) for field in fields}
    if isinstance(value, enum.Enum):
        return [type(value).__qualname__, value.name, _plain(value.value, name)]
    if isinstance(value, PurePath):
        return str(value)
    if isinstance(value, re.Pattern):
        return [value.pattern, value.flags]
    if isinstance(value, struct.Struct):
        return value.format
    if isinstance(value, ModuleType):
        return value.__name__
    if isinstance(value, FunctionType | type):  # its code is in the hashed source
        return f"{value.__module__}.{value.__qualname__}"
    if not callable(value) and getattr(value, "__dict__", None) == {}:
        return type(value).__qualname__
    raise TypeError(
        f"{name}: the cache key cannot read a {type(value).__name__}; make it "
        "plain data (numbers, strings, tuples, dicts, dataclasses) or teach cache._plain "
        "to read it"
    )


def cache_dir() -> Path:
    """Where built scenarios live: $TUNER_CACHE_DIR or ~/.cache/tuner."""
    default = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "tuner"
    return Path(os.environ.get("TUNER_CACHE_DIR", default))


def write_atomically(target: Path, write: Callable[[Path], None]) -> None:
    """Build into a temporary directory, then rename; a concurrent builder's
    identical result wins the race harmlessly."""
    if target.exists():
        return
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=target.parent, prefix=".building-"))
    try:
        write(tmp)
        os.replace(tmp, target)
    except OSError:
        if not target.exists():
            raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
