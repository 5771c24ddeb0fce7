"""The TidyBot benchmark scenarios (Wu et al., 2023) as plain records.

Each scenario is one user's preferences in one room: a few receptacles, *seen* objects with the
place the user put them (the examples), and *unseen* objects whose place must be inferred. The
sorting criteria behind the user's choices are the scenario's ``tags``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from tidyscene.errors import InputError
from tidyscene.paths import TIDYBOT_SCENARIOS
from tidyscene.scene.io import yaml_loader

CRITERIA = ("category", "attribute", "function", "subcategory", "multiple categories")


@dataclass(frozen=True)
class Scenario:
    index: int
    room: str
    receptacles: tuple[str, ...]
    seen: tuple[tuple[str, str], ...]  # (object, receptacle) examples
    unseen: tuple[tuple[str, str], ...]  # (object, receptacle) to predict
    tags: tuple[str, ...]
    notes: str = ""


def _pairs(value: object, file: str, where: str, receptacles: tuple[str, ...]) -> list:
    if not isinstance(value, list):
        raise InputError("expected a list of [object, receptacle] pairs", file=file, path=where)
    out = []
    for k, pair in enumerate(value):
        if (
            not isinstance(pair, list | tuple)
            or len(pair) != 2
            or not all(isinstance(x, str) and x for x in pair)
        ):
            raise InputError("expected [object, receptacle]", file=file, path=f"{where}[{k}]")
        if pair[1] not in receptacles:
            problem = f"receptacle {pair[1]!r} is not among the scenario's receptacles"
            raise InputError(problem, file=file, path=f"{where}[{k}][1]")
        out.append((pair[0], pair[1]))
    return out


def load_scenarios(path: str | Path = TIDYBOT_SCENARIOS) -> list[Scenario]:
    """All scenarios of a TidyBot ``scenarios.yml``; malformed entries name their YAML path."""
    p = Path(path)
    file = str(p)
    if not p.exists():
        raise InputError("no such scenarios file", file=file)
    try:
        data = yaml.load(p.read_text(encoding="utf-8"), Loader=yaml_loader())  # noqa: S506
    except yaml.YAMLError as e:
        raise InputError(f"invalid YAML: {str(e).splitlines()[0]}", file=file) from None
    if not isinstance(data, list) or not data:
        raise InputError("expected a non-empty list of scenarios", file=file, path="$")
    out: list[Scenario] = []
    for i, s in enumerate(data):
        where = f"$[{i}]"
        if not isinstance(s, dict):
            raise InputError("expected a mapping", file=file, path=where)
        recs = s.get("receptacles")
        if not isinstance(recs, list) or not recs or not all(isinstance(r, str) for r in recs):
            raise InputError("expected a list of names", file=file, path=f"{where}.receptacles")
        recs_t = tuple(recs)
        tags = s.get("tags") or []
        if not isinstance(tags, list) or not all(isinstance(t, str) for t in tags):
            raise InputError("expected a list of names", file=file, path=f"{where}.tags")
        out.append(
            Scenario(
                index=i,
                room=str(s.get("room", "")),
                receptacles=recs_t,
                seen=tuple(
                    _pairs(s.get("seen_placements"), file, f"{where}.seen_placements", recs_t)
                ),
                unseen=tuple(
                    _pairs(s.get("unseen_placements"), file, f"{where}.unseen_placements", recs_t)
                ),
                tags=tuple(tags),
                notes=str(s.get("annotator_notes", "")),
            )
        )
    return out
