"""How paths and storage URLs are shown to people, and short content digests."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import re
from pathlib import Path
from typing import Any


def shown(path: Path | str) -> str:
    """A path relative to the current directory when inside it, else as given."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def shown_url(url: str) -> str:
    """A storage URL, with a SQLite file's path shown as `shown` shows it and a
    password replaced by ***."""
    prefix = "sqlite:///"
    if url.startswith(prefix):
        return prefix + shown(url[len(prefix) :])
    return re.sub(r"^([\w+.-]+://[^:/@]*):.*@", r"\1:***@", url)  # to the last @


def digest(*parts: object) -> str:
    """16 hex digits of SHA-256 over the parts as sorted JSON (dataclasses as dicts)."""
    text = json.dumps(parts, sort_keys=True, default=_plain)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def file_sha256(path: Path) -> str:
    """The SHA-256 of a file's bytes, in hex: a file known by its content."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _plain(value: object) -> dict[str, Any]:
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return dataclasses.asdict(value)
    raise TypeError(type(value))
