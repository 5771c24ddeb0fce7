"""Ground truth for a scene: where each carriable belongs.

Kept in its own file format beside the scene so that the pipeline can never read it by
accident: only the benchmarks load truth files. Importers write one when the source data knows
the answers (Housekeep's ``end_matrix``, TidyBot's unseen placements).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from tidyscene.errors import InputError

TRUTH_FORMAT = "tidyscene.truth"
TRUTH_VERSION = 1


class TruthItem(BaseModel):
    model_config = ConfigDict(extra="forbid")

    object: str = Field(min_length=1, description="carriable object id in the scene file")
    start: str | None = Field(None, description="receptacle id it starts on (None: nowhere yet)")
    correct: list[str] = Field(description="receptacle ids where it belongs (any one is right)")
    misplaced: bool = Field(description="True when start is not among the correct receptacles")


class Truth(BaseModel):
    model_config = ConfigDict(extra="forbid")

    format: Literal["tidyscene.truth"] = TRUTH_FORMAT
    version: int = TRUTH_VERSION
    scene: str | None = Field(None, description="name of the scene graph this truth belongs to")
    source: dict[str, Any] = Field(default_factory=dict)
    items: list[TruthItem] = Field(default_factory=list)

    def by_object(self) -> dict[str, TruthItem]:
        return {t.object: t for t in self.items}

    @property
    def misplaced(self) -> list[str]:
        return [t.object for t in self.items if t.misplaced]


def truth_from_data(data: Any, file: str | None = None) -> Truth:
    from tidyscene.scene.io import validate_model

    if not isinstance(data, dict):
        raise InputError(f"expected a JSON object, got {type(data).__name__}", file=file, path="$")
    if data.get("format") != TRUTH_FORMAT:
        raise InputError(f"'format' must be {TRUTH_FORMAT!r} (got {data.get('format')!r})",
                         file=file, path="$.format")
    if data.get("version") != TRUTH_VERSION:
        raise InputError(f"unsupported truth version {data.get('version')!r}; this tidyscene "
                         f"reads version {TRUTH_VERSION}", file=file, path="$.version")
    truth = validate_model(Truth, data, file)
    seen: set[str] = set()
    for i, t in enumerate(truth.items):
        if t.object in seen:
            raise InputError(f"duplicate object {t.object!r}", file=file,
                             path=f"$.items[{i}].object")
        seen.add(t.object)
    return truth


def load_truth(path: str | Path) -> Truth:
    """Read a truth file (benchmarks only)."""
    from tidyscene.scene.io import read_json

    return truth_from_data(read_json(path), file=str(path))


def save_truth(t: Truth, path: str | Path) -> None:
    from tidyscene.scene.io import dump_json

    dump_json(t.model_dump(mode="json"), path)


def check_against(t: Truth, scene_ids: set[str], file: str | None = None) -> None:
    """Every id in the truth exists in the scene it claims to describe."""
    for i, item in enumerate(t.items):
        if item.object not in scene_ids:
            raise InputError(f"object {item.object!r} is not in the scene", file=file,
                             path=f"$.items[{i}].object")
        for j, c in enumerate(item.correct):
            if c not in scene_ids:
                raise InputError(f"receptacle {c!r} is not in the scene", file=file,
                                 path=f"$.items[{i}].correct[{j}]")
