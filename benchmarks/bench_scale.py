"""How ``tidyscene tidy --llm prior`` scales with the size of the house (issue #16).

Synthetic houses, generated here so the run needs no data: rooms of furniture on a grid with
carriables resting on it (real Housekeep categories, so the learned prior meets the words it
knows), relations computed by the library as an importer would, and no areas (tidy clusters
them). Two shapes:

About 10% of the carriables are put anywhere, the rest where such things usually go.

* ``house``: N objects over rooms of about 60 objects each (1k, 3k, 10k objects);
* ``room``: all N objects in one big room (1k, 3k) -- the case that made area clustering and
  the dense all-pairs distance matrix blow up.

Each size is tidied by the installed console script (``tidyscene tidy --llm prior --plot``
and ``--report``), cold processes, sharing one cache folder as runs on one machine do. The
folder is first filled with what every house reads (the knowledge table's and the
vocabulary's MiniLM vectors, a tiny house's run). Then per size one *first* run (this house's
own texts are not on disk yet: the embedding model is loaded) and ``--repeats`` runs after it
(the model is not loaded). The tables show medians of the repeats -- wall and CPU seconds
side by side with the ratios to the 1k house, and per stage -- the first run's, the model's
load time on its own, and the plan, report and picture sizes per object (flat per-object
sizes = linear growth).

    PYTHONPATH=src python benchmarks/bench_scale.py            # default threads
    PYTHONPATH=src TIDYSCENE_THREADS=1 OMP_NUM_THREADS=1 python benchmarks/bench_scale.py
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXE = Path(sys.executable).parent / "tidyscene"

RECEPTACLES = [
    ("table", (1.6, 0.9, 0.75)), ("counter", (2.4, 0.6, 0.9)), ("shelf", (1.0, 0.4, 1.8)),
    ("bottom_cabinet", (0.8, 0.6, 0.9)), ("sofa", (2.0, 0.9, 0.8)), ("bed", (2.0, 1.6, 0.6)),
    ("desk", (1.4, 0.7, 0.75)), ("sink", (0.6, 0.5, 0.9)), ("fridge", (0.8, 0.7, 1.8)),
    ("chair", (0.5, 0.5, 0.9)), ("coffee_table", (1.0, 0.6, 0.45)),
    ("dishwasher", (0.6, 0.6, 0.85)),
]
CARRIABLES = [
    "plate", "bowl", "cup", "mug", "fork", "spoon", "book", "pillow", "towel", "shoe",
    "lamp", "laptop", "remote_control", "toothbrush", "soap_dispenser", "vase", "candle",
    "toy_car", "teddy_bear", "basket", "frying_pan", "kettle", "blanket", "notebook",
]
ROOM_KINDS = ["kitchen", "living_room", "bedroom", "bathroom", "office", "dining_room"]
#: where each carriable usually goes; a house is mostly tidy: MESSY of them go anywhere
HOME = {
    "counter": ["plate", "bowl", "cup", "mug", "kettle", "frying_pan"],
    "bottom_cabinet": ["plate", "bowl", "frying_pan", "basket"],
    "sink": ["toothbrush", "soap_dispenser", "towel"],
    "dishwasher": ["plate", "bowl", "fork", "spoon"],
    "table": ["plate", "cup", "vase", "candle", "notebook"],
    "desk": ["laptop", "lamp", "notebook", "book", "mug"],
    "shelf": ["book", "vase", "candle", "toy_car", "basket", "shoe"],
    "coffee_table": ["remote_control", "book", "candle", "mug"],
    "sofa": ["pillow", "blanket", "teddy_bear", "remote_control"],
    "bed": ["pillow", "blanket", "teddy_bear"],
    "chair": ["pillow", "towel"],
    "fridge": ["bowl", "plate"],
}
MESSY = 0.1
#: metres between the centres of neighbouring furniture (the widest, a counter, is 2.4 m)
SPACING = 2.5
#: the furniture each kind of room has
FURNITURE = {
    "kitchen": ["counter", "bottom_cabinet", "sink", "fridge", "dishwasher", "table"],
    "living_room": ["sofa", "coffee_table", "shelf", "chair", "table"],
    "bedroom": ["bed", "shelf", "desk", "chair"],
    "bathroom": ["sink", "bottom_cabinet", "shelf"],
    "office": ["desk", "shelf", "chair"],
    "dining_room": ["table", "chair", "bottom_cabinet"],
}


def synthetic_scene(n: int, *, one_room: bool, seed: int = 0) -> dict:
    """A scene graph file of about ``n`` objects: 40% furniture, 60% carriables on it."""
    from tidyscene.scene.io import complete_relations
    from tidyscene.scene.model import Box, Room, SceneGraph, SceneObject
    from tidyscene.scene.relations import infer_relations

    rng = random.Random(seed)
    per_room = n if one_room else 60
    n_rooms = max(1, round(n / per_room))
    # rooms on a square grid, furniture 2.5 m apart: the 10k house stays within the 200 m
    # a house can be (scene.plausible refuses wider ones)
    cols = max(1, math.ceil(n_rooms ** 0.5))
    rooms, objects = [], []
    k = 0
    for r in range(n_rooms):
        kind = ROOM_KINDS[r % len(ROOM_KINDS)]
        rid = f"{kind}_{r}"
        rooms.append(Room(id=rid, category=kind))
        count = n - k if r == n_rooms - 1 else per_room
        n_rec = max(1, int(count * 0.4))
        side = max(1, int(n_rec ** 0.5 + 0.999))
        ox, oy = (r % cols) * (side * SPACING + 2), (r // cols) * (side * SPACING + 2)
        recs = []
        sizes = dict(RECEPTACLES)
        for i in range(n_rec):
            cat = rng.choice(FURNITURE[kind])
            ext = sizes[cat]
            cx, cy = ox + (i % side) * SPACING, oy + (i // side) * SPACING
            box = Box(center=(cx, cy, ext[2] / 2), extent=ext, yaw=0.0)
            o = SceneObject(id=f"{cat}_{k}", category=cat, room=rid, type="receptacle", box=box)
            objects.append(o)
            recs.append(o)
            k += 1
        for _ in range(count - n_rec):
            rec = recs[rng.randrange(len(recs))]
            on = rec.box
            home = HOME.get(rec.category, CARRIABLES)
            cat = rng.choice(CARRIABLES) if rng.random() < MESSY else rng.choice(home)
            dx = rng.uniform(-0.3, 0.3) * on.extent[0]
            dy = rng.uniform(-0.3, 0.3) * on.extent[1]
            box = Box(center=(on.center[0] + dx, on.center[1] + dy, on.top + 0.05),
                      extent=(0.1, 0.1, 0.1))
            objects.append(SceneObject(id=f"{cat}_{k}", category=cat, room=rid,
                                       type="carriable", box=box))
            k += 1
    g = SceneGraph(name=f"synthetic_{'room' if one_room else 'house'}_{n}", rooms=rooms,
                   objects=objects, relations=infer_relations(objects, 1.0))
    # no areas in the file: tidy builds them (spectral clustering per room), as for a scene
    # written by hand or imported with --no-areas
    return complete_relations(g).model_dump(mode="json", exclude_none=True)


STAGES = ("load", "enhance", "detect", "plan", "verify", "explain", "write", "report", "plot")


def tidy_once(scene: Path, work: Path, cache: Path) -> dict:
    plan, report, plot = work / "plan.json", work / "report.html", work / "plan.png"
    env = {**os.environ, "TIDYSCENE_CACHE_DIR": str(cache), "HF_HUB_OFFLINE": "1"}
    cmd = [str(EXE), "tidy", str(scene), "--llm", "prior", "-o", str(plan), "--report",
           str(report), "--plot", str(plot), "--json"]
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    if p.returncode != 0:
        raise SystemExit(f"tidy failed on {scene} (exit {p.returncode}): {p.stderr[-2000:]}")
    out = json.loads(p.stdout)
    stages = dict(out.get("usage", {}).get("wall_seconds", {}))
    outs = out.get("output_seconds", {})
    stages.update(load=outs.get("load"), write=outs.get("plan"), report=outs.get("report"),
                  plot=outs.get("plot"))
    # the rest of the process: interpreter and imports (and the model, when it is loaded)
    stages["start"] = wall - sum(v or 0 for k, v in stages.items() if k != "total")
    areas = len(json.loads(plan.read_text())["aeg"].get("areas", []))
    return {"wall": wall, "cpu": cpu, "stages": stages, "areas": areas,
            "moves": len(out.get("moves", [])), "plan": plan.stat().st_size,
            "report": report.stat().st_size, "png": plot.stat().st_size}


def model_load(repeats: int) -> tuple[float, float]:
    """Median wall and CPU seconds of a process that imports and loads MiniLM and embeds one
    text (what a run pays when a text is not on disk), minus a bare interpreter's."""
    code = ("from tidyscene.llm.embeddings import embed; embed(['a coffee mug'])", "pass")
    got = []
    for c in code:
        walls, cpus = [], []
        for _ in range(repeats):
            r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-c", c], check=True, env={**os.environ,
                           "HF_HUB_OFFLINE": "1"})
            walls.append(time.perf_counter() - t0)
            r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpus.append(r1.ru_utime - r0.ru_utime + r1.ru_stime - r0.ru_stime)
        got.append((statistics.median(walls), statistics.median(cpus)))
    return got[0][0] - got[1][0], got[0][1] - got[1][1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--house", default="1000,3000,10000", help="sizes of multi-room houses")
    ap.add_argument("--room", default="1000,3000", help="sizes of one-room houses")
    ap.add_argument("--json", type=Path, help="also write the measurements here")
    args = ap.parse_args()
    shapes = [("house", int(s)) for s in args.house.split(",") if s] + \
             [("room", int(s)) for s in args.room.split(",") if s]
    rows = []
    threads = {k: os.environ.get(k, "default") for k in ("TIDYSCENE_THREADS", "OMP_NUM_THREADS")}
    with tempfile.TemporaryDirectory(prefix="tidyscene-scale-") as tmp:
        tmpd = Path(tmp)
        cache = tmpd / "cache"
        t0 = time.perf_counter()
        warm = tmpd / "warm.json"
        warm.write_text(json.dumps(synthetic_scene(100, one_room=False)))
        (tmpd / "warm").mkdir()
        tidy_once(warm, tmpd / "warm", cache)
        print(f"cache filled in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
        load_wall, load_cpu = model_load(args.repeats)
        for shape, n in shapes:
            t0 = time.perf_counter()
            data = synthetic_scene(n, one_room=shape == "room")
            scene = tmpd / f"{shape}_{n}.json"
            scene.write_text(json.dumps(data))
            gen = time.perf_counter() - t0
            runs = []
            for r in range(args.repeats + 1):
                work = tmpd / f"{shape}_{n}_{r}"
                work.mkdir()
                runs.append(tidy_once(scene, work, cache))
                print(f"{shape} {n}: run {r}: {runs[-1]['wall']:.1f} s wall, "
                      f"{runs[-1]['cpu']:.1f} s CPU", file=sys.stderr)
            first, runs = runs[0], runs[1:]
            rows.append({"shape": shape, "objects": len(data["objects"]),
                         "areas": runs[-1]["areas"], "generate_s": round(gen, 1),
                         "wall_s": statistics.median(x["wall"] for x in runs),
                         "cpu_s": statistics.median(x["cpu"] for x in runs),
                         "first_wall_s": first["wall"], "first_cpu_s": first["cpu"],
                         "moves": runs[-1]["moves"],
                         "walls": [round(x["wall"], 2) for x in runs],
                         "stages": {k: statistics.median(x["stages"].get(k) or 0 for x in runs)
                                    for k in ("start", *STAGES)},
                         **{k: runs[-1][k] for k in ("plan", "report", "png")}})
    base = next((r for r in rows if r["shape"] == "house"), None)
    try:
        load = f"{os.getloadavg()[0]:.1f}"
    except OSError:
        load = "?"
    print(f"{os.cpu_count()} cores, load average {load} at the end; threads {threads}; "
          f"model load (import + MiniLM, one text) {load_wall:.1f} s wall, {load_cpu:.1f} s CPU")
    print("| shape | objects | moves | areas | wall s | x 1k | CPU s | x 1k | first run wall s "
          "| first run CPU s | plan KB | plan B/object | report KB | report B/object | PNG KB |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        wr = f"{r['wall_s'] / base['wall_s']:.2f}" if base else "-"
        cr = f"{r['cpu_s'] / base['cpu_s']:.2f}" if base else "-"
        print(f"| {r['shape']} | {r['objects']} | {r['moves']} | {r['areas']} | "
              f"{r['wall_s']:.1f} | {wr} | {r['cpu_s']:.1f} | {cr} | {r['first_wall_s']:.1f} | "
              f"{r['first_cpu_s']:.1f} | {r['plan'] / 1024:.0f} | {r['plan'] / r['objects']:.0f} | "
              f"{r['report'] / 1024:.0f} | {r['report'] / r['objects']:.0f} | "
              f"{r['png'] / 1024:.0f} |")
    print()
    print("| shape | objects | " + " | ".join(("start", *STAGES)) + " |  (median wall s)")
    print("|---|---|" + "---|" * (len(STAGES) + 1))
    for r in rows:
        print(f"| {r['shape']} | {r['objects']} | "
              + " | ".join(f"{r['stages'][k]:.2f}" for k in ("start", *STAGES)) + " |")
    if args.json:
        args.json.write_text(json.dumps({"rows": rows, "threads": threads, "load": load,
                                         "model_load_s": [load_wall, load_cpu]}, indent=2))


if __name__ == "__main__":
    main()
