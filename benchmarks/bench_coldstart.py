"""What a user meets first, side by side: an empty cache, a new house, a rerun, the floor.

Every case is a cold process of the installed console script (``tidyscene tidy SCENE --llm
prior -o plan.json --json``, the default profile), as a user runs it:

* ``python -c pass``: the floor (interpreter start-up);
* ``import``: the floor plus importing the CLI (``python -c "import tidyscene.cli"``);
* ``empty cache``: a held-out house (val__Ihlen_1, episode 0) with an empty cache folder, as
  the first run after set-up;
* ``new house``: that house with a cache that has seen another house only (the demo scene),
  as the first run of a house never seen;
* ``rerun``: that house again, its own texts on disk.

and, with ``--scale`` (default on), synthetic houses (``benchmarks/bench_scale.py``'s, with
``--report`` and ``--plot`` as there) on an empty cache each time: 1k and 10k objects over
rooms of about 60, and 3k objects in one room.

Rounds interleave the cases (case 1, 2, ... then again), so a change in the machine's load
hits every case alike; the tables show medians of ``--repeats`` (5) runs, wall and CPU seconds
of the process, the ratios the targets are stated in, and the load average before and after.

    PYTHONPATH=src python benchmarks/bench_coldstart.py [--repeats 5] [--no-scale] [--json F]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXE = Path(sys.executable).parent / "tidyscene"
DEMO = ROOT / "examples" / "merom_1_ep0.json"
HELD_OUT = ROOT / "src/tidyscene/data/housekeep/episodes/val__Ihlen_1_int.json.gz"
SCALE = (("house", 1000), ("house", 10000), ("room", 3000))


def timed(cmd: list[str], cache: Path | None) -> tuple[float, float, dict]:
    """Wall and CPU seconds of one process (and its ``--json`` output, when it printed one)."""
    env = {**os.environ, "HF_HUB_OFFLINE": "1"}
    if cache is not None:
        env["TIDYSCENE_CACHE_DIR"] = str(cache)
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed (exit {p.returncode}): {p.stderr[-2000:]}")
    out = json.loads(p.stdout) if p.stdout.lstrip().startswith("{") else {}
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return wall, cpu, out


def tidy_cmd(scene: Path, work: Path, pictures: bool = False) -> list[str]:
    cmd = [str(EXE), "tidy", str(scene), "--llm", "prior", "-o", str(work / "plan.json"),
           "--json"]
    if pictures:
        cmd += ["--report", str(work / "report.html"), "--plot", str(work / "plan.png")]
    return cmd


def embedded_texts(cache: Path) -> int:
    """How many texts the house's run kept on disk: the ones the model computed for it."""
    import numpy as np

    n = 0
    for f in cache.glob("house-*.npz"):
        with np.load(f) as z:  # texts as one byte string and their ends (tidyscene.llm.vectors)
            n += len(z["text_ends"]) if "text_ends" in z else len(z["texts"])
    return n


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--no-scale", action="store_true", help="leave out the synthetic houses")
    ap.add_argument("--json", type=Path, help="also write the measurements here")
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from bench_scale import synthetic_scene

    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="tidyscene-coldstart-") as tmp:
        tmpd = Path(tmp)
        held = tmpd / "held_out.json"
        subprocess.run([str(EXE), "graph", "import", "housekeep", str(HELD_OUT), "--episode",
                        "0", "-o", str(held)], check=True, capture_output=True)
        # a cache that has seen another house only, copied for every "new house" run
        seen = tmpd / "seen-other"
        (tmpd / "w").mkdir()
        timed(tidy_cmd(DEMO, tmpd / "w"), seen)
        # a cache that has seen this house, for the reruns
        warm = tmpd / "warm"
        timed(tidy_cmd(held, tmpd / "w"), warm)
        scenes = {}
        if not args.no_scale:
            for shape, n in SCALE:
                scenes[(shape, n)] = tmpd / f"{shape}_{n}.json"
                scenes[(shape, n)].write_text(json.dumps(synthetic_scene(n,
                                                                         one_room=shape == "room")))

        def case(name: str):
            def run(r: int):
                work = tmpd / f"{name.replace(' ', '_')}_{r}"
                work.mkdir()
                if name == "python -c pass":
                    return timed([sys.executable, "-c", "pass"], None)
                if name == "import":
                    return timed([sys.executable, "-c", "import tidyscene.cli"], None)
                if name == "empty cache":
                    return timed(tidy_cmd(held, work), work / "cache")
                if name == "new house":
                    shutil.copytree(seen, work / "cache")
                    got = timed(tidy_cmd(held, work), work / "cache")
                    return (*got[:2], {**got[2], "embedded": embedded_texts(work / "cache")})
                if name == "rerun":
                    return timed(tidy_cmd(held, work), warm)
                shape, n = name.split()
                return timed(tidy_cmd(scenes[(shape, int(n))], work, pictures=True),
                             work / "cache")
            return run

        names = ["python -c pass", "import", "empty cache", "new house", "rerun"]
        names += [f"{s} {n}" for s, n in scenes]
        results: dict[str, list[tuple[float, float, dict]]] = {n: [] for n in names}
        for r in range(args.repeats):
            for n in names:
                results[n].append(case(n)(r))
                w, c, _ = results[n][-1]
                print(f"round {r + 1}: {n}: {w:.2f} s wall, {c:.2f} s CPU", file=sys.stderr)
    load_after = os.getloadavg()
    med = {n: (statistics.median(x[0] for x in v), statistics.median(x[1] for x in v))
           for n, v in results.items()}
    rerun = med["rerun"][0]
    print(f"{os.cpu_count()} cores; load average (1, 5, 15 min) before "
          f"{', '.join(f'{x:.1f}' for x in load_before)}, after "
          f"{', '.join(f'{x:.1f}' for x in load_after)}; medians of {args.repeats}")
    print()
    print("| case | wall s | x rerun | CPU s | all walls |")
    print("|---|---|---|---|---|")
    for n in names[:5]:
        w, c = med[n]
        walls = ", ".join(f"{x[0]:.2f}" for x in results[n])
        print(f"| {n} | {w:.2f} | {w / rerun:.2f} | {c:.2f} | {walls} |")
    new = results["new house"][-1][2].get("embedded")
    print()
    print(f"new house: {new} texts of its own embedded (the rest shipped or on disk)")
    if scenes:
        base = med["house 1000"][0]
        print()
        print("| cold house (empty cache) | objects | wall s | x 1k | CPU s | all walls |")
        print("|---|---|---|---|---|---|")
        for shape, n in scenes:
            k = f"{shape} {n}"
            w, c = med[k]
            walls = ", ".join(f"{x[0]:.1f}" for x in results[k])
            print(f"| {'one room' if shape == 'room' else 'rooms of ~60'} | {n} | {w:.1f} | "
                  f"{w / base:.2f} | {c:.1f} | {walls} |")
    if args.json:
        args.json.write_text(json.dumps({
            "repeats": args.repeats, "cores": os.cpu_count(),
            "load_before": load_before, "load_after": load_after,
            "median_wall_cpu_s": med,
            "walls": {n: [x[0] for x in v] for n, v in results.items()},
        }, indent=2))


if __name__ == "__main__":
    main()
