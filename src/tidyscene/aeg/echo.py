"""The prompt-echo check of the texts shown to people (:mod:`tidyscene.aeg.explain`): a small
writer model may copy its prompt ("what this particular basket is used for here."), so a text
whose words mostly lie in runs of the prompt templates' wording (with this node's name filled
in), or that copies one long run, is an echo, not an explanation."""

from __future__ import annotations

import re
from functools import cache

#: a copied run of this many template words is an echo whatever the rest says
ECHO_RUN = 8
#: ... and so is a text whose words lie mostly (this share) in 4-word runs of a template
ECHO_SHARE = 0.6
_N = 4
_WORD = re.compile(r"[a-z0-9]+")


def words(text: str) -> list[str]:
    return _WORD.findall(text.lower())


@cache
def _template_pieces() -> tuple[str, ...]:
    """The static text of every prompt template and scorer piece, placeholders kept."""
    from tidyscene.prompts import templates

    out = []
    for name in templates.names():
        out.extend(templates.load(name).sections.values())

    def walk(x) -> None:
        if isinstance(x, str):
            out.append(x)
        elif isinstance(x, dict):
            for v in x.values():
                walk(v)
        elif isinstance(x, list):
            for v in x:
                walk(v)

    walk(templates.parts())
    return tuple(out)


class _Break(dict):
    def __missing__(self, key: str) -> str:
        return "\x00"


@cache
def _echo_grams(fills: tuple[tuple[str, str], ...]) -> frozenset[tuple[str, ...]]:
    """4-grams of the templates with ``fills`` put in; unknown placeholders break runs."""
    grams: set[tuple[str, ...]] = set()
    fill = _Break(fills)
    own = set()  # 4-grams inside a filled-in value (a name) are the text's own words
    for v in dict(fills).values():
        ws = tuple(words(v))
        own.update(ws[i : i + _N] for i in range(len(ws) - _N + 1))
    for piece in _template_pieces():
        try:
            text = piece.format_map(fill)
        except (ValueError, IndexError):  # a brace that is not a placeholder
            text = piece
        for part in text.split("\x00"):
            ws = tuple(words(part))
            grams.update(ws[i : i + _N] for i in range(len(ws) - _N + 1))
    return frozenset(grams - own)


def echoes_prompt(text: str, fills: dict[str, str] | None = None) -> bool:
    """Is ``text`` mostly (or in one long run) copied from the prompt templates?"""
    ws = words(text)
    if len(ws) < _N:
        return False
    grams = _echo_grams(tuple(sorted((fills or {}).items())))
    covered = [False] * len(ws)
    longest = run = 0
    for i in range(len(ws) - _N + 1):
        if tuple(ws[i : i + _N]) in grams:
            for k in range(i, i + _N):
                covered[k] = True
            run = run + 1 if run else _N
            longest = max(longest, run)
        else:
            run = 0
    return longest >= ECHO_RUN or sum(covered) / len(ws) >= ECHO_SHARE
