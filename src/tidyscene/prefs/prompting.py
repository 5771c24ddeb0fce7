"""The household's preferences as prompt text, for judges and writers that read prompts.

The wording lives in ``prompts/templates/preferences.yaml``. Two pieces: what the person keeps
on a receptacle (its examples, as receptacle context) and the rules in words. Both are empty
for a scene without preferences, so its prompts -- and their cache keys -- are unchanged.
"""

from __future__ import annotations

from collections.abc import Sequence

from tidyscene.prompts import templates
from tidyscene.scene.model import SceneGraph

PARTS = "preferences"


def kept_here(scene: SceneGraph) -> dict[str, tuple[str, ...]]:
    """Receptacle id -> the example objects (in words) the person keeps there; a later
    statement about the same object replaces an earlier one."""
    latest: dict[str, tuple[str, str]] = {}
    for e in scene.preferences.examples:
        latest[e.object_id or e.object.lower()] = (e.object, e.receptacle)
    out: dict[str, list[str]] = {}
    for obj, rec in latest.values():
        out.setdefault(rec, []).append(obj)
    return {k: tuple(v) for k, v in out.items()}


def kept_sentence(objects: Sequence[str]) -> str:
    if not objects:
        return ""
    return templates.fill(templates.parts(PARTS)["kept_here"], objects=", ".join(objects))


def rules_block(rules: Sequence[str]) -> str:
    if not rules:
        return ""
    p = templates.parts(PARTS)
    lines = "\n".join(templates.fill(p["rule_line"], rule=r) for r in rules)
    return templates.fill(p["rules"], rules=lines)


def digest() -> str:
    return templates.parts_digest(PARTS)
