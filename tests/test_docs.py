"""The README and the pages of docs/ say what the code does.

- The README stays short and links every docs page; every relative link resolves.
- docs/architecture.md's module map lists exactly the modules under tuner/.
- Every command shown works from a fresh clone as written. A command is a line of a
  fenced code block (or an indented one) that starts with `make`, `.venv/bin/...` or a
  bare `tuner`, `python` or `pytest` (refused: a fresh clone has none of them on PATH),
  or inline code in the prose that starts with `.venv/bin/`.
  They run in a copy of the tracked files, with this venv as its `.venv` and the copy's
  package first on PYTHONPATH, after the docs' example files (a TOML or CSV block whose
  first line is `# path/in/the/repo`) are written into it. Short commands run as written:
  `--help`, `tuner evaluate`, ruff, pytest on a named test file. The others (the long jobs,
  those that need a server or a file of the reader's own) are checked: a make target by
  `make -n`, a program's options against its `--help`, `tuner`'s also by its parser, and
  every file of the repository they name must exist.
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

if sys.version_info >= (3, 11):
    import tomllib
else:
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
PAGES = sorted((ROOT / "docs").glob("*.md"))
DOCUMENTS = [README, *PAGES]
README_MAX_LINES = 200
# The folders of the repository: a path under one of them must exist in a fresh clone; any
# other path a command names is the reader's own file (or an output).
REPO_DIRS = ("studies/", "scenarios/", "benchmarks/", "tests/", "docs/", "tuner/")
OUTPUT_OPTIONS = ("--json", "-o", "--out", "--root")
RUN_TIMEOUT_S = 600


def _name(path: Path) -> str:
    return str(path.relative_to(ROOT))


# --- reading markdown ----------------------------------------------------------------------

FENCE = re.compile(r"^(\s*)```(\S*)\s*$")
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
INLINE_CODE = re.compile(r"`[^`\n]*`")


@dataclass(frozen=True)
class Block:
    """A code block: its language (`indented` for an indented one), its first line's
    number in the file, and its lines."""

    language: str
    line: int
    lines: tuple[str, ...]


def blocks(path: Path) -> list[Block]:
    """The fenced code blocks of a markdown file, and its indented command lines."""
    found, fence, body, start, indent = [], None, [], 0, ""
    for number, line in enumerate(path.read_text().splitlines(), 1):
        match = FENCE.match(line)
        if fence is None and match:
            fence, indent, body, start = match[2], match[1], [], number + 1
        elif fence is not None and match and line.strip() == "```":
            found.append(Block(fence, start, tuple(body)))
            fence = None
        elif fence is not None:
            body.append(line[len(indent) :] if line.startswith(indent) else line.lstrip())
        elif line.startswith("    ") and _is_command(line.strip()):
            found.append(Block("indented", number, (line.strip(),)))
    assert fence is None, f"{_name(path)}: a code block is not closed"
    return found


def _without_fences(path: Path) -> list[str]:
    lines, fenced = [], False
    for line in path.read_text().splitlines():
        if FENCE.match(line):
            fenced = not fenced
        elif not fenced:
            lines.append(line)
    return lines


def prose(path: Path) -> str:
    """The file without its fenced blocks and inline code: where its links are."""
    return "\n".join(INLINE_CODE.sub("", line) for line in _without_fences(path))


def slug(heading: str) -> str:
    """GitHub's anchor for a heading."""
    text = heading.strip().lower().replace("`", "")
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(path: Path) -> set[str]:
    """The anchors of a file's headings (a repeated one gets -1, -2, ... as on GitHub)."""
    found: set[str] = set()
    headings = [line for line in _without_fences(path) if re.match(r"#+ ", line)]
    for heading in headings:
        base = slug(heading.lstrip("#"))
        name, count = base, 0
        while name in found:
            count += 1
            name = f"{base}-{count}"
        found.add(name)
    return found


def relative_links(path: Path) -> list[str]:
    return [t for t in LINK.findall(prose(path)) if not re.match(r"[a-z]+:", t)]


# --- (a) the README and the links ----------------------------------------------------------


def test_the_readme_is_read_in_five_minutes():
    lines = README.read_text().splitlines()
    assert len(lines) <= README_MAX_LINES, f"README.md has {len(lines)} lines"


def test_the_readme_links_every_docs_page_and_each_exists():
    linked = {
        (README.parent / t.split("#")[0]).resolve()
        for t in relative_links(README)
        if t.split("#")[0].startswith("docs/") and t.split("#")[0].endswith(".md")
    }
    assert {p.resolve() for p in PAGES} <= linked, "a docs page the README does not link"
    assert all(p.exists() for p in linked)


@pytest.mark.parametrize("document", DOCUMENTS, ids=_name)
def test_every_relative_link_resolves(document):
    from urllib.parse import unquote

    broken = []
    for target in relative_links(document):
        file_part, _, anchor = target.partition("#")
        file = (document.parent / unquote(file_part)).resolve() if file_part else document
        if not file.exists():
            broken.append(f"{target}: no such file")
        elif anchor and file.suffix == ".md" and anchor not in anchors(file):
            broken.append(f"{target}: no heading #{anchor} in {_name(file)}")
    assert broken == []


def test_every_pytest_marker_is_documented():
    ini = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["pytest"]["ini_options"]
    development = README.read_text().partition("## Development")[2]
    for marker in ini.get("markers", []):
        name = marker.split(":")[0].strip()
        assert f"`{name}`" in development, f"marker {name} is not in the README's Development"


# --- (b) the module map --------------------------------------------------------------------


def test_the_module_map_lists_exactly_the_modules_of_tuner():
    text = (ROOT / "docs" / "architecture.md").read_text()
    section = text.partition("\n## Module map\n")[2].partition("\n## ")[0]
    listed = re.findall(r"^- `(tuner/[\w/]+\.py)`", section, flags=re.M)
    modules = sorted(
        str(p.relative_to(ROOT)) for p in (ROOT / "tuner").rglob("*.py") if p.name != "__init__.py"
    )
    assert len(listed) == len(set(listed)), "a module listed twice"
    assert sorted(set(modules) - set(listed)) == [], "modules missing from the map"
    assert sorted(set(listed) - set(modules)) == [], "modules in the map but not in tuner/"


# --- (c) the commands ----------------------------------------------------------------------

BARE = ("tuner", "python", "python3", "pytest")
ASSIGNMENT = re.compile(r"^[A-Z_]+=\S")


def _is_command(line: str) -> bool:
    first = line.split(" ", 1)[0]
    return first == "make" or first.startswith(".venv/bin/") or first in BARE


@dataclass(frozen=True)
class Command:
    """A command line of the docs, with the variable assignments before it in its block."""

    where: str
    text: str
    setup: tuple[str, ...] = ()

    @property
    def argv(self) -> list[str]:
        return shlex.split(self.text, comments=True)

    @property
    def shell(self) -> str:
        return "; ".join([*self.setup, self.text])


def _commands() -> list[Command]:
    found = []
    for document in DOCUMENTS:
        for block in blocks(document):
            if block.language not in ("", "sh", "shell", "bash", "console", "indented"):
                continue
            setup: list[str] = []
            lines = list(block.lines)
            number = block.line
            while lines:
                line = lines.pop(0)
                at = f"{_name(document)}:{number}"
                number += 1
                while line.endswith("\\") and lines:
                    line = line[:-1] + " " + lines.pop(0).strip()
                    number += 1
                line = line.strip()
                if ASSIGNMENT.match(line):
                    setup.append(line)
                elif _is_command(line):
                    found.append(Command(at, line, tuple(setup)))
        for number, line in enumerate(document.read_text().splitlines(), 1):
            # a command in the prose (not a program's name alone)
            for inline in re.findall(r"`(\.venv/bin/[^` ]+ [^`]+)`", line):
                found.append(Command(f"{_name(document)}:{number}", inline))
    return found


def _example_files() -> dict[str, str]:
    """The docs' example files: a TOML or CSV block whose first line is `# path`."""
    files = {}
    for document in DOCUMENTS:
        for block in blocks(document):
            first = block.lines[0] if block.lines else ""
            match = re.fullmatch(r"# ([\w./-]+\.(?:toml|csv))(?::.*)?", first)
            if block.language in ("toml", "csv") and match:
                assert match[1] not in files, f"{match[1]} is shown twice"
                files[match[1]] = "\n".join(block.lines) + "\n"
    return files


COMMANDS = _commands()
EXAMPLES = _example_files()


def _is_path(token: str) -> bool:
    return "/" in token or bool(re.search(r"\.(toml|csv|xml|json|py)$", token))


def _operands(argv: list[str]) -> list[tuple[str, str | None]]:
    """(token, the option it is the value of) for every token but the program."""
    pairs, option = [], None
    for token in argv[1:]:
        pairs.append((token, option))
        option = token if token.startswith("-") and "=" not in token else None
    return pairs


def _own_files(argv: list[str], copy: Path) -> list[str]:
    """The paths a command reads that are the reader's own (missing, outside the repo)."""
    return [
        token
        for token, option in _operands(argv)
        if _is_path(token)
        and option not in OUTPUT_OPTIONS
        and not token.startswith(("-", "$", "sqlite:", "postgresql:", "tcp:"))
        and not token.startswith(REPO_DIRS)
        and not (copy / token).exists()
    ]


def _mode(command: Command, copy: Path) -> str:
    """run: as written; make: a dry run of the target; check: options and files."""
    argv = command.argv
    program = Path(argv[0]).name
    if argv[0] == "make":
        return "make"
    if _own_files(argv, copy) or "$" in command.text:
        return "check"
    if "--help" in argv or "-h" in argv:
        return "run"
    if program == "tuner" and argv[1:2] == ["evaluate"]:
        return "run"
    if program == "ruff":
        return "run"
    if program == "pytest" and any(a.startswith("tests/") for a in argv):
        return "run"
    return "check"


def _param(command: Command):
    argv = command.argv
    simulates = Path(argv[0]).name == "tuner" and argv[1:2] == ["evaluate"]
    marks = [pytest.mark.sumo] if simulates and "--help" not in argv else []
    return pytest.param(command, id=f"{command.where} {command.text[:60]}", marks=marks)


def _tracked_files() -> list[Path]:
    try:
        out = subprocess.run(
            ["git", "-C", str(ROOT), "ls-files", "-z"], capture_output=True, check=True
        ).stdout
    except (OSError, subprocess.CalledProcessError):
        out = b""
    names = [n for n in out.decode().split("\0") if n]
    if not names:  # not a git checkout: every file but generated ones
        skip = {".git", ".venv", "results", "mutants", "__pycache__", ".pytest_cache"}
        names = [
            str(p.relative_to(ROOT))
            for p in ROOT.rglob("*")
            if p.is_file() and not skip & set(p.relative_to(ROOT).parts)
        ]
    return [ROOT / n for n in names if (ROOT / n).is_file()]


@pytest.fixture(scope="module")
def fresh_copy(tmp_path_factory) -> Path:
    """The tracked files copied, this venv as its .venv, the docs' examples written."""
    copy = tmp_path_factory.mktemp("clone")
    for file in _tracked_files():
        target = copy / file.relative_to(ROOT)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(file, target)
    (copy / ".venv").symlink_to(Path(sys.prefix))
    for name, text in EXAMPLES.items():
        assert not (copy / name).exists(), f"the docs' example {name} overwrites a shipped file"
        (copy / name).parent.mkdir(parents=True, exist_ok=True)
        (copy / name).write_text(text)
    return copy


def _environment(copy: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTEST_")}
    env["PYTHONPATH"] = str(copy)  # the copy's tuner (and its scenarios/) before the venv's
    return env


def _run(argv_or_text, copy: Path, timeout_s: float = RUN_TIMEOUT_S):
    args = ["bash", "-c", argv_or_text] if isinstance(argv_or_text, str) else argv_or_text
    return subprocess.run(
        args,
        cwd=copy,
        env=_environment(copy),
        capture_output=True,
        text=True,
        timeout=timeout_s,
    )


_HELP: dict[str, str] = {}


def _help(shell_prefix: str, copy: Path) -> str:
    """`PREFIX --help` run in the copy, cached."""
    if shell_prefix not in _HELP:
        done = _run(f"{shell_prefix} --help", copy, timeout_s=120)
        assert done.returncode == 0, f"{shell_prefix} --help failed:\n{done.stderr[-2000:]}"
        _HELP[shell_prefix] = done.stdout + done.stderr
    return _HELP[shell_prefix]


def _options(argv: list[str]) -> list[str]:
    return [
        t.split("=")[0]
        for t in argv[1:]
        if t.startswith("-") and t not in ("-", "--") and not re.match(r"-\d", t)
    ]


def _help_prefix(command: Command) -> str:
    """The program (and subcommand, or script) whose --help lists the command's options."""
    argv = command.argv
    prefix = [argv[0]]
    rest = argv[1:]
    if Path(argv[0]).name.startswith("python") and rest:
        prefix.append(rest[0])  # a script
    elif rest and not rest[0].startswith("-") and not _is_path(rest[0]):
        prefix.append(rest[0])  # a subcommand (tuner run, dask worker, optuna studies)
    return "; ".join([*command.setup, " ".join(prefix)])  # as written: $TOOLS expands


def test_the_docs_show_commands_and_examples():
    """The extraction finds what the docs show (a parser that found nothing would pass)."""
    texts = [" ".join(c.argv) for c in COMMANDS]
    assert "make run" in texts and "make test" in texts
    assert any(t.startswith(".venv/bin/tuner evaluate") for t in texts)
    assert "studies/mine.toml" in EXAMPLES


def test_the_docs_examples_load(fresh_copy):
    """Each example file is valid where the docs put it: its loader accepts it."""
    loaders = {
        "studies/": "from tuner.experiment.file import load_experiment as load",
        "scenarios/profiles/": "from tuner.site.profile import load_profile as load",
        "scenarios/calibration/": (
            "from tuner.stages.calibration_file import load_calibration as load"
        ),
        "scenarios/intersections/": "from tuner.simulation.sites import load_site as load",
    }
    checked = 0
    for name in EXAMPLES:
        if not name.endswith(".toml"):
            continue  # a CSV is read by the file that names it
        folder = next((f for f in loaders if name.startswith(f)), None)
        assert folder, f"{name}: an example in a folder that no loader reads"
        code = f"{loaders[folder]}; load({str(fresh_copy / name)!r})"
        done = _run([str(fresh_copy / ".venv/bin/python"), "-c", code], fresh_copy)
        assert done.returncode == 0, f"{name}:\n{done.stderr[-3000:]}"
        checked += 1
    assert checked


@pytest.mark.parametrize("command", [_param(c) for c in COMMANDS])
def test_every_command_works_from_a_fresh_clone(command, fresh_copy):
    argv = command.argv
    assert argv[0] not in BARE, (
        f"{command.where}: write .venv/bin/{argv[0]}: a fresh clone has no {argv[0]} on PATH"
    )
    missing = [
        token
        for token, _ in _operands(argv)
        if token.startswith(REPO_DIRS) and not (fresh_copy / token.split("::")[0]).exists()
    ]
    assert missing == [], f"{command.where}: no such file in the repository"
    mode = _mode(command, fresh_copy)
    if mode == "make":
        done = _run(["make", "-n", *argv[1:]], fresh_copy)
        assert done.returncode == 0, f"{command.where}: make -n failed:\n{done.stderr}"
        return
    if mode == "run":
        done = _run(command.shell, fresh_copy)
        assert done.returncode == 0, (
            f"{command.where}: {command.text}\n{done.stdout[-2000:]}\n{done.stderr[-3000:]}"
        )
        return
    assert (fresh_copy / argv[0]).exists() or shutil.which(argv[0]), f"no program {argv[0]}"
    options = _options(argv)
    if options:
        text = _help(_help_prefix(command), fresh_copy)
        unknown = [o for o in options if not re.search(rf"(?<![\w-]){re.escape(o)}(?![\w-])", text)]
        assert unknown == [], f"{command.where}: not in {argv[0]}'s --help"
    if Path(argv[0]).name == "tuner":  # the values too: types, choices, arity
        from tuner.cli import build_parser

        try:
            build_parser().parse_args(argv[1:])
        except SystemExit:
            pytest.fail(f"{command.where}: tuner's parser refuses it (its error above)")


def _synopses() -> list[tuple[str, list[str]]]:
    found = []
    for block in blocks(ROOT / "docs" / "cli.md"):
        if block.language == "text":
            for line in block.lines:
                if line.startswith("tuner "):
                    found.append((line.split()[1], re.findall(r"--[\w-]+", line)))
    return found


def test_the_command_line_page_lists_every_option_of_every_command(fresh_copy):
    synopses = dict(_synopses())
    help_text = _help(".venv/bin/tuner", fresh_copy)
    commands = re.findall(r"^    (\w+)", help_text.partition("positional arguments:")[2], re.M)
    assert sorted(synopses) == sorted(commands)
    for name, shown in synopses.items():
        text = _help(f".venv/bin/tuner {name}", fresh_copy)
        usage = text.partition("\n\n")[0]
        options = set(re.findall(r"--[\w-]+", usage)) - {"--help"}
        assert set(shown) == options, f"tuner {name}"


def test_every_make_target_named_in_the_docs_exists(fresh_copy):
    targets = set()
    for document in DOCUMENTS:
        targets |= set(re.findall(r"`make ([\w.-]+)`", document.read_text()))
    assert "run" in targets
    rules = re.findall(r"^([\w.-]+):", (fresh_copy / "Makefile").read_text(), re.M)
    assert len(rules) == len(set(rules)), "a make target has two recipes"
    for target in sorted(targets):
        assert target in rules, f"make {target}: no rule (a .PHONY name alone dry-runs clean)"
        done = _run(["make", "-n", target], fresh_copy)
        assert done.returncode == 0, f"make {target}: {done.stderr}"
        assert "warning" not in done.stderr, f"make {target}: {done.stderr}"
