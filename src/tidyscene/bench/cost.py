"""``bench cost``: what tidying one Housekeep house costs, paper-faithful vs fast, side by side.

Both arms are :func:`tidyscene.aeg.pipeline.tidy`, run in one process one after the other,
each with a fresh (cold) reply cache file, on the same imported episode:

* ``generate`` -- the ``full`` preset with ``--mode generate`` (the paper): full enhancement
  (local analysis of every node, areas, semantic edges, update), detection of every carriable
  and scoring of every receptacle with a generated score, then the top-k decision;
* ``fast`` -- the ``fast`` preset with ``--mode likelihood`` (compact likelihood judge with
  prefix reuse, lazy enhancement, short caps; ``--hierarchical``: rooms first).

Both arms plan the episode's *truly* misplaced carriables (as ``bench housekeep`` does), so
NDCG@3 is over the same objects; detection still runs over every carriable and is paid for.
NDCG@3 uses the Housekeep benchmark's truth and gain (binary: >= 6 of 10 annotator votes).
``seconds`` is the wall time of the pipeline, model load excluded (the model is loaded before
the first arm; it is shared by the process).
"""

from __future__ import annotations

import statistics
import tempfile
import time
from functools import partial
from pathlib import Path
from typing import Any

from tidyscene.errors import InputError
from tidyscene.scale import preflight, run_items
from tidyscene.scene.model import SceneGraph

KEYS = ("calls", "prompt_tokens", "generated_tokens", "seconds", "ndcg3")
ARMS = ("generate", "fast")


def cut_rooms(g: SceneGraph, rooms: int, keep_first: list[str]) -> SceneGraph:
    """``g`` restricted to ``rooms`` rooms: those holding ``keep_first`` objects first, then the
    rooms with most receptacles. Only for bounding a run; the default is the whole house."""
    by_id = {o.id: o for o in g.objects}
    wanted = [by_id[o].room for o in keep_first if o in by_id and by_id[o].room]
    count: dict[str, int] = {}
    for o in g.receptacles:
        if o.room:
            count[o.room] = count.get(o.room, 0) + 1
    order = list(dict.fromkeys(wanted + sorted(count, key=lambda r: (-count[r], r))))
    keep = set(order[:rooms])
    objs = [o for o in g.objects if o.room in keep]
    ids = {o.id for o in objs}
    rels = [r for r in g.relations if r.source in ids and r.target in ids]
    areas = [
        a.model_copy(update={"members": [m for m in a.members if m in ids]})
        for a in g.areas
        if a.room in keep
    ]
    return g.model_copy(
        update={
            "objects": objs,
            "relations": rels,
            "rooms": [r for r in g.rooms if r.id in keep],
            "areas": areas,
        }
    )


def _truth(file: Path, episode: int, rooms: int | None):
    from tidyscene.bench.episodes import scene_name
    from tidyscene.bench.housekeep import Unit, episodes_of, unit_truth

    n = len(episodes_of(file))
    if not 0 <= episode < n:
        raise InputError(f"--episode {episode}: the file has episodes 0..{n - 1}", file=str(file))
    ut = unit_truth(Unit(file, scene_name(file), episode))
    if rooms is not None:
        todo = sorted(o for o, m in ut.misplaced.items() if m)
        g = cut_rooms(ut.g, rooms, [ut.start[o] for o in todo if ut.start.get(o)] + todo)
        ids = {o.id for o in g.objects}
        rec = {o.id for o in g.receptacles}
        ut.g = g
        ut.candidates = [c for c in ut.candidates if c in rec]
        ut.misplaced = {o: m for o, m in ut.misplaced.items() if o in ids}
        ut.start = {o: s for o, s in ut.start.items() if o in ids}
    return ut


def ndcg3(ut, rankings: dict[str, list[str]]) -> float | None:
    from tidyscene.bench.housekeep import _annotations
    from tidyscene.bench.metrics import ndcg_at_k

    ann = _annotations()
    vals = []
    for o, ranking in sorted(rankings.items()):
        v = ndcg_at_k(ranking, ut.relevance(ann, o, "binary"), 3)
        if v is not None:
            vals.append(v)
    return round(statistics.fmean(vals), 4) if vals else None


def _arm(arm: str, ut, spec: str, cache_file: Path, progress: bool, hierarchical: bool):
    from tidyscene.aeg.pipeline import tidy
    from tidyscene.aeg.profiles import resolve_profile
    from tidyscene.aeg.settings import configure
    from tidyscene.llm.base import Usage

    usage = Usage()
    if arm == "generate":
        choice, settings = configure("full", mode="generate")
    else:
        choice, settings = configure(
            "fast", mode="likelihood", retrieval="hierarchical" if hierarchical else None
        )
    prof = resolve_profile(spec, choice=choice, cache=cache_file, usage=usage, progress=progress)
    todo = sorted(o for o, m in ut.misplaced.items() if m)
    t0 = time.perf_counter()
    p = tidy(ut.g, prof, settings, objects=todo, usage=usage, progress=progress)
    judgements, moves, judge_name = p.judgements, p.moves, prof.judge.name
    seconds = time.perf_counter() - t0
    u = usage.as_dict()
    detected = {m.object for m in judgements if m.misplaced}
    truth = {o for o, m in ut.misplaced.items() if m}
    return {
        "calls": u["calls"],
        "prompt_tokens": u["prompt_tokens"],
        "generated_tokens": u["generated_tokens"],
        "seconds": round(seconds, 3),
        "ndcg3": ndcg3(ut, {m.object: list(m.ranking) for m in moves}),
        "_detail": {
            "judge": judge_name,
            "by_stage": {k: dict(v) for k, v in usage.by_stage.items()},
            "detected": len(detected),
            "detected_true": len(detected & truth),
            "truly_misplaced": len(truth),
        },
    }


def _repeat(ut, llm: str, fast_llm: str | None, hierarchical: bool, progress: bool,
            i: int) -> dict[str, dict[str, Any]]:
    """Repeat ``i``: both arms one after the other in one process, each with a cold cache, so
    a Ray task (one per repeat) measures the two arms side by side on one machine as well."""
    out = {}
    with tempfile.TemporaryDirectory(prefix="tidyscene-cost-") as d:
        for arm in ARMS:
            spec = llm if arm == "generate" or not fast_llm else fast_llm
            cache = Path(d) / f"{arm}-{i}.sqlite"  # a fresh file: a cold cache
            out[arm] = _arm(arm, ut, spec, cache, progress, hierarchical)
    return out


def run_cost(
    file: Path,
    episode: int,
    *,
    llm: str = "embedded",
    fast_llm: str | None = None,
    repeats: int = 1,
    rooms: int | None = None,
    hierarchical: bool = False,
    progress: bool = True,
    ray: str | None = None,
) -> dict[str, Any]:
    """Both arms ``repeats`` times (alternating, each with a cold cache); medians per key.

    With ``ray`` each repeat is one Ray task (:mod:`tidyscene.scale`), so repeats run on
    several workers at once: their seconds then include what the workers of one machine take
    from each other (run one worker per machine for clean times)."""
    preflight(ray)
    if repeats < 1:
        raise InputError("--repeats must be >= 1")
    if rooms is not None and rooms < 1:
        raise InputError("--rooms must be >= 1")
    ut = _truth(Path(file), episode, rooms)
    runs: dict[str, list[dict[str, Any]]] = {a: [] for a in ARMS}

    def keep(_, arms: dict[str, dict[str, Any]]) -> None:
        for arm in ARMS:
            runs[arm].append(arms[arm])

    run_items(list(range(repeats)), partial(_repeat, ut, llm, fast_llm, hierarchical,
                                            progress and ray is None),
              keep, ray=ray, desc="cost", progress=progress and ray is not None,
              label=lambda i: f"repeat {i + 1}")
    out: dict[str, Any] = {}
    for arm in ARMS:
        rs = runs[arm]
        med: dict[str, Any] = {}
        for k in KEYS:
            vals = [r[k] for r in rs if r[k] is not None]
            if not vals:
                med[k] = None
            elif k == "calls" or k.endswith("tokens"):
                med[k] = int(statistics.median(vals))
            else:
                med[k] = round(statistics.median(vals), 4)
        out[arm] = med
    g, f = out["generate"], out["fast"]
    gt = g["prompt_tokens"] + g["generated_tokens"]
    ft = f["prompt_tokens"] + f["generated_tokens"]
    out["ratio"] = {
        "tokens": round(gt / ft, 2) if ft else None,
        "seconds": round(g["seconds"] / f["seconds"], 2) if f["seconds"] else None,
    }
    detail = {
        "scene": ut.g.name,
        "rooms": len(ut.g.rooms),
        "receptacles": len(ut.g.receptacles),
        "objects": len(ut.g.objects),
        "carriables": len(ut.g.carriables),
        "repeats": repeats,
        "llm": llm,
        "fast_llm": fast_llm or llm,
        "hierarchical": hierarchical,
        "runs": {a: [{k: r[k] for k in KEYS} | r["_detail"] for r in runs[a]] for a in ARMS},
    }
    return {"result": out, "detail": detail}
