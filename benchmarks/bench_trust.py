"""Can a person trust the default ``tidy``? The runner of :mod:`tidyscene.trust`.

``cv``: the safe-move rules chosen by cross-validation on the train houses' tables
(:func:`tidyscene.trust.select.cv`); ``--synthetic`` adds the five train houses that ship
no episodes, ``--unseen-gate`` chooses on the normal and gate-open tables summed.
``val``: the default ``tidy`` on val episodes scored against their truth
(:func:`tidyscene.trust.heldout.val`). ``all``: ``cv``, then ``val`` with the rule it
chose (one command when the judge changes: ``--llm SPEC``). ``writer``: does a language model
deciding among the safe candidates beat the judge's best, on the train houses. ``wall``: the
default ``tidy`` as a person runs it (a fresh CLI process per val episode).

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
from pathlib import Path

from tidyscene.trust.heldout import val, wall, writer
from tidyscene.trust.select import KEYS, cv, rule_settings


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
    print(f"  pooled CV of the base rule (margin x bar x lead): {res['cv_pooled_base']}")
    print(f"  no rules (every flagged object to the judge's best): {res['unsafe']}")
    print(f"  the rule in aeg/safety.py now: {res['on_main']}")
    print(f"  base rule chosen on all train houses: {res['base']}")
    print(f"  chosen on all train houses: {res['chosen']}")
    if res.get("unseen_gate"):
        for k in ("on_main", "base", "chosen"):
            print(f"  {k}, halves: {res[k]['halves']}")


def _brief(c: dict) -> str:
    return " ".join(f"{k}={c[k]}" for k in (*KEYS, "moved", "moved_misplaced", "moved_correct",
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
