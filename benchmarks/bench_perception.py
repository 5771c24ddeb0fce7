"""Benchmark: RGB-D frames -> scene graph (``tidyscene graph build``).

Renders the synthetic two-room house of ``tests/perception/synth.py`` with its exact ray-box
caster to N frames of W x H (default 300 x 640x480; cached between runs), then runs the real
command in a child process, ``--repeat`` times, and reports wall time (median and range) and
the child's peak resident memory. A second table splits one in-process run at the end of the
frame loop (decode + back-projection + fusion vs merge/boxes/relations/areas) so a regression
points at its cause.

    .venv/bin/python benchmarks/bench_perception.py [--frames 300] [--size 640x480] [--repeat 3]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "perception"))


def generate(out: Path, n: int, w: int, h: int) -> float:
    import synth

    stamp = out / "done.json"
    if stamp.exists() and json.loads(stamp.read_text()) == {"n": n, "w": w, "h": h}:
        return 0.0
    t = time.perf_counter()
    house = synth.make_house()
    synth.write_frames(out, house, w, h, views=synth.many_views(house, n))
    stamp.write_text(json.dumps({"n": n, "w": w, "h": h}))
    return time.perf_counter() - t


def run_child(frames: Path, out: Path) -> tuple[float, float, dict]:
    """Wall seconds, peak RSS (MB) and the --json summary of one ``graph build``."""
    code = (
        "import resource, sys, time\n"
        "from tidyscene.cli import main\n"
        "t = time.perf_counter()\n"
        "try:\n"
        f"    main(['graph', 'build', {str(frames)!r}, '-o', {str(out)!r}, '--json',"
        f" '--keyframes', {str(out.parent / 'kf')!r}])\n"
        "except SystemExit as e:\n"
        "    code = e.code\n"
        "sys.stderr.write('WALL %.4f RSS %d\\n' % (time.perf_counter() - t,"
        " resource.getrusage(resource.RUSAGE_SELF).ru_maxrss))\n"
        "sys.exit(code)\n"
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env={**os.environ, "HF_HUB_OFFLINE": "1"})
    if p.returncode != 0:
        raise SystemExit(f"graph build failed ({p.returncode}): {p.stderr.strip()[-500:]}")
    line = [x for x in p.stderr.splitlines() if x.startswith("WALL ")][-1].split()
    return float(line[1]), int(line[3]) / 1024, json.loads(p.stdout)


def stages(frames: Path) -> list[tuple[str, float]]:
    """Wall time of one in-process run, split where the frame loop ends."""
    from tidyscene.perception import frames as fr
    from tidyscene.perception.pipeline import _load, build_scene

    fs = fr.discover(frames)
    t = time.perf_counter()
    for f in fs.frames:
        _load(f, fs.intrinsics, False)
    decode = time.perf_counter() - t
    marks: list[float] = []
    t = time.perf_counter()
    build_scene(frames, on_frame=lambda done, total: marks.append(time.perf_counter()))
    total = time.perf_counter() - t
    loop = marks[-1] - t
    return [("decode images alone (sequential, for scale)", decode),
            ("frame loop: decode (1 reader thread) + back-project + fuse", loop),
            ("after the loop: merge, boxes, relations, areas, key frames", total - loop),
            ("total in-process (no key-frame pictures)", total)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--size", default="640x480")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--dir", type=Path, default=None, help="where to cache the frames")
    args = ap.parse_args()
    w, h = (int(x) for x in args.size.split("x"))
    cache = args.dir or (Path(tempfile.gettempdir())
                         / f"tidyscene-bench-frames-{args.frames}-{w}x{h}")
    gen = generate(cache, args.frames, w, h)
    print(f"frames: {cache} ({args.frames} x {w}x{h}; generated in {gen:.1f} s"
          f"{' (cached)' if gen == 0 else ''})")
    with tempfile.TemporaryDirectory() as tmp:
        runs = [run_child(cache, Path(tmp) / "scene.json") for _ in range(args.repeat)]
    walls = [r[0] for r in runs]
    rss = max(r[1] for r in runs)
    s = runs[-1][2]
    print()
    print(f"| {'frames':>6} | {'size':>7} | {'median s':>8} | {'min s':>6} | {'max s':>6} | "
          f"{'ms/frame':>8} | {'peak RSS MB':>11} | objects | on |")
    print(f"|{'-' * 8}|{'-' * 9}|{'-' * 10}|{'-' * 8}|{'-' * 8}|{'-' * 10}|{'-' * 13}|"
          f"{'-' * 9}|{'-' * 4}|")
    med = statistics.median(walls)
    print(f"| {args.frames:>6} | {args.size:>7} | {med:>8.2f} | {min(walls):>6.2f} | "
          f"{max(walls):>6.2f} | {1000 * med / args.frames:>8.1f} | {rss:>11.0f} | "
          f"{s['objects']:>7} | {s['counts']['relations']['on']:>2} |")
    print()
    print("stages of one in-process run:")
    for name, sec in stages(cache):
        print(f"  {name:<60} {sec:7.2f} s")
    print(f"\ncpu count: {os.cpu_count()}, load average: "
          f"{' '.join(f'{x:.1f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
