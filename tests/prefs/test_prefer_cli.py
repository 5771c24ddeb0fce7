"""Teaching a household's way from the command line: import, tidy, correct, tidy again.

In-process (``tidyscene.cli.main``) so the embedding model loads once for the module.
"""

import json
import shutil

import pytest

from tidyscene.cli import main
from tidyscene.paths import TIDYBOT_SCENARIOS

pytestmark = pytest.mark.model


def run(capsys, *args, code=0):
    with pytest.raises(SystemExit) as e:
        main([str(a) for a in args])
    out = capsys.readouterr()
    assert e.value.code == code, out.err
    return out


@pytest.fixture(scope="module")
def imported(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("prefer")
    scene = tmp / "kitchen.json"
    with pytest.raises(SystemExit):
        main(["graph", "import", "tidybot", str(TIDYBOT_SCENARIOS), "--scenario", "56",
              "-o", str(scene)])
    return scene


@pytest.fixture
def scene(imported, tmp_path, monkeypatch):
    monkeypatch.setenv("TIDYSCENE_CACHE_DIR", str(tmp_path / "cache"))
    mine = tmp_path / "kitchen.json"
    shutil.copy(imported, mine)
    return mine


def moves(capsys, scene, *extra):
    # --unsafe: every flagged object moves, so each one shows where the preferences send it
    # (safe moves would leave the ones with no clearly better place where they are)
    out = run(capsys, "tidy", scene, "-o", scene.with_name("plan.json"), "--llm", "prior",
              "--unsafe", "--json", *extra)
    return {m["object"]: m["to"] for m in json.loads(out.out)["moves"]}


def test_examples_stay_and_a_correction_changes_the_next_plan(scene, capsys):
    first = moves(capsys, scene)
    seen = {"vase", "lasagna", "decorative_bowl", "cutting_board", "meat_thermometer", "taco"}
    assert set(first) == {"lemonade", "candle", "sculpture", "salad", "wine_opener", "can_opener"}
    assert not seen & set(first)  # the user's examples are context, never moved
    assert first["candle"] == "counter"
    run(capsys, "prefer", scene, "candle", "table")
    second = moves(capsys, scene)
    assert second["candle"] == "table"
    # what was taught survives a re-import into the same file
    run(capsys, "graph", "import", "tidybot", TIDYBOT_SCENARIOS, "--scenario", 56, "-o", scene)
    assert moves(capsys, scene)["candle"] == "table"


def test_preferences_file_adds_examples(scene, capsys):
    prefs = scene.with_name("mine.yml")
    prefs.write_text("examples:\n  - {object: candle, receptacle: fridge}\n")
    assert moves(capsys, scene, "--preferences", prefs)["candle"] == "fridge"
    out = run(capsys, "rank", scene, "--preferences", prefs, "--json").out
    ranked = {o["object"]: o for o in json.loads(out)["objects"]}
    assert next(iter(ranked["candle"]["scores"])) == "fridge"
    assert not ranked["vase"]["misplaced"] and ranked["candle"]["misplaced"]


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("examples:\n  - {object: candle, receptacle: sofa}\n",
         "$.examples[0].receptacle: unknown receptacle 'sofa'"),
        ("examples:\n  - {object: [1, 2], receptacle: fridge}\n", "$.examples[0].object"),
        ("examples: 3\n", "$.examples"),
    ],
)
def test_bad_preference_files_one_line_exit_2(scene, capsys, text, message):
    bad = scene.with_name("bad.yml")
    bad.write_text(text)
    for cmd in (["tidy", scene, "-o", scene.with_name("p.json")], ["plan", scene],
                ["rank", scene]):
        err = run(capsys, *cmd, "--llm", "prior", "--preferences", bad, code=2).err
        lines = err.strip().splitlines()
        assert len(lines) == 1 and str(bad) in lines[0] and message in lines[0], err
    err = run(capsys, "prefer", scene, "candle", "sofa", code=2).err
    assert len(err.strip().splitlines()) == 1 and "unknown receptacle 'sofa'" in err


def _newspaper_scene(path):
    """A kitchen with a recycling bin and a living room, the newspaper on the kitchen floor."""
    def box(x, z):
        return {"center": [x, 0.5, z], "extent": [0.8, 0.6, 2 * z]}

    objects = [
        {"id": "counter_0", "category": "counter", "room": "kitchen_0", "box": box(1.0, 0.45)},
        {"id": "recycling_bin_0", "category": "recycling_bin", "room": "kitchen_0",
         "box": box(2.5, 0.3)},
        {"id": "sofa_0", "category": "sofa", "room": "living_room_0", "box": box(5.0, 0.4)},
        {"id": "coffee_table_0", "category": "coffee_table", "room": "living_room_0",
         "box": box(6.5, 0.225)},
    ]
    objects = [{**o, "type": "receptacle"} for o in objects] + [
        {"id": "newspaper_0", "category": "newspaper", "room": "kitchen_0", "type": "carriable",
         "box": {"center": [0.5, 2.0, 0.01], "extent": [0.3, 0.4, 0.02]}}]
    path.write_text(json.dumps({
        "format": "tidyscene.scene", "version": 2, "name": "newspaper",
        "rooms": [{"id": "kitchen_0", "category": "kitchen"},
                  {"id": "living_room_0", "category": "living_room"}],
        "objects": objects}), encoding="utf-8")


def test_a_correction_naming_a_bin_is_followed(tmp_path, capsys, monkeypatch):
    """The disposal rule keeps the judge's guesses out of the bins, not the person's word:
    "the newspaper goes in the recycling bin" is planned, with the safe-move rules on."""
    monkeypatch.setenv("TIDYSCENE_CACHE_DIR", str(tmp_path / "cache"))
    scene = tmp_path / "paper.json"
    _newspaper_scene(scene)

    def tidied():
        out = run(capsys, "tidy", scene, "-o", tmp_path / "plan.json", "--llm", "prior",
                  "--json")
        return json.loads(out.out)

    first = tidied()
    assert not any(m["to"] == "recycling_bin_0" for m in first["moves"])
    run(capsys, "prefer", scene, "newspaper_0", "recycling_bin_0")
    second = tidied()
    assert {m["object"]: m["to"] for m in second["moves"]} == {"newspaper_0": "recycling_bin_0"}
    assert not second["unsure"]
    said = second["moves"][0]["analysis"]
    assert "you said it belongs on the recycling bin" in said
