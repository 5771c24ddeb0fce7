"""The JSON Schema of the scene-graph file, generated from the pydantic model.

The committed ``scene.schema.json`` is for other tools (editors, validators in other
languages); a test keeps it equal to :func:`scene_schema`, so the model stays the one source
of truth. Regenerate with ``python -m tidyscene.scene.schema``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from tidyscene.scene.model import FORMAT, VERSION, SceneGraph

SCHEMA_PATH = Path(__file__).resolve().parent / "scene.schema.json"


def scene_schema() -> dict[str, Any]:
    s = SceneGraph.model_json_schema()
    s["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    s["$id"] = f"https://tidyscene.invalid/schema/{FORMAT}/v{VERSION}.json"
    s["properties"]["version"] = {"const": VERSION, "title": "Version", "type": "integer"}
    s.setdefault("required", [])
    for k in ("format", "version"):
        if k not in s["required"]:
            s["required"].append(k)
    return s


def schema_text() -> str:
    return json.dumps(scene_schema(), indent=1, sort_keys=True) + "\n"


def write_schema(path: Path = SCHEMA_PATH) -> Path:
    path.write_text(schema_text(), encoding="utf-8")
    return path


if __name__ == "__main__":  # pragma: no cover
    print(write_schema())
