"""Prompt templates as data files, rendered into chat messages with a traceable id.

Wording lives in ``templates/*.txt`` (and the scorer's pieces in ``templates/judge_parts.yaml``)
so that a prompt can be read, reviewed and changed without touching the pipeline. A template's
id carries a short hash of its text (``judge@1a2b3c4d``): provenance then says which wording
produced a reply, and the reply cache misses as soon as the wording changes.

File format: lines starting with ``#`` before the first section are comments; ``[system]`` and
``[user]`` start the two messages; ``{field}`` placeholders are filled by :func:`render`. A
placeholder left unfilled is a programming error and raises ``KeyError`` naming it.
"""

from __future__ import annotations

import hashlib
import string
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

from tidyscene.datafiles import load_yaml_file
from tidyscene.llm.base import Message

TEMPLATE_DIR = Path(__file__).resolve().parent / "templates"
_SECTIONS = ("system", "user")


@dataclass(frozen=True)
class Template:
    name: str
    sections: dict[str, str]
    digest: str

    @property
    def id(self) -> str:
        return f"{self.name}@{self.digest}"

    @property
    def fields(self) -> set[str]:
        out: set[str] = set()
        for text in self.sections.values():
            out |= {f for _, f, _, _ in string.Formatter().parse(text) if f}
        return out


def _parse(name: str, text: str) -> Template:
    sections: dict[str, list[str]] = {}
    current: str | None = None
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith("[") and stripped.endswith("]") and stripped[1:-1] in _SECTIONS:
            current = stripped[1:-1]
            sections[current] = []
        elif current is None:
            if stripped and not stripped.startswith("#"):
                raise ValueError(f"template {name}: text before the first [system]/[user] section")
        else:
            sections[current].append(line)
    if "user" not in sections:
        raise ValueError(f"template {name}: no [user] section")
    digest = hashlib.sha256(text.encode("utf-8")).hexdigest()[:8]
    return Template(name, {k: "\n".join(v).strip() for k, v in sections.items()}, digest)


@cache
def load(name: str) -> Template:
    path = TEMPLATE_DIR / f"{name}.txt"
    if not path.exists():
        raise KeyError(f"no prompt template {name!r} in {TEMPLATE_DIR}")
    return _parse(name, path.read_text(encoding="utf-8"))


def names() -> list[str]:
    return sorted(p.stem for p in TEMPLATE_DIR.glob("*.txt"))


@cache
def parts(name: str = "judge_parts") -> dict[str, Any]:
    """A YAML file of prompt pieces (e.g. the scorer's calibration wordings)."""
    return load_yaml_file(TEMPLATE_DIR / f"{name}.yaml")


def parts_digest(name: str = "judge_parts") -> str:
    raw = (TEMPLATE_DIR / f"{name}.yaml").read_bytes()
    return hashlib.sha256(raw).hexdigest()[:8]


class _Strict(dict):
    def __missing__(self, key: str) -> str:
        raise KeyError(f"prompt field {key!r} not given")


def fill(text: str, **fields: Any) -> str:
    """Fill ``{field}`` placeholders; blank lines left by empty fields collapse to one."""
    out = text.format_map(_Strict({k: "" if v is None else str(v) for k, v in fields.items()}))
    lines: list[str] = []
    for line in out.splitlines():
        if not line.strip() and lines and not lines[-1].strip():
            continue
        lines.append(line.rstrip())
    return "\n".join(lines).strip()


def render(
    template: str, /, *, images: tuple[str, ...] = (), **fields: Any
) -> tuple[str, list[Message]]:
    """``(prompt_id, messages)`` for ``template``; images go with the user message."""
    t = load(template)
    msgs = []
    if "system" in t.sections:
        msgs.append(Message("system", fill(t.sections["system"], **fields)))
    msgs.append(Message("user", fill(t.sections["user"], **fields), images=tuple(images)))
    return t.id, msgs
