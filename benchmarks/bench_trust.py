"""Can a person trust the default ``tidy``? Safe-move rules by cross-validation on the train
houses, then the default ``tidy`` scored on held-out (val) houses against each episode's truth.

``cv``: for 100 seeded episodes of each Housekeep **train** house, the judge's scores of every
carriable on its current place and on every receptacle are tabulated once (``--tables`` keeps
them); the safe-move rules of :mod:`tidyscene.aeg.safety` (the function the planner calls) are
then replayed over a grid of margin x target bar x lead (the unsure-ranking rule: the target
must beat the best place of another kind by ``lead``). A learned prior judge saw every train
object in training, so by default each carriable is scored by a prior trained without it
(:func:`fold_judges`; ``--in-sample``: the judge itself). Selection, written down before the
grid was first run: among settings whose rates on the training houses meet the issue's targets
(:data:`TARGETS`), the best F0.5 of "moves that go to a correct place" (precision) and
"misplaced objects fixed" (recall) -- a wrong move costs a person more than a missed one --;
ties to the larger lead, margin, bar. Leave-one-house-out: each train house is scored with the
setting chosen on the other two; the setting chosen on all three is the one to ship. The
detection threshold stays the method's calibrated 50.

``--synthetic`` (``cv`` and ``all``): the three shipped train houses have no kitchen, living or
dining room, so the knowledge table credits a receptacle of the house for about 4 % of their
carriables (val: 68 %); this adds the five train houses that ship no episodes, as seeded
episodes built from train objects and their votes only (:mod:`tidyscene.bench.synth`), where
the table credits 68-76 % of carriables.

``all``: ``cv``, then ``val`` with the rule it chose: one command when the judge changes
(``--llm SPEC``). ``--unseen-gate`` (``cv`` and ``all``): the choice is made on the normal
out-of-fold tables and gate-open ones summed (:func:`fold_judges`): each train object also
judged as an unseen one. With prior-v7 the gate-open tables equal the normal ones (0 of 2,562
carriables change a score: the gate is already open for 91 % of them, and the other 9 % have no
table credit anywhere in their house).

``writer``: does a language model deciding among the safe candidates beat the judge's best, on
the train houses -- the measurement behind the default profile.

``wall``: the default ``tidy`` as a person runs it (a fresh CLI process per val episode):
median wall time, model calls and tokens.

``val``: the default ``tidy`` (library call, the same composition as the CLI, default settings
and profile) on episodes of the **val** houses, each plan scored by
:func:`tidyscene.bench.plan_score.score_plan`; the aggregate, the analysis checks
(category names, ids), ``detect`` on the applied plan, and wall time, calls and tokens
(medians).

    .venv/bin/python benchmarks/bench_trust.py cv [--per-house 100] [--llm SPEC] [--json]
    .venv/bin/python benchmarks/bench_trust.py val [--per-house 40] [--json] [--out FILE]
    .venv/bin/python benchmarks/bench_trust.py all [--llm SPEC] [--tables FILE] [--unseen-gate]
                                                   [--synthetic]
    .venv/bin/python benchmarks/bench_trust.py writer [--per-house 15] [--llm prior+embedded]
    .venv/bin/python benchmarks/bench_trust.py wall [--runs 5] [--llm SPEC] [--fast]
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import sys
import time
from dataclasses import replace
from functools import partial
from pathlib import Path

from tidyscene.paths import HOUSEKEEP_DIR

EPISODES = HOUSEKEEP_DIR / "episodes"
#: no 0: the issue asks that an object move only to a place better "with a margin" (with
#: prior-v6, 0/50 led 10/50 by 0.001 in F0.5: 1047 vs 1045 moves on the train houses)
MARGINS = (10.0, 20.0, 30.0, 40.0, 50.0)
BARS = (50.0, 60.0, 70.0, 80.0, 90.0)
LEADS = (5.0, 10.0, 15.0, 20.0, 30.0)
#: session 4: another room needs more; the second opinion of the prior's parts (the score
#: without the knowledge table) for every target or the knowledge-led ones
ROOM_MARGINS = (0.0, 10.0, 20.0, 30.0)
AGREES = (0.0, 10.0, 20.0)
AGREE_BARS = (0.0, 30.0, 50.0)
#: the selection's floor: a rule may not fix fewer than this share of what the base rule fixes
#: (sessions 4-6). Session 6 scanned :data:`SHARES` held out by house and object fold
#: (:func:`choose_share`, ``--choose-share``): precision on unseen objects is flat across the
#: floors, and which floor first meets the targets flips with the object grouping, so the
#: floor stays 0.75 (``docs/history/rules/s6-safe-moves.md``).
FIXED_SHARE = 0.75
SHARES = (0.75, 0.70, 0.65, 0.60, 0.55, 0.50, 0.45, 0.40, 0.35, 0.30, 0.25)
#: the issue's targets; the selection rule prefers settings that meet them on the training houses
TARGETS = {"moved_misplaced": 0.85, "moved_correct": 0.60}


def houses(split: str) -> list[Path]:
    return sorted(EPISODES.glob(f"{split}__*.json.gz"))


#: episodes written per synthetic train house (:mod:`tidyscene.bench.synth`)
SYNTH_EPISODES = 100


def train_houses(synthetic: bool) -> list[Path]:
    """The shipped train houses' episode files, and with ``synthetic`` also the five train
    houses that ship none (kitchens, living and dining rooms among them), as episodes made
    from the train objects and their votes only (:func:`tidyscene.bench.synth.write_synthetic`,
    kept under ``cache_dir()/synth_episodes``)."""
    out = houses("train")
    if synthetic:
        from tidyscene.bench.annotations import load_annotations
        from tidyscene.bench.synth import write_synthetic
        from tidyscene.paths import cache_dir

        out += write_synthetic(cache_dir() / "synth_episodes", train_objects(),
                               load_annotations(), SYNTH_EPISODES)
    return out


def train_objects() -> list[str]:
    """The prior's train objects, in its order (``PriorData.split_objects["train"]``), without
    loading and embedding the prior's data."""
    from tidyscene.bench.annotations import load_splits
    from tidyscene.bench.orr import split_objects

    return split_objects(load_splits().objects["train"])


def sample(path: Path, n: int, seed: int = 0) -> list[int]:
    """``n`` episode indices of ``path``, seeded (the same every run)."""
    from tidyscene.scene.importers.housekeep import read_episodes

    total = len(read_episodes(path)["episodes"])
    idx = list(range(total))
    random.Random(f"{path.name}:{seed}").shuffle(idx)
    return sorted(idx[:n])


def spec_judge(llm: str | None):
    """The judge ``llm`` (default: the CLI's default profile) scores with, as ``tidy`` makes it."""
    from tidyscene.aeg.profiles import DEFAULT_LLM, resolve_profile
    from tidyscene.aeg.settings import DEFAULT_PRESET, configure

    llm = llm or DEFAULT_LLM
    choice, _ = configure(DEFAULT_PRESET)
    return resolve_profile(llm, choice=choice, progress=False).judge, llm


# ---------------------------------------------------------------------------- cv
class _OpenGate:
    """Mixin for :class:`~tidyscene.prior.model.PriorModel`: the knowledge gate fully open for
    every object, as the model computes it for an object with no train object within its gate's
    cosine (an unseen object); everything else -- towers, blend, calibration -- the model's."""

    def knowledge_gate(self, e_obj, exact=None):
        import numpy as np

        return np.ones(len(e_obj))


def open_gate(model):
    """``model`` judging every object as an unseen one (:class:`_OpenGate`)."""
    from tidyscene.prior.model import PriorModel

    cls = type("OpenGatePriorModel", (_OpenGate, PriorModel), {})
    return cls(model.arrays, model.config)


def fold_judges(judge, unseen_gate: bool = False) -> dict[str, object]:
    """Train-object category -> a prior trained *without* it: the prior's own folds of the train
    objects (grouped by head noun), each model trained by the shipped recipe
    (:func:`tidyscene.prior.train.train`, with the settings the judge's weights file records)
    on the other folds only.

    The train houses hold only train objects, which the shipped prior was trained on: scored by
    it, the train-house tables are in-sample, and the rules chosen on them trust the judge more
    than it deserves on unseen objects (the val houses are mostly val objects). Each fold's
    weights are cached (``cache_dir()/bench_trust``, keyed by data hashes, config and fold).

    ``unseen_gate``: each fold model judges with its knowledge gate open (:func:`open_gate`).
    Train objects nearly always have a near train neighbour, val and test objects do not: the
    gate-open tables score train objects as the held-out splits' objects are scored."""
    import hashlib
    from dataclasses import asdict, fields

    from tidyscene.paths import cache_dir
    from tidyscene.prior.data import load_prior_data
    from tidyscene.prior.judge import PriorJudge
    from tidyscene.prior.model import load_model, save_model
    from tidyscene.prior.train import TrainConfig, object_folds, train

    known = {f.name for f in fields(TrainConfig)}
    recorded = {k: v for k, v in judge.model.config.items() if k in known}
    # older files record no setting for a term they lack
    if not judge.model.uses_knowledge:
        recorded["knowledge_weight"] = 0.0
    if not judge.model.uses_zeroshot:
        recorded["zeroshot_weight"] = 0.0
    recorded["knowledge_other_room"] = judge.model.knowledge_other_room  # 0.5 before prior-v7
    cfg = TrainConfig(**recorded)  # the judge's own recipe, as its weights file records it
    data = load_prior_data()
    objs = data.split_objects["train"]
    out: dict[str, object] = {}
    for k, (a, b) in enumerate(object_folds(objs, cfg.folds)):
        keep = [objs[i] for i in a]
        key = hashlib.sha256(json.dumps([data.hashes, asdict(cfg), keep], sort_keys=True)
                             .encode()).hexdigest()[:16]
        path = cache_dir() / "bench_trust" / f"prior-fold{k}-{key}.npz"
        if not path.exists():
            t0 = time.perf_counter()
            d = replace(data, split_objects={**data.split_objects, "train": keep},
                        split_rows={**data.split_rows, "train": data.ann.rows(keep)})
            res = train(d, cfg)
            save_model(path, res.arrays, res.config)
            print(f"trained fold {k + 1}/{cfg.folds} without {len(b)} objects "
                  f"({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
        m = load_model(path)
        j = PriorJudge(open_gate(m) if unseen_gate else m, context=judge.context)
        for i in b:
            out[objs[i]] = j
    return out


def table(path: Path, episode: int, judge, folds: dict | None = None) -> list[dict]:
    """Per carriable: detection score, current-place placement score, every receptacle's score,
    category and room category, the truth; scored by the carriable's fold judge when ``folds``
    is given (``oof`` says whether it was). With a judge made of parts (the prior), also the
    parts of the current place (``here_parts``) and of every receptacle (``parts``: towers,
    and credit / gate with a knowledge term)."""
    from tidyscene.aeg.requests import Context
    from tidyscene.bench.annotations import norm_name
    from tidyscene.scene.importers.housekeep import import_episode

    g, truth = import_episode(path, episode)
    ctx = Context(g)
    recs = g.receptacles
    by = truth.by_object()
    rows = []
    for c in g.carriables:
        j = (folds or {}).get(norm_name(c.category))
        here = g.support_of(c.id)
        place = ctx.index.get(here) if here else None
        others = [r for r in recs if r.id != here]
        reqs = [ctx.request("detect", c, place), ctx.request("place", c, place)]
        reqs += [ctx.request("place", c, r) for r in others]
        js = (j or judge).rate(reqs)
        t = by[c.id]
        parts = {}
        if "towers" in js[1].extra:
            parts = {"here_parts": _parts(js[1].extra),
                     "parts": {r.id: _parts(x.extra) for r, x in zip(others, js[2:],
                                                                      strict=True)}}
        rows.append({
            "object": c.id, "category": c.category, "oof": j is not None,
            "room": ctx.room_category(c),
            "detect": js[0].score, "here": js[1].score,
            "scores": {r.id: x.score for r, x in zip(others, js[2:], strict=True)},
            "cats": {r.id: r.category for r in others},
            "rooms": {r.id: ctx.room_category(r) for r in others},
            "misplaced": t.misplaced, "correct": list(t.correct), **parts,
        })
    return rows


def _parts(extra: dict) -> dict[str, float]:
    from tidyscene.prior.judge import PriorJudge

    return {k: round(float(extra[k]), 4) for k in PriorJudge.parts if k in extra}


def replay(rows: list[dict], threshold: float, rules) -> dict[str, int]:
    """The safe-move rules (``None``: no rules, every flagged object goes to the judge's best)
    on tabulated scores, through the planner's own :func:`~tidyscene.aeg.safety.eligible_places`:
    counts of moves, correct moves, fixes, moves to a worse place."""
    from tidyscene.aeg.safety import eligible_places

    n = {"moved": 0, "moved_misplaced": 0, "moved_correct": 0, "misplaced": 0, "fixed": 0,
         "worse": 0}
    for r in rows:
        n["misplaced"] += r["misplaced"]
        if r["detect"] > threshold or not r["scores"]:
            continue
        order = r.get("_order")
        if order is None:
            order = r["_order"] = sorted(r["scores"], key=lambda k: (-r["scores"][k], k))
        if rules is not None:
            order = eligible_places(order, r["scores"], r["here"], r["cats"], lambda: False,
                                    rules, threshold=threshold, room=r["rooms"],
                                    here_room=r["room"],
                                    parts=r.get("parts"), here_parts=r.get("here_parts")).places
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


def rates(n: dict[str, int]) -> dict[str, float | int | None]:
    def r(a: str, b: str) -> float | None:
        return round(n[a] / n[b], 3) if n[b] else None

    return {"moved": n["moved"], "moved_misplaced": r("moved_misplaced", "moved"),
            "moved_correct": r("moved_correct", "moved"), "fixed": r("fixed", "misplaced"),
            "f": round(fbeta(n), 3), "worse": n["worse"]}


def meets(n: dict[str, int]) -> bool:
    rt = rates(n)
    return all((rt[k] or 0.0) >= v for k, v in TARGETS.items())


#: a setting: (margin, bar, lead kind, lead, room margin, second opinion, agree, agree bar,
#: the table's places)
Setting = tuple[float, float, str, float, float, str, float, float, bool]


def grid() -> list[Setting]:
    """The sessions 1-3 grid -- margin x bar x lead (lead 0 is the rule off, kind "none") --
    and, with the lead off, margin x bar x room margin x second opinion (off, or always /
    knowledge x agree x agree bar); session 5: with the room margin 0, each of the latter
    also with the table's places (``known``)."""
    from tidyscene.aeg.safety import LEAD_KINDS

    kinds = [("none", 0.0)] + [(k, x) for k in LEAD_KINDS for x in LEADS]
    old = [(m, b, k, x, 0.0, "off", 0.0, 0.0, False) for m in MARGINS for b in BARS
           for k, x in kinds]
    seconds = [("off", 0.0, 0.0)] + [(w, a, ab) for w in ("always", "knowledge")
                                     for a in AGREES for ab in AGREE_BARS]
    new = [(m, b, "none", 0.0, rm, w, a, ab, False) for m in MARGINS for b in BARS
           for rm in ROOM_MARGINS for w, a, ab in seconds if rm or w != "off"]
    known = [(m, b, "none", 0.0, 0.0, w, a, ab, True) for m in MARGINS for b in BARS
             for w, a, ab in seconds]
    return old + new + known


def is_base(st: Setting) -> bool:
    """A setting of the sessions 1-3 grid (no room margin, no second opinion)."""
    return st[4] == 0 and st[5] == "off" and not st[8]


#: tie order of the kinds, broader kind first (written down before the grid was run)
_KIND_RANK = {"none": 0, "place": 1, "receptacle": 2, "room": 3}


def rules_of(setting: Setting):
    from tidyscene.aeg.safety import Rules

    m, b, k, x, rm, w, a, ab, kn = setting
    return Rules(margin=m, target_bar=b, lead=x, lead_kind="place" if k == "none" else k,
                 room_margin=rm, second=w, agree=a, agree_bar=ab, known=kn)


def choose_base(settings: list, counts) -> Setting:
    """Sessions 1-3's pre-declared rule over their grid: among the settings whose rates meet
    :data:`TARGETS`, the highest F0.5; if none does, the highest F0.5. Ties: larger lead,
    margin, bar, then broader kind."""
    base = [st for st in settings if is_base(st)]
    ok = [st for st in base if meets(counts(st))] or base
    return max(ok, key=lambda st: (round(fbeta(counts(st)), 6), st[3], st[0], st[1],
                                   _KIND_RANK[st[2]]))


def _rate(n: dict[str, int], k: str) -> float:
    return n[k] / n["moved"] if n["moved"] else 0.0


def choose(settings: list, counts, share: float = FIXED_SHARE) -> Setting:
    """Session 4's pre-declared rule (written down before its grid ran): among the settings
    that fix at least ``share`` of what :func:`choose_base`'s setting fixes and move
    misplaced objects at least as often, the highest share of moves to a correct receptacle.
    Ties: more fixed, then the base's tie order (larger lead, margin, bar, broader kind), then
    no second opinion before one and a smaller room margin. The base setting qualifies, so the
    rule can choose no change."""
    nb = counts(choose_base(settings, counts))
    ok = [st for st in settings
          if counts(st)["fixed"] >= share * nb["fixed"]
          and _rate(counts(st), "moved_misplaced") >= _rate(nb, "moved_misplaced")]
    return max(ok, key=lambda st: (round(_rate(counts(st), "moved_correct"), 9),
                                   counts(st)["fixed"], st[3], st[0], st[1], _KIND_RANK[st[2]],
                                   st[5] == "off", -st[4], -st[6], -st[7], not st[8]))


def _counts(per: dict, names: list):
    """The counts of a setting summed over the tables ``per[name]`` of ``names`` (houses or
    (house, object fold) cells), as :func:`choose` asks for them."""
    return lambda st: _sum([per[x][st] for x in names])


def _merged(tables: list[dict], settings: list) -> dict:
    """Per setting, the sum of several tables' counts (a house from its cells, ...)."""
    return {st: _sum([t[st] for t in tables]) for st in settings}


def choose_share(settings: list, per: dict, cells: list[tuple[str, int]]
                 ) -> tuple[float, list[dict]]:
    """The declared rule (``docs/history/rules/s6-safe-moves.md``, its addendum): the largest share
    of :data:`SHARES` whose held-out rates meet :data:`TARGETS`; if none does, the share with
    the best pooled held-out moved-correct rate (ties to the larger share). Held out means
    each (house, object fold) cell is scored with :func:`choose` at that share on the cells of
    the *other* houses and the *other* folds, and the held-out cells' counts are pooled: the
    train objects are in every train house, so holding out the house alone lets the rule be
    chosen on the very objects it is scored on. Returns the share and the scan."""
    scan = []
    for s in SHARES:
        held = [per[c][choose(settings, _counts(per, [x for x in cells
                                                      if x[0] != c[0] and x[1] != c[1]]), s)]
                for c in cells]
        n = _sum(held)
        scan.append({"share": s, "meets": meets(n), **rates(n)})
    ok = [r for r in scan if r["meets"]]
    if ok:
        return ok[0]["share"], scan
    return max(scan, key=lambda r: (r["moved_correct"] or 0.0, r["share"]))["share"], scan


def object_fold_of():
    """Train-object category -> its fold (the prior's own grouped folds, as
    :func:`fold_judges` trains them); -1 for any other category."""
    from tidyscene.bench.annotations import norm_name
    from tidyscene.prior.train import TrainConfig, object_folds

    objs = train_objects()
    fold = {objs[i]: k for k, (_, b) in enumerate(object_folds(objs, TrainConfig().folds))
            for i in b}
    return lambda category: fold.get(norm_name(category), -1)


def fingerprint(judge) -> str:
    """What the tables depend on: a prior's weights and knowledge table, else the judge's name."""
    import hashlib

    model = getattr(judge, "model", None)
    if model is None:
        return judge.name
    from tidyscene.prior.data import sha256
    from tidyscene.prior.knowledge import KNOWLEDGE_FILE

    h = hashlib.sha256()
    for k in sorted(model.arrays):
        h.update(k.encode())
        h.update(model.arrays[k].tobytes())
    h.update(sha256(KNOWLEDGE_FILE).encode())
    return h.hexdigest()[:16]


def tabulate(llm: str | None, per_house: int, oof: bool, tables: Path | None,
             unseen_gate: bool = False, synthetic: bool = False) -> dict:
    """The train-house tables: read from ``tables`` when it holds this judge's (same spec,
    weights, knowledge table, scoring, gate and episodes), else made (and saved there).
    ``unseen_gate``: the out-of-fold judges with the knowledge gate open (:func:`fold_judges`)."""
    import gzip

    judge, llm = spec_judge(llm)
    from tidyscene.prior.judge import PriorJudge

    oof = oof and isinstance(judge, PriorJudge)
    key = {"llm": llm, "judge": judge.name, "fingerprint": fingerprint(judge),
           "out_of_fold": oof, "episodes_per_house": per_house,
           "table": "parts (named too), unrounded scores", "gate": "open" if unseen_gate else None,
           "synthetic": SYNTH_EPISODES if synthetic else None}
    if unseen_gate and not oof:
        raise SystemExit("--unseen-gate needs out-of-fold tables (a prior judge, no --in-sample)")
    if tables is not None and tables.exists():
        with gzip.open(tables, "rt") as f:
            res = json.load(f)
        if {k: res.get(k) for k in key} == key:
            return res
        print(f"{tables} holds other tables ({ {k: res.get(k) for k in key} }); remaking",
              file=sys.stderr)
    folds = fold_judges(judge, unseen_gate) if oof else None
    data: dict[str, list[list[dict]]] = {}
    t0 = time.perf_counter()
    for h in train_houses(synthetic):
        data[h.name] = [table(h, e, judge, folds) for e in sample(h, per_house)]
        print(f"tabulated {h.name}: {len(data[h.name])} episodes "
              f"({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
    res = {**key, "houses": data}
    if tables is not None:
        tables.parent.mkdir(parents=True, exist_ok=True)
        with gzip.open(tables, "wt") as f:
            json.dump(res, f)
    return res


def open_tables(tables: Path | None) -> Path | None:
    """Where the gate-open tables of ``tables`` are kept (next to it)."""
    if tables is None:
        return None
    name = tables.name.removesuffix(".gz").removesuffix(".json")
    return tables.with_name(name + "-open-gate.json.gz")


def cv(per_house: int, llm: str | None = None, oof: bool = True,
       tables: Path | None = None, unseen_gate: bool = False, synthetic: bool = False,
       choose_floor: bool = False) -> dict:
    """Tabulate, replay the grid per house, choose (:func:`choose`) with leave-one-house-out and
    on all train houses. ``choose_floor``: the fixes floor is chosen first, by
    :func:`choose_share` (else :data:`FIXED_SHARE`). ``unseen_gate``: the counts of every house
    and setting are the sums of
    the normal out-of-fold tables and the gate-open ones (each train object judged once as
    itself and once as an unseen object would be, :func:`fold_judges`); both halves are
    reported."""
    from tidyscene.aeg import safety
    from tidyscene.aeg.detect import THRESHOLD

    tab = tabulate(llm, per_house, oof, tables, synthetic=synthetic)
    halves = {"normal": tab["houses"]}
    if unseen_gate:
        halves["gate_open"] = tabulate(llm, per_house, oof, open_tables(tables),
                                       unseen_gate=True, synthetic=synthetic)["houses"]
    t0 = time.perf_counter()
    settings = grid()
    # the detection threshold is the method's calibrated 50 (other benchmarks measure detection
    # with it); the margin, the bar and the lead are chosen here. One pass per house and setting.
    # replayed per (house, object fold) cell: a house's counts are its cells' sums, and the
    # fixes floor is chosen with both the house and the objects held out (choose_share)
    fold_of = object_fold_of()
    cell_rows: dict[str, dict[tuple[str, int], list[list[dict]]]] = {}
    for name, data in halves.items():
        cell_rows[name] = {}
        for h, eps in data.items():
            for rows in eps:
                by: dict[int, list[dict]] = {}
                for r in rows:
                    by.setdefault(fold_of(r["category"]), []).append(r)
                for f, part in by.items():
                    cell_rows[name].setdefault((h, f), []).append(part)
    per_cell = {
        name: {c: {st: _sum([replay(rows, THRESHOLD, rules_of(st)) for rows in eps])
                   for st in settings}
               for c, eps in by_cell.items()}
        for name, by_cell in cell_rows.items()
    }
    per_half = {name: {h: _merged([n for c, n in per_cell[name].items() if c[0] == h],
                                  settings) for h in halves[name]}
                for name in halves}
    hs = list(tab["houses"])
    per = {h: _merged([p[h] for p in per_half.values()], settings) for h in hs}
    cells = sorted({c for p in per_cell.values() for c in p})
    per_c = {c: _merged([p[c] for p in per_cell.values() if c in p], settings) for c in cells}

    counts = partial(_counts, per)

    def whole(rules) -> dict:
        n = {name: _sum([replay(rows, THRESHOLD, rules) for eps in data.values()
                         for rows in eps]) for name, data in halves.items()}
        return {"pooled": _sum(list(n.values())), **n}

    share, share_scan = (choose_share(settings, per_c, cells) if choose_floor
                         else (FIXED_SHARE, []))
    folds = []
    held: dict[str, list] = {"pooled": [], **{name: [] for name in halves}}
    base_held = []
    for h in hs:
        rest = [x for x in hs if x != h]
        st = choose(settings, counts(rest), share)
        n = per[h][st]
        held["pooled"].append(n)
        for name in halves:
            held[name].append(per_half[name][h][st])
        b = choose_base(settings, counts(rest))
        base_held.append(per[h][b])
        folds.append({"held_out": h, **_setting(st), "met_targets_on_rest": meets(counts(rest)(st)),
                      **rates(n), "base": {**_setting(b), **rates(per[h][b])},
                      "halves": {name: rates(per_half[name][h][st]) for name in halves}})
    st = choose(settings, counts(hs), share)
    b = choose_base(settings, counts(hs))
    shipped = safety.Rules()
    unsafe, on_main = whole(None), whole(shipped)

    def split(st: Setting) -> dict:
        return {name: rates(_sum([per_half[name][h][st] for h in hs])) for name in halves}

    return {
        "llm": tab["llm"], "judge": tab["judge"], "out_of_fold": tab["out_of_fold"],
        "episodes_per_house": tab["episodes_per_house"], "unseen_gate": unseen_gate,
        "rows": sum(len(rows) for eps in tab["houses"].values() for rows in eps),
        "fixed_share": share, "share_scan": share_scan,
        "folds": folds,
        "cv_pooled": rates(_sum(held["pooled"])),
        "cv_pooled_halves": {name: rates(_sum(held[name])) for name in halves},
        "cv_pooled_base": rates(_sum(base_held)),
        "unsafe": rates(unsafe["pooled"]),
        "on_main": {**_setting(_of_rules(shipped)), **rates(on_main["pooled"]),
                    "halves": {name: rates(on_main[name]) for name in halves}},
        "chosen": {**_setting(st), "met_targets": meets(counts(hs)(st)),
                   **rates(counts(hs)(st)), "halves": split(st)},
        "base": {**_setting(b), "met_targets": meets(counts(hs)(b)), **rates(counts(hs)(b)),
                 "halves": split(b)},
        "grid_seconds": round(time.perf_counter() - t0, 1),
        "grid": [{**_setting(x), **rates(counts(hs)(x)), "halves": split(x)} for x in settings],
    }


_KEYS = ("margin", "bar", "lead_kind", "lead", "room_margin", "second", "agree", "agree_bar",
         "known")


def _setting(st: Setting) -> dict:
    return dict(zip(_KEYS, st, strict=True))


def _of_rules(r) -> Setting:
    return (r.margin, r.target_bar, r.lead_kind if r.lead else "none", r.lead, r.room_margin,
            r.second, r.agree, r.agree_bar, r.known)


def rule_settings(c: dict) -> dict:
    """A chosen setting as :class:`~tidyscene.aeg.settings.Settings` fields."""
    r = rules_of(tuple(c[k] for k in _KEYS))
    out = {"margin": r.margin, "target_bar": r.target_bar, "lead": r.lead, "lead_kind": r.lead_kind,
           "room_margin": r.room_margin, "second": r.second, "known": r.known}
    if r.second != "off":  # else unused: the settings keep their defaults (Settings.check)
        out |= {"agree": r.agree, "agree_bar": r.agree_bar}
    return out


# ---------------------------------------------------------------------------- writer
def writer(per_house: int, llm: str, out: Path | None) -> dict:
    """Train houses: for every flagged object with a safe place, does the writer choosing among
    the top-3 safe candidates (lazily analysed, the method's decision prompt) pick a correct
    receptacle more often than the judge's best? One JSON line per decision in ``out``."""
    from tidyscene.aeg.enhance import analyse_lazily
    from tidyscene.aeg.plan import UNREADABLE_DECISION, _decide
    from tidyscene.aeg.profiles import resolve_profile
    from tidyscene.aeg.requests import Context
    from tidyscene.aeg.safety import decision_set, eligible_places
    from tidyscene.aeg.settings import configure
    from tidyscene.scene.importers.housekeep import import_episode

    choice, s = configure("fast")
    prof = resolve_profile(llm, choice=choice, progress=False)
    rules = s.safety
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
                sc = {r.id: j.score for r, j in zip(others, js, strict=True)}
                order = sorted(sc, key=lambda k: (-sc[k], k))
                el = eligible_places(order, sc, cur.score, {r.id: r.category for r in others},
                                     lambda: False, rules, threshold=s.threshold,
                                     room={r.id: ctx.room_category(r) for r in others})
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


# ---------------------------------------------------------------------------- wall
def wall(runs: int, llm: str | None, fast: bool, house: str, out_dir: Path) -> dict:
    """The default ``tidy`` as a person runs it: ``graph import housekeep`` of a val episode
    (not timed), then ``tidyscene tidy SCENE -o PLAN --json --no-cache`` in a fresh process
    (timed: model loading included), ``runs`` seeded episodes; median wall time, and the
    plan's model calls and tokens (the reply cache is off, so every call is paid)."""
    import subprocess

    path = EPISODES / house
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


def val(per_house: int, llm: str | None, safe: bool, rule: dict | None = None) -> dict:
    """``rule``: Settings fields of the safe-move rules to plan with (:func:`rule_settings`;
    default: the shipped settings)."""
    from tidyscene.aeg.pipeline import tidy
    from tidyscene.aeg.profiles import DEFAULT_LLM, resolve_profile
    from tidyscene.aeg.settings import DEFAULT_PRESET, configure
    from tidyscene.bench.plan_score import aggregate, score_plan
    from tidyscene.llm.base import Usage
    from tidyscene.scene.hierarchy import build_areas
    from tidyscene.scene.importers.housekeep import import_episode

    llm = llm or DEFAULT_LLM
    choice, settings = configure(DEFAULT_PRESET)
    if rule is not None:
        settings = replace(settings, **rule)
    if not safe:  # the paper's planner: every flagged object moves
        settings = replace(settings, safety=None, decision_margin=None)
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


def _cv_args(a) -> None:
    a.add_argument("--per-house", type=int, default=100)
    a.add_argument("--llm", default=None, help="judge spec; default: the CLI's default profile")
    a.add_argument("--in-sample", action="store_true",
                   help="score the train houses with the judge itself, not out-of-fold priors")
    a.add_argument("--tables", type=Path, help="train-house tables (.json.gz): read if it "
                   "exists, else written")
    a.add_argument("--unseen-gate", action="store_true",
                   help="choose on the normal out-of-fold tables plus gate-open ones (every "
                   "train object also judged as an unseen object: knowledge gate open); the "
                   "gate-open tables are kept next to --tables as NAME-open-gate.json.gz")
    a.add_argument("--choose-share", action="store_true",
                   help="choose the fixes floor first, held out by house and object fold "
                   "(the declared scan, docs/history/rules/s6-safe-moves.md: a measurement, "
                   "not how the default was chosen)")
    a.add_argument("--synthetic", action="store_true",
                   help="also the five train houses that ship no episodes (kitchens, living "
                   "and dining rooms), as episodes made from train objects and votes only")


def print_cv(res: dict) -> None:
    print(f"judge {res['judge']} ({res['llm']}), out of fold: {res['out_of_fold']}, "
          f"{res['episodes_per_house']} episodes per train house, {res['rows']} carriables")
    for f in res["folds"]:
        print(f"  held out {f['held_out']}: chose margin={f['margin']:g} bar={f['bar']:g} "
              f"lead={f['lead_kind']}:{f['lead']:g} room_margin={f['room_margin']:g} "
              f"second={f['second']} agree={f['agree']:g} agree_bar={f['agree_bar']:g} "
              f"known={f['known']} "
              f"(base {_brief(f['base'])}; targets met on the rest: "
              f"{f['met_targets_on_rest']}) -> moved {f['moved']} moved_misplaced "
              f"{f['moved_misplaced']} moved_correct {f['moved_correct']} fixed {f['fixed']} "
              f"F0.5 {f['f']} worse {f['worse']}")
    for r in res.get("share_scan") or []:
        print(f"  fixes floor {r['share']:.2f}: held-out pooled {r}")
    print(f"  fixes floor: {res.get('fixed_share')}")
    print(f"  pooled CV: {res['cv_pooled']}")
    if res.get("unseen_gate"):
        print(f"  pooled CV, halves (normal / gate open): {res['cv_pooled_halves']}")
    print(f"  pooled CV of the base rule (sessions 1-3's choice): {res['cv_pooled_base']}")
    print(f"  no rules (every flagged object to the judge's best): {res['unsafe']}")
    print(f"  the rule in aeg/safety.py now: {res['on_main']}")
    print(f"  base rule chosen on all train houses: {res['base']}")
    print(f"  chosen on all train houses: {res['chosen']}")
    if res.get("unseen_gate"):
        for k in ("on_main", "base", "chosen"):
            print(f"  {k}, halves: {res[k]['halves']}")


def _brief(c: dict) -> str:
    return " ".join(f"{k}={c[k]}" for k in (*_KEYS, "moved", "moved_misplaced", "moved_correct",
                                             "fixed"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("cv")
    _cv_args(a)
    a.add_argument("--json", action="store_true")
    a.add_argument("--out", type=Path)
    a = sub.add_parser("val")
    a.add_argument("--per-house", type=int, default=40)
    a.add_argument("--llm", default=None, help="default: the CLI's default profile")
    a.add_argument("--unsafe", action="store_true", help="safe moves off (the old planner)")
    a.add_argument("--json", action="store_true")
    a.add_argument("--out", type=Path)
    a = sub.add_parser("all", help="cv, then val with the rule cv chose for this judge")
    _cv_args(a)
    a.add_argument("--val-per-house", type=int, default=100)
    a.add_argument("--out", type=Path)
    a = sub.add_parser("wall", help="cold CLI tidy of val episodes: wall time, calls, tokens")
    a.add_argument("--runs", type=int, default=5)
    a.add_argument("--llm", default=None, help="default: the CLI's default profile")
    a.add_argument("--fast", action="store_true")
    a.add_argument("--house", default="val__Merom_1_int.json.gz")
    a.add_argument("--dir", type=Path, default=Path("/tmp/bench_trust_wall"))
    a = sub.add_parser("writer")
    a.add_argument("--per-house", type=int, default=15)
    a.add_argument("--llm", default="prior+embedded")
    a.add_argument("--out", type=Path, help="one JSON line per decision (appended)")
    args = ap.parse_args()
    if args.cmd == "wall":
        print(json.dumps(wall(args.runs, args.llm, args.fast, args.house, args.dir), indent=1))
        return
    if args.cmd == "writer":
        print(json.dumps(writer(args.per_house, args.llm, args.out), indent=1))
        return
    if args.cmd in ("cv", "all"):
        res = cv(args.per_house, args.llm, oof=not args.in_sample, tables=args.tables,
                 unseen_gate=args.unseen_gate, synthetic=args.synthetic,
                 choose_floor=args.choose_share)
        if args.cmd == "all":
            print_cv(res)
            v = val(args.val_per_house, args.llm, safe=True,
                    rule=rule_settings(res["chosen"]))
            res = {"cv": res, "val": v}
            print_val(v)
        if args.out:
            args.out.write_text(json.dumps(res, indent=1))
        if args.cmd == "cv":
            if args.json:
                print(json.dumps(res, indent=1))
            else:
                print_cv(res)
        return
    res = val(args.per_house, args.llm, safe=not args.unsafe)
    if args.out:
        args.out.write_text(json.dumps(res, indent=1))
    if args.json:
        print(json.dumps(res, indent=1))
    else:
        print_val(res)


def print_val(res: dict) -> None:
    keys = ("llm", "judge", "safe", "settings", "plans", "carriables", "misplaced", "moved",
            "moved_misplaced", "moved_correct", "fixed", "unsure", "worse_moves",
            "misplaced_after", "rates", "analysis_problems", "moved_flagged_after_apply",
            "median_wall_seconds", "max_wall_seconds", "profile_load_seconds",
            "median_calls", "median_prompt_tokens", "median_generated_tokens")
    for k in keys:
        print(f"{k}: {res[k]}")


if __name__ == "__main__":
    main()
