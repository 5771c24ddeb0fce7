"""Can a person trust the default ``tidy``? Safe-move margins by cross-validation on the train
houses, then the default ``tidy`` scored on held-out (val) houses against each episode's truth.

Three sub-commands (``writer``: does a language model deciding among the safe candidates beat
the judge's best, on the train houses -- the measurement behind the default profile):

``cv``: for many episodes of the Housekeep **train** houses, the default judge's scores of every
carriable on its current place and on every receptacle are tabulated once; the safe-move rules
of :mod:`tidyscene.aeg.safety` (the same function the planner calls) are then replayed for a grid
of (safety margin, target bar). Leave-one-house-out: each train house is scored with
the setting chosen on the other two, and the setting chosen on all three is the one to ship.
The detection threshold stays the method's calibrated 50. The objective is the F0.5 of "moves
that go to a correct place" (precision over moves) and "misplaced objects fixed" (recall over
the truly misplaced): a wrong move costs a person more than a missed one.

``val``: the default ``tidy`` (library call, the same composition as the CLI, default settings
and profile) on episodes of the **val** houses, each plan scored by
:func:`tidyscene.bench.plan_score.score_plan`; the aggregate, the analysis checks
(category names, ids), ``detect`` on the applied plan, and wall time, calls and tokens
(medians).

    .venv/bin/python benchmarks/bench_trust.py cv [--per-house 100] [--json]
    .venv/bin/python benchmarks/bench_trust.py val [--per-house 40] [--json] [--out FILE]
    .venv/bin/python benchmarks/bench_trust.py writer [--per-house 15] [--llm prior+embedded]
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path

from tidyscene.paths import HOUSEKEEP_DIR

EPISODES = HOUSEKEEP_DIR / "episodes"
MARGINS = (0.0, 5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0)
BARS = (50.0, 60.0, 70.0, 80.0, 90.0, 95.0)


def houses(split: str) -> list[Path]:
    return sorted(EPISODES.glob(f"{split}__*.json.gz"))


def sample(path: Path, n: int, seed: int = 0) -> list[int]:
    """``n`` episode indices of ``path``, seeded (the same every run)."""
    from tidyscene.scene.importers.housekeep import read_episodes

    total = len(read_episodes(path)["episodes"])
    idx = list(range(total))
    random.Random(f"{path.name}:{seed}").shuffle(idx)
    return sorted(idx[:n])


def default_judge():
    """The judge of the default profile (whatever ``--llm embedded`` resolves to)."""
    from tidyscene.aeg.profiles import effective, make_judge
    from tidyscene.llm.spec import split_combination

    spec, mode = effective("embedded", "auto")
    part = str(split_combination(spec)[0])
    return make_judge(part, None, mode, progress=False), part


# ---------------------------------------------------------------------------- cv
def table(path: Path, episode: int, judge) -> list[dict]:
    """Per carriable: detection score, current-place placement score, every receptacle's score
    and category, the truth."""
    from tidyscene.aeg.requests import Context
    from tidyscene.scene.importers.housekeep import import_episode

    g, truth = import_episode(path, episode)
    ctx = Context(g)
    recs = g.receptacles
    by = truth.by_object()
    rows = []
    for c in g.carriables:
        here = g.support_of(c.id)
        place = ctx.index.get(here) if here else None
        others = [r for r in recs if r.id != here]
        reqs = [ctx.request("detect", c, place), ctx.request("place", c, place)]
        reqs += [ctx.request("place", c, r) for r in others]
        js = judge.rate(reqs)
        t = by[c.id]
        rows.append({
            "object": c.id, "category": c.category,
            "room": ctx.room_category(c),
            "detect": js[0].score, "here": js[1].score,
            "scores": {r.id: round(j.score, 3) for r, j in zip(others, js[2:], strict=True)},
            "cats": {r.id: r.category for r in others},
            "misplaced": t.misplaced, "correct": list(t.correct),
        })
    return rows


def replay(rows: list[dict], threshold: float, margin: float | None, bar: float) -> dict[str, int]:
    """The safe-move rules on tabulated scores (``margin=None``: no rules, every flagged object
    goes to the judge's best): counts of moves, correct moves, fixes, moves to a worse place."""
    from tidyscene.aeg.safety import Rules, eligible_places

    rules = Rules(margin=margin, threshold=threshold, bar=bar) if margin is not None else None
    n = {"moved": 0, "moved_misplaced": 0, "moved_correct": 0, "misplaced": 0, "fixed": 0,
         "worse": 0}
    for r in rows:
        n["misplaced"] += r["misplaced"]
        if r["detect"] > threshold or not r["scores"]:
            continue
        order = sorted(r["scores"], key=lambda k: (-r["scores"][k], k))
        if rules is not None:
            order = eligible_places(order, r["scores"], r["here"], r["cats"], lambda: False,
                                    rules).places
            if not order:
                continue
        to = order[0]
        n["moved"] += 1
        n["moved_misplaced"] += r["misplaced"]
        ok = to in r["correct"]
        n["moved_correct"] += ok
        n["fixed"] += ok and r["misplaced"]
        n["worse"] += r["scores"][to] < r["here"]
    return n


#: the objective weighs precision (a move goes to a correct place) twice as much as recall
#: (a misplaced object is fixed): the issue's "a person can trust it" -- a wrong move costs
#: more than a missed one. Chosen before any val run was scored.
BETA = 0.5


def fbeta(n: dict[str, int], beta: float = BETA) -> float:
    p = n["moved_correct"] / n["moved"] if n["moved"] else 0.0
    rc = n["fixed"] / n["misplaced"] if n["misplaced"] else 0.0
    b2 = beta * beta
    return (1 + b2) * p * rc / (b2 * p + rc) if p + rc else 0.0


def _sum(ns: list[dict[str, int]]) -> dict[str, int]:
    return {k: sum(n[k] for n in ns) for k in ns[0]}


def rates(n: dict[str, int]) -> dict[str, float | None]:
    def r(a: str, b: str) -> float | None:
        return round(n[a] / n[b], 3) if n[b] else None

    return {"moved_misplaced": r("moved_misplaced", "moved"),
            "moved_correct": r("moved_correct", "moved"), "fixed": r("fixed", "misplaced"),
            "f": round(fbeta(n), 3), "worse": n["worse"]}


def cv(per_house: int) -> dict:
    judge, name = default_judge()
    data: dict[str, list[list[dict]]] = {}
    t0 = time.perf_counter()
    for h in houses("train"):
        data[h.name] = [table(h, e, judge) for e in sample(h, per_house)]
        print(f"tabulated {h.name}: {len(data[h.name])} episodes "
              f"({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
    from tidyscene.aeg.detect import THRESHOLD

    # the detection threshold is the method's calibrated 50 (other benchmarks measure detection
    # with it); the margin and the target bar are chosen here
    grid = [(m, b) for m in MARGINS for b in BARS]

    def counts(names: list[str], m: float, b: float) -> dict[str, int]:
        return _sum([replay(rows, THRESHOLD, m, b) for h in names for rows in data[h]])

    def best(names: list[str]) -> tuple[float, float]:
        # ties: the larger margin and bar (the safer setting)
        return max(grid, key=lambda mb: (round(fbeta(counts(names, *mb)), 6), mb))

    folds = []
    held_counts = []
    for h in data:
        rest = [x for x in data if x != h]
        m, b = best(rest)
        n = counts([h], m, b)
        held_counts.append(n)
        folds.append({"held_out": h, "margin": m, "bar": b, **rates(n)})
    m, b = best(list(data))
    table_all = [{"margin": mm, "bar": bb, **rates(counts(list(data), mm, bb))}
                 for mm, bb in grid]
    return {
        "judge": name,
        "episodes_per_house": per_house,
        "folds": folds,
        "cv_pooled": rates(_sum(held_counts)),
        "unsafe": rates(_sum([replay(rows, THRESHOLD, None, 0.0) for h in data
                              for rows in data[h]])),
        "chosen": {"margin": m, "bar": b, **rates(counts(list(data), m, b))},
        "grid": table_all,
    }


# ---------------------------------------------------------------------------- writer
def writer(per_house: int, llm: str, out: Path | None) -> dict:
    """Train houses: for every flagged object with a safe place, does the writer choosing among
    the top-3 safe candidates (lazily analysed, the method's decision prompt) pick a correct
    receptacle more often than the judge's best? One JSON line per decision in ``out``."""
    from tidyscene.aeg.enhance import analyse_lazily
    from tidyscene.aeg.plan import UNREADABLE_DECISION, _decide
    from tidyscene.aeg.profiles import resolve_profile
    from tidyscene.aeg.requests import Context
    from tidyscene.aeg.safety import Rules, decision_set, eligible_places
    from tidyscene.aeg.settings import configure
    from tidyscene.scene.importers.housekeep import import_episode

    choice, s = configure("fast")
    prof = resolve_profile(llm, choice=choice, progress=False)
    rules = Rules(margin=s.margin, threshold=s.threshold, bar=s.target_bar)
    rows = []
    for h in houses("train"):
        for e in sample(h, per_house, seed=1):
            g, truth = import_episode(h, e)
            by = truth.by_object()
            ctx = Context(g)
            labels = {r.id: r.name for r in g.receptacles}
            for c in g.carriables:
                here_id = g.support_of(c.id)
                here = ctx.index.get(here_id) if here_id else None
                det, cur = prof.judge.rate([ctx.request("detect", c, here),
                                            ctx.request("place", c, here)])
                if det.score > s.threshold:
                    continue
                others = [r for r in g.receptacles if r.id != here_id]
                js = prof.judge.rate([ctx.request("place", c, r) for r in others])
                sc = {r.id: round(j.score, 2) for r, j in zip(others, js, strict=True)}
                order = sorted(sc, key=lambda k: (-sc[k], k))
                el = eligible_places(order, sc, cur.score, {r.id: r.category for r in others},
                                     lambda: False, rules)
                cands = decision_set(el.places, sc, 3, None)
                if len(cands) < 2:
                    continue
                t0 = time.perf_counter()
                analyse_lazily(g, prof.lm, [c.id, *cands], max_tokens=s.lazy_tokens,
                               progress=False)
                ctx2 = Context(g)
                chosen, why = _decide(g, ctx2, prof.lm, ctx2.index[c.id], cands, labels, sc,
                                      s.task, s.decide_tokens)
                row = {"house": h.name, "episode": e, "object": c.id, "judge": cands[0],
                       "writer": chosen, "analysis": why,
                       "unreadable": why == UNREADABLE_DECISION,
                       "within": {k: round(sc[cands[0]] - sc[k], 2) for k in cands},
                       "correct": list(by[c.id].correct),
                       "seconds": round(time.perf_counter() - t0, 2)}
                rows.append(row)
                if out is not None:
                    with out.open("a") as f:
                        f.write(json.dumps(row) + "\n")
    n = len(rows)
    return {
        "llm": llm, "decisions": n,
        "judge_correct": sum(r["judge"] in r["correct"] for r in rows),
        "writer_correct": sum(r["writer"] in r["correct"] for r in rows),
        "unreadable": sum(r["unreadable"] for r in rows),
        "median_seconds": statistics.median([r["seconds"] for r in rows]) if rows else None,
    }


# ---------------------------------------------------------------------------- val
def analysis_problems(plan) -> list[str]:
    """Moves whose analysis does not name the object's and the target's category, or names an
    id absent from the scene (the must-show check of issue 14)."""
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


def val(per_house: int, llm: str | None, safe: bool) -> dict:
    from tidyscene.aeg.pipeline import tidy
    from tidyscene.aeg.profiles import DEFAULT_LLM, resolve_profile
    from tidyscene.aeg.settings import DEFAULT_PRESET, configure
    from tidyscene.bench.plan_score import aggregate, score_plan
    from tidyscene.llm.base import Usage
    from tidyscene.scene.hierarchy import build_areas
    from tidyscene.scene.importers.housekeep import import_episode

    llm = llm or DEFAULT_LLM
    choice, settings = configure(DEFAULT_PRESET)
    if not safe:  # the paper's planner: every flagged object moves
        settings = replace(settings, margin=None, decision_margin=None)
    scores, walls, calls, prompt, gen, bad, flagged, quotes = [], [], [], [], [], [], [], []
    usage = Usage()
    t0 = time.perf_counter()
    prof = resolve_profile(llm, choice=choice, usage=usage, progress=False)
    load = time.perf_counter() - t0
    for h in houses("val"):
        for e in sample(h, per_house):
            g, truth = import_episode(h, e)
            g = build_areas(g)  # what `graph import` writes
            before = usage.as_dict()
            t1 = time.perf_counter()
            plan = tidy(g, prof, settings, usage=usage, progress=False)
            walls.append(time.perf_counter() - t1)
            after = usage.as_dict()
            calls.append(after["calls"] - before["calls"])
            prompt.append(after["prompt_tokens"] - before["prompt_tokens"])
            gen.append(after["generated_tokens"] - before["generated_tokens"])
            scores.append(score_plan(plan, truth))
            bad += analysis_problems(plan)
            flagged += flagged_after_apply(plan, prof.judge, settings.threshold)
            quotes += [(h.name, e, m.object, m.analysis) for m in plan.moves]
        print(f"{h.name}: {len(scores)} plans ({time.perf_counter() - t0:.0f} s)",
              file=sys.stderr)
    agg = aggregate(scores)
    return {
        "llm": llm,
        "judge": prof.judge.name,
        "safe": safe,
        "settings": settings.record(),
        "episodes_per_house": per_house,
        **agg,
        "analysis_problems": len(bad),
        "moved_flagged_after_apply": len(flagged),
        "median_wall_seconds": round(statistics.median(walls), 3),
        "max_wall_seconds": round(max(walls), 3),
        "profile_load_seconds": round(load, 3),
        "median_calls": statistics.median(calls),
        "median_prompt_tokens": statistics.median(prompt),
        "median_generated_tokens": statistics.median(gen),
        "analyses": [{"house": q[0], "episode": q[1], "object": q[2], "analysis": q[3]}
                     for q in quotes[:40]],
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("cv")
    a.add_argument("--per-house", type=int, default=100)
    a.add_argument("--json", action="store_true")
    a.add_argument("--out", type=Path)
    a = sub.add_parser("val")
    a.add_argument("--per-house", type=int, default=40)
    a.add_argument("--llm", default=None, help="default: the CLI's default profile")
    a.add_argument("--unsafe", action="store_true", help="safe moves off (the old planner)")
    a.add_argument("--json", action="store_true")
    a.add_argument("--out", type=Path)
    a = sub.add_parser("writer")
    a.add_argument("--per-house", type=int, default=15)
    a.add_argument("--llm", default="prior+embedded")
    a.add_argument("--out", type=Path, help="one JSON line per decision (appended)")
    args = ap.parse_args()
    if args.cmd == "writer":
        print(json.dumps(writer(args.per_house, args.llm, args.out), indent=1))
        return
    if args.cmd == "val":
        res = val(args.per_house, args.llm, safe=not args.unsafe)
        if args.out:
            args.out.write_text(json.dumps(res, indent=1))
        if args.json:
            print(json.dumps(res, indent=1))
            return
        keys = ("llm", "judge", "safe", "plans", "carriables", "misplaced", "moved",
                "moved_misplaced", "moved_correct", "fixed", "unsure", "worse_moves",
                "misplaced_after", "rates", "analysis_problems", "moved_flagged_after_apply",
                "median_wall_seconds", "max_wall_seconds", "profile_load_seconds",
                "median_calls", "median_prompt_tokens", "median_generated_tokens")
        for k in keys:
            print(f"{k}: {res[k]}")
        return
    if args.cmd == "cv":
        res = cv(args.per_house)
        if args.out:
            args.out.write_text(json.dumps(res, indent=1))
        if args.json:
            print(json.dumps(res, indent=1))
            return
        print(f"judge {res['judge']}, {res['episodes_per_house']} episodes per train house")
        for f in res["folds"]:
            print(f"  held out {f['held_out']}: chosen margin={f['margin']:g} bar={f['bar']:g} "
                  f"-> moved_misplaced {f['moved_misplaced']} moved_correct "
                  f"{f['moved_correct']} fixed {f['fixed']} F0.5 {f['f']}")
        print(f"  pooled CV: {res['cv_pooled']}")
        print(f"  no rules (every flagged object to the judge's best): {res['unsafe']}")
        print(f"  chosen on all train houses: {res['chosen']}")


if __name__ == "__main__":
    main()
