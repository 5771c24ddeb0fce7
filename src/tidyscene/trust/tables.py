"""The train-house tables of the trust cross-validation: for seeded episodes of each Housekeep
train house, every carriable's detection score, the placement score of its current place and
of every receptacle, with the receptacles' kinds and rooms and the episode's truth.

A learned prior judge saw every train object in training: scored by it, the tables would be
in-sample, and rules chosen on them would trust the judge more than it deserves on unseen
objects. So by default each carriable is scored by a prior trained without it
(:func:`fold_judges`). ``synthetic``: the five train houses that ship no episodes are added as
episodes made from train objects and their votes only (:mod:`tidyscene.bench.synth`) -- the
shipped train houses have no kitchen, living or dining room.
"""

from __future__ import annotations

import gzip
import hashlib
import json
import sys
import time
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any

from tidyscene.bench.episodes import EPISODES_DIR, sample

#: episodes written per synthetic train house (:mod:`tidyscene.bench.synth`)
SYNTH_EPISODES = 100


def houses(split: str) -> list[Path]:
    """The bundled episode files of ``split`` (``train``, ``val``), sorted."""
    return sorted(EPISODES_DIR.glob(f"{split}__*.json.gz"))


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


def spec_judge(llm: str | None) -> tuple[Any, str]:
    """The judge ``llm`` (default: the CLI's default profile) scores with, as ``tidy`` makes
    it, and the spec."""
    from tidyscene.aeg.profiles import DEFAULT_LLM, resolve_profile
    from tidyscene.aeg.settings import DEFAULT_PRESET, configure

    llm = llm or DEFAULT_LLM
    choice, _ = configure(DEFAULT_PRESET)
    return resolve_profile(llm, choice=choice, progress=False).judge, llm


# ---------------------------------------------------------------------------- fold judges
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


def fold_recipe(model) -> Any:
    """The training settings of the judge's weights, read from the record its file keeps
    (:func:`tidyscene.prior.train.recipe`, as ``prior train --recipe`` reads them): a setting
    the file does not name gets the value it had when the file was written, not today's
    default, and a file of another architecture is refused."""
    from tidyscene.prior.train import recipe

    return recipe({"model": model.config}, file="the judge's weights")


def fold_judges(judge, unseen_gate: bool = False) -> dict[str, object]:
    """Train-object category -> a prior trained *without* it: the prior's own folds of the train
    objects (grouped by head noun), each model trained by the judge's recipe
    (:func:`fold_recipe`) on the other folds only. Each fold's weights are cached
    (``cache_dir()/bench_trust``, keyed by data hashes, recipe and fold).

    ``unseen_gate``: each fold model judges with its knowledge gate open (:func:`open_gate`).
    Train objects nearly always have a near train neighbour, val and test objects do not: the
    gate-open tables score train objects as the held-out splits' objects are scored."""
    from tidyscene.paths import cache_dir
    from tidyscene.prior.data import load_prior_data
    from tidyscene.prior.judge import PriorJudge
    from tidyscene.prior.model import load_model, save_model
    from tidyscene.prior.train import object_folds, train

    cfg = fold_recipe(judge.model)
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


def object_fold_of():
    """Train-object category -> its fold (the prior's own grouped folds, as
    :func:`fold_judges` trains them); -1 for any other category."""
    from tidyscene.bench.annotations import norm_name
    from tidyscene.prior.train import TrainConfig, object_folds

    objs = train_objects()
    fold = {objs[i]: k for k, (_, b) in enumerate(object_folds(objs, TrainConfig().folds))
            for i in b}
    return lambda category: fold.get(norm_name(category), -1)


# ---------------------------------------------------------------------------- tables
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


def fingerprint(judge) -> str:
    """What the tables depend on: a prior's weights and knowledge table, else the judge's name."""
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
    ``oof``: each carriable scored by its fold judge (a prior judge only);
    ``unseen_gate``: the out-of-fold judges with the knowledge gate open (:func:`fold_judges`)."""
    from tidyscene.prior.judge import PriorJudge

    judge, llm = spec_judge(llm)
    oof = oof and isinstance(judge, PriorJudge)
    key = {"llm": llm, "judge": judge.name, "fingerprint": fingerprint(judge),
           "out_of_fold": oof, "episodes_per_house": per_house,
           "table": "parts (named and trained too), unrounded scores",
           "gate": "open" if unseen_gate else None,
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
