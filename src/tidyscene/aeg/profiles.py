"""``--llm`` profiles: which language model writes, and which judge scores.

Syntax (on top of :mod:`tidyscene.llm.spec`, whose table of kinds says which are judges only)::

    SPEC            one backend does everything it can
                      embedded | openai:MODEL | llamacpp:PATH.gguf -> the model writes the
                      affordances, scores (LMJudge, --mode generate|likelihood) and decides;
                      embedding | random[:SEED] -> no text model: template affordances, the
                      similarity / random judge scores, the top-scored receptacle is chosen;
                      prior[:PATH] -> the learned placement prior scores, no text model.
    JUDGE+WRITER    two parts: the first scores (detection and retrieval), the second is
                      the language model that writes the affordances and makes the decision
                      among the top-k; e.g. prior+embedded, embedding+openai:gpt-4o-mini.

The default ``--mode auto`` picks, per spec, the judge that won on the benchmarks: for the
offline ``embedded`` spec that is the learned prior scoring with SmolLM2 writing and deciding
(``prior+embedded``; SmolLM2-135M as a scorer ranked receptacles at or below random on Housekeep,
see the README's results); for every other spec it is the preset's mode for a language-model
judge (``generate``, the paper's, or ``likelihood`` under the fast preset). An explicit
``--mode generate|likelihood`` always makes the language model the judge.

Keeping the split here (not in the backends) lets any judge be paired with any writer without
the pipeline knowing which it has.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from tidyscene.aeg.scoring import LMJudge
from tidyscene.aeg.settings import JudgeChoice, configure
from tidyscene.errors import InputError, ModelUnavailable
from tidyscene.judging import Judge
from tidyscene.llm.base import LanguageModel, Message, Reply, Scored
from tidyscene.llm.spec import BACKENDS, Spec, parse_spec, short_name, split_combination

#: The profile ``tidy`` (and ``detect``, ``plan``, ``heatmap``) use without ``--llm``: the
#: learned prior judges and decides, no language model writes. Chosen by measurement: it
#: ranks best on Housekeep (README), SmolLM2 as the writer choosing among the prior's top
#: candidates was right less often than the prior's own best (train houses, docs/history.md) and
#: took ~25 s per decision, and the full SmolLM2 enhancement took ~25 minutes per house. A
#: language model is one flag away: ``--llm embedded`` (the prior judges, SmolLM2 writes the
#: full AEG and decides near-ties), ``--llm embedded --mode generate`` (SmolLM2 does all).
DEFAULT_LLM = "prior"
#: What ``--llm embedded --mode auto`` (the default) runs; chosen by measurement (README).
EMBEDDED_DEFAULT = "prior+embedded"


def effective(spec: str, mode: str, auto_mode: str = "generate") -> tuple[str, str]:
    """Resolve ``--mode auto``: the measured default profile for ``embedded``, else
    ``auto_mode`` (the preset's mode for a language-model judge)."""
    if mode != "auto":
        return spec, mode
    return (EMBEDDED_DEFAULT if spec.strip() == "embedded" else spec), auto_mode


class NoTextModel(LanguageModel):
    """The writer of a profile without a language model: it cannot generate or score."""

    can_generate = False
    supports_images = False
    supports_scoring = False

    def __init__(self, backend: str, model: str = "-"):
        self.backend = backend
        self.model = model

    def generate(self, messages: list[Message], **_: Any) -> Reply:
        raise ModelUnavailable(
            f"--llm {self.backend} has no text model; add one, e.g. {self.backend}+embedded"
        )

    def score_detailed(self, messages: list[Message], candidates: list[str]) -> Scored:
        raise ModelUnavailable(f"--llm {self.backend} has no text model to score with")


@dataclass
class Profile:
    """What a run's models are: ``tidy(scene, profile, settings)`` takes one."""

    spec: str
    lm: LanguageModel  # the writer (affordances, decisions)
    judge: Judge  # the scorer (detection, retrieval, heatmap)


#: a run's models: a Profile, or an ``(lm, judge)`` pair (the writer and the scorer)
Models = Profile | tuple[LanguageModel, Judge]


def unpack(models: Models) -> tuple[LanguageModel, Judge]:
    """``(lm, judge)`` of ``models``."""
    return (models.lm, models.judge) if isinstance(models, Profile) else models


def make_judge(
    spec: str,
    lm: LanguageModel | None,
    mode: str = "generate",
    prompting: str = "calibrated",
    *,
    progress: bool = True,
) -> Judge:
    """The judge a single spec names: a judge-only kind of the backend table is built from
    its row; a language-model spec makes ``lm`` (already resolved) the judge."""
    s = parse_spec(spec)
    if s.backend.judge_only:
        return s.backend.build(s.arg)
    if lm is None:
        raise ValueError(f"spec {spec!r} needs a language model")
    return LMJudge(lm, mode=mode, prompting=prompting, progress=progress)


def resolve_profile(
    spec: str,
    *,
    preset: str = "full",
    mode: str | None = None,
    prompting: str | None = None,
    choice: JudgeChoice | None = None,
    base_url: str | None = None,
    concurrency: int = 4,
    cache: bool = True,
    usage: Any = None,
    progress: bool = True,
) -> Profile:
    """The writer and the judge ``spec`` names.

    A language-model judge scores as ``preset`` says with ``mode``/``prompting`` (see
    :func:`tidyscene.aeg.settings.configure`), or as an already made ``choice`` says.
    """
    from tidyscene.llm import resolve

    if choice is None:
        choice, _ = configure(preset, mode=mode, prompting=prompting)
    elif mode is not None or prompting is not None:
        raise TypeError("give choice or mode/prompting, not both")
    spec, mode = effective(spec, choice.mode, choice.auto_mode)
    prompting = choice.prompting
    parts = split_combination(spec)
    if len(parts) > 2:
        raise InputError(f"--llm {spec!r}: at most two parts, JUDGE+WRITER")

    def writer(part: Spec) -> LanguageModel:
        if part.backend.judge_only:
            return NoTextModel(part.kind)
        return resolve(
            str(part), base_url=base_url, concurrency=concurrency, cache=cache, usage=usage
        )

    if len(parts) == 1:
        lm = writer(parts[0])
        judge = make_judge(str(parts[0]), lm, mode, prompting, progress=progress)
        return Profile(spec, lm, judge)
    jpart, wpart = parts
    if wpart.backend.judge_only:
        models = ", ".join(short_name(b) for b in BACKENDS.values() if not b.judge_only)
        raise InputError(
            f"--llm {spec!r}: the part after '+' must be a language model "
            f"({models}), not {wpart.kind}"
        )
    lm = writer(wpart)
    jlm = None if jpart.backend.judge_only else writer(jpart)
    judge = make_judge(str(jpart), jlm, mode, prompting, progress=progress)
    return Profile(spec, lm, judge)
