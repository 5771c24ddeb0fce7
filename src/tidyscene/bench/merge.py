"""Joining the parts of a sharded benchmark run.

The merged directory is a results directory like any other (``run.json``, ``items.jsonl``,
report): its numbers come from the same aggregate functions over the same item records as an
unsharded run, so they are the same numbers.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from tidyscene.bench.registry import benchmark
from tidyscene.bench.runs import ITEMS_FILE, RUN_FILE, load_parts, write_json


def merge(dirs: list[str | Path], out: str | Path) -> tuple[str, dict[str, Any], dict[str, Any]]:
    bench, settings, records = load_parts(list(dirs))
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    merged = {**settings, "shard": "1/1", "merged_from": [str(d) for d in dirs]}
    write_json(out / RUN_FILE, {"bench": bench, "settings": merged})
    with open(out / ITEMS_FILE, "w", encoding="utf-8") as f:
        for r in records:
            f.write(json.dumps(r, ensure_ascii=False, sort_keys=True) + "\n")
    b = benchmark(bench)
    result = b.aggregate(records, list(settings.get("methods", [])))
    result.update(b.extras())
    return bench, merged, result
