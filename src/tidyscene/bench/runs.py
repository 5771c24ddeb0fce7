"""A benchmark run on disk: its settings, per-item results as they complete, shards and merging.

Why items on disk: a run of thousands of scenes takes hours with a real model. Each finished
(method, item) result is appended to ``items.jsonl`` and flushed at once, so a killed run
restarted with the same ``--out`` skips everything it finished (and the model-reply cache
answers the half-finished item without new model calls). The aggregate numbers are computed
*only* from the items, sorted by id, so an unsharded run and the merge of its shards are the
same computation on the same records and give the same numbers.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tidyscene.errors import InputError

ITEMS_FILE = "items.jsonl"
RUN_FILE = "run.json"


def parse_shard(text: str | None) -> tuple[int, int]:
    """``"2/4"`` -> (2, 4); shards are numbered 1..n. None -> (1, 1)."""
    if not text:
        return 1, 1
    try:
        i_s, n_s = text.split("/")
        i, n = int(i_s), int(n_s)
    except ValueError:
        raise InputError(f"--shard {text!r}: expected i/n, e.g. 1/4") from None
    if n < 1 or not 1 <= i <= n:
        raise InputError(f"--shard {text!r}: need 1 <= i <= n")
    return i, n


def in_shard(position: int, shard: tuple[int, int]) -> bool:
    """Round-robin: unit ``position`` (0-based, in the run's fixed order) belongs to shard i."""
    i, n = shard
    return position % n == i - 1


def default_out(bench: str) -> Path:
    return Path("results") / f"{bench}-{time.strftime('%Y%m%d-%H%M%S')}"


def method_key(name: str, settings: dict[str, Any]) -> str:
    """A stable key for one method under one configuration (what makes results comparable)."""
    blob = json.dumps({"name": name, **settings}, sort_keys=True, default=str)
    return f"{name}#{hashlib.sha256(blob.encode()).hexdigest()[:12]}"


@dataclass
class Run:
    """The results directory of one (part of a) benchmark run."""

    out: Path
    bench: str
    settings: dict[str, Any]
    done: dict[tuple[str, str], dict[str, Any]] = field(default_factory=dict)

    @classmethod
    def open(cls, out: str | Path, bench: str, settings: dict[str, Any]) -> Run:
        """Create ``out`` or resume it; items of the same method keys are kept, others ignored."""
        path = Path(out)
        path.mkdir(parents=True, exist_ok=True)
        run = cls(path, bench, settings)
        old = path / RUN_FILE
        if old.exists():
            prev = json.loads(old.read_text(encoding="utf-8"))
            if prev.get("bench") != bench:
                raise InputError(
                    f"{path} holds a {prev.get('bench')!r} run, not {bench!r}; use another --out"
                )
        _write_json(old, {"bench": bench, "settings": settings})
        for rec in read_items(path):
            run.done[(rec["method_key"], rec["item"])] = rec
        return run

    def get(self, mkey: str, item: str) -> dict[str, Any] | None:
        return self.done.get((mkey, item))

    def put(self, record: dict[str, Any]) -> None:
        """Append one finished (method, item) record and make it durable before going on."""
        line = json.dumps(record, ensure_ascii=False, sort_keys=True, allow_nan=False)
        with open(self.out / ITEMS_FILE, "a", encoding="utf-8") as f:
            f.write(line + "\n")
            f.flush()
            os.fsync(f.fileno())
        self.done[(record["method_key"], record["item"])] = record


def read_items(directory: str | Path) -> Iterator[dict[str, Any]]:
    """Records of ``items.jsonl``; a torn last line (the run was killed mid-write) is skipped."""
    path = Path(directory) / ITEMS_FILE
    if not path.exists():
        return
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    for n, line in enumerate(lines):
        if not line.strip():
            continue
        try:
            yield json.loads(line)
        except json.JSONDecodeError:
            if n == len(lines) - 1:
                continue
            raise InputError("corrupt record", file=str(path), path=f"line {n + 1}") from None


def latest(records: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    """One record per (method key, item), the last written, sorted for a deterministic sum."""
    by: dict[tuple[str, str], dict[str, Any]] = {}
    for r in records:
        by[(r["method_key"], r["item"])] = r
    return [by[k] for k in sorted(by)]


def by_method(
    records: Iterable[dict[str, Any]], order: list[str]
) -> Iterator[tuple[str, list[dict[str, Any]]]]:
    """Each method's records sorted by item, methods in ``order`` first, then any others.

    Both benchmarks aggregate from these groups, so sharded, merged and resumed runs add up the
    same records in the same order.
    """
    by: dict[str, list[dict[str, Any]]] = {}
    for r in records:
        by.setdefault(r["method"], []).append(r)
    for name in [m for m in order if m in by] + sorted(set(by) - set(order)):
        yield name, sorted(by[name], key=lambda r: r["item"])


def load_parts(dirs: list[str | Path]) -> tuple[str, dict[str, Any], list[dict[str, Any]]]:
    """The bench, shared settings and all item records of shard directories, checked alike."""
    if not dirs:
        raise InputError("bench merge needs at least one results directory")
    bench = None
    settings: dict[str, Any] | None = None
    records: list[dict[str, Any]] = []
    for d in dirs:
        f = Path(d) / RUN_FILE
        if not f.exists():
            raise InputError("not a benchmark results directory (no run.json)", file=str(f))
        meta = json.loads(f.read_text(encoding="utf-8"))
        s = {k: v for k, v in meta["settings"].items() if k != "shard"}
        if bench is None:
            bench, settings = meta["bench"], s
        elif meta["bench"] != bench or s != settings:
            raise InputError(
                "results were made with different settings and cannot be merged", file=str(f)
            )
        records.extend(read_items(d))
    assert bench is not None and settings is not None
    return bench, settings, latest(records)


def _write_json(path: Path, data: Any) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(data, indent=2, ensure_ascii=False, default=str) + "\n", "utf-8")
    os.replace(tmp, path)


def write_json(path: str | Path, data: Any) -> None:
    _write_json(Path(path), data)


def sum_usage(usages: Iterable[dict[str, Any]]) -> dict[str, Any]:
    """Add up per-item usage dicts (numbers only; ``seconds`` rounded at the end)."""
    total: dict[str, float] = {}
    for u in usages:
        for k, v in (u or {}).items():
            if isinstance(v, int | float) and not isinstance(v, bool):
                total[k] = total.get(k, 0) + v
    return {k: (round(v, 3) if isinstance(v, float) else v) for k, v in sorted(total.items())}
