import json
from pathlib import Path

import jsonschema

from tidyscene.scene.schema import SCHEMA_PATH, schema_text


def test_committed_schema_is_generated_one():
    assert SCHEMA_PATH.read_text(encoding="utf-8") == schema_text(), (
        "run: python -m tidyscene.scene.schema")


def test_demo_validates_against_schema():
    schema = json.loads(SCHEMA_PATH.read_text())
    demo = json.loads((Path(__file__).resolve().parents[2] / "examples" /
                       "merom_1_ep0.json").read_text())
    jsonschema.validate(demo, schema)
    demo["version"] = 3
    try:
        jsonschema.validate(demo, schema)
    except jsonschema.ValidationError:
        return
    raise AssertionError("schema accepted version 3")
