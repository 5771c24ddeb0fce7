"""Wall time of ``rank`` (every carriable x every receptacle, plus detection) on whole houses.

The judge is the learned prior (``--weights`` to compare files). Model load (torch, MiniLM, the
weights) is timed once; each repeat then builds a *fresh* judge from the loaded model, so the
per-phrase memo starts empty and every object and place vector is computed again (the MiniLM
memo of the process is kept: a long-running user pays each phrase's embedding once). Houses:
the first episode of each bundled Housekeep file (real iGibson houses, 17-51 receptacles).

    .venv/bin/python benchmarks/bench_rank.py [--repeats 5] [--weights PATH] [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

from tidyscene.aeg.rank import rank
from tidyscene.bench.episodes import scene_name
from tidyscene.bench.housekeep import Unit, import_unit
from tidyscene.paths import HOUSEKEEP_DIR


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--weights", default=None)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()

    t0 = time.perf_counter()
    from tidyscene.llm.embeddings import embed
    from tidyscene.prior.judge import PriorJudge
    from tidyscene.prior.model import DEFAULT_WEIGHTS, load_model

    model = load_model(args.weights or DEFAULT_WEIGHTS)
    embed(["warm up"])
    load_s = time.perf_counter() - t0
    rows = []
    for f in sorted((HOUSEKEEP_DIR / "episodes").glob("*.json.gz")):
        g, _ = import_unit(Unit(f, scene_name(f), 0))
        rank(g, PriorJudge(model))  # first call embeds this house's phrases once
        walls = []
        for _ in range(args.repeats):
            judge = PriorJudge(model)
            t = time.perf_counter()
            res = rank(g, judge)
            walls.append(time.perf_counter() - t)
        rows.append(
            {
                "house": scene_name(f),
                "carriables": len(res),
                "receptacles": len(g.receptacles),
                "median_s": round(statistics.median(walls), 4),
            }
        )
    out = {"model_load_s": round(load_s, 2), "houses": rows}
    if args.json:
        print(json.dumps(out, indent=2))
        return
    print(f"model load {out['model_load_s']} s")
    for r in rows:
        print(
            f"{r['house']:28s} {r['carriables']:3d} carriables x {r['receptacles']:3d} "
            f"receptacles: median {r['median_s']:.3f} s"
        )


if __name__ == "__main__":
    main()
