"""Asking the model and reading its replies, for the method's stages.

Reply parsing belongs to :mod:`tidyscene.prompts.parsing`; this module adds what only the
method knows: which ids exist in the scene, which candidates were offered, and how to repair an
answer that names a receptacle by its category ("the counter" for ``counter_3``). Every ask
goes through :func:`ask_many`, which batches first attempts (``tidyscene.llm.batch.generate_all``,
so an ``openai:`` server sees concurrent requests) and re-asks an unreadable reply once with
``parsing.ask_structured`` before raising ModelReplyError.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from tidyscene.errors import ModelReplyError
from tidyscene.llm.base import LanguageModel, Message, Reply
from tidyscene.llm.batch import generate_all
from tidyscene.prompts import parsing

T = TypeVar("T")


ParseProblem = parsing.ParseError


def fields(text: str, names: Sequence[str]) -> list[str]:
    """The named fields of a numbered reply, in order (ParseError when one is missing)."""
    got = parsing.parse_fields(text, names)
    return [got[n] for n in names]


def parse_score(text: str) -> tuple[float, str | None]:
    """``(score, analysis)`` from the reply to a prompt that ends with "Score:".

    The reply continues that line ("85. The plate belongs in a cabinet."), or restates it
    ("Score: 85 / Analysis: ..."); either way the score is read by ``parsing.parse_score`` and
    the words after it are the analysis.
    """
    body = text.strip()
    labelled = re.match(r"^\W*score\W", body, re.I)
    score = parsing.parse_score(body if labelled else f"Score: {body}")
    m = re.search(r"analysis\W{0,3}\s*[:\-]\s*(.+)", parsing.clean(body), re.I | re.S)
    if m:
        analysis = m.group(1)
    else:
        rest = re.sub(
            r"^\W*(?:score\W*)?\d{1,3}(?:\.\d+)?\s*(?:/\s*100|%)?[\s.,:;)\-]*",
            "",
            parsing.clean(body),
            flags=re.I,
        )
        analysis = rest
    analysis = " ".join(analysis.split())[:400]
    return score, analysis or None


def parse_paragraph(text: str) -> str:
    """A free-text answer, whitespace-normalised; empty is a problem worth a re-ask."""
    out = " ".join(parsing.clean(text).split())
    if len(out) < 3:
        raise ParseProblem("the answer is empty")
    return out[:800]


def parse_related(text: str, ids: Sequence[str]) -> tuple[list[tuple[str, str]], int]:
    """``([(id, relation text)], dropped)`` for a "<id>: <relation>" list.

    Only objects of the room count; ``dropped`` is the number of listed lines that named none
    of them (the model's invented neighbours), counted in the AEG's meta rather than silently
    forgotten.
    """
    items = [ln for ln in parsing.clean(text).splitlines() if ln.strip()]
    try:
        found = parsing.parse_related(text, list(ids))
    except ParseProblem:
        if items and not any(parsing.norm(i) == "none" for i in items):
            # every line named something that is not in the room: all dropped, no re-ask needed
            return [], len(items)
        raise
    pairs = [(r.name, " ".join(r.relation.split())[:200] or "related") for r in found]
    return pairs, max(0, len(items) - len(pairs))


def parse_choice(text: str, ids: Sequence[str], labels: dict[str, str]) -> tuple[str, str | None]:
    """``(chosen id, analysis)`` from the decision reply; the id is always one of ``ids``.

    By id or number first; then by category name (a small model often writes "the counter" for
    ``counter_3``), taking the best-scored candidate of that category. Anything else is a
    ParseError, so the model is asked again.
    """
    body = text
    m = re.search(r"analysis\W{0,3}\s*[:\-]\s*(.+)", parsing.clean(text), re.I | re.S)
    # without an "Analysis:" label the whole reply (it continues "Best receptacle:") is the why
    analysis = " ".join((m.group(1) if m else parsing.clean(text)).split())[:400] or None
    if m:
        body = parsing.clean(text)[: m.start()]
    try:
        return ids[parsing.parse_choice(body, list(ids))], analysis
    except ParseProblem as first:
        names = [labels.get(i, i) for i in ids]
        if len(set(names)) == len(names):
            try:
                return ids[parsing.parse_choice(body, names)], analysis
            except ParseProblem:
                pass
        # "the bottom cabinet" when two candidates are bottom cabinets: the first named category
        # wins, and within it the best-scored candidate (``ids`` come best first)
        said = f" {parsing.norm(body)} "
        named = [i for i, n in zip(ids, names, strict=True) if f" {parsing.norm(n)} " in said]
        if named:
            return named[0], analysis
        # prose that names several candidates: the reply continues "Best receptacle:", so the
        # first one it names is its answer
        first_at = []
        for i, n in zip(ids, names, strict=True):
            for key in {parsing.norm(i), parsing.norm(n)}:
                pos = said.find(f" {key} ")
                if key and pos >= 0:
                    first_at.append((pos, i))
        if first_at:
            return min(first_at)[1], analysis
        raise first from None


# ---------------------------------------------------------------- asking


def _generate_all(
    lm: LanguageModel, batch: list[list[Message]], max_tokens: int, desc: str, progress: bool
) -> list[Reply]:
    return list(generate_all(lm, batch, max_tokens=max_tokens, desc=desc, progress=progress))


def generate_text(lm: LanguageModel, messages: list[Message], max_tokens: int = 128) -> str:
    return lm.generate(messages, max_tokens=max_tokens).text


def ask_many(
    lm: LanguageModel,
    batch: list[list[Message]],
    parser: Callable[[str], T] | None,
    prompt_ids: Sequence[str],
    *,
    max_tokens: int = 200,
    desc: str = "asking",
    progress: bool = True,
    parsers: Sequence[Callable[[str], T]] | None = None,
    fallback: Callable[[str], T] | None = None,
) -> list[tuple[T, Reply]]:
    """Ask every prompt, parse every reply; re-ask a failed one once, then ModelReplyError.

    ``parsers`` gives one parser per prompt when they differ (e.g. per-room id lists).
    ``fallback`` turns a reply that stayed unreadable after the re-ask into a value instead of
    failing: only for free-text stages where the raw words are still the model's analysis.
    """
    if parsers is None:
        if parser is None:
            raise ValueError("give parser or parsers")
        parsers = [parser] * len(batch)
    if not batch:
        return []
    replies = _generate_all(lm, batch, max_tokens, desc, progress)
    out: list[tuple[T, Reply]] = []
    for msgs, reply, pid, parser in zip(batch, replies, prompt_ids, parsers, strict=True):
        try:
            out.append((parser(reply.text), reply))
            continue
        except ParseProblem:
            pass
        # the first ask is in the reply cache, so this only pays for the re-ask
        try:
            got = parsing.ask_structured(lm, msgs, parser, pid, max_tokens=max_tokens)
        except ModelReplyError:
            if fallback is None:
                raise
            out.append((fallback(reply.text), reply))
            continue
        out.append((got.value, got.reply))
    return out


def provenance_of(stage: str, subject: str | None, pid: str, reply: Reply) -> dict[str, Any]:
    return {
        "stage": stage,
        "subject": subject,
        "prompt_id": pid,
        "backend": reply.backend,
        "model": reply.model,
        "cache_key": reply.cache_key,
        "reply": reply.text,
    }
