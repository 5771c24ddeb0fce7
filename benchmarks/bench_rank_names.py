"""Wall time of ``rank`` on 50-object houses named in each convention, prior-v8 and the default
side by side.

The houses are the naming check sets' (``prior/data/naming/*.yaml``: CamelCase, LVIS-style free
text, ScanNet200 labels, snake_case, ReplicaCAD + YCB, CamelCase mixed with snake_case, and
CamelCase mixed with free text, ScanNet200 and Objects365 names), each
as a scene graph with its receptacles and 50 carriables (its objects, cycled; the first 50 of a
larger set), every carriable on a receptacle of another room than its
first acceptable one. Model load is timed once per weights file; each repeat builds a fresh judge
from the loaded model (as ``bench_rank.py``), after one warm-up call that embeds the house's
phrases.

    .venv/bin/python benchmarks/bench_rank_names.py [--repeats 5] [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

from tidyscene.aeg.rank import rank
from tidyscene.prior.check import NAMING_SETS, load_check
from tidyscene.prior.model import WEIGHTS_DIR
from tidyscene.scene.model import Relation, Room, SceneGraph, SceneObject

N_OBJECTS = 50


def house(name: str) -> SceneGraph:
    (h,) = load_check(NAMING_SETS[name]).houses
    rooms = sorted({r for r, _ in h.places})
    rid = {r: f"room_{i}" for i, r in enumerate(rooms)}
    recs = [SceneObject(id=f"rec_{i}", category=c, room=rid[r], type="receptacle")
            for i, (r, c) in enumerate(h.places)]
    objs, rels = [], []
    names = list(h.objects)
    for i in range(N_OBJECTS):
        obj = names[i % len(names)]
        first_room = sorted(h.objects[obj])[0][0]
        on = next(r for r in recs if r.room != rid[first_room])
        objs.append(SceneObject(id=f"obj_{i}", category=obj, room=on.room, type="carriable"))
        rels.append(Relation(kind="on", source=f"obj_{i}", target=on.id))
        rels.append(Relation(kind="support", source=on.id, target=f"obj_{i}"))
    return SceneGraph(name=name, rooms=[Room(id=rid[r], category=r) for r in rooms],
                      objects=recs + objs, relations=rels)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    from tidyscene.llm.embeddings import embed
    from tidyscene.prior.judge import PriorJudge
    from tidyscene.prior.model import DEFAULT_WEIGHTS, load_model

    out = {"objects": N_OBJECTS, "weights": {}}
    for weights in dict.fromkeys([WEIGHTS_DIR / "prior-v8.npz", DEFAULT_WEIGHTS]):
        t0 = time.perf_counter()
        model = load_model(weights)
        embed(["warm up"])
        rows = []
        for name in NAMING_SETS:
            g = house(name)
            rank(g, PriorJudge(model))
            walls = []
            for _ in range(args.repeats):
                judge = PriorJudge(model)
                t = time.perf_counter()
                rank(g, judge)
                walls.append(time.perf_counter() - t)
            rows.append({"house": name, "receptacles": len(g.receptacles),
                         "carriables": len(g.carriables),
                         "median_s": round(statistics.median(walls), 4)})
        out["weights"][weights.stem] = {"load_s": round(time.perf_counter() - t0, 2),
                                        "houses": rows}
    if args.json:
        print(json.dumps(out, indent=2))
        return
    for w, r in out["weights"].items():
        print(f"{w}: " + ", ".join(f"{h['house']} {h['median_s']:.3f} s" for h in r["houses"]))


if __name__ == "__main__":
    main()
