"""Preferences in the scene file: schema, migration from version 1, corrections, re-imports."""

import json

import pytest

from tidyscene.errors import InputError
from tidyscene.paths import TIDYBOT_SCENARIOS
from tidyscene.prefs.store import (
    add_preferences,
    carry_corrections,
    load_preferences,
    prefer,
    prefer_file,
)
from tidyscene.scene.importers.tidybot import import_scenario
from tidyscene.scene.io import load_scene, save_scene, scene_from_data
from tidyscene.scene.model import VERSION


@pytest.fixture(scope="module")
def scenario0():
    g, truth = import_scenario(TIDYBOT_SCENARIOS, 0)
    return g, truth


def test_tidybot_import_writes_seen_placements_as_examples(scenario0):
    g, _ = scenario0
    seen = {o.id for o in g.carriables if o.attributes.get("tidybot") == "seen"}
    ex = g.preferences.examples
    assert {e.object_id for e in ex} == seen and len(ex) == 4
    assert all(g.support_of(e.object_id) == e.receptacle for e in ex)
    assert {e.object for e in ex} == {"banana", "Lego brick", "toy car", "apple"}
    assert not g.preferences.rules  # the annotators' notes are the answer key, not the user's


def test_version_1_tidybot_file_migrates_to_examples(scenario0, tmp_path):
    g, _ = scenario0
    data = g.model_dump(mode="json", exclude_none=True)
    data["version"] = 1
    del data["preferences"]
    p = tmp_path / "old.json"
    p.write_text(json.dumps(data))
    back = load_scene(p)
    assert back.version == VERSION == 2
    assert back.preferences == g.preferences


def test_version_1_file_without_tidybot_source_gets_empty_preferences(scenario0):
    g, _ = scenario0
    data = g.model_dump(mode="json", exclude_none=True)
    data.update(version=1, source={"kind": "hand"})
    del data["preferences"]
    assert not scene_from_data(data).preferences


def test_bad_preferences_in_scene_name_the_field(scenario0):
    g, _ = scenario0
    data = g.model_dump(mode="json", exclude_none=True)
    data["preferences"]["examples"][1]["receptacle"] = "sofa"
    with pytest.raises(InputError, match=r"examples\[1\]\.receptacle: unknown receptacle 'sofa'"):
        scene_from_data(data, "s.json")
    data["preferences"]["examples"][1]["receptacle"] = "floor"  # an "other" object
    with pytest.raises(InputError, match="not a receptacle 'floor'"):
        scene_from_data(data, "s.json")


@pytest.mark.parametrize(
    ("text", "where", "problem"),
    [
        ("examples:\n  - {object: mug, receptacle: sofa}\n", "$.examples[0].receptacle",
         "unknown receptacle 'sofa'"),
        ("examples:\n  - {object: mug, receptacle: 3}\n", "$.examples[0].receptacle",
         "valid string"),
        ("examples:\n  - mug\n", "$.examples[0]", "valid dictionary"),
        ("examples: {object: mug}\n", "$.examples", "valid list"),
        ("examples:\n  - {object: mug}\n", "$.examples[0].receptacle", "required field"),
        ("rules: [1]\n", "$.rules[0]", "valid string"),
        ("- mug\n", "$", "expected a mapping"),
        ("colour: red\n", "$.colour", "unknown field"),
        ("version: 7\n", "$.version", "unsupported preferences version"),
    ],
)
def test_bad_preference_files(scenario0, tmp_path, text, where, problem):
    g, _ = scenario0
    p = tmp_path / "prefs.yml"
    p.write_text(text)
    with pytest.raises(InputError) as e:
        add_preferences(g, load_preferences(p), str(p))
    assert e.value.path == where and e.value.file == str(p)
    assert problem in e.value.problem and "\n" not in str(e.value)


def test_preferences_file_json_and_yaml_add_to_the_scene(scenario0, tmp_path):
    g, _ = scenario0
    y = tmp_path / "p.yml"
    y.write_text("examples:\n  - {object: pear, receptacle: coffee_table}\nrules:\n  - fruit out\n")
    j = tmp_path / "p.json"
    j.write_text(json.dumps({"format": "tidyscene.preferences", "version": 1,
                             "examples": [{"object": "pear", "receptacle": "coffee_table"}],
                             "rules": ["fruit out"]}))
    a, b = (add_preferences(g, load_preferences(f), str(f)) for f in (y, j))
    assert a.preferences == b.preferences
    assert a.preferences.examples[-1].object == "pear" and a.preferences.rules == ["fruit out"]
    assert len(a.preferences.examples) == len(g.preferences.examples) + 1


def test_prefer_replaces_earlier_statements_about_the_object(scenario0):
    g, _ = scenario0
    g1 = prefer(g, "orange", "storage_box")
    g2 = prefer(g1, "orange", "coffee table")  # by name too
    taught = [e for e in g2.preferences.examples if e.source == "correction"]
    assert [(e.object, e.object_id, e.receptacle) for e in taught] == [
        ("orange", "orange", "coffee_table")]
    g3 = prefer(g2, "pears", "storage_box")  # words, not an object of the scene
    assert g3.preferences.examples[-1].object_id is None
    with pytest.raises(InputError, match="unknown receptacle 'bed'"):
        prefer(g, "orange", "bed")
    with pytest.raises(InputError, match="not a receptacle"):
        prefer(g, "orange", "floor")
    with pytest.raises(InputError, match="only carriables move"):
        prefer(g, "storage_box", "coffee_table")


def test_prefer_file_is_atomic_and_keeps_the_file_on_error(scenario0, tmp_path):
    g, _ = scenario0
    p = tmp_path / "s.json"
    save_scene(g, p)
    before = p.read_bytes()
    with pytest.raises(InputError):
        prefer_file(p, "orange", "bed")
    assert p.read_bytes() == before
    prefer_file(p, "orange", "storage_box")
    assert load_scene(p).preferences.examples[-1].receptacle == "storage_box"
    assert not list(tmp_path.glob(".*.tmp"))


def test_reimport_keeps_corrections(scenario0):
    g, _ = scenario0
    taught = prefer(g, "orange", "storage_box")
    fresh, _ = import_scenario(TIDYBOT_SCENARIOS, 0)
    kept = carry_corrections(taught, fresh)
    assert kept.preferences.examples[-1].source == "correction"
    assert len(kept.preferences.examples) == 5
    other, _ = import_scenario(TIDYBOT_SCENARIOS, 1)  # other receptacles: refuse, never drop
    with pytest.raises(InputError, match="lacks"):
        carry_corrections(taught, other, "s.json")
