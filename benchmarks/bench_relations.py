"""Time ``infer_relations`` (near / on / support from boxes) on synthetic houses.

A house of N objects: rooms on a grid (8 m x 8 m each), each with furniture and small items
resting on it, some rotated -- the shape of a real scan, so the broad phase prunes as it would
there. Reports the median of several runs per size and the relation counts, and beside it the
median time of exact box distances over *all* pairs (what the k-d tree broad phase avoids),
with the ratio.

    .venv/bin/python benchmarks/bench_relations.py [--sizes 250 500 1000 2000] [--repeat 5]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from tidyscene.scene.model import Box, SceneObject
from tidyscene.scene.relations import BoxArrays, distance_matrix, infer_relations


def synthetic_house(n: int, seed: int = 0) -> list[SceneObject]:
    rng = np.random.default_rng(seed)
    per_room = 60
    objs: list[SceneObject] = []
    rooms = int(np.ceil(n / per_room))
    side = int(np.ceil(np.sqrt(rooms)))
    k = 0
    for r in range(rooms):
        ox, oy = (r % side) * 8.0, (r // side) * 8.0
        while k < min(n, (r + 1) * per_room):
            fx, fy = ox + rng.uniform(0.5, 7.5), oy + rng.uniform(0.5, 7.5)
            fext = rng.uniform([0.4, 0.4, 0.4], [2.0, 1.2, 1.2])
            yaw = float(rng.choice([0.0, np.pi / 2, rng.uniform(0, np.pi)]))
            objs.append(SceneObject(id=f"f{k}", category="table", type="receptacle",
                                    box=Box(center=(fx, fy, fext[2] / 2), extent=tuple(fext),
                                            yaw=yaw)))
            k += 1
            for _ in range(int(rng.integers(1, 5))):
                if k >= min(n, (r + 1) * per_room):
                    break
                e = rng.uniform([0.05, 0.05, 0.05], [0.3, 0.3, 0.3])
                dx, dy = rng.uniform(-0.25, 0.25, 2) * fext[:2]
                objs.append(SceneObject(
                    id=f"s{k}", category="mug", type="carriable",
                    box=Box(center=(fx + dx, fy + dy, fext[2] + e[2] / 2 + rng.uniform(0, 0.05)),
                            extent=tuple(e), yaw=float(rng.uniform(0, np.pi)))))
                k += 1
    return objs[:n]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[250, 500, 1000, 2000])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--all-pairs-max", type=int, default=1000,
                    help="time the all-pairs reference only up to this size (it is O(N^2))")
    a = ap.parse_args()
    print(f"{'objects':>8} {'median s':>9} {'min s':>7} {'on':>6} {'near':>7} "
          f"{'all-pairs s':>12} {'ratio':>6}  runs")
    for n in a.sizes:
        objs = synthetic_house(n)
        infer_relations(objs)  # warm-up
        times = []
        for _ in range(a.repeat):
            t = time.perf_counter()
            rels = infer_relations(objs)
            times.append(time.perf_counter() - t)
        on = sum(r.kind == "on" for r in rels)
        near = sum(r.kind == "near" for r in rels)
        boxes = BoxArrays.from_objects(objs)
        med = statistics.median(times)
        if n > a.all_pairs_max:
            print(f"{n:>8} {med:>9.3f} {min(times):>7.3f} {on:>6} {near:>7} {'-':>12} "
                  f"{'-':>6}  {a.repeat}")
            continue
        brute = []
        for _ in range(a.repeat):
            t = time.perf_counter()
            distance_matrix(boxes)
            brute.append(time.perf_counter() - t)
        bmed = statistics.median(brute)
        print(f"{n:>8} {med:>9.3f} {min(times):>7.3f} {on:>6} {near:>7} {bmed:>12.3f} "
              f"{bmed / med:>6.1f}  {a.repeat}")


if __name__ == "__main__":
    main()
