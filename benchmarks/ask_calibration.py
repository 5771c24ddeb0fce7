"""How often asking about an open object pays: the calibration of the question rule, fit on
train houses only (``src/tidyscene/ask/weights/ask-v2.json``, read by
:func:`tidyscene.ask.questions.chances`).

``collect``: for each shipped Housekeep train house (or each file of ``--episodes``: the
synthetic train houses), the episodes at positions ``[lo, hi)`` of bench_trust's seeded order
(the default 100-179: disjoint from the positions ``tidyscene bench ask`` compares the rules
on), tidied in order as one value-rule chain with a household memory and one question per
episode (answers from each episode's truth), so the drafts look like the ones the loop meets
(the first design's rule chooses the chain's questions, so the data do not depend on the fit).
Before each question, every open object of the first draft (unsure objects, and every planned
move with a rival of another kind: ``move_lead`` 1000) is written with its features
(:meth:`tidyscene.ask.questions.Open.features`), what the truth says (misplaced; for a move: is
the target correct) and the generalisation weight ``g(o | c)`` between the open objects.

``fit`` (over one or more collected files, the moves the rule opens: lead under 100): per kind,
logistic regressions (scikit-learn, ``--C``) of "asking fixes it" (an unsure object that is
misplaced; a move of a misplaced object to a wrong place) and, for moves, "asking saves a
correct object from a wrong move"; leave-one-house-out log loss against the base rate is
printed, then, per house, what the one question of each first draft gains (fixes + saves) when
the models are fit without that house, against list and random order; the models fit on every
house are written. It also prints, per band of ``g``, how often the answer about ``c`` is right
for ``o`` when ``o``'s outcome is wrong (``helps``) and how often it is wrong for an ``o`` whose
outcome is right (``hurts``): the evidence for the weight of the spread term.

    python benchmarks/ask_calibration.py collect --out cal.jsonl     # ~15 min on 2 cores
    python benchmarks/ask_calibration.py collect --out syn.jsonl --lo 60 --hi 100 \
        --episodes ~/.cache/tidyscene/synth_episodes/train__Rs_int.json.gz ...  # the five
    python benchmarks/ask_calibration.py fit cal.jsonl syn.jsonl --C 10 --save-weight 1 \
        --write src/tidyscene/ask/weights/ask-v2.json
"""

from __future__ import annotations

import argparse
import json
import random
from pathlib import Path

SPLIT = "train"


def collect(out: Path, lo: int, hi: int, houses: list[int] | None,
            episodes: list[Path] | None = None) -> None:
    from tidyscene.aeg.profiles import DEFAULT_LLM, resolve_profile
    from tidyscene.aeg.settings import DEFAULT_PRESET, configure
    from tidyscene.ask.answers import truth_answer
    from tidyscene.ask.household import Household, with_household
    from tidyscene.ask.loop import Asking, tidy_asking
    from tidyscene.ask.questions import AskParams, generalisation, open_objects
    from tidyscene.paths import HOUSEKEEP_DIR
    from tidyscene.scene.hierarchy import build_areas
    from tidyscene.scene.importers.housekeep import import_episode, read_episodes

    files = episodes or sorted((HOUSEKEEP_DIR / "episodes").glob(f"{SPLIT}__*.json.gz"))
    choice, s = configure(DEFAULT_PRESET)
    prof = resolve_profile(DEFAULT_LLM, choice=choice, progress=False)
    wide = AskParams(move_lead=1000.0, calibrated=False)
    with open(out, "a", encoding="utf-8") as fh:
        for i, f in enumerate(files):
            if houses and i not in houses:
                continue
            idx = list(range(len(read_episodes(f)["episodes"])))
            random.Random(f"{f.name}:0").shuffle(idx)
            memory = Household()
            for e in sorted(idx[lo:hi]):
                g, truth = import_episode(f, e)
                g = with_household(build_areas(g), memory)
                by = truth.by_object()
                p0 = tidy_asking(g, prof, s, Asking(n=0, answer=lambda q: None),
                                 progress=False, explain=False)
                rows = []
                for o in open_objects(p0, p0.aeg, wide):
                    t = by.get(o.object)
                    if t is None:
                        continue
                    target_ok = None
                    if o.kind == "move":
                        m = next(m for m in p0.moves if m.object == o.object)
                        target_ok = m.to in t.correct
                    rows.append({"object": o.object, "kind": o.kind, "features": o.features(),
                                 "here": o.here_score, "top": o.top, "lead": o.lead,
                                 "misplaced": t.misplaced, "target_ok": target_ok,
                                 "correct": list(t.correct)})
                ids = [r["object"] for r in rows]
                pairs = {c: {k: round(v, 4) for k, v in generalisation(
                    p0.aeg, [x for x in ids if x != c], c).items()} for c in ids}
                # then the chain's step, for the memory: the first design's rule (the one the
                # shipped weights were collected with), so the data do not depend on the fit
                tidy_asking(g, prof, s, Asking(n=1, answer=truth_answer(truth), household=memory,
                                               params=AskParams(calibrated=False)),
                            progress=False, explain=False)
                fh.write(json.dumps({"house": f.name, "episode": e, "open": rows, "g": pairs})
                         + "\n")
                fh.flush()


def outcomes(r: dict) -> tuple[bool, bool]:
    """(asking fixes it, asking saves a correct object from a wrong move)."""
    if r["kind"] == "unsure":
        return bool(r["misplaced"]), False
    wrong = not r["target_ok"]
    return bool(r["misplaced"] and wrong), bool(not r["misplaced"] and wrong)


def _logistic(x, y, reg: float):
    from sklearn.linear_model import LogisticRegression

    return LogisticRegression(C=reg, max_iter=1000).fit(x, y)


def worth(models: dict, r: dict, save_weight: float) -> float:
    """``u`` of an open object under fitted ``models`` (sklearn), as the rule computes it."""
    x = [r["features"]]
    if r["kind"] == "unsure":
        return float(models["unsure_fix"].predict_proba(x)[0, 1])
    return float(models["move_fix"].predict_proba(x)[0, 1]
                 + save_weight * models["move_save"].predict_proba(x)[0, 1])


def fit(paths: list[Path], write: Path | None, reg: float = 1.0, save_weight: float = 1.0,
        move_lead: float = 100.0) -> None:
    """The models (module docstring); ``reg``: scikit-learn's C (inverse regularisation)."""
    import numpy as np
    from sklearn.metrics import log_loss

    eps = [json.loads(x) for path in paths
           for x in path.read_text(encoding="utf-8").splitlines() if x.strip()]
    # the open objects the shipped rule sees (the collection opened every move: move_lead 1000)
    for d in eps:
        d["open"] = [r for r in d["open"] if r["kind"] == "unsure" or r["lead"] < move_lead]
    rows = [dict(r, house=d["house"]) for d in eps for r in d["open"]]
    houses = sorted({d["house"] for d in eps})
    models, held = {}, {h: {} for h in houses}
    for kind, targets in (("unsure", ("fix",)), ("move", ("fix", "save"))):
        rs = [r for r in rows if r["kind"] == kind]
        x = np.array([r["features"] for r in rs])
        h = np.array([r["house"] for r in rs])
        for name in targets:
            y = np.array([outcomes(r)[0 if name == "fix" else 1] for r in rs])
            p, base = np.zeros(len(y)), np.zeros(len(y))
            for house in houses:
                tr = h != house
                m = _logistic(x[tr], y[tr], reg)
                held[house][f"{kind}_{name}"] = m
                if (~tr).any():
                    p[~tr] = m.predict_proba(x[~tr])[:, 1]
                    base[~tr] = y[tr].mean()
            print(f"{kind} {name}: n={len(y)} rate {y.mean():.3f}  leave-one-house-out log loss "
                  f"{log_loss(y, p):.3f} (base rate {log_loss(y, base):.3f})")
            m = _logistic(x, y, reg)
            models[f"{kind}_{name}"] = {"coef": [round(float(v), 4) for v in m.coef_[0]],
                                        "intercept": round(float(m.intercept_[0]), 4),
                                        "n": int(len(y)), "rate": round(float(y.mean()), 4)}
    # the one question of each first draft, the models fit without its house: what it gains
    # (a fix, or a correct object kept from a wrong move) against the first open object
    # (list order) and a random one (expected)
    print("first draft, one question (models fit without the house): fixed + kept = gained")
    total = {"value": [0, 0], "list": [0, 0], "random": [0.0, 0.0]}
    for house in houses:
        mine = [d for d in eps if d["house"] == house and d["open"]]
        got = {"value": [0, 0], "list": [0, 0], "random": [0.0, 0.0]}
        for d in mine:
            pick = max(d["open"], key=lambda r: worth(held[house], r, save_weight))
            for rule, r in (("value", pick), ("list", d["open"][0])):
                f, k = outcomes(r)
                got[rule][0] += f
                got[rule][1] += k
            got["random"][0] += float(np.mean([outcomes(r)[0] for r in d["open"]]))
            got["random"][1] += float(np.mean([outcomes(r)[1] for r in d["open"]]))
        for rule, (f, k) in got.items():
            total[rule][0] += f
            total[rule][1] += k
        print(f"  {house}: {len(mine)} episodes; " + "; ".join(
            f"{rule} {f:.0f} + {k:.0f} = {f + k:.0f}" for rule, (f, k) in got.items()))
    print("  all: " + "; ".join(f"{rule} {f:.0f} + {k:.0f} = {f + k:.0f}"
                                for rule, (f, k) in total.items()))
    bands = [(0, 0.1), (0.1, 0.5), (0.5, 0.9), (0.9, 1.01)]
    tally = {b: [0, 0, 0] for b in bands}
    for d in eps:
        by = {r["object"]: r for r in d["open"]}
        for c, gs in d["g"].items():
            for o, v in gs.items():
                if c not in by or o not in by:  # a move with a lead of move_lead or more
                    continue
                rc, ro = by[c], by[o]
                share = bool(set(rc["correct"]) & set(ro["correct"]))
                o_wrong = outcomes(ro)[0] or outcomes(ro)[1]
                b = next(b for b in bands if b[0] <= v < b[1])
                tally[b][0] += 1
                tally[b][1] += o_wrong and rc["misplaced"] and share
                tally[b][2] += (not o_wrong) and not share
    for b, (n, helps, hurts) in tally.items():
        if n:
            print(f"g in [{b[0]}, {b[1]}): {n} pairs, helps {helps / n:.2f}, hurts {hurts / n:.2f}")
    if write:
        data = {"format": "tidyscene.ask-calibration", "version": 1,
                "features": {"unsure": ["here/100", "best other place/100"],
                             "move": ["here/100", "target/100", "lead/100 (0..1)"]},
                "fit": f"benchmarks/ask_calibration.py fit on {len(eps)} train episodes "
                       f"({len(houses)} houses), C = {reg}",
                "models": models}
        write.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
        print(f"wrote {write}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("collect")
    c.add_argument("--out", type=Path, required=True)
    c.add_argument("--lo", type=int, default=100)
    c.add_argument("--hi", type=int, default=180)
    c.add_argument("--house", type=int, action="append", help="only these train houses (0-2)")
    c.add_argument("--episodes", type=Path, action="append",
                   help="these episode files instead of the shipped train houses (repeat): the "
                        "synthetic train houses that --split train+synthetic writes")
    f = sub.add_parser("fit")
    f.add_argument("data", type=Path, nargs="+", help="collected files (train houses only)")
    f.add_argument("--write", type=Path)
    f.add_argument("--C", type=float, default=1.0, dest="c",
                   help="inverse regularisation strength of the logistic models")
    f.add_argument("--save-weight", type=float, default=1.0,
                   help="what keeping a correct object from a wrong move is worth (the rule's)")
    a = ap.parse_args()
    if a.cmd == "collect":
        collect(a.out, a.lo, a.hi, a.house, a.episodes)
    else:
        fit(a.data, a.write, a.c, a.save_weight)


if __name__ == "__main__":
    main()
