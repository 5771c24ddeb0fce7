"""The whole method in one call, :func:`tidy`: enhance -> detect -> plan, into a Plan file.

This is the only function that chains the stages: ``tidyscene tidy`` / ``plan``, the fast
preset, ``make demo`` and the "ours" method of every benchmark run it. What differs between
them is data: the :class:`~tidyscene.aeg.settings.Settings` (a preset, e.g.
``Settings.fast()``) and the profile (which model writes, which judge scores).

Each stage's model calls are attributed to it in the usage record (``usage.by_stage``), and
wall time per stage is kept in ``plan.usage["wall_seconds"]``: the numbers the cost study and
the ``tidy`` summary print.

Example::

    from tidyscene.aeg.pipeline import tidy
    from tidyscene.aeg.profiles import resolve_profile
    from tidyscene.aeg.settings import configure

    choice, settings = configure("fast")          # or configure("full", context="vanilla")
    plan = tidy(scene, resolve_profile("embedded", choice=choice), settings)
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import replace
from typing import Any

from tidyscene.aeg.detect import detect as find_misplaced
from tidyscene.aeg.enhance import enhance
from tidyscene.aeg.explain import explain_plan
from tidyscene.aeg.plan import plan, rates_rooms, retrieval_judge
from tidyscene.aeg.profiles import Models, Profile, unpack
from tidyscene.aeg.progress import stage_progress
from tidyscene.aeg.results import Misplacement, Plan
from tidyscene.aeg.safety import reports_parts, unflagged
from tidyscene.aeg.scoring import LMJudge
from tidyscene.aeg.settings import Settings
from tidyscene.errors import InputError
from tidyscene.judging import Judge
from tidyscene.llm.base import LanguageModel, Usage
from tidyscene.llm.cache import stage
from tidyscene.prefs.judge import with_preferences
from tidyscene.scene.model import SceneGraph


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
    models: Models,
    settings: Settings | None = None,
    *,
    objects: Sequence[str] | None = None,
    detect: bool = True,
    usage: Usage | None = None,
    progress: bool = True,
    explain: bool = True,
) -> Plan:
    """Tidy ``scene``: the Plan with every carriable judged and every misplaced one moved.

    ``models`` is a :class:`~tidyscene.aeg.profiles.Profile` or an ``(lm, judge)`` pair: the
    writer (affordances, decisions) and the scorer (detection, retrieval).

    ``objects`` plans exactly these carriables (from where they stand) instead of the detected
    ones: a benchmark's own truth, so methods are ranked on the same objects. Detection still
    judges every carriable, unless ``detect=False`` (no judgements: a benchmark that measures
    placement only). Objects the judge could not score (ModelReplyError) are then skipped and
    listed in ``plan.usage["failed_objects"]`` instead of stopping the run.

    A graph that is already enhanced (an AEG file) is not enhanced again.

    ``explain=False`` skips the explain stage (no text is checked or grounded, and
    ``usage["texts"]`` is absent): for plans no person reads -- the drafts the question loop
    of :mod:`tidyscene.ask` plans between answers, and benchmarks that score moves only.
    """
    lm, judge = unpack(models)
    s = settings or Settings()
    s.check()
    if s.retrieval == "hierarchical" and not rates_rooms(judge):
        raise InputError(
            "--retrieval hierarchical rates rooms, which only the compact likelihood judge does "
            f"(--fast or --mode likelihood --prompting compact); the judge is {judge.name}"
        )
    if objects is None and not detect:
        raise ValueError("detect=False plans nothing unless objects are given")
    wall: dict[str, float] = {}
    t0 = time.perf_counter()
    enhanced = scene.is_enhanced or bool(scene.meta.get("aeg"))
    steps = [name for name, on in (("enhance", not enhanced), ("detect", detect), ("plan", True),
                                   ("verify", s.safety is not None and objects is None),
                                   ("explain", explain)) if on]

    def announce(name: str, estimate: str = ""):
        return stage_progress(steps.index(name) + 1, len(steps), name, estimate,
                              enabled=progress)

    if enhanced:
        aeg = scene.deep_copy()
    else:
        with announce("enhance", _enhance_estimate(scene, lm, s.context)), stage("enhance"):
            aeg = enhance(scene, lm, context=s.context, progress=progress)
    wall["enhance"] = time.perf_counter() - t0
    t1 = time.perf_counter()
    # unchanged when the scene has no preferences
    judge = with_preferences(judge, aeg, language_model=isinstance(judge, LMJudge))
    judgements: list[Misplacement] = []
    if detect:
        with announce("detect", f"{len(aeg.carriables)} carriables, judge {judge.name}"), \
                stage("detect"):
            judgements = find_misplaced(aeg, judge, s.threshold, task=s.task)
    wall["detect"] = time.perf_counter() - t1
    to_plan: Sequence[Misplacement] = judgements
    if objects is not None:
        to_plan = [
            Misplacement(object=o, receptacle=aeg.support_of(o), score=0.0, misplaced=True)
            for o in sorted(dict.fromkeys(objects))
        ]
    # safe moves judge the detected objects; a benchmark's own objects are all ranked
    rules = s.safety if objects is None else None
    moves, unsure, failed = _plan_and_verify(aeg, to_plan, (lm, judge), replace(s, safety=rules),
                                             announce, wall, progress=progress,
                                             skip_failed=objects is not None)
    p = Plan(aeg=aeg, judgements=judgements, moves=moves, unsure=unsure,
             settings=recorded(s, lm, judge, models))
    used = _usage(usage, wall, moves, judge, failed)  # before explain grounds the markers
    if rules is not None and rules.second != "off":
        used["second_opinion"] = (
            "applied" if reports_parts(retrieval_judge(s.retrieval, judge, s.seed))
            else f"not applied: the judge ({judge.name}) reports no parts")
    texts = None
    if explain:
        t4 = time.perf_counter()
        with announce("explain", "check every text shown; ground the ones that fail"):
            texts = explain_plan(p, judge, task=s.task, decision_margin=s.decision_margin)
        wall["explain"] = time.perf_counter() - t4
    wall["total"] = time.perf_counter() - t0
    used["wall_seconds"] = {k: round(v, 3) for k, v in wall.items()}
    p.usage = used
    if texts is not None:
        p.usage["texts"] = texts
    if unsure:
        p.usage["unsure"] = len(unsure)
    return p


def _plan_and_verify(aeg: SceneGraph, to_plan: Sequence[Misplacement], models, s: Settings,
                     announce, wall: dict[str, float], *, progress: bool, skip_failed: bool):
    """The plan stage, then (with safe moves) the verify stage: ``detect`` on the applied plan,
    a move whose object the run would flag at its target becomes unsure. Returns the moves,
    the unsure objects and the failed ones; ``wall`` gets each stage's seconds."""
    lm, judge = models
    t2 = time.perf_counter()
    flagged = sum(1 for m in to_plan if m.misplaced)
    with announce("plan", f"{flagged} objects x {len(aeg.receptacles)} receptacles, "
                          f"{_decide_estimate(lm, s)}"), stage("plan"):
        planned = plan(aeg, to_plan, models, s, progress=progress, skip_failed=skip_failed)
    moves, unsure, failed = planned.moves, planned.unsure, planned.failed
    wall["plan"] = time.perf_counter() - t2
    if s.safety is not None:
        t3 = time.perf_counter()
        with announce("verify", f"detect on the applied plan ({len(moves)} moves)"), \
                stage("detect"):
            moves, dropped = unflagged(aeg, moves, judge, s.threshold, s.task)
        unsure += dropped
        wall["verify"] = time.perf_counter() - t3
    return moves, unsure, failed


def _enhance_estimate(scene: SceneGraph, lm: LanguageModel, context: str) -> str:
    """What the enhance stage is about to do, in model calls (first attempts; a re-ask of an
    unreadable reply adds one)."""
    if not lm.can_generate:
        return "template affordances, no model calls"
    n = len(scene.objects)
    if context == "lazy":
        return "lazy: only the nodes the decisions read, after retrieval"
    if context == "vanilla":
        return "templated sentences, no model calls"
    if context != "full":
        return f"about {n} model calls (one local analysis per node)"
    others = sum(1 for o in scene.objects if o.type != "carriable")
    return (f"about {n + 2 * others} model calls plus one per area (local analysis of {n} "
            f"nodes, semantic edges and an update for {others})")


def _decide_estimate(lm: LanguageModel, s: Settings) -> str:
    if not lm.can_generate:
        return "the judge decides (no writer)"
    margin = ("any of the top k" if s.decision_margin is None
              else f"candidates within {s.decision_margin:g} points of the best")
    return f"up to one writer call per object ({margin})"


def recorded(s: Settings, lm: LanguageModel, judge: Judge, models: Models) -> dict[str, Any]:
    """What a plan says about how it was made: only settings that ran."""
    out: dict[str, Any] = {}
    if isinstance(models, Profile):
        out["llm"] = models.spec
    out.update(s.record())
    if isinstance(judge, LMJudge):
        out["mode"] = judge.mode
        out["prompting"] = judge.prompting
    out["judge"] = judge.name
    out["writer"] = f"{lm.backend}:{lm.model}"
    return out


def _usage(usage, wall, moves, judge, failed) -> dict[str, Any]:
    used = usage_dict(usage, wall)
    undecided = sum(1 for m in moves if m.decided_by == "fallback")
    if undecided:
        used["unreadable_decisions"] = undecided  # took the top-scored candidate, see plan
    if isinstance(judge, LMJudge) and judge.fallbacks:
        used["unreadable_scores"] = judge.fallbacks  # scored by likelihood instead, see LMJudge
    if failed:
        used["failed_objects"] = failed
    return used
