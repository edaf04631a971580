"""The package's layout: lower layers never import higher ones, and no import
cycle exists, counting imports inside functions (read from the source's AST)."""

from __future__ import annotations

import ast
from pathlib import Path

import tuner

PACKAGE = Path(tuner.__file__).parent
# Bottom to top; a module may import its own layer and the layers below it.
LAYERS = (
    ("tuner.errors", "tuner.vocabulary", "tuner.paths", "tuner.config"),
    ("tuner.site",),
    ("tuner.controllers",),
    ("tuner.simulation",),
    ("tuner.search",),
    ("tuner.experiment",),
    ("tuner.stages",),
    ("tuner.report",),
    ("tuner.pipeline",),
    ("tuner.cli",),
)


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in PACKAGE.rglob("*.py")}


def imports(name: str) -> set[str]:
    """Every tuner module `name` imports, at the top or inside a function."""
    found = set()
    for node in ast.walk(ast.parse(MODULES[name].read_text())):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            found.add(node.module)
            found |= {f"{node.module}.{a.name}" for a in node.names}
    return {m for m in found if m in MODULES and m != name and m != "tuner"}


def layer(name: str) -> int:
    for rank, prefixes in enumerate(LAYERS):
        if any(name == p or name.startswith(p + ".") for p in prefixes):
            return rank
    raise AssertionError(f"{name} is in no layer: add it to LAYERS")


def test_every_module_is_in_a_layer():
    for name in MODULES:
        if name != "tuner":
            layer(name)


def test_no_module_imports_a_higher_layer():
    upward = [
        f"{name} -> {dep}"
        for name in MODULES
        if name != "tuner"
        for dep in sorted(imports(name))
        if layer(dep) > layer(name)
    ]
    assert upward == []


def test_no_import_cycle():
    graph = {
        name: imports(name) - {p for p in MODULES if name.startswith(p + ".")} for name in MODULES
    }
    cycles, done = [], set()

    def visit(name: str, path: list[str]) -> None:
        if name in path:
            cycles.append(" -> ".join(path[path.index(name) :] + [name]))
            return
        if name in done:
            return
        for dep in sorted(graph[name]):
            visit(dep, [*path, name])
        done.add(name)

    for name in sorted(graph):
        visit(name, [])
    assert cycles == []
