"""Audit of every text shown or read about the seen naming sets' houses: how many texts are false or
unreadable, per set and kind.

Each seen naming set's house (``explain_checks.SEEN_SETS``) is laid out as a scene
(:func:`tidyscene.prior.check.house_scene`) and tidied with a profile (the default ``prior``,
or e.g. ``embedded`` with ``--fast``: SmolLM2 writes), then every text is checked:

* ``move``: each move's analysis (``tests/aeg/explain_checks``: the stated reason matches the
  scores and rules; every "the X in the Y" is a receptacle of that room; what the target holds
  and is near is true; no identifier; no prompt echo);
* ``other``: the reasons for leaving flagged things in place and the detection analyses;
* ``affordance``: every affordance field of the AEG (what ``graph show``, the report and a
  language-model judge read): no identifier or raw name, no id beside a name no other node
  shares, every "the X in the Y" a place of the scene;
* ``question``: the question (and its numbered options) ``tidy --ask`` and ``prior check
  --ask`` would put about every open object: no identifier or raw name, the verb agrees;
* ``rank`` and ``detect``: the terminal tables of ``tidyscene rank`` and ``tidyscene detect``
  (ids aside): no identifier or raw name, every "X in the Y" a place of the scene.

    PYTHONPATH=src python benchmarks/text_audit.py [--sets a,b] [--llm embedded --fast]
        [--show 5]

Exit 1 when any fault is found. By default every seen set (``explain_checks.SEEN_SETS``); the
sets written blind are read only when named.
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "aeg"))
KINDS = ("move", "other", "affordance", "question", "rank", "detect")


def question_faults(plan, g, judge) -> list[tuple[str, str]]:
    from explain_checks import question_problems

    from tidyscene.ask.questions import AskParams, open_objects, question, rank_open

    params = AskParams()
    out = []
    for r in rank_open(g, open_objects(plan, g, params, judge), params):
        q = question(g, r, judge, params, "tidy the house")
        problems = question_problems(q, g)
        if problems:
            out.append((q.object, "; ".join(problems)))
    return out


def table_faults(cmd: str, scene: Path, g) -> list[tuple[str, str]]:
    """The faults of ``tidyscene CMD SCENE``'s table (run in this process: one model load)."""
    from explain_checks import text_problems
    from typer.testing import CliRunner

    from tidyscene.cli import _register, app

    _register()
    res = CliRunner().invoke(app, [cmd, str(scene)], env={"COLUMNS": "400"})
    if res.exit_code != 0:
        return [("-", f"{cmd} failed: {res.output.strip()[-300:]}")]
    out = []
    for line in res.output.splitlines():
        if str(scene) in line:  # the title: the file's path
            continue
        cells = [c.strip() for c in re.split(r"[│┃|]", line) if c.strip()]
        for c in cells:
            # a cell names a place as "X in the Y": read as "the X in the Y"
            problems = text_problems("the " + c, g, ids_ok=True)
            if problems:
                out.append((c[:60], "; ".join(problems)))
    return out


def audit(name: str, profile, settings, tmp: Path) -> dict[str, list[tuple[str, str]]]:
    from explain_checks import (
        affordance_problems,
        naming_problems,
        other_problems,
        reason_problems,
    )

    from tidyscene.aeg.pipeline import tidy
    from tidyscene.prior.check import NAMING_SETS, house_scene, load_check
    from tidyscene.scene.io import save_scene

    g0 = house_scene(load_check(NAMING_SETS[name]).houses[0])
    plan = tidy(g0, profile, settings, progress=False)
    g = plan.aeg
    faults: dict[str, list[tuple[str, str]]] = defaultdict(list)
    for m in plan.moves:
        # the stated-reason check reads the default's reasons (the judge's best, the safe-move
        # rules); a move the writer decided says "the writer's choice", or the writer's words
        reason = reason_problems(plan, m, profile.judge) if m.decided_by != "writer" else []
        problems = reason + naming_problems(plan, m)
        if problems:
            faults["move"].append((m.object, "; ".join(problems)))
    faults["other"] += [("-", p) for p in other_problems(plan)]
    faults["affordance"] += [(k, "; ".join(v)) for k, v in affordance_problems(g).items()]
    faults["question"] += question_faults(plan, g0, profile.judge)
    scene = tmp / f"{name}.json"
    save_scene(g0, scene)
    if profile.spec == "prior":  # the tables of the default profile's commands
        faults["rank"] += table_faults("rank", scene, g0)
        faults["detect"] += table_faults("detect", scene, g0)
    faults["_moves"] = [("-", str(len(plan.moves)))]
    # what the checks of aeg.explain replaced (a writer's analyses and affordances) and why
    texts = plan.usage.get("texts") or {}
    written = sum(m.decided_by == "writer" for m in plan.moves)
    faults["_replaced"] = [("-", f"writer decided {written} moves; texts {texts}")]
    faults["_replaced"] += [(k, "; ".join(v)) for k, v in
                            (g.meta.get("aeg") or {}).get("replaced_texts", {}).items()]
    return faults


#: a problem's kind, for the summary: the first words the checks start it with
_FAULT = re.compile(r"^(?:\w+: )?(identifier|raw name|names the|the id of the one|"
                    r"'where do(?:es)?'|not a question|two full stops|says|shows|echoes|"
                    r"does not name|no stated|stops|gives no|names ids)")


def fault_kinds(problems: str) -> list[str]:
    """The kinds of the problems of one text (joined by "; ")."""
    out = []
    for p in problems.split("; "):
        m = _FAULT.match(p)
        out.append(m.group(1).strip("'") if m else p[:30])
    return list(dict.fromkeys(out))


def main() -> None:
    from explain_checks import SEEN_SETS

    from tidyscene.aeg.profiles import resolve_profile
    from tidyscene.aeg.settings import Settings, configure
    from tidyscene.prior.check import NAMING_SETS

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sets", help="comma-separated sets (default: every seen set)")
    ap.add_argument("--llm", default="prior")
    ap.add_argument("--fast", action="store_true", help="the fast preset (lazy enhancement)")
    ap.add_argument("--show", type=int, default=3, help="faults shown per set and kind")
    ap.add_argument("--replaced", action="store_true",
                    help="also show what the text checks replaced, and why")
    args = ap.parse_args()
    sets = args.sets.split(",") if args.sets else list(SEEN_SETS)
    unknown = [s for s in sets if s not in NAMING_SETS]
    if unknown:
        raise SystemExit(f"--sets: no naming set {', '.join(unknown)} "
                         f"(known: {', '.join(NAMING_SETS)})")
    preset = "fast" if args.fast else "full"
    profile = resolve_profile(args.llm, preset=preset, progress=False)
    _, settings = configure(preset) if args.fast else (None, Settings())
    total = Counter()
    kinds = Counter()  # texts per (kind of text, kind of fault)
    print(f"{'set':12} {'moves':>5} " + " ".join(f"{k:>10}" for k in KINDS))
    with tempfile.TemporaryDirectory(prefix="text-audit-") as t:
        for name in sets:
            f = audit(name, profile, settings, Path(t))
            moves = f.pop("_moves")[0][1]
            replaced = f.pop("_replaced")
            print(f"{name:12} {moves:>5} " + " ".join(f"{len(f[k]):>10}" for k in KINDS),
                  flush=True)
            for k in KINDS:
                total[k] += len(f[k])
                for _, p in f[k]:
                    kinds.update(f"{k}: {x}" for x in fault_kinds(p))
                for oid, p in f[k][: args.show]:
                    print(f"    {k}: {oid}: {p}")
            if args.replaced:
                for oid, p in replaced[: args.show + 1]:
                    print(f"    replaced: {oid}: {p}")
    print(f"{'total':12} {'':>5} " + " ".join(f"{total[k]:>10}" for k in KINDS))
    for k, n in sorted(kinds.items()):
        print(f"  texts with {k}: {n}")
    sys.exit(1 if sum(total.values()) else 0)


if __name__ == "__main__":
    main()
