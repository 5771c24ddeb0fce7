"""Carry out plans in the simulator: per house, moves on the planned target, placed on an
alternative, failure reasons, route vs plan order, simulated time against wall time (median
over runs, no video).

    .venv/bin/python benchmarks/bench_execute.py PLAN.json [PLAN.json ...] [--repeat 3]
        [--json out.json]

Plans come from ``tidyscene tidy`` (docs/sim.md has the commands that made the ones in the
notes). Each plan is executed ``--repeat`` times; the physics and the plan are deterministic,
so outcomes and distances are the same every run and only time varies (the table shows the
median wall time, the median CPU time of this one-threaded process -- what a house costs when
the machine is shared -- and the ratio simulated / wall). "on target" counts moves verified on
the plan's own target (``succeeded``); "alt" those verified on the plan's next choice instead,
because the target had no reachable free space -- not a success; the last column names the
reasons of the rest. The totals: the share on the planned target, and the median over houses
with at least one move of the route's saving against the plan's order.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from collections import Counter
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")


def main() -> None:
    from tidyscene.aeg.results import load_plan
    from tidyscene.sim.execute import execute_plan

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("plans", nargs="+", type=Path)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json", type=Path, default=None, help="also write the rows here")
    a = ap.parse_args()

    rows = []
    print(f"{'house':<30} {'moves':>5} {'on target':>9} {'alt':>3} {'route m':>8} "
          f"{'plan m':>7} {'saved':>6} {'sim s':>6} {'wall s':>6} {'cpu s':>6} {'sim/wall':>8}  "
          "not on target: why")
    for path in a.plans:
        plan = load_plan(path)
        walls, cpus, run = [], [], None
        for _ in range(a.repeat):
            c0 = time.process_time()
            run = execute_plan(plan, file=str(path))
            cpus.append(time.process_time() - c0)
            walls.append(run.wall_seconds)
        s = run.summary()
        wall, cpu = statistics.median(walls), statistics.median(cpus)
        saved = 1 - s["travel_m"] / s["baseline_travel_m"] if s["baseline_travel_m"] else 0.0
        alt = len(s["placed_on_alternative"])
        reasons = Counter(f["reason"].split(":")[0] for f in s["failed"])
        row = {"plan": str(path), **s, "wall_seconds": wall, "wall_runs": walls,
               "cpu_seconds": cpu, "cpu_runs": cpus, "saved": saved, "reasons": dict(reasons),
               "alternative": alt,
               "outcomes": [o.as_dict() for o in run.outcomes]}
        rows.append(row)
        why = "; ".join(f"{f['object']}: {f['reason']}" for f in s["failed"]) or "-"
        print(f"{path.stem[:30]:<30} {s['moves']:>5} {s['succeeded']:>9} {alt:>3} "
              f"{s['travel_m']:>8.1f} {s['baseline_travel_m']:>7.1f} {100 * saved:>5.1f}% "
              f"{s['sim_seconds']:>6.0f} {wall:>6.1f} {cpu:>6.1f} {s['sim_seconds'] / wall:>8.1f}  "
              f"{why}", flush=True)
    moves = sum(r["moves"] for r in rows)
    done = sum(r["succeeded"] for r in rows)
    alt = sum(r["alternative"] for r in rows)
    busy = [r for r in rows if r["moves"]] or rows
    ratio = statistics.median(r["sim_seconds"] / r["wall_seconds"] for r in busy)
    reasons = Counter(k for r in rows for k, v in r["reasons"].items() for _ in range(v))
    print(f"\non the planned target: {done}/{moves} ({100 * done / max(moves, 1):.1f} %); "
          f"placed on an alternative instead: {alt}; the rest failed: "
          + (", ".join(f"{k} x{v}" for k, v in reasons.items() if k != "placed on alternative")
             or "-"))
    print(f"route vs the plan's order over the {len(busy)} houses with moves: median saving "
          f"{100 * statistics.median(r['saved'] for r in busy):.1f} % "
          f"(min {100 * min(r['saved'] for r in busy):.1f} %, "
          f"max {100 * max(r['saved'] for r in busy):.1f} %)")
    print(f"wall time per house: median {statistics.median(r['wall_seconds'] for r in busy):.1f} s "
          f"(max {max(r['wall_seconds'] for r in rows):.1f} s); CPU time median "
          f"{statistics.median(r['cpu_seconds'] for r in busy):.1f} s (max "
          f"{max(r['cpu_seconds'] for r in rows):.1f} s); simulated/wall median {ratio:.1f}; "
          f"load average during the run {os.getloadavg()[0]:.1f}")
    if a.json:
        a.json.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
