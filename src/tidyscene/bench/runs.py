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
#: run settings that change what a method computes (a resume must keep them)
METHOD_SETTINGS = ("llm", "seed", "gain", "threshold", "objects")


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
        """Create ``out`` or resume the same run in it; another method setting is refused.

        Records are keyed by method and item, and a method's numbers are the mean of its
        records in the folder, so resuming with another value of a setting that changes what
        a method computes (:data:`METHOD_SETTINGS`: another ``--llm``, seed, gain, threshold,
        object split) would average two methods' items as if they were one (measured: NDCG@1
        0.50 = mean of prior 0.75 and random 0.25). Settings that only choose items or methods
        (limit, files, shard, method list) may differ.
        """
        from tidyscene.outputs import check_output

        path = check_output(out, "--out", "dir")
        try:
            path.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise InputError(f"cannot create: {e.strerror or e}", file=str(path)) from None
        run = cls(path, bench, settings)
        old = path / RUN_FILE
        if old.exists():
            prev = read_run(old)
            if prev["bench"] != bench:
                raise InputError(
                    f"this folder holds a {prev['bench']!r} run, not {bench!r}; use another --out",
                    file=str(old),
                )
            now = json.loads(json.dumps(settings, default=str))  # as it would be stored
            for key in METHOD_SETTINGS:
                a, b = prev["settings"].get(key), now.get(key)
                if a != b:
                    raise InputError(
                        f"this folder holds a run with {key}={a!r}, this run has {key}={b!r}; "
                        "its results would be averaged with the old ones: use another --out",
                        file=str(old),
                    )
        _write_json(old, {"bench": bench, "settings": settings})
        for rec in read_items(path):
            run.done[(rec["method_key"], rec["item"])] = rec
        return run

    def get(self, mkey: str, item: str) -> dict[str, Any] | None:
        return self.done.get((mkey, item))

    def put(self, record: dict[str, Any]) -> None:
        """Append one finished (method, item) record and make it durable before going on."""
        self.put_many([record])

    def put_many(self, records: list[dict[str, Any]]) -> None:
        """Append records finished together (a Ray task's methods of one episode) with one
        ``fsync``: each costs milliseconds, and the process that collects every worker's
        results must not spend its time waiting for the disk."""
        if not records:
            return
        text = "".join(
            json.dumps(r, ensure_ascii=False, sort_keys=True, allow_nan=False) + "\n"
            for r in records
        )
        with open(self.out / ITEMS_FILE, "a", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        for r in records:
            self.done[(r["method_key"], r["item"])] = r


def read_items(directory: str | Path) -> Iterator[dict[str, Any]]:
    """Records of ``items.jsonl``; a torn last line (the run was killed mid-write) is skipped."""
    path = Path(directory) / ITEMS_FILE
    if not path.exists():
        return
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    from tidyscene.scene.io import parse_json_text

    for n, line in enumerate(lines):
        if not line.strip():
            continue
        try:
            rec = parse_json_text(line)
        except InputError:
            if n == len(lines) - 1:
                continue
            raise InputError("corrupt record", file=str(path), path=f"line {n + 1}") from None
        if not (isinstance(rec, dict) and isinstance(rec.get("method_key"), str)
                and isinstance(rec.get("item"), str)):
            raise InputError("not a result record (needs method_key and item)",
                             file=str(path), path=f"line {n + 1}")
        yield rec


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
    for r in records:  # method_key is "<method label>#<hash of its settings>"
        by.setdefault(r.get("method") or r["method_key"].split("#")[0], []).append(r)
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
        meta = read_run(f)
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


def read_run(path: str | Path) -> dict[str, Any]:
    """A ``run.json``: ``{"bench": name, "settings": {...}}``, else one InputError naming it."""
    from tidyscene.scene.io import read_json

    meta = read_json(path)
    if not (
        isinstance(meta, dict)
        and isinstance(meta.get("bench"), str)
        and isinstance(meta.get("settings"), dict)
    ):
        raise InputError(
            'not a benchmark run record (expected {"bench": NAME, "settings": {...}})',
            file=str(path),
        )
    return meta


def _write_json(path: Path, data: Any) -> None:
    from tidyscene.outputs import write_text

    write_text(path, json.dumps(data, indent=2, ensure_ascii=False, default=str) + "\n")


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
