"""Are the plans of this checkout the same as a saved set? For speed work that must not change
behaviour.

``tidyscene tidy --llm prior`` on the demo scene, five val episodes (val__Ihlen_1 0-2,
val__Merom_1 0-1) and benchmarks/bench_scale.py's synthetic 1k and 10k houses; each plan file
and ``--json`` output is kept without its timing keys (``usage.seconds``,
``usage.wall_seconds``, ``output_seconds``).

    PYTHONPATH=src python scripts/same_plans.py save DIR       # before the change
    PYTHONPATH=src python scripts/same_plans.py check DIR      # after it: exit 1 on a difference
    ... [--only demo,house_1000]                               # a subset of the cases
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXE = Path(sys.executable).parent / "tidyscene"
EPISODES = ROOT / "src/tidyscene/data/housekeep/episodes"
VAL = (("val__Ihlen_1", 0), ("val__Ihlen_1", 1), ("val__Ihlen_1", 2), ("val__Merom_1", 0),
       ("val__Merom_1", 1))
CASES = ("demo", *(f"{h}_{e}" for h, e in VAL), "house_1000", "house_10000")


def untimed(d: dict) -> dict:
    """The output without what differs from run to run on the same input: the timings."""
    d = dict(d)
    d.pop("output_seconds", None)
    if isinstance(d.get("usage"), dict):
        d["usage"] = {k: v for k, v in d["usage"].items() if k not in ("seconds", "wall_seconds")}
    return d


def scene(case: str, tmp: Path) -> Path:
    """The scene file of one case, written into ``tmp`` when it is generated."""
    if case == "demo":
        return ROOT / "examples" / "merom_1_ep0.json"
    out = tmp / f"{case}.json"
    if case.startswith("house_"):
        sys.path.insert(0, str(ROOT / "benchmarks"))
        from bench_scale import synthetic_scene

        out.write_text(json.dumps(synthetic_scene(int(case.split("_")[1]), one_room=False)))
        return out
    house, ep = case.rsplit("_", 1)
    src = EPISODES / f"{house}_int.json.gz"
    subprocess.run([str(EXE), "graph", "import", "housekeep", str(src), "--episode", ep, "-o",
                    str(out)], check=True, capture_output=True)
    return out


def run(case: str, tmp: Path, cache: Path) -> dict:
    plan = tmp / f"{case}.plan.json"
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "TIDYSCENE_CACHE_DIR": str(cache)}
    p = subprocess.run([str(EXE), "tidy", str(scene(case, tmp)), "--llm", "prior", "-o",
                        str(plan), "--json"], capture_output=True, text=True, env=env)
    if p.returncode != 0:
        raise SystemExit(f"{case}: tidy failed (exit {p.returncode}): {p.stderr[-2000:]}")
    return {"plan": untimed(json.loads(plan.read_text())), "stdout": untimed(json.loads(p.stdout))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=("save", "check"))
    ap.add_argument("dir", type=Path)
    ap.add_argument("--only", help="comma-separated cases: " + ",".join(CASES))
    args = ap.parse_args()
    cases = args.only.split(",") if args.only else CASES
    args.dir.mkdir(parents=True, exist_ok=True)
    bad = 0
    with tempfile.TemporaryDirectory(prefix="same-plans-") as t:
        tmp = Path(t)
        for case in cases:
            got = run(case, tmp, args.dir / "cache")
            f = args.dir / f"{case}.json"
            if args.mode == "save":
                f.write_text(json.dumps(got, indent=1, sort_keys=True))
                print(f"{case}: saved ({len(got['plan']['moves'])} moves)")
                continue
            want = json.loads(f.read_text())
            same = json.dumps(got, sort_keys=True) == json.dumps(want, sort_keys=True)
            bad += not same
            print(f"{case}: {'same' if same else 'DIFFERENT'} ({len(got['plan']['moves'])} moves)")
            if not same:
                (args.dir / f"{case}.got.json").write_text(json.dumps(got, indent=1,
                                                                      sort_keys=True))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
