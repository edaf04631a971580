"""No private name of Optuna, or of the process pool that runs batch trials, anywhere
in tuner but tuner/search/pool.py, the one adapter (tests/test_pool.py checks the
name it reads): an upgrade of either cannot break the search silently.

Read from the source's AST: imports of Optuna's private modules or names, attribute
chains through them (`optuna.storages._CachedStorage`), and any `x._name` (or
`getattr(x, "_name")`) whose `_name` is private in Optuna's or concurrent.futures'
source (`optuna_study._storage`, `trial._trial_id`, `pool._processes`). A class's
own attributes (`self._x`) are its own business.
"""

from __future__ import annotations

import ast
import concurrent.futures
import re
from pathlib import Path

import optuna
import pytest

import tuner

PACKAGE = Path(tuner.__file__).parent
ADAPTER = PACKAGE / "search" / "pool.py"
LIBRARIES = (Path(optuna.__file__).parent, Path(concurrent.futures.__file__).parent)
PRIVATE_NAME = re.compile(r"\b(?:self|cls)\.(_[A-Za-z]\w*)|^\s*def (_[A-Za-z]\w*)", re.MULTILINE)


def _private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def library_private_names() -> set[str]:
    """The private attributes and methods that Optuna's and concurrent.futures' classes
    define (Optuna's own test helpers, optuna.testing, aside)."""
    names = set()
    for root in LIBRARIES:
        for path in root.rglob("*.py"):
            if "testing" in path.relative_to(root).parts:
                continue
            for found in PRIVATE_NAME.findall(path.read_text(encoding="utf-8")):
                names |= {n for n in found if n}
    return names


def _root_name(node: ast.expr) -> str | None:
    while isinstance(node, ast.Attribute):
        node = node.value
    return node.id if isinstance(node, ast.Name) else None


def private_uses(source: str, names: set[str]) -> list[str]:
    """Where `source` uses a private name of Optuna or of the process pool (`names`:
    `library_private_names()`), as 'line: text'."""
    found = []

    def add(node: ast.AST) -> None:
        found.append(f"{node.lineno}: {ast.get_source_segment(source, node)}")

    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] == "optuna":
            module = (node.module or "").split(".")
            if any(map(_private, module)) or any(_private(a.name) for a in node.names):
                add(node)
        elif isinstance(node, ast.Import):
            if any(
                a.name.split(".")[0] == "optuna" and any(map(_private, a.name.split(".")))
                for a in node.names
            ):
                add(node)
        elif isinstance(node, ast.Attribute) and _private(node.attr):
            owner = _root_name(node.value)
            if owner == "optuna" or (owner not in ("self", "cls") and node.attr in names):
                add(node)
        elif (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id in ("getattr", "setattr", "hasattr", "delattr")
            and len(node.args) > 1
            and isinstance(node.args[1], ast.Constant)
            and node.args[1].value in names
        ):
            add(node)
    return found


@pytest.fixture(scope="module")
def names() -> set[str]:
    return library_private_names()


def test_no_private_optuna_or_pool_name_outside_the_adapter(names):
    uses = {
        str(path.relative_to(PACKAGE.parent)): private_uses(path.read_text(), names)
        for path in sorted(PACKAGE.rglob("*.py"))
        if path != ADAPTER
    }
    # A tuner class's private attribute read from outside it can share a name with one
    # of Optuna's: read it through a public name instead.
    assert {path: lines for path, lines in uses.items() if lines} == {}


def test_the_adapter_is_where_the_pool_s_private_name_is_read(names):
    assert private_uses(ADAPTER.read_text(), names) != []


@pytest.mark.parametrize(
    "line",
    [
        "optuna_study._storage.set_trial_user_attr(1, 'claim', None)",
        "storage.set_trial_user_attr(t._trial_id, 'claim', None)",
        "workers = list(pool._processes.values())",
        "workers = getattr(pool, '_processes', {})",
        "rows = query(optuna_study._study_id)",
        "engine = storage._backend.engine",
        "cache = optuna.storages._CachedStorage(backend)",
        "from optuna.storages._cached_storage import CachedStorage",
        "from optuna.trial import _LazyTrialSystemAttrs",
        "import optuna.study._study_direction",
    ],
)
def test_the_check_finds_private_names(line, names):
    assert private_uses(line, names) != []


@pytest.mark.parametrize(
    "line",
    [
        "self._storage = storage",
        "storage = optuna.storages.RDBStorage(url)",
        "study.tell(3, 1.0)",
        "from optuna.trial import FrozenTrial",
        "os._exit(1)",
    ],
)
def test_the_check_passes_public_names_and_a_class_s_own(line, names):
    assert private_uses(line, names) == []
