"""The default ``tidy`` checked: on the held-out val houses against each episode's truth
(:func:`val`), as a person runs it (:func:`wall`), and whether its writer earns its place
(:func:`writer`). Every plan is made by :func:`tidyscene.aeg.pipeline.tidy`, the composition
the CLI runs, with the settings and the profile the CLI would use.
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

from tidyscene.bench.episodes import EPISODES_DIR, sample
from tidyscene.trust.tables import houses


def _episode(path: Path, episode: int):
    """The scene ``graph import housekeep`` writes for the episode, and its truth."""
    from tidyscene.scene.hierarchy import build_areas
    from tidyscene.scene.importers.housekeep import import_episode

    g, truth = import_episode(path, episode)
    return build_areas(g), truth


# ---------------------------------------------------------------------------- writer
def writer(per_house: int, llm: str, out: Path | None) -> dict:
    """Train houses: for every move ``tidy`` (the fast preset: the writer decides, lazily
    analysed nodes) gives the writer -- two or more safe candidates, the top 3, no decision
    margin -- does the writer pick a correct receptacle more often than the judge's best
    (the first candidate)? One JSON line per decision in ``out``."""
    from tidyscene.aeg.pipeline import tidy
    from tidyscene.aeg.plan import UNREADABLE_DECISION
    from tidyscene.aeg.profiles import resolve_profile
    from tidyscene.aeg.settings import configure

    choice, s = configure("fast")
    s = replace(s, top_k=3, decision_margin=None)  # the writer sees every safe candidate
    prof = resolve_profile(llm, choice=choice, progress=False)
    rows, plan_seconds = [], []
    for h in houses("train"):
        for e in sample(h, per_house, seed=1):
            g, truth = _episode(h, e)
            by = truth.by_object()
            p = tidy(g, prof, s, progress=False, explain=False)
            plan_seconds.append(p.usage["wall_seconds"]["plan"])
            for m in p.moves:
                cands = [c.receptacle for c in m.candidates]
                if len(cands) < 2:
                    continue
                sc = {c.receptacle: c.score for c in m.candidates}
                row = {"house": h.name, "episode": e, "object": m.object, "judge": cands[0],
                       "writer": m.to, "analysis": m.analysis,
                       "unreadable": m.analysis == UNREADABLE_DECISION,
                       "within": {k: round(sc[cands[0]] - sc[k], 2) for k in cands},
                       "correct": list(by[m.object].correct)}
                rows.append(row)
                if out is not None:
                    with out.open("a") as f:
                        f.write(json.dumps(row) + "\n")
    return {
        "llm": llm, "decisions": len(rows),
        "judge_correct": sum(r["judge"] in r["correct"] for r in rows),
        "writer_correct": sum(r["writer"] in r["correct"] for r in rows),
        "unreadable": sum(r["unreadable"] for r in rows),
        "median_plan_seconds": statistics.median(plan_seconds) if plan_seconds else None,
    }


# ---------------------------------------------------------------------------- wall
def wall(runs: int, llm: str | None, fast: bool, house: str, out_dir: Path) -> dict:
    """The default ``tidy`` as a person runs it: ``graph import housekeep`` of a val episode
    (not timed), then ``tidyscene tidy SCENE -o PLAN --json --no-cache`` in a fresh process
    (timed: model loading included), ``runs`` seeded episodes; median wall time, and the
    plan's model calls and tokens (the reply cache is off, so every call is paid)."""
    import subprocess

    path = EPISODES_DIR / house
    exe = [sys.executable, "-m", "tidyscene"]
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = []
    for e in sample(path, runs, seed=2):
        scene, plan = out_dir / f"{path.stem}_{e}.json", out_dir / f"{path.stem}_{e}_plan.json"
        subprocess.run([*exe, "graph", "import", "housekeep", str(path), "--episode", str(e),
                        "-o", str(scene)], check=True, capture_output=True)
        cmd = [*exe, "tidy", str(scene), "-o", str(plan), "--json", "--no-cache"]
        cmd += ["--llm", llm] if llm else []
        cmd += ["--fast"] if fast else []
        t0 = time.perf_counter()
        done = subprocess.run(cmd, check=True, capture_output=True, text=True)
        seconds = time.perf_counter() - t0
        res = json.loads(done.stdout)
        u = res["usage"]
        rows.append({"episode": e, "seconds": round(seconds, 2),
                     "calls": u.get("calls", 0), "prompt_tokens": u.get("prompt_tokens", 0),
                     "generated_tokens": u.get("generated_tokens", 0),
                     "moves": len(res["moves"]), "unsure": len(res["unsure"]),
                     "stages": u.get("wall_seconds", {})})
        print(json.dumps(rows[-1]), file=sys.stderr)

    def med(k: str) -> float:
        return statistics.median(r[k] for r in rows)

    return {"house": house, "llm": llm or "default", "fast": fast, "runs": len(rows),
            "median_seconds": med("seconds"), "max_seconds": max(r["seconds"] for r in rows),
            "median_calls": med("calls"), "median_prompt_tokens": med("prompt_tokens"),
            "median_generated_tokens": med("generated_tokens"), "rows": rows}


# ---------------------------------------------------------------------------- val
def analysis_problems(plan) -> list[str]:
    """Moves whose analysis does not name the object's and the target's category, or names an
    id absent from the scene."""
    from tidyscene.aeg.explain import named_ids, names

    idx = plan.aeg.index()
    bad = []
    for m in plan.moves:
        a = m.analysis or ""
        ghosts = [i for i in named_ids(a) if i not in idx]
        if not (names(a, idx[m.object].category) and names(a, idx[m.to].category)) or ghosts:
            bad.append(m.object)
    return bad


def flagged_after_apply(plan, judge, threshold: float) -> list[str]:
    """Moved objects that ``detect`` flags on the applied plan."""
    from tidyscene.aeg.apply import apply_plan
    from tidyscene.aeg.detect import detect

    moved = {m.object for m in plan.moves}
    return [j.object for j in detect(apply_plan(plan), judge, threshold)
            if j.misplaced and j.object in moved]


def val(per_house: int, llm: str | None, safe: bool, rule: dict | None = None) -> dict:
    """The default ``tidy`` (library call, default settings and profile) on ``per_house``
    seeded episodes of each val house, each plan scored by
    :func:`tidyscene.bench.plan_score.score_plan`: the aggregate, the analysis checks
    (:func:`analysis_problems`), ``detect`` on the applied plan, and wall time, calls and
    tokens (medians). ``rule``: Settings fields of the safe-move rules to plan with
    (:func:`tidyscene.trust.select.rule_settings`; default: the shipped settings);
    ``safe=False``: the paper's planner (every flagged object moves)."""
    from tidyscene.aeg.pipeline import tidy
    from tidyscene.aeg.profiles import DEFAULT_LLM, resolve_profile
    from tidyscene.aeg.settings import DEFAULT_PRESET, configure
    from tidyscene.bench.plan_score import aggregate, score_plan
    from tidyscene.llm.base import Usage

    llm = llm or DEFAULT_LLM
    choice, settings = configure(DEFAULT_PRESET)
    if rule is not None:
        settings = replace(settings, **rule)
    if not safe:
        settings = replace(settings, safety=None, decision_margin=None)
    usage = Usage()
    t0 = time.perf_counter()
    prof = resolve_profile(llm, choice=choice, usage=usage, progress=False)
    load = time.perf_counter() - t0
    got: dict[str, list[Any]] = {k: [] for k in ("scores", "walls", "calls", "prompt", "gen")}
    bad, flagged, quotes = [], [], []
    for h in houses("val"):
        for e in sample(h, per_house):
            g, truth = _episode(h, e)
            before = usage.as_dict()
            t1 = time.perf_counter()
            plan = tidy(g, prof, settings, usage=usage, progress=False)
            got["walls"].append(time.perf_counter() - t1)
            after = usage.as_dict()
            got["calls"].append(after["calls"] - before["calls"])
            got["prompt"].append(after["prompt_tokens"] - before["prompt_tokens"])
            got["gen"].append(after["generated_tokens"] - before["generated_tokens"])
            got["scores"].append(score_plan(plan, truth))
            bad += analysis_problems(plan)
            flagged += flagged_after_apply(plan, prof.judge, settings.threshold)
            quotes += [(h.name, e, m.object, m.analysis) for m in plan.moves]
        print(f"{h.name}: {len(got['scores'])} plans ({time.perf_counter() - t0:.0f} s)",
              file=sys.stderr)
    return {
        "llm": llm,
        "judge": prof.judge.name,
        "safe": safe,
        "settings": settings.record(),
        "episodes_per_house": per_house,
        **aggregate(got["scores"]),
        "analysis_problems": len(bad),
        "moved_flagged_after_apply": len(flagged),
        "median_wall_seconds": round(statistics.median(got["walls"]), 3),
        "max_wall_seconds": round(max(got["walls"]), 3),
        "profile_load_seconds": round(load, 3),
        "median_calls": statistics.median(got["calls"]),
        "median_prompt_tokens": statistics.median(got["prompt"]),
        "median_generated_tokens": statistics.median(got["gen"]),
        "analyses": [{"house": q[0], "episode": q[1], "object": q[2], "analysis": q[3]}
                     for q in quotes[:40]],
    }
