"""Reading older scene files: each step lifts the raw data of one version to the next.

Migrations work on the parsed JSON (before validation), so the model only ever knows the
current version and a file is never rewritten behind the user's back: it is upgraded in
memory, and saved in the current version only when a command writes it.

* 1 -> 2: the ``preferences`` section appears. A version 1 TidyBot import already held the
  user's example placements as objects marked ``attributes.tidybot == "seen"`` resting on
  their receptacle; they become the section's examples, so an old file behaves like a new
  import (its examples are context, not objects to move).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

Migration = Callable[[dict[str, Any]], dict[str, Any]]


def _v1_to_v2(data: dict[str, Any]) -> dict[str, Any]:
    out = {**data, "version": 2}
    if "preferences" in data:  # a v1 file cannot have one; let validation name the problem
        return out
    examples = []
    src = data.get("source")
    objects = data.get("objects")
    relations = data.get("relations")
    if isinstance(src, dict) and src.get("kind") == "tidybot" and isinstance(objects, list):
        on: dict[str, str] = {}
        for r in relations if isinstance(relations, list) else []:
            if isinstance(r, dict) and r.get("kind") == "on":
                on.setdefault(str(r.get("source")), str(r.get("target")))
        for o in objects:
            if not isinstance(o, dict):
                continue
            attrs = o.get("attributes")
            if isinstance(attrs, dict) and attrs.get("tidybot") == "seen" and o.get("id") in on:
                name = attrs.get("name") or str(o.get("category", "")).replace("_", " ")
                examples.append(
                    {"object": str(name), "receptacle": on[o["id"]], "object_id": o["id"]}
                )
    out["preferences"] = {"examples": examples, "rules": []}
    return out


#: version -> the step that lifts it to version + 1
MIGRATIONS: dict[int, Migration] = {1: _v1_to_v2}


def migrate(data: dict[str, Any], target: int) -> dict[str, Any]:
    """``data`` lifted step by step to ``target``; versions without a step are left as they
    are (the loader then reports them as unsupported)."""
    ver = data.get("version")
    while isinstance(ver, int) and not isinstance(ver, bool) and ver < target:
        step = MIGRATIONS.get(ver)
        if step is None:
            break
        data = step(data)
        ver = data.get("version")
    return data
