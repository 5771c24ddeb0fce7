"""Parsers for every structured model reply, and the one re-ask that follows a failure.

Models wrap answers in markdown, quotes, bold, chatter and numbering of their own; these
parsers look through that, but they never guess: when a reply does not contain the answer (or
contains two different ones) they raise :class:`ParseError` naming the problem, and
:func:`ask_structured` quotes that problem back to the model once before giving up with a
:class:`~tidyscene.errors.ModelReplyError` naming the prompt. There is no silent default.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Generic, TypeVar

from tidyscene.errors import ModelReplyError

T = TypeVar("T")


class ParseError(ValueError):
    """A reply that does not hold the requested answer; ``problem`` is said back to the model."""

    def __init__(self, problem: str):
        self.problem = problem
        super().__init__(problem)


# ---------------------------------------------------------------------------- normalising
_MARKUP = re.compile(r"[*_`#>~|]+")
_QUOTES = str.maketrans({c: " " for c in "\"'“”‘’«»"})


def clean(text: str) -> str:
    """Text without markdown emphasis, headings, code ticks and quotes; whitespace kept."""
    return _MARKUP.sub(" ", text).translate(_QUOTES)


def norm(text: str) -> str:
    """Lowercase words separated by single spaces (underscores and punctuation are spaces)."""
    return " ".join(re.findall(r"[a-z0-9]+", text.lower().replace("_", " ")))


# ---------------------------------------------------------------------------- score 0-100
_NUM = r"(\d+(?:\.\d+)?)"
_SCORE_LABEL = re.compile(
    r"\b(?:score|rating|suitability|answer)\b\s*(?:\(\s*0\s*-\s*100\s*\)\s*)?[:=]\s*"
    r"(?:about|around|approximately|roughly|~)?\s*" + _NUM + r"(?:\s*(?:/|out\s+of)\s*(100|10)\b)?",
    re.I,
)
_OUT_OF = re.compile(_NUM + r"\s*(?:/|out\s+of)\s*(100|10)\b", re.I)
_PERCENT = re.compile(_NUM + r"\s*%")
_SCORE_WORDS = re.compile(
    r"\b(?:score|rate|rating)\b(?:\s+(?:it|this|is|of|would\s+be|will\s+be|be|at|as|a|an|"
    r"about|around|approximately|roughly|the|final|my))*\s+" + _NUM,
    re.I,
)
_ANY_NUM = re.compile(r"(?<![\w.])" + _NUM + r"(?![\w]|\.\d)")


def parse_score(text: str) -> float:
    """A 0-100 score from a reply such as ``Score: 85/100``, ``**85**``, ``score = 85.``.

    Looks for, in order: a labelled score (``score: 85``), ``85/100`` (``8/10`` counts as 80),
    ``85%``, ``I would rate it 85``, and finally a reply holding exactly one number. Within a
    kind the last occurrence wins (models explain first and answer last).
    """
    t = clean(text)
    for rx in (_SCORE_LABEL, _OUT_OF, _PERCENT, _SCORE_WORDS):
        found = list(rx.finditer(t))
        if found:
            m = found[-1]
            value = float(m.group(1))
            if rx in (_OUT_OF, _SCORE_LABEL) and m.group(2) == "10":
                value *= 10
            return _in_range(value, m.group(0).strip())
    nums = {float(m.group(1)) for m in _ANY_NUM.finditer(t)}
    if not nums:
        raise ParseError("the reply holds no score; answer with a number from 0 to 100")
    if len(nums) > 1:
        shown = ", ".join(f"{n:g}" for n in sorted(nums))
        raise ParseError(
            f"the reply holds several numbers ({shown}) and none is marked as the score; "
            "answer with 'Score: N' (0-100)"
        )
    return _in_range(nums.pop(), text.strip()[:40])


def _in_range(value: float, where: str) -> float:
    if not 0 <= value <= 100:
        raise ParseError(f"score {value:g} ({where!r}) is outside 0-100")
    return value


# ---------------------------------------------------------------------------- numbered fields
_HEADER = re.compile(
    r"^\s*(?:[-*•>]+\s*)?(?:(\d{1,2})\s*[.):]\s*)?"  # bullet, number
    r"([A-Za-z][A-Za-z0-9&/,() '\-]{0,60}?)"  # label
    r"\s*(?::|\s[-–—]+\s|\s[-–—]+$)\s*(.*)$"  # separator, value
)
_BARE = re.compile(
    r"^\s*(?:[-*•>]+\s*)?(?:\d{1,2}\s*[.)]\s*)?([A-Za-z][A-Za-z0-9&/,() '\-]{0,60}?)\s*$"
)
_NUMBERED_ONLY = re.compile(r"^\s*(?:[-*•>]+\s*)?(\d{1,2})\s*[.)]\s+(.*)$")


def _label_matches(label: str, name: str) -> float:
    a, b = norm(label), norm(name)
    if not a or not b:
        return 0.0
    if a == b:
        return 1.0
    if min(len(a), len(b)) >= 4 and (a.startswith(b) or b.startswith(a)):
        return 0.9
    wa, wb = set(a.split()), set(b.split())
    overlap = len(wa & wb) / len(wa | wb)
    return max(overlap, difflib.SequenceMatcher(None, a, b).ratio() - 0.1)


def parse_fields(text: str, fields: Sequence[str]) -> dict[str, str]:
    """Fields of a reply such as ``1. Geometry: ...`` / ``**Unique usage** - ...``.

    A line starts a field when its label matches a field name (case, markdown and small
    misspellings ignored) or, without a label, when its number is the next field's number.
    Following lines belong to the field until the next one starts. Every field must be present
    and non-empty.
    """
    lines = clean(text).splitlines()
    got: dict[str, list[str]] = {}
    current: str | None = None
    for line in lines:
        start = _field_start(line, fields, got)
        if start is not None:
            current, value = start
            got.setdefault(current, [])
            if value.strip():
                got[current].append(value.strip())
        elif current is not None and line.strip():
            got[current].append(line.strip())
    missing = [f for f in fields if not " ".join(got.get(f, [])).strip()]
    if missing:
        numbered = "; ".join(f"{i}. {f}: ..." for i, f in enumerate(fields, 1))
        raise ParseError(
            f"missing field(s): {', '.join(missing)}; answer with one line per field: {numbered}"
        )
    return {f: " ".join(got[f]).strip() for f in fields}


def _field_start(
    line: str, fields: Sequence[str], got: dict[str, list[str]]
) -> tuple[str, str] | None:
    m = _HEADER.match(line)
    if m:
        number, label, value = m.group(1), m.group(2), m.group(3)
        best = max(fields, key=lambda f: _label_matches(label, f))
        if _label_matches(label, best) >= 0.6:
            return best, value
        if number and 1 <= int(number) <= len(fields) and fields[int(number) - 1] not in got:
            # "2. Relationships to others: ..." with a label reworded beyond recognition
            return fields[int(number) - 1], value if len(label.split()) <= 5 else line
    m = _BARE.match(line)  # a heading line ("### Unique usage") with the value below
    if m:
        best = max(fields, key=lambda f: _label_matches(m.group(1), f))
        # not a field already filled: "4. rela" is the fourth field's value, not a second
        # "Relationships" heading (found by the property test below)
        if _label_matches(m.group(1), best) >= 0.9 and best not in got:
            return best, ""
    m = _NUMBERED_ONLY.match(line)
    if m:
        i = int(m.group(1))
        if 1 <= i <= len(fields) and fields[i - 1] not in got and len(got) == i - 1:
            return fields[i - 1], m.group(2)
    return None


# ---------------------------------------------------------------------------- best receptacle
_CHOICE_LABEL = re.compile(
    r"\b(?:best\s+receptacle|best\s+place|best\s+choice|receptacle|answer|choice|final\s+answer|"
    r"target|placement|destination|selected|pick)\b\s*(?:is)?\s*[:=]\s*(.+)",
    re.I,
)


def _mentions(text: str, names: Sequence[str]) -> list[tuple[int, int]]:
    """(position, index) of each candidate named in ``text``; longer names win over parts."""
    t = f" {norm(text)} "
    spans: list[tuple[int, int, int]] = []  # start, end, index
    for i, name in enumerate(names):
        n = norm(name)
        if not n:
            continue
        for m in re.finditer(rf"(?<= ){re.escape(n)}(?= )", t):
            spans.append((m.start(), m.end(), i))
        # plural or singular of the last word ("shelves" / "shelf" is left to fuzzy matching)
        for alt in (n + "s", n + "es", n[:-1] if n.endswith("s") else None):
            if alt:
                for m in re.finditer(rf"(?<= ){re.escape(alt)}(?= )", t):
                    spans.append((m.start(), m.end(), i))
    spans.sort(key=lambda s: (s[0], -(s[1] - s[0])))
    kept: list[tuple[int, int, int]] = []
    for s in spans:
        if any(s[0] < k[1] and k[0] < s[1] for k in kept):
            continue  # inside a longer name already kept ("table" in "coffee table")
        kept.append(s)
    return [(s[0], s[2]) for s in kept]


def _fuzzy(text: str, names: Sequence[str]) -> list[int]:
    words = norm(text).split()
    hits: set[int] = set()
    for i, name in enumerate(names):
        n = norm(name)
        k = max(1, len(n.split()))
        grams = {" ".join(words[j : j + k]) for j in range(max(1, len(words) - k + 1))}
        if any(difflib.SequenceMatcher(None, g, n).ratio() >= 0.84 for g in grams if g):
            hits.add(i)
    return sorted(hits)


def parse_choice(text: str, candidates: Sequence[str]) -> int:
    """Index of the candidate a reply picks, by name (fuzzy) or by its 1-based number.

    A labelled answer (``Best receptacle: 2. kitchen counter``) decides; otherwise the reply must
    name exactly one candidate.
    """
    if not candidates:
        raise ParseError("there were no candidates to choose from")
    t = clean(text)
    labelled = [m.group(1) for m in _CHOICE_LABEL.finditer(t)]
    segments = [labelled[-1]] if labelled else []
    segments.append(t)
    for k, seg in enumerate(segments):
        is_label = labelled and k == 0
        mentioned = list(dict.fromkeys(i for _, i in _mentions(seg, candidates)))
        if len(mentioned) == 1 or (is_label and mentioned):
            return mentioned[0]
        if len(mentioned) > 1:
            names = ", ".join(candidates[i] for i in mentioned)
            raise ParseError(
                f"the reply names several candidates ({names}); name the single best one "
                "as 'Best receptacle: NAME'"
            )
        num = re.match(r"\s*(?:option|candidate|number|no\.?|#)?\s*\(?(\d{1,3})\b", seg, re.I)
        if num is None and not is_label:
            nums = set(re.findall(r"(?<![\w.])(\d{1,3})(?![\w]|\.\d)", seg))
            num = re.match(r"(\d+)", nums.pop()) if len(nums) == 1 else None
        if num is not None and 1 <= int(num.group(1)) <= len(candidates):
            return int(num.group(1)) - 1
        fuzzy = _fuzzy(seg, candidates)
        if len(fuzzy) == 1:
            return fuzzy[0]
    listed = "; ".join(f"{i}. {c}" for i, c in enumerate(candidates, 1))
    raise ParseError(f"the reply names none of the candidates ({listed})")


# ---------------------------------------------------------------------------- related objects
@dataclass(frozen=True)
class Related:
    index: int  # into the allowed names
    name: str
    relation: str


_NONE = re.compile(r"^\s*(?:none|no\s+(?:related\s+)?objects?|nothing|n/?a)\b", re.I)
_ITEM = re.compile(r"^\s*(?:[-*•]+|\d{1,2}\s*[.)])\s*(.+)$")
_SPLIT = re.compile(r"\s*(?::|\s[-–—]+\s|\(|;)\s*")


def parse_related(text: str, allowed: Sequence[str]) -> list[Related]:
    """Functionally related objects with a short relation text, e.g. ``- kettle: boils water``.

    Only objects in ``allowed`` count (the room's objects); lines naming others are dropped,
    because the method adds edges only to objects that exist. A reply of ``None`` is an empty
    list; a reply naming none of the allowed objects is an error.
    """
    t = clean(text)
    if _NONE.match(t.strip()):
        return []
    items = [m.group(1) for line in t.splitlines() if (m := _ITEM.match(line))]
    if not items:
        items = [line for line in t.splitlines() if line.strip()]
    out: list[Related] = []
    seen: set[int] = set()
    for item in items:
        parts = _SPLIT.split(item, maxsplit=1)
        head = parts[0]
        relation = parts[1].rstrip(") .").strip() if len(parts) > 1 else ""
        found = _mentions(head, allowed)
        if not found:
            fz = _fuzzy(head, allowed)
            found = [(0, fz[0])] if len(fz) == 1 else []
        if not found:
            continue
        idx = found[0][1]
        if idx in seen:
            continue
        seen.add(idx)
        out.append(Related(idx, allowed[idx], relation or head.strip()))
    if not out:
        raise ParseError(
            "the reply names none of the room's objects; list related ones as "
            "'- OBJECT: relation', choosing only from the given objects, or answer 'None'"
        )
    return out


# ---------------------------------------------------------------------------- asking
@dataclass
class Structured(Generic[T]):
    value: T
    reply: object  # the tidyscene.llm.Reply the value was read from
    attempts: list = field(default_factory=list)  # every Reply, first to last


def ask_structured(
    lm,
    messages: list,
    parser: Callable[[str], T],
    prompt_id: str,
    *,
    max_tokens: int = 256,
    temperature: float = 0.0,
    stop: list[str] | None = None,
) -> Structured[T]:
    """Generate, parse; on a ParseError re-ask once quoting the problem; then fail loudly.

    The re-ask shows the model its own reply and the problem, which fixes most format slips of
    small models. A second failure raises ModelReplyError naming ``prompt_id``.
    """
    from tidyscene.llm.base import Message

    reply = lm.generate(messages, max_tokens=max_tokens, temperature=temperature, stop=stop)
    try:
        return Structured(parser(reply.text), reply, [reply])
    except ParseError as e:
        first_problem = e.problem
    retry = [
        *messages,
        Message("assistant", reply.text),
        Message(
            "user",
            f"I could not read your answer: {first_problem}. "
            "Answer again, exactly in the requested format.",
        ),
    ]
    again = lm.generate(retry, max_tokens=max_tokens, temperature=temperature, stop=stop)
    try:
        return Structured(parser(again.text), again, [reply, again])
    except ParseError as e:
        snippet = " ".join(again.text.split())[:80]
        raise ModelReplyError(
            f"prompt {prompt_id!r}: {getattr(lm, 'backend', '?')}/{getattr(lm, 'model', '?')} "
            f"replied twice in a form that cannot be read ({e.problem}); last reply: {snippet!r}"
        ) from None
