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
