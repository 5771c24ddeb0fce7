"""Answers without a person: an answers file bound to a scene, and a truth file."""

import json
from pathlib import Path

import pytest

from tidyscene.ask.answers import load_answers, truth_answer
from tidyscene.ask.questions import LEAVE, Option, Question
from tidyscene.errors import InputError
from tidyscene.scene.io import load_scene
from tidyscene.scene.relations import relate
from tidyscene.scene.truth import load_truth

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def scene():
    return relate(load_scene(ROOT / "examples" / "two_rooms.json"))


def q(obj, name, here, options):
    return Question(object=obj, name=name, here=here, here_label=here or "floor", kind="unsure",
                    why="", options=tuple(Option(r, r or "leave") for r in options),
                    value=1.0, unsure=1.0)


def test_truth_answers_leave_offered_correct_else_first_correct():
    truth = load_truth(ROOT / "examples" / "two_rooms.truth.json")
    a = truth_answer(truth)
    # already correct: leave it
    assert a(q("book_0", "book", "coffee_table_0", ["sofa_0", None])) == LEAVE
    # the first offered option the truth counts correct (sofa_0 before coffee_table_0 here)
    assert a(q("remote_control_0", "remote control", "counter_0",
               ["bottom_cabinet_0", "sofa_0", "coffee_table_0", None])) == "sofa_0"
    # none offered is correct: the truth's first correct receptacle
    assert a(q("remote_control_0", "remote control", "counter_0",
               ["bottom_cabinet_0", None])) == "coffee_table_0"
    assert a(q("mug_9", "mug", None, [None])) is None  # the truth knows nothing of it


def test_answers_file_by_id_then_words_and_names(scene, tmp_path):
    f = tmp_path / "a.yml"
    f.write_text("plate_0: bottom cabinet\nremote control: leave\nbook: sofa_0\n")
    a = load_answers(f, scene)
    assert a(q("plate_0", "plate", "sofa_0", [None])) == "bottom_cabinet_0"
    assert a(q("remote_control_0", "remote control", "counter_0", [None])) == LEAVE
    assert a(q("book_0", "book", "coffee_table_0", [None])) == "sofa_0"
    assert a(q("mug_0", "mug", None, [None])) is None
    j = tmp_path / "a.json"
    j.write_text(json.dumps({"format": "tidyscene.answers", "answers": {"plate_0": "counter_0"}}))
    assert load_answers(j, scene)(q("plate_0", "plate", "sofa_0", [None])) == "counter_0"
    t = load_answers(ROOT / "examples" / "two_rooms.truth.json", scene)
    assert t(q("book_0", "book", "coffee_table_0", [None])) == LEAVE


@pytest.mark.parametrize("text,where", [
    ("plate_0: garage shelf\n", "$.plate_0"),
    ("plate_0: 3\n", "$.plate_0"),
    ("answers: [1, 2]\n", "$.answers"),
    ("format: tidyscene.plan\n", "$.format"),
    ("answers: {plate_0: nowhere}\n", "$.answers.plate_0"),
    ("answers: {}\ncolour: red\n", "$.colour"),
])
def test_bad_answers_file_names_file_and_field(scene, tmp_path, text, where):
    f = tmp_path / "a.yml"
    f.write_text(text)
    with pytest.raises(InputError) as e:
        load_answers(f, scene)
    assert e.value.file == str(f) and e.value.path == where
    assert "\n" not in e.value.line()


def test_truth_of_another_scene_is_refused(scene, tmp_path):
    f = tmp_path / "t.json"
    data = json.loads((ROOT / "examples" / "two_rooms.truth.json").read_text())
    data["items"][0]["object"] = "ghost_0"
    f.write_text(json.dumps(data))
    with pytest.raises(InputError) as e:
        load_answers(f, scene)
    assert e.value.path == "$.items[0].object"
