"""A deterministic fake language model for the method's unit tests (pipeline logic only).

It answers each of the method's prompts in the requested format, with contents derived from a
hash of the prompt, so runs are reproducible and every code path (parsing, repair, re-ask,
dropped edges) can be driven. Real-model behaviour is tested with the embedded backend.
"""

from __future__ import annotations

import hashlib
import math
import re
from dataclasses import dataclass, field

from tidyscene.llm.base import LanguageModel, Message, Reply, Scored


def _h(*parts: object) -> int:
    return int(hashlib.sha256("|".join(map(str, parts)).encode()).hexdigest()[:12], 16)


@dataclass
class FakeLM(LanguageModel):
    backend: str = "fake"
    model: str = "fake-1"
    can_generate: bool = True
    supports_images: bool = False
    supports_scoring: bool = True
    #: reply garbage to the first ask of these prompt kinds (to drive the re-ask)
    garble: set[str] = field(default_factory=set)
    #: reply garbage to every ask (first and re-ask) of these prompt kinds
    garble_always: set[str] = field(default_factory=set)
    #: the decision names the candidate by category only ("the shelf"), to drive the repair
    loose_choice: bool = False
    calls: list[str] = field(default_factory=list)

    def _kind(self, text: str) -> str:
        if "worked example" in text:
            return "example"
        if "Rewrite the description" in text:
            return "update"
        if "Which objects of this room" in text:
            return "edges"
        if "An area of a" in text:
            return "area"
        if "Which candidate is the best place" in text:
            return "decide"
        if "Geometry and functionality" in text:
            return "local_carriable"
        if "Geometry and position" in text:
            return "local"
        if "Rate from 0 to 100" in text or "Score:" in text:
            return "judge"
        if "worked example" in text:
            return "example"
        return "other"

    def generate(
        self,
        messages: list[Message],
        *,
        max_tokens: int = 256,
        temperature: float = 0.0,
        stop: list[str] | None = None,
    ) -> Reply:
        first_user = next(m.content for m in messages if m.role == "user")
        kind = self._kind(first_user)
        retry = messages[-1].role == "user" and len([m for m in messages if m.role == "user"]) > 1
        self.calls.append(kind if not retry else kind + ":retry")
        garbled = kind in self.garble_always or (kind in self.garble and not retry)
        text = "hmm?" if garbled else self._answer(kind, first_user)
        return Reply(
            text=text,
            backend=self.backend,
            model=self.model,
            prompt_tokens=len(first_user.split()),
            completion_tokens=len(text.split()),
            cache_key=f"fake-{_h(first_user, retry):x}",
        )

    def _answer(self, kind: str, text: str) -> str:
        if kind == "local":
            return (
                "1. Geometry and position: a box against the wall\n2. Relationship: near "
                "other furniture\n3. Unique usage: holds things\n4. Fine-grained category: "
                "plain piece"
            )
        if kind == "local_carriable":
            return "1. Geometry and functionality: small and handy\n2. Fine-grained category: thing"
        if kind == "area":
            return "1. Name: corner area\n2. Description: where people keep things."
        if kind == "edges":
            ids = re.findall(r"^([A-Za-z0-9_.\-]+): ", text.split("The object we look at")[0], re.M)
            picks = ids[:2]
            lines = [f"{i}: used together" for i in picks] + ["ghost_object_99: imaginary"]
            return "\n".join(lines)
        if kind == "update":
            return "It stands in its area and holds what belongs there."
        if kind == "decide":
            cands = re.findall(r"^\d+\. (\S+) \(the ([^)]+?) in the", text, re.M)
            pick = _h(text) % len(cands)
            cid, name = cands[pick]
            if self.loose_choice:
                return f"Best receptacle: the {name}\nAnalysis: it fits."
            return f"Best receptacle: {pick + 1}. {cid}\nAnalysis: it fits."
        if kind == "judge":
            return f"Score: {_h(text) % 101}\nAnalysis: fake reasoning."
        if kind == "example":
            return "Example: cup on the shelf -> Score: 90. Analysis: cups go on shelves."
        return "ok"

    def score_detailed(self, messages: list[Message], candidates: list[str]) -> Scored:
        self.calls.append("score")
        text = " ".join(m.content for m in messages)
        vals = tuple(-(_h(text, c) % 1000) / 100.0 for c in candidates)
        return Scored(vals, self.backend, self.model)

    def next_token_logprobs_detailed(self, messages: list[Message], options: list[str]) -> Scored:
        vals = self.score(messages, options)
        z = math.log(sum(math.exp(v) for v in vals))
        return Scored(tuple(v - z for v in vals), self.backend, self.model)
