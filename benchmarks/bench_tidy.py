"""Wall time of a whole fast ``tidy`` of the demo scene (a real Housekeep house), cold cache.

Each repeat resolves the profile with a fresh reply-cache file (so nothing is served from a
previous run) and runs :func:`tidyscene.aeg.pipeline.tidy` with the fast preset
(``configure("fast")``): the same code path as ``tidyscene tidy SCENE --fast``. Model load is
timed separately (once per process; the CLI pays it on every invocation). ``--profile`` prints
a pyinstrument profile of the last repeat, to see what bounds the rest (prompt reading,
generation, Python overhead).

    .venv/bin/python benchmarks/bench_tidy.py [--llm embedded] [--repeats 3] [--profile] [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

from tidyscene.aeg.pipeline import tidy
from tidyscene.aeg.profiles import resolve_profile
from tidyscene.aeg.settings import configure
from tidyscene.llm.base import Usage
from tidyscene.scene.io import load_scene

DEMO = Path(__file__).resolve().parents[1] / "examples" / "merom_1_ep0.json"


def once(scene, llm: str, mode: str, cache: Path, profiler=None) -> dict:
    usage = Usage()
    t0 = time.perf_counter()
    choice, settings = configure("fast", mode=mode)
    prof = resolve_profile(llm, choice=choice, cache=cache, usage=usage, progress=False)
    load = time.perf_counter() - t0
    if profiler is not None:
        profiler.start()
    t1 = time.perf_counter()
    p = tidy(scene, prof, settings, usage=usage, progress=False)
    wall = time.perf_counter() - t1
    if profiler is not None:
        profiler.stop()
    u = usage.as_dict()
    return {
        "wall_seconds": round(wall, 3),
        "resolve_seconds": round(load, 3),
        "calls": u["calls"],
        "prompt_tokens": u["prompt_tokens"],
        "generated_tokens": u["generated_tokens"],
        "model_seconds": u["seconds"],
        "judge": p.settings["judge"],
        "misplaced": len(p.misplaced),
        "moves": len(p.moves),
        "by_stage": {
            k: {kk: round(vv, 2) for kk, vv in v.items()} for k, v in usage.by_stage.items()
        },
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--llm", default="embedded")
    ap.add_argument(
        "--mode",
        default="auto",
        help="auto (embedded = prior judge + SmolLM2 writer) | likelihood (the LM judges)",
    )
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--scene", type=Path, default=DEMO)
    ap.add_argument("--profile", action="store_true", help="pyinstrument profile of the last run")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    t0 = time.perf_counter()
    scene = load_scene(a.scene)
    read = time.perf_counter() - t0
    runs = []
    with tempfile.TemporaryDirectory(prefix="bench-tidy-") as d:
        for i in range(a.repeats):
            profiler = None
            if a.profile and i == a.repeats - 1:
                from pyinstrument import Profiler

                profiler = Profiler()
            runs.append(once(scene, a.llm, a.mode, Path(d) / f"c{i}.sqlite", profiler))
            if profiler is not None:
                prof_text = profiler.output_text(unicode=False, color=False)
    keys = ("wall_seconds", "calls", "prompt_tokens", "generated_tokens", "model_seconds")
    med = {k: statistics.median(r[k] for r in runs) for k in keys}
    out = {
        "llm": a.llm,
        "scene": str(a.scene),
        "repeats": a.repeats,
        "scene_read_seconds": round(read, 3),
        "first_resolve_seconds": runs[0]["resolve_seconds"],
        "median": med,
        "runs": runs,
    }
    if a.json:
        print(json.dumps(out, indent=2))
    else:
        print(
            f"fast tidy of {a.scene.name} with --llm {a.llm} --mode {a.mode} "
            f"(judge {runs[0]['judge']}): {a.repeats} cold-cache runs"
        )
        print(
            f"  median wall {med['wall_seconds']:.2f} s (model {med['model_seconds']:.2f} s), "
            f"calls {med['calls']:.0f}, prompt tokens {med['prompt_tokens']:.0f}, "
            f"generated {med['generated_tokens']:.0f}"
        )
        print(
            f"  walls: {[r['wall_seconds'] for r in runs]}; model load (first resolve) "
            f"{runs[0]['resolve_seconds']:.2f} s; scene read {read:.2f} s"
        )
        print(f"  last run by stage: {runs[-1]['by_stage']}")
    if a.profile:
        print(prof_text)


if __name__ == "__main__":
    main()
