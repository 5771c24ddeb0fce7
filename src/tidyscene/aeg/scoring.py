"""Judges: the scorers behind detection, planning and the activity heatmap.

Every judge rates :class:`~tidyscene.judging.JudgeRequest` s on the method's 0-100 scale.

* :class:`LMJudge` asks a language model. ``generate`` is the paper's way: the model writes a
  score and a short analysis, which are parsed. ``likelihood`` reads the model's probabilities
  over the digits ``0``-``9`` (a 0-100 score / 11.1) and takes the expected score: no text
  is generated and the prompt is laid out so the shared prefix (task, calibration, subject)
  comes first and
  the place last, which lets in-process backends keep the prefix in their KV cache across the
  receptacles of one carriable.
* :class:`EmbeddingJudge` is the paper's similarity retrieval: cosine of MiniLM embeddings of
  the subject and place phrases, mapped linearly to 0-100.
* :class:`RandomJudge` is the paper's random baseline, seeded per (subject, place) so the same
  question always gets the same draw whatever the batch order.

Prompting ablations (the paper's study of the scorer prompt): ``calibrated`` (the calibration
points), ``uncalibrated`` (the bare 0-100 question), ``fixed-example`` (calibration plus one fixed
worked example), ``random-example`` (one drawn per subject) and ``self-example`` (the model first
writes its own worked example for the wording, once per judge, then judges with it). ``compact``
is the fast preset's scorer (likelihood mode only): the calibration, the digit answer format and
two short lines (``judge_compact.txt``), categories and rooms only -- no scene ids and no
descriptions -- so the same question in another scene, episode or benchmark method is the same
prompt; requests are asked subject by subject so the shared prefix stays in the KV cache, and it
can rate a room as a whole (``place_category == ROOM_PLACE``, hierarchical retrieval).

In likelihood mode a judge asks each distinct prompt once and remembers the answer.
"""

from __future__ import annotations

import hashlib
import math
import random
from collections.abc import Sequence
from typing import Any

from tidyscene.aeg import replies
from tidyscene.aeg.requests import ROOM_PLACE
from tidyscene.errors import ModelUnavailable
from tidyscene.judging import Judgement, JudgeRequest, Place
from tidyscene.llm.base import LanguageModel, Message
from tidyscene.llm.batch import score_all
from tidyscene.prefs.prompting import digest as prefs_digest
from tidyscene.prefs.prompting import kept_sentence, rules_block
from tidyscene.prompts import templates

MODES = ("generate", "likelihood")
PROMPTINGS = (
    "calibrated",
    "fixed-example",
    "random-example",
    "self-example",
    "uncalibrated",
    "compact",
)
#: The likelihood mode reads the probability of each digit 0-9 as the first token of the
#: reply: one forward pass, and single tokens work on every backend (an OpenAI-compatible server
#: gives first-token logprobs only). "0".."100" would not: "1" starts both 10 and 100. Digit d
#: stands for the score d * 100 / 9 (0 -> 0, 9 -> 100, 4.5 -> 50).
SCORE_CANDIDATES = tuple(str(d) for d in range(10))
SCORE_VALUES = tuple(d * 100.0 / 9.0 for d in range(10))


def _name(cat: str) -> str:
    return cat.replace("_", " ").strip()


def _seed_of(*parts: object) -> int:
    h = hashlib.sha256("|".join(str(p) for p in parts).encode("utf-8")).digest()
    return int.from_bytes(h[:8], "big")


def judge_messages(
    req: JudgeRequest, mode: str = "generate", prompting: str = "calibrated", example: str = ""
) -> tuple[str, list[Message]]:
    """The scorer prompt for one request: ``(prompt_id, messages)``."""
    p = templates.parts()
    w = req.wording
    calibration = (p["uncalibrated"] if prompting == "uncalibrated" else p["calibration"])[w]
    subject_text = req.subject_text if req.subject_text and w != "activity" else ""
    holds = ""
    if req.place_holds:
        holds = " It holds: " + ", ".join(_name(c) for c in req.place_holds) + "."
    area = f" It is in the {req.area_name}." if req.area_name else ""
    kept = (" " + kept_sentence(req.kept_here)) if req.kept_here else ""
    fields = {
        "subject_name": _name(req.subject_category),
        "subject_text": subject_text,
        "place_name": _name(req.place_category),
        "room": _name(req.room_category),
        "place_text": (req.place_text or "") + area + holds + kept,
    }
    if req.rules:  # before the subject, where a worked example would go
        example = rules_block(req.rules) + ("\n" + example if example else "")
    pid, msgs = templates.render(
        "judge",
        task=req.task,
        calibration=calibration,
        example=example,
        subject_block=templates.fill(p["subject"][w], **fields),
        place_block=templates.fill(p["place"][w], **fields),
        answer_format=p["answer"][mode],
    )
    variant = f"{mode}.{prompting}.{w}@{templates.parts_digest()}"
    return f"{pid}/{variant}{_prefs_variant(req)}", msgs


def _prefs_variant(req: JudgeRequest) -> str:
    """The prompt id's mark of the household's preferences (none: no mark, ids as before)."""
    return f"+prefs@{prefs_digest()}" if req.kept_here or req.rules else ""


def compact_messages(req: JudgeRequest) -> tuple[str, list[Message]]:
    """The compact scorer prompt (the fast preset's): ``(prompt_id, messages)``."""
    p = templates.parts()
    c = p["compact"]
    w = req.wording
    fields = {
        "subject_name": req.subject_category if w == "activity" else _name(req.subject_category),
        "place_name": _name(req.place_category),
        "room": _name(req.room_category),
    }
    where = c["room"] if req.place_category == ROOM_PLACE and w != "activity" else c["place"]
    pid, msgs = templates.render(
        "judge_compact",
        task=req.task,
        calibration=p["calibration"][w],
        answer=c["answer"],
        # the rules (if any) go before the subject line, the examples after the place
        subject_line="\n\n".join(
            x for x in (rules_block(req.rules), templates.fill(c["subject"][w], **fields)) if x
        ),
        place_line=" ".join(
            x for x in (templates.fill(where[w], **fields), kept_sentence(req.kept_here)) if x
        ),
    )
    return f"{pid}/likelihood.compact.{w}@{templates.parts_digest()}{_prefs_variant(req)}", msgs


def _example_text(entry: dict[str, Any]) -> str:
    return templates.fill(templates.parts()["example_format"], **entry)


def expected_score(logliks: Sequence[float], values: Sequence[float] = SCORE_VALUES) -> float:
    """Expected value under the softmax of the log-likelihoods (numerically stable)."""
    m = max(logliks)
    ws = [math.exp(x - m) for x in logliks]
    z = sum(ws)
    return float(sum(w * v for w, v in zip(ws, values, strict=True)) / z)


class LMJudge:
    """A language model as the scorer (paper-faithful ``generate`` or ``likelihood``)."""

    def __init__(
        self,
        lm: LanguageModel,
        mode: str = "generate",
        prompting: str = "calibrated",
        *,
        seed: int = 0,
        progress: bool = True,
        desc: str = "scoring",
    ):
        if mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, got {mode!r}")
        if prompting not in PROMPTINGS:
            raise ValueError(f"prompting must be one of {PROMPTINGS}, got {prompting!r}")
        if prompting == "compact" and mode != "likelihood":
            raise ValueError("the compact scorer prompt is read by likelihood (mode='likelihood')")
        if not lm.can_generate:
            raise ModelUnavailable(
                f"--llm {lm.backend} cannot write or score text; it is not a language-model judge"
            )
        if mode == "likelihood" and not lm.supports_scoring:
            raise ModelUnavailable(
                f"--mode likelihood needs token log-probabilities, but the {lm.backend} backend "
                f"({lm.model}) returns none; use --mode generate"
            )
        self.lm = lm
        self.mode = mode
        self.prompting = prompting
        self.seed = seed
        self.progress = progress
        self.desc = desc
        self.name = f"{lm.backend}/{mode}" + ("" if prompting == "calibrated" else f".{prompting}")
        self._self_examples: dict[str, str] = {}
        self._memo: dict[tuple, Judgement] = {}  # likelihood answers by prompt
        #: generate-mode requests whose replies held no readable score (see _rate_generate)
        self.fallbacks = 0

    # -- prompts ---------------------------------------------------------------------------

    def _example(self, req: JudgeRequest) -> str:
        pool = templates.parts()["examples"][req.wording]
        if self.prompting == "fixed-example":
            return _example_text(pool[0])
        if self.prompting == "random-example":
            rng = random.Random(_seed_of(self.seed, req.wording, req.subject_id))
            return _example_text(rng.choice(pool))
        if self.prompting == "self-example":
            return self._self_example(req.wording)
        return ""

    def _self_example(self, wording: str) -> str:
        if wording not in self._self_examples:
            p = templates.parts()
            ask = (
                "Write one worked example of the following rating task, about an object and a "
                "place of your choice, in the form:\n"
                f"{p['example_format']}\n\n{p['calibration'][wording]}"
            )
            msgs = [Message("user", ask)]
            text = replies.generate_text(self.lm, msgs, max_tokens=60)
            lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
            line = lines[0][:300] if lines else ""
            if line and not line.lower().startswith("example"):
                line = "Example: " + line
            self._self_examples[wording] = line or _example_text(p["examples"][wording][0])
        return self._self_examples[wording]

    def messages(self, req: JudgeRequest) -> tuple[str, list[Message]]:
        if self.prompting == "compact":
            return compact_messages(req)
        return judge_messages(req, self.mode, self.prompting, self._example(req))

    # -- rating ----------------------------------------------------------------------------

    def rate(self, requests: list[JudgeRequest]) -> list[Judgement]:
        if not requests:
            return []
        prompts = [self.messages(r) for r in requests]
        if self.mode == "generate":
            return self._rate_generate(requests, prompts)
        order = None
        if self.prompting == "compact":  # subject by subject: the longest shared prefixes
            order = sorted(
                range(len(requests)),
                key=lambda i: (requests[i].wording, requests[i].task, requests[i].subject_category),
            )
        return self._rate_likelihood(prompts, order)

    def _rate_generate(
        self, requests: list[JudgeRequest], prompts: list[tuple[str, list[Message]]]
    ) -> list[Judgement]:
        can_fall_back = self.lm.supports_scoring
        answers = replies.ask_many(
            self.lm,
            [m for _, m in prompts],
            replies.parse_score,
            [pid for pid, _ in prompts],
            max_tokens=64,
            desc=self.desc,
            progress=self.progress,
            fallback=(lambda _text: None) if can_fall_back else None,
        )
        out: list[Judgement | None] = []
        unreadable: list[int] = []
        for i, ((pid, _), (value, reply)) in enumerate(zip(prompts, answers, strict=True)):
            if value is None:
                unreadable.append(i)
                out.append(None)
                continue
            score, analysis = value
            out.append(
                Judgement(
                    score=max(0.0, min(100.0, float(score))),
                    analysis=analysis,
                    prompt_id=pid,
                    cache_key=reply.cache_key if reply else None,
                )
            )
        if unreadable:
            # The model wrote no readable score twice: rather than abort the whole house, read
            # its own probabilities over the score digits for these requests, and say so.
            self.fallbacks += len(unreadable)
            lik = [
                judge_messages(
                    requests[i], "likelihood", self.prompting, self._example(requests[i])
                )
                for i in unreadable
            ]
            for i, j in zip(unreadable, self._rate_likelihood(lik), strict=True):
                j.extra["fallback_from_generate"] = 1.0
                j.analysis = "(no readable score in the reply; likelihood of the score digits)"
                out[i] = j
        return [j for j in out if j is not None]

    def _rate_likelihood(
        self, prompts: list[tuple[str, list[Message]]], order: list[int] | None = None
    ) -> list[Judgement]:
        """Expected digit scores; each distinct prompt is asked once (in ``order``) per judge."""
        keys = [tuple((m.role, m.content, m.images) for m in msgs) for _, msgs in prompts]
        todo: dict[tuple, int] = {}
        for i in order if order is not None else range(len(prompts)):
            if keys[i] not in self._memo and keys[i] not in todo:
                todo[keys[i]] = i
        if todo:
            asked = list(todo.values())
            scored = score_all(
                self.lm,
                [(prompts[i][1], list(SCORE_CANDIDATES)) for i in asked],
                next_token=True,
                desc=self.desc,
                progress=self.progress and len(asked) > 1,
            )
            for i, sc in zip(asked, scored, strict=True):
                values = list(sc.values)
                if len(values) != len(SCORE_CANDIDATES):
                    raise ModelUnavailable(
                        f"{self.lm.backend} returned {len(values)} scores for "
                        f"{len(SCORE_CANDIDATES)} candidates"
                    )
                probs = _softmax(values)
                self._memo[keys[i]] = Judgement(
                    score=expected_score(values),
                    prompt_id=prompts[i][0],
                    cache_key=sc.cache_key or None,
                    extra={c: round(p, 4) for c, p in zip(SCORE_CANDIDATES, probs, strict=True)},
                )
        out = []
        for k in keys:
            j = self._memo[k]
            out.append(Judgement(j.score, j.analysis, j.prompt_id, j.cache_key, dict(j.extra)))
        return out


def _softmax(xs: Sequence[float]) -> list[float]:
    m = max(xs)
    ws = [math.exp(x - m) for x in xs]
    z = sum(ws)
    return [w / z for w in ws]


def subject_phrase(req: JudgeRequest) -> str:
    return _name(req.subject_category)


def place_phrase(req: JudgeRequest) -> str:
    if req.wording == "activity":
        return _name(req.place_category)
    return _place_words(req.room_category, req.place_category)


def _place_words(room: str, receptacle: str) -> str:
    return f"{_name(receptacle)} in the {_name(room)}"


class EmbeddingJudge:
    """Cosine similarity of MiniLM embeddings of short subject / place phrases, as 0-100.

    Short category phrases, not the long affordance paragraphs: long texts share so many
    household words that their cosines bunch together. The linear map puts cosine ``low`` at 0
    and ``high`` at 100 (clipped); the defaults put the detection threshold 50 at cosine 0.35,
    between the typical unrelated (~0.2) and related (~0.5) pairs of MiniLM.
    """

    name = "embedding"

    def __init__(self, low: float = 0.1, high: float = 0.6):
        self.low, self.high = low, high

    def rate(self, requests: list[JudgeRequest]) -> list[Judgement]:
        if not requests:
            return []
        from tidyscene.llm.embeddings import embed

        subj = embed([subject_phrase(r) for r in requests])
        place = embed([place_phrase(r) for r in requests])
        cos = (subj * place).sum(axis=1)
        out = []
        for c in cos:
            s = 100.0 * (float(c) - self.low) / (self.high - self.low)
            out.append(Judgement(score=max(0.0, min(100.0, s)), extra={"cosine": float(c)}))
        return out

    def place_texts(self, places: Sequence[Place]) -> list[str]:
        """The place phrases :meth:`rate` embeds for placement requests at ``places``
        (:class:`~tidyscene.judging.EmbedsPlaces`)."""
        return [_place_words(room, cat) for _, room, cat in places]


class RandomJudge:
    """The random baseline: a uniform 0-100 draw seeded by (seed, wording, subject, place)."""

    def __init__(self, seed: int | str = 0):
        self.seed = int(seed)
        self.name = f"random:{self.seed}"

    def rate(self, requests: list[JudgeRequest]) -> list[Judgement]:
        return [
            Judgement(
                score=random.Random(
                    _seed_of(self.seed, r.wording, r.subject_id, r.place_id)
                ).uniform(0.0, 100.0)
            )
            for r in requests
        ]
