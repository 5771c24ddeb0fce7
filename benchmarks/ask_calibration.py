"""How often asking about an open object pays: the calibration of the question rule, fit on
train houses only (``src/tidyscene/ask/weights/ask-v3.json``, read by
:func:`tidyscene.ask.questions.chances`).

``outcomes``: for each shipped Housekeep train house (or each file of ``--episodes``; with
``--synthetic-seed N`` the five synthetic train houses of :mod:`tidyscene.bench.synth` drawn
with seed N), the episodes at positions ``[lo, hi)`` of bench_trust's seeded order, tidied in
order as one chain with a household memory and one question per episode (answers from each
episode's truth), the questions chosen by the value rule with the weights ``--chain`` (fit
before these data). For each episode, every open object of the first draft with everything
the rule may read of it (:meth:`tidyscene.ask.questions.Open.features`), what the truth says
(misplaced; for a move: is the target correct), and the episode's ``net`` (fixed - broken)
had its one question been about that object -- the paired comparison's record of any rule
that picks it, so a rule can be scored on these data without running it.

``fit`` (over one or more ``outcomes`` files): per kind, logistic regressions (scikit-learn,
``--C``) of "asking fixes it" (an unsure object that is misplaced; a move of a misplaced
object to a wrong place) and, for moves, "asking saves a correct object from a wrong move",
over the features named by ``--unsure-features`` / ``--move-features``; leave-one-house-out
log loss against the base rate is printed, then, on the episodes with two open objects or
more, the net of the value rule with the models fit without the episode's house against list
order, random order (expected), the chain's own rule and the best question; the models fit
on every house are written.

    python benchmarks/ask_calibration.py outcomes --out shipped.jsonl --lo 280 --hi 380
    python benchmarks/ask_calibration.py outcomes --out syn.jsonl --lo 0 --hi 60 \
        --synthetic-seed 1
    python benchmarks/ask_calibration.py fit shipped.jsonl syn.jsonl \
        --write src/tidyscene/ask/weights/ask-v3.json
"""

from __future__ import annotations

import argparse
import json
import random
from dataclasses import replace
from pathlib import Path

SPLIT = "train"


def _net(p, truth) -> tuple[int, dict[str, bool]]:
    """``net`` (fixed - broken) of a plan and, per scored object, whether it ends in a correct
    place."""
    from tidyscene.bench.ask import episode_record
    from tidyscene.bench.plan_score import score_plan

    score = score_plan(p, truth)
    rec = episode_record(p, score)
    ok = {r.object: (r.to in r.correct) if r.to is not None else not r.misplaced
          for r in score.objects}
    return rec["fixed"] - rec["broken"], ok


def synthetic_houses(seed: int) -> list[Path]:
    """The five synthetic train houses drawn with ``seed`` (100 episodes each), written to
    the cache's ``synth_episodes_seedN/`` (seed 0: ``synth_episodes/``, the ones
    ``bench ask --split train+synthetic`` writes)."""
    from tidyscene.bench.annotations import load_annotations, load_splits
    from tidyscene.bench.orr import split_objects
    from tidyscene.bench.synth import write_synthetic
    from tidyscene.paths import cache_dir

    name = "synth_episodes" + (f"_seed{seed}" if seed else "")
    return write_synthetic(cache_dir() / name, split_objects(load_splits().objects["train"]),
                           load_annotations(), 100, seed=seed)


def collect_outcomes(out: Path, lo: int, hi: int, episodes: list[Path] | None = None,
                     chain: str = "ask-v2", synthetic: int | None = None) -> None:
    """Every open object's whole outcome: for each episode of a chain (one question per
    episode, a household memory, answers from the truth), the first draft's open objects with
    everything the rule may read of them (:meth:`~tidyscene.ask.questions.Open.features`),
    what the truth says of each (misplaced; for a move, is the target correct), and for each
    the episode's ``net`` (fixed - broken) had its one question been about it: exactly the
    paired comparison's record of a rule that picks it. The chain asks the questions of the
    value rule with the weights ``chain`` (a calibration fit before these data, so they do
    not depend on the fit made from them), each checked against its own outcome."""
    from tidyscene.aeg.pipeline import tidy
    from tidyscene.aeg.profiles import DEFAULT_LLM, resolve_profile
    from tidyscene.aeg.settings import DEFAULT_PRESET, configure
    from tidyscene.ask.answers import truth_answer
    from tidyscene.ask.household import Household, with_household
    from tidyscene.ask.loop import LEAVE, Asking, _Kept, apply_answer, check_choice, tidy_asking
    from tidyscene.ask.questions import AskParams, Ranked, open_objects, question
    from tidyscene.paths import HOUSEKEEP_DIR
    from tidyscene.prefs.judge import with_preferences
    from tidyscene.scene.hierarchy import build_areas
    from tidyscene.scene.importers.housekeep import import_episode, read_episodes

    files = episodes or sorted((HOUSEKEEP_DIR / "episodes").glob(f"{SPLIT}__*.json.gz"))
    if synthetic is not None:
        files = synthetic_houses(synthetic)
    choice, s = configure(DEFAULT_PRESET)
    prof = resolve_profile(DEFAULT_LLM, choice=choice, progress=False)
    params = AskParams(calibration=chain)
    task = "tidy the house"
    with open(out, "a", encoding="utf-8") as fh:
        for f in files:
            idx = list(range(len(read_episodes(f)["episodes"])))
            random.Random(f"{f.name}:0").shuffle(idx)
            memory = Household()
            for e in sorted(idx[lo:hi]):
                g, truth = import_episode(f, e)
                g = with_household(build_areas(g), memory)
                answer = truth_answer(truth)
                models = replace(prof, judge=_Kept(prof.judge))  # as the loop does
                p0 = tidy(g, models, s, progress=False, explain=False)
                base, ok0 = _net(p0, truth)
                found = open_objects(p0, p0.aeg, params, models.judge, task)
                by = truth.by_object()
                moves = {m.object: m.to for m in p0.moves}
                wrapped = with_preferences(prof.judge, p0.aeg, language_model=False)
                rows = []
                for o in found:
                    q = question(p0.aeg, Ranked(o, o.u, ()), wrapped, params, task)
                    ch = check_choice(p0.aeg, q, answer(q)) or LEAVE
                    p1 = tidy(apply_answer(p0.aeg, q, ch), models, s, progress=False,
                              explain=False)
                    net, ok1 = _net(p1, truth)
                    t = by.get(o.object)
                    rows.append({
                        "object": o.object, "kind": o.kind, "u": o.u, "features": o.features(),
                        "here": o.here_score, "top": o.top, "lead": o.lead,
                        "misplaced": t.misplaced if t else None,
                        "target_ok": (moves[o.object] in t.correct) if t and o.kind == "move"
                        else None,
                        "answer": ch, "net": net,
                        "changed": sorted(x for x in ok1 if ok1[x] != ok0.get(x))})
                # the chain's own step: its rule's question, as bench ask asks it
                p = tidy_asking(g, prof, s, Asking(n=1, answer=answer, household=memory,
                                                   params=params), progress=False, explain=False)
                net, _ = _net(p, truth)
                asked = [i["object"] for i in p.usage["questions"]["items"]]
                mine = [r for r in rows if r["object"] in asked]
                check = (mine[0]["net"] == net) if mine else (net == base)
                fh.write(json.dumps({"house": f.name, "episode": e, "base": base, "net": net,
                                     "asked": asked, "check": check, "open": rows}) + "\n")
                fh.flush()


def collect_check(out: Path, sets: list[str], seed: int = 0) -> None:
    """The same records for the commonsense check's houses (:mod:`tidyscene.prior.asking`):
    each house laid out with every object on a wrong place (``seed``), its first draft's open
    objects, what the key says of each (every object is misplaced; for a move, is the target
    acceptable; ``top_ok``: is the judge's top place acceptable) and the house's ``net`` had
    the one question been about it, the answer the key's first place as ``prior check --ask``
    answers: the objects the plan leaves on an acceptable place (every object starts on a
    wrong one, so that is fixed - broken, as an episode's ``net``; ``base``: the draft's). One line
    per house, its ``house`` the set's name (and the house's, for a set of several), so the
    fit's leave-one-house-out is leave-one-set-out."""
    from tidyscene.aeg.pipeline import tidy
    from tidyscene.aeg.profiles import DEFAULT_LLM, resolve_profile
    from tidyscene.aeg.settings import DEFAULT_PRESET, configure
    from tidyscene.ask.loop import LEAVE, _Kept, apply_answer, check_choice
    from tidyscene.ask.questions import AskParams, Ranked, open_objects, question
    from tidyscene.prefs.judge import with_preferences
    from tidyscene.prior.asking import key_answer, layout, top_misses
    from tidyscene.prior.check import load_check

    choice, s = configure(DEFAULT_PRESET)
    prof = resolve_profile(DEFAULT_LLM, choice=choice, progress=False)
    params, task = AskParams(), "tidy the house"
    with open(out, "a", encoding="utf-8") as fh:
        for name in sets:
            check = load_check(name)
            for house in check.houses:
                lay = layout(house, seed)
                objects, answer = lay.objects, key_answer(lay)
                models = replace(prof, judge=_Kept(prof.judge))

                def right(p, lay=lay, house=house) -> dict[str, bool]:
                    to = {m.object: m.to for m in p.moves}
                    return {i: lay.places.get(to.get(i, lay.scene.support_of(i)))
                            in house.objects[o] for o, i in lay.ids.items()}

                p0 = tidy(lay.scene, models, s, progress=False, explain=False)
                ok0 = right(p0)
                top = top_misses(lay, p0.aeg, prof.judge)
                found = open_objects(p0, p0.aeg, params, models.judge, task)
                moves = {m.object: m.to for m in p0.moves}
                wrapped = with_preferences(prof.judge, p0.aeg, language_model=False)
                rows = []
                for o in found:
                    obj = objects[o.object]
                    q = question(p0.aeg, Ranked(o, o.u, ()), wrapped, params, task)
                    ch = check_choice(p0.aeg, q, answer(q)) or LEAVE
                    ok1 = right(tidy(apply_answer(p0.aeg, q, ch), models, s, progress=False,
                                     explain=False))
                    rows.append({
                        "object": o.object, "kind": o.kind, "u": o.u, "features": o.features(),
                        "here": o.here_score, "top": o.top, "lead": o.lead, "misplaced": True,
                        "target_ok": (lay.places.get(moves[o.object]) in house.objects[obj])
                        if o.kind == "move" else None,
                        "top_ok": top[obj] is None, "answer": ch,
                        "net": sum(ok1.values()),
                        "changed": sorted(x for x in ok1 if ok1[x] != ok0[x])})
                tag = name if len(check.houses) == 1 else f"{name}:{house.name}"
                fh.write(json.dumps({"house": tag, "episode": 0, "base": sum(ok0.values()),
                                     "net": 0, "asked": [], "check": True, "open": rows}) + "\n")
                fh.flush()


def outcomes(r: dict) -> tuple[bool, bool]:
    """(asking fixes it, asking saves a correct object from a wrong move)."""
    if r["kind"] == "unsure":
        return bool(r["misplaced"]), False
    wrong = not r["target_ok"]
    return bool(r["misplaced"] and wrong), bool(not r["misplaced"] and wrong)


class Kept:
    """A model of shipped weights, read as the rule reads it, with sklearn's
    ``predict_proba``: ``fit --familiar NAME`` keeps those models for the houses named as the
    train houses. ``coef`` is over ``names``; the features the model does not read weigh 0."""

    def __init__(self, model: dict, names: tuple[str, ...], features: tuple[str, ...]):
        self.coef = [dict(zip(names, model["coef"], strict=True)).get(f, 0.0) for f in features]
        self.intercept = float(model["intercept"])
        self.record = {"coef": self.coef, "intercept": self.intercept, "n": model["n"],
                       "rate": model["rate"]}

    def predict_proba(self, x):
        import numpy as np

        z = self.intercept + np.asarray(x, dtype=float) @ np.asarray(self.coef)
        p = 1.0 / (1.0 + np.exp(-z))
        return np.stack([1.0 - p, p], axis=1)


def kept_models(name: str, features: dict) -> dict[str, Kept]:
    """The models of the shipped weights ``name`` (``ask/weights/NAME.json``) over
    ``features`` (each kind's names must include the ones those weights read)."""
    from tidyscene.ask.questions import WEIGHTS

    data = json.loads((WEIGHTS / f"{name}.json").read_text(encoding="utf-8"))
    out = {}
    for k, m in data["models"].items():
        kind = k.split("_")[0]
        names = tuple(data["features"][kind])
        if not set(names) <= set(features[kind]):
            raise SystemExit(f"--familiar {name}: {k} reads {names}, not all fit here")
        out[k] = Kept(m, names, tuple(features[kind]))
    return out


def _logistic(x, y, reg: float):
    from sklearn.linear_model import LogisticRegression

    return LogisticRegression(C=reg, max_iter=3000).fit(x, y)


#: what each model reads (:meth:`tidyscene.ask.questions.Open.features`' names)
FEATURES = {
    "unsure": ("here", "top", "towers_here", "towers_top", "pull_here", "pull_top"),
    "move": ("here", "top", "lead", "towers_here", "towers_top", "pull_here", "pull_top"),
}


def _x(r: dict, features: dict) -> list[float]:
    return [r["features"][n] for n in features[r["kind"]]]


def _part(r: dict, by_reading: bool) -> str:
    """Which models read an open object: ``""`` (one set for every house), or with
    ``by_reading`` ``"novel:"`` for a house named otherwise than the train houses."""
    return "novel:" if by_reading and r["features"].get("novel") else ""


def worth(models: dict, r: dict, save_weight: float, features: dict,
          by_reading: bool = False) -> float:
    """``u`` of an open object under fitted ``models`` (sklearn), as the rule computes it."""
    x = [_x(r, features)]
    at = _part(r, by_reading)
    if r["kind"] == "unsure":
        return float(models[f"{at}unsure_fix"].predict_proba(x)[0, 1])
    return min(1.0, float(models[f"{at}move_fix"].predict_proba(x)[0, 1]
                          + save_weight * models[f"{at}move_save"].predict_proba(x)[0, 1]))


def _total(diffs: list[float], seed: int = 0) -> str:
    """A per-episode difference's total with its 95 % bootstrap interval."""
    rng = random.Random(seed)
    n = len(diffs)
    boot = sorted(sum(diffs[rng.randrange(n)] for _ in range(n)) for _ in range(2000))
    return f"{sum(diffs):+.1f} ({boot[50]:+.0f}..{boot[1949]:+.0f})" if n else "+0"


def fit(paths: list[Path], write: Path | None, reg: float = 10.0, save_weight: float = 1.0,
        move_lead: float = 100.0, features: dict | None = None,
        by_reading: bool = False, familiar: str | None = None) -> None:
    """The models (module docstring) over the ``outcomes`` data; ``reg``: scikit-learn's C
    (inverse regularisation); ``features``: what each kind's models read. ``by_reading``: two
    sets of models, one for the houses named as the train houses (fit on those houses' open
    objects only: every train episode and the check houses named so) and one for the houses
    named otherwise (``"novel:..."``, fit on every open object), each held-out object
    predicted by its own set. ``familiar``: the models for the houses named as the train houses
    are not fit but those of the shipped weights of that name (``ask-v4`` keeps ``ask-v3``'s:
    refit there, they measured worse on ``bench ask``, docs/ask.md)."""
    import numpy as np
    from sklearn.metrics import log_loss

    features = features or FEATURES
    eps = [json.loads(x) for path in paths
           for x in path.read_text(encoding="utf-8").splitlines() if x.strip()]
    for d in eps:  # the open objects the rule sees
        d["open"] = [r for r in d["open"] if r["kind"] == "unsure" or r["lead"] < move_lead]
    rows = [dict(r, house=d["house"]) for d in eps for r in d["open"]]
    houses = sorted({d["house"] for d in eps})
    models, held = {}, {h: {} for h in houses}
    parts = ("", "novel:") if by_reading else ("",)
    kept = kept_models(familiar, features) if familiar else {}
    for kind, targets in (("unsure", ("fix",)), ("move", ("fix", "save"))):
        rs = [r for r in rows if r["kind"] == kind]
        x = np.array([_x(r, features) for r in rs])
        h = np.array([r["house"] for r in rs])
        mine = np.array([_part(r, by_reading) for r in rs])
        for name in targets:
            y = np.array([outcomes(r)[0 if name == "fix" else 1] for r in rs])
            p, base = np.zeros(len(y)), np.zeros(len(y))
            for at in parts:
                # a part's models learn from its own houses ("novel:": from every house)
                use = mine == at if at == "" else np.ones(len(y), dtype=bool)
                for house in houses:
                    tr, te = use & (h != house), (mine == at) & (h == house)
                    m = kept[f"{kind}_{name}"] if at == "" and kept else _logistic(x[tr], y[tr],
                                                                                    reg)
                    held[house][f"{at}{kind}_{name}"] = m
                    if te.any():
                        p[te] = m.predict_proba(x[te])[:, 1]
                        base[te] = y[tr].mean()
            print(f"{kind} {name}: n={len(y)} rate {y.mean():.3f}  leave-one-house-out log loss "
                  f"{log_loss(y, p):.3f} (base rate {log_loss(y, base):.3f})")
            hk = np.array([str(v).startswith(f"{SPLIT}__") for v in h])
            for part, on in (("Housekeep", hk), ("check sets", ~hk)):
                if on.any() and not on.all():
                    print(f"  {part}: n={int(on.sum())} rate {y[on].mean():.3f}  log loss "
                          f"{log_loss(y[on], p[on], labels=[0, 1]):.3f} (base rate "
                          f"{log_loss(y[on], base[on], labels=[0, 1]):.3f})")
            for at in parts:
                use = mine == at if at == "" else np.ones(len(y), dtype=bool)
                if at == "" and kept:
                    models[f"{kind}_{name}"] = kept[f"{kind}_{name}"].record
                    continue
                m = _logistic(x[use], y[use], reg)
                models[f"{at}{kind}_{name}"] = {
                    "coef": [round(float(v), 4) for v in m.coef_[0]],
                    "intercept": round(float(m.intercept_[0]), 4),
                    "n": int(use.sum()), "rate": round(float(y[use].mean()), 4)}
    # the one question of each episode with two open objects or more, the models fit without
    # its house: the episode's net had the rule asked it, against list order, random order
    # (expected), the chain's own question and the best one could ask
    print("episodes with >= 2 open objects, the models fit without the house: net per rule; "
          "this rule minus list / random / the chain's rule (95 % bootstrap)")
    # the Housekeep houses and the check houses (collect_check) each as a group too
    train = [h for h in houses if h.startswith(f"{SPLIT}__")]
    checks = [h for h in houses if h not in train]
    groups = [(houses, "all")]
    if train and checks:
        groups += [(train, "Housekeep"), (checks, "check sets")]
    for group, name in (*groups, *(([h], h) for h in houses)):
        mine = [d for d in eps if d["house"] in group and len(d["open"]) >= 2]
        got: dict[str, list[float]] = {"value": [], "list": [], "random": [], "chain": [],
                                       "best": []}
        for d in mine:
            o = d["open"]
            pick = max(o, key=lambda r, d=d: (worth(held[d["house"]], r, save_weight,
                                                   features, by_reading), r["object"]))
            got["value"].append(pick["net"])
            got["list"].append(o[0]["net"])
            got["random"].append(float(np.mean([r["net"] for r in o])))
            got["chain"].append(next((r["net"] for r in o if r["object"] in d["asked"]),
                                     d["net"]))
            got["best"].append(max(r["net"] for r in o))
        print(f"  {name}: {len(mine)} episodes; " + ", ".join(
            f"{k} {sum(v):.0f}" for k, v in got.items()) + "; value - " + ", ".join(
            f"{k} {_total([a - b for a, b in zip(got['value'], got[k], strict=True)])}"
            for k in ("list", "random", "chain")))
    if write:
        n_train = sum(d["house"] in train for d in eps)
        fit_on = f"{n_train} train episodes ({len(train)} houses)"
        source = "the train houses"
        if checks:
            fit_on += f" and the first drafts of {len(checks)} check houses"
            source = "the train houses and the check houses"
        if kept:
            fit_on += (f"; for houses named as the train houses the models of {familiar}")
        if by_reading:  # the houses each part's models learned from, in words
            source = {"": "the train houses" if kept or not checks else source,
                      "novel:": source}
        data = {"format": "tidyscene.ask-calibration", "version": 2,
                "features": {k: list(v) for k, v in features.items()},
                "fit": f"benchmarks/ask_calibration.py fit on {fit_on}, C = {reg}",
                "source": source, "models": models}
        write.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
        print(f"wrote {write}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    o = sub.add_parser("outcomes", help="every open object's whole outcome in a chain")
    o.add_argument("--out", type=Path, required=True)
    o.add_argument("--lo", type=int, default=280)
    o.add_argument("--hi", type=int, default=380)
    o.add_argument("--episodes", type=Path, action="append")
    o.add_argument("--chain", default="ask-v2", help="the weights of the chain's own rule")
    o.add_argument("--synthetic-seed", type=int, default=None,
                   help="the five synthetic train houses drawn with this seed")
    c = sub.add_parser("check", help="the same records for the commonsense check's houses")
    c.add_argument("--out", type=Path, required=True)
    c.add_argument("sets", nargs="+", help="check sets (prior check --set names)")
    f = sub.add_parser("fit")
    f.add_argument("data", type=Path, nargs="+", help="collected files (train houses only)")
    f.add_argument("--write", type=Path)
    f.add_argument("--C", type=float, default=10.0, dest="c",
                   help="inverse regularisation strength of the logistic models")
    for kind in FEATURES:
        f.add_argument(f"--{kind}-features", default=",".join(FEATURES[kind]),
                       help=f"what the {kind} models read (Open.features' names)")
    f.add_argument("--by-reading", action="store_true",
                   help="one set of models for houses named as the train houses, one for others")
    f.add_argument("--familiar", help="with --by-reading: keep these shipped weights' models "
                   "for the houses named as the train houses (e.g. ask-v3)")
    f.add_argument("--save-weight", type=float, default=1.0,
                   help="what keeping a correct object from a wrong move is worth (the rule's)")
    a = ap.parse_args()
    if a.cmd == "outcomes":
        collect_outcomes(a.out, a.lo, a.hi, a.episodes, a.chain, a.synthetic_seed)
    elif a.cmd == "check":
        collect_check(a.out, a.sets)
    else:
        fit(a.data, a.write, a.c, a.save_weight,
            features={k: tuple(x for x in getattr(a, f"{k}_features").split(",") if x)
                      for k in FEATURES}, by_reading=a.by_reading, familiar=a.familiar)


if __name__ == "__main__":
    main()
