"""How far two people agree on where things go in a house, and the judge against each of them.

For every naming set with a second key (``prior/data/naming/second/``, written blind from what the
judge sees): the share of objects whose second writer's first choice the first writer accepts
(and the other way round) -- the people's top-1 -- beside the judge's top-1 against the first key
(what ``tidyscene prior check`` prints), the second, either and both. Where people agree about as
often as the judge does, a miss is the household's taste; where they agree far more often, it is
the judge's.

    .venv/bin/python benchmarks/naming_agreement.py [--sets plain5,mixed5] [--llm prior] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys

from tidyscene.aeg.profiles import make_judge
from tidyscene.errors import InputError
from tidyscene.prior.agreement import agreement, second_keys

COLUMNS = (("second_in_first", "2nd in 1st"), ("first_in_second", "1st in 2nd"),
           ("judge_first", "judge 1st"), ("judge_second", "judge 2nd"),
           ("judge_either", "judge either"), ("judge_both", "judge both"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sets", default=",".join(second_keys()),
                    help="comma-separated naming sets (default: all with a second key)")
    ap.add_argument("--llm", default="prior", help="the judge, as `prior check --llm`")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    judge = make_judge(args.llm, None, progress=False)
    try:
        rows = [agreement(judge, s) for s in args.sets.split(",") if s]
    except InputError as e:
        print(f"naming_agreement: error: {e}", file=sys.stderr)
        sys.exit(2)
    if args.json:
        print(json.dumps({"llm": args.llm, "sets": [r.as_dict() for r in rows]}, indent=2))
        return
    print(f"{'set':10}{'objects':>8}" + "".join(f"{t:>14}" for _, t in COLUMNS))
    for r in rows:
        print(f"{r.set:10}{r.objects:>8}"
              + "".join(f"{getattr(r, k) / r.objects:>14.1%}" for k, _ in COLUMNS))
    for r in rows:
        print(f"\n{r.set}: people differ on {len(r.people_differ)}; "
              f"judge misses both keys on {len(r.judge_misses)}")
        for o, top in r.judge_misses.items():
            print(f"  judge: {o} -> {top}")
        for o, d in r.people_differ.items():
            print(f"  people: {o}: 1st {d['first places']}, 2nd {d['second places']}")


if __name__ == "__main__":
    main()
