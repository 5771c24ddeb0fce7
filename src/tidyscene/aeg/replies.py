"""Asking the model and reading its replies, for the method's stages.

Low-level reply parsing (numbered fields, a score, related objects) belongs to
:mod:`tidyscene.prompts.parsing`; this module adds what only the method knows: which ids exist
in the scene, which candidates were offered, and how to repair an answer that names a
receptacle loosely ("the kitchen counter" for ``kitchen_0-counter_3``). Every ask goes through
:func:`ask_many`, which batches first attempts (``tidyscene.llm.batch.generate_all`` where
available, so an ``openai:`` server sees concurrent requests) and re-asks a reply it cannot
parse once, with the parse problem spelled out, before raising ModelReplyError.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from tidyscene.aeg.progress import track
from tidyscene.errors import ModelReplyError
from tidyscene.llm.base import LanguageModel, Message, Reply

T = TypeVar("T")


class ParseProblem(ValueError):
    """A reply that does not have the requested form; the message is shown to the model."""


# ---------------------------------------------------------------- generic parsers

_NUMBERED = re.compile(r"^\s*(?:\*\*)?\(?(\d{1,2})[.):\]]\s*(.*)$")


def parse_fields(text: str, n: int) -> list[str]:
    """The ``n`` numbered lines of a reply, without their "Label:" prefix.

    Continuation lines join the field above; a reply with fewer than ``n`` numbered fields but
    exactly ``n`` non-empty lines is read line by line (small models drop the numbers).
    """
    fields: dict[int, list[str]] = {}
    current: int | None = None
    for line in text.splitlines():
        m = _NUMBERED.match(line)
        if m and 1 <= int(m.group(1)) <= n and int(m.group(1)) not in fields:
            current = int(m.group(1))
            fields[current] = [m.group(2)]
        elif current is not None and line.strip():
            fields[current].append(line.strip())
    if len(fields) < n:
        lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
        if len(lines) == n:
            fields = {i + 1: [ln] for i, ln in enumerate(lines)}
    missing = [i for i in range(1, n + 1) if not " ".join(fields.get(i, [])).strip()]
    if missing:
        raise ParseProblem(f"expected {n} numbered lines, line(s) {missing} missing or empty")
    return [_strip_label(" ".join(fields[i])) for i in range(1, n + 1)]


def _strip_label(s: str) -> str:
    s = s.strip().strip("*").strip()
    m = re.match(r"^([A-Za-z][A-Za-z &/-]{0,40}):\s*(.*)$", s)
    if m and m.group(2):
        s = m.group(2)
    return s.strip().strip("*").strip()


_SCORE = re.compile(r"(?<![\d.])(\d{1,3}(?:\.\d+)?)\s*(?:/\s*100|%|points?)?")


def parse_score(text: str) -> tuple[float, str | None]:
    """``(score, analysis)`` from a "1. Score: N / 2. Analysis: ..." reply."""
    m_label = re.search(r"score\s*[:=\-]?\s*\**\s*(\d{1,3}(?:\.\d+)?)", text, re.I)
    value = float(m_label.group(1)) if m_label else None
    if value is None:
        for m in _SCORE.finditer(text):
            v = float(m.group(1))
            if m.start() and text[max(0, m.start() - 1)] not in " :\n*(":
                continue
            if 0 <= v <= 100 and not re.match(r"\s*[.)]\s", text[m.end() : m.end() + 2]):
                value = v
                break
    if value is None or not 0 <= value <= 100:
        raise ParseProblem("no score from 0 to 100 found; answer '1. Score: <number>'")
    analysis = None
    m_an = re.search(r"analysis\s*[:\-]\s*(.+)", text, re.I | re.S)
    if m_an:
        analysis = " ".join(m_an.group(1).split())[:400] or None
    return value, analysis


def parse_paragraph(text: str) -> str:
    """A free-text answer, whitespace-normalised; empty is a problem worth a re-ask."""
    out = " ".join(text.split())
    if len(out) < 3:
        raise ParseProblem("empty answer")
    return out[:800]


def norm(s: str) -> str:
    return re.sub(r"[^a-z0-9]+", " ", s.lower()).strip()


def match_id(name: str, ids: Sequence[str], labels: dict[str, str] | None = None) -> str | None:
    """The id among ``ids`` that ``name`` refers to: exact id, then label, then fuzzy."""
    key = norm(name)
    if not key:
        return None
    by_norm = {norm(i): i for i in ids}
    if key in by_norm:
        return by_norm[key]
    for i in sorted(ids, key=len, reverse=True):  # an id quoted inside the text
        if re.search(rf"(?<![a-z0-9]){re.escape(norm(i))}(?![a-z0-9])", key):
            return i
    if labels:
        by_label: dict[str, list[str]] = {}
        for i, lab in labels.items():
            by_label.setdefault(norm(lab), []).append(i)
        if key in by_label and len(by_label[key]) == 1:
            return by_label[key][0]
    close = difflib.get_close_matches(key, list(by_norm), n=1, cutoff=0.8)
    return by_norm[close[0]] if close else None


def parse_related(
    text: str, ids: Sequence[str], labels: dict[str, str]
) -> tuple[list[tuple[str, str]], int]:
    """``([(id, relation text)], dropped)``: lines "<id>: <relation>" naming existing objects.

    ``dropped`` counts the lines that named an object the room does not have: the model's
    invented neighbours, counted in the AEG's meta rather than silently forgotten.
    """
    found: list[tuple[str, str]] = []
    dropped = 0
    if norm(text) in ("none", "no", ""):
        return [], 0
    for raw in text.splitlines():
        line = raw.strip().lstrip("-*•").strip()
        line = re.sub(r"^\d{1,2}[.)]\s*", "", line)
        if not line or norm(line) == "none":
            continue
        name, sep, rel = line.partition(":")
        if not sep:
            name, sep, rel = line.partition(" - ")
        oid = match_id(name.strip().strip("`'\""), ids, labels)
        if oid is None:
            dropped += 1
            continue
        if all(oid != f for f, _ in found):
            found.append((oid, " ".join(rel.split())[:200] or "related"))
    return found, dropped


def parse_choice(
    text: str, candidates: Sequence[str], labels: dict[str, str]
) -> tuple[str, str | None]:
    """``(chosen id, analysis)`` from the decision reply; the id must be a candidate.

    Accepts the candidate's number, its id or (when unambiguous) its category name; anything
    else is a ParseProblem so the model is asked again.
    """
    try:
        first, analysis = parse_fields(text, 2)
    except ParseProblem:
        lines = [ln for ln in text.splitlines() if ln.strip()]
        if not lines:
            raise ParseProblem("empty reply") from None
        first, analysis = _strip_label(lines[0]), None
    oid = match_id(first, candidates, labels)
    if oid is None:
        m = re.match(r"^\s*\(?(\d{1,2})\b", first)
        if m and 1 <= int(m.group(1)) <= len(candidates):
            oid = candidates[int(m.group(1)) - 1]
    if oid is None:  # a category named alone, if only one candidate has it
        hits = [c for c in candidates if c in labels and norm(labels[c]) in norm(first)]
        if len(hits) == 1:
            oid = hits[0]
    if oid is None:
        raise ParseProblem("the answer must name one of the candidates: " + ", ".join(candidates))
    return oid, analysis


# ---------------------------------------------------------------- asking


def _generate_all(
    lm: LanguageModel, batch: list[list[Message]], max_tokens: int, desc: str, progress: bool
) -> list[Reply]:
    try:
        from tidyscene.llm.batch import generate_all
    except ModuleNotFoundError:
        generate_all = None
    if generate_all is not None and len(batch) > 1:
        try:
            return list(
                generate_all(lm, batch, max_tokens=max_tokens, desc=desc, progress=progress)
            )
        except TypeError:  # an older signature without progress / desc
            return list(generate_all(lm, batch, max_tokens=max_tokens))
    return [
        lm.generate(m, max_tokens=max_tokens)
        for m in track(batch, total=len(batch), desc=desc, enabled=progress)
    ]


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
) -> list[tuple[T, Reply]]:
    """Ask every prompt, parse every reply; re-ask a failed one once, then ModelReplyError.

    ``parsers`` gives one parser per prompt when they differ (e.g. per-room id lists).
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
        except ParseProblem as problem:
            retry = [
                *msgs,
                Message("assistant", reply.text),
                Message(
                    "user",
                    f"I could not read that answer: {problem}. "
                    "Please answer again in exactly the requested format.",
                ),
            ]
        again = lm.generate(retry, max_tokens=max_tokens)
        try:
            out.append((parser(again.text), again))
        except ParseProblem as problem:
            raise ModelReplyError(
                f"{lm.backend} ({lm.model}) answered prompt {pid} twice in a form that cannot "
                f"be read ({problem}); last reply: {again.text[:160]!r}"
            ) from None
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
