"""The whole method in one call: enhance -> detect -> plan, into a Plan file.

Each stage's model calls are attributed to it in the usage record (``usage.by_stage``), and
wall time per stage is kept in ``plan.usage["wall_seconds"]``: the numbers the cost study and
the ``tidy`` summary print. The ablation switches of the paper live in :class:`Settings`.
"""

from __future__ import annotations

import contextlib
import time
from dataclasses import asdict, dataclass
from typing import Any

from tidyscene.aeg.detect import THRESHOLD, detect
from tidyscene.aeg.enhance import CONTEXTS, enhance
from tidyscene.aeg.judging import Judge
from tidyscene.aeg.plan import RETRIEVALS, plan
from tidyscene.aeg.results import Plan
from tidyscene.aeg.scoring import MODES, PROMPTINGS
from tidyscene.llm.base import LanguageModel, Usage
from tidyscene.scene.model import SceneGraph


@dataclass
class Settings:
    llm: str = "embedded"
    mode: str = "auto"
    context: str = "full"
    prompting: str = "calibrated"
    retrieval: str = "score"
    top_k: int = 3
    threshold: float = THRESHOLD
    task: str = "tidy the house"
    seed: int = 0
    #: the fast mode (tidyscene.aeg.fast): compact likelihood judge, hierarchical retrieval,
    #: lazy enhancement; ``mode`` and ``context`` are then not used
    fast: bool = False

    def check(self) -> None:
        for name, value, allowed in (
            ("mode", self.mode, ("auto", *MODES)),
            ("context", self.context, CONTEXTS),
            ("prompting", self.prompting, PROMPTINGS),
            ("retrieval", self.retrieval, RETRIEVALS),
        ):
            if value not in allowed:
                from tidyscene.errors import InputError

                raise InputError(f"--{name} {value!r}: choose one of {', '.join(allowed)}")
        if self.top_k < 1:
            from tidyscene.errors import InputError

            raise InputError(f"--top-k must be >= 1 (got {self.top_k})")


def stage(name: str):
    """The llm layer's per-stage accounting, or nothing if it is not there."""
    try:
        from tidyscene.llm.cache import stage as llm_stage
    except ImportError:
        return contextlib.nullcontext()
    return llm_stage(name)


def usage_dict(usage: Usage | None, wall: dict[str, float]) -> dict[str, Any]:
    out: dict[str, Any] = usage.as_dict() if usage is not None else {}
    if usage is not None and usage.by_stage:
        out["by_stage"] = {
            k: {kk: (round(vv, 3) if isinstance(vv, float) else vv) for kk, vv in v.items()}
            for k, v in usage.by_stage.items()
        }
    out["wall_seconds"] = {k: round(v, 3) for k, v in wall.items()}
    return out


def tidy(
    scene: SceneGraph,
    lm: LanguageModel,
    judge: Judge,
    settings: Settings | None = None,
    *,
    usage: Usage | None = None,
    progress: bool = True,
) -> Plan:
    """Tidy ``scene``: the Plan with every carriable judged and every misplaced one moved.

    A graph that is already enhanced (an AEG file) is not enhanced again.
    """
    s = settings or Settings()
    s.check()
    if s.fast:
        from tidyscene.aeg.fast import tidy_fast

        return tidy_fast(scene, lm, judge, s, usage=usage, progress=progress)
    wall: dict[str, float] = {}
    t0 = time.perf_counter()
    if scene.is_enhanced or scene.meta.get("aeg"):
        aeg = scene.model_copy(deep=True)
    else:
        with stage("enhance"):
            aeg = enhance(scene, lm, context=s.context, progress=progress)
    wall["enhance"] = time.perf_counter() - t0
    t1 = time.perf_counter()
    with stage("detect"):
        judgements = detect(aeg, judge, s.threshold, task=s.task)
    wall["detect"] = time.perf_counter() - t1
    t2 = time.perf_counter()
    with stage("plan"):
        moves = plan(
            aeg,
            judgements,
            judge,
            lm,
            top_k=s.top_k,
            retrieval=s.retrieval,
            task=s.task,
            progress=progress,
            seed=s.seed,
        )
    wall["plan"] = time.perf_counter() - t2
    wall["total"] = time.perf_counter() - t0
    settings_d = {
        **asdict(s),
        "judge": getattr(judge, "name", type(judge).__name__),
        "writer": f"{lm.backend}:{lm.model}",
    }
    used = usage_dict(usage, wall)
    from tidyscene.aeg.plan import UNREADABLE_DECISION

    undecided = sum(1 for m in moves if m.analysis == UNREADABLE_DECISION)
    if undecided:
        used["unreadable_decisions"] = undecided  # took the top-scored candidate, see plan
    if getattr(judge, "fallbacks", 0):
        used["unreadable_scores"] = judge.fallbacks  # scored by likelihood instead, see LMJudge
    return Plan(aeg=aeg, judgements=judgements, moves=moves, settings=settings_d, usage=used)
