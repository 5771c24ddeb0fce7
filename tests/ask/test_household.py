"""The household memory: a file that outlives a scene, keyed for later scenes of the house."""

from pathlib import Path

import pytest

from tidyscene.ask.household import (
    Household,
    Remembered,
    add_to_household,
    applies,
    entry_for,
    load_household,
    resolve,
    save_household,
    update_household,
    with_household,
)
from tidyscene.errors import InputError
from tidyscene.scene.io import load_scene
from tidyscene.scene.model import Room, SceneObject
from tidyscene.scene.relations import relate

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def scene():
    return relate(load_scene(ROOT / "examples" / "two_rooms.json"))


def test_round_trip_and_latest_answer_wins(scene, tmp_path):
    h = Household()
    h.remember(entry_for(scene, "plate_0", "counter_0", leave=False))
    h.remember(entry_for(scene, "book_0", "coffee_table_0", leave=True))
    h.remember(entry_for(scene, "plate_0", "bottom_cabinet_0", leave=False))
    f = save_household(h, tmp_path / "home.yml")
    back = load_household(f)
    assert [(a.object, a.receptacle, a.leave) for a in back.latest()] == [
        ("book", "coffee_table_0", True), ("plate", "bottom_cabinet_0", False)]
    e = back.latest()[1]
    assert (e.receptacle_category, e.room, e.room_category, e.object_id) == (
        "bottom_cabinet", "kitchen_0", "kitchen", "plate_0")
    assert load_household(tmp_path / "missing.yml").answers == []
    with pytest.raises(InputError, match="no such file"):
        load_household(tmp_path / "missing.yml", missing_ok=False)


def _add(path: str, i: int) -> None:
    add_to_household(path, Remembered(object=f"thing {i}", receptacle="shelf_0",
                                      receptacle_category="shelf"))


def test_parallel_writers_keep_every_answer(tmp_path):
    # eight processes add one answer each to the same file at the same time: read-modify-write
    # under the file's lock, so none is lost to a write based on an older read
    import multiprocessing as mp

    f = str(tmp_path / "home.yml")
    ctx = mp.get_context("spawn")
    procs = [ctx.Process(target=_add, args=(f, i)) for i in range(8)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(60)
    assert [p.exitcode for p in procs] == [0] * 8
    assert sorted(a.object for a in load_household(f).answers) == [f"thing {i}" for i in range(8)]


def test_an_answer_added_keeps_what_another_run_wrote_meanwhile(scene, tmp_path):
    f = tmp_path / "home.yml"
    mine = load_household(f)  # read at the start of a tidy-up: empty
    other = Household()
    other.remember(entry_for(scene, "book_0", "sofa_0", leave=False))
    save_household(other, f)  # another tidy-up of the house answered meanwhile
    mine.remember(entry_for(scene, "plate_0", "counter_0", leave=False))
    got = add_to_household(f, mine.answers[-1])
    assert [a.object for a in got.latest()] == ["book", "plate"]
    assert [a.object for a in load_household(f).latest()] == ["book", "plate"]
    # a change that returns None leaves the file as it was; one that raises too
    before = f.read_bytes()
    assert update_household(f, lambda h: None) is None
    with pytest.raises(InputError):
        update_household(f, lambda h: (_ for _ in ()).throw(InputError("no")))
    assert f.read_bytes() == before


def test_forget_by_words_or_id(scene):
    h = Household()
    h.remember(entry_for(scene, "plate_0", "counter_0", leave=False))
    h.remember(entry_for(scene, "book_0", "sofa_0", leave=False))
    assert [a.object for a in h.forget("plate_0")] == ["plate"]
    assert [a.object for a in h.forget("BOOK")] == ["book"]
    assert h.forget("mug") == [] and h.answers == []


def test_applies_by_id_then_by_category_and_room(scene):
    h = Household()
    h.remember(entry_for(scene, "plate_0", "bottom_cabinet_0", leave=False))
    h.remember(entry_for(scene, "book_0", "sofa_0", leave=True))
    # a later scene of the house whose ids differ: the cabinet is bottom_cabinet_7 there, and
    # the sofa stands in a bedroom (no sofa in a living room: that entry cannot apply)
    objs = []
    for o in scene.objects:
        if o.id == "bottom_cabinet_0":
            o = o.model_copy(update={"id": "bottom_cabinet_7"})
        if o.id == "sofa_0":
            o = o.model_copy(update={"room": "bedroom_0"})
        objs.append(o)
    rooms = [*scene.rooms, Room(id="bedroom_0", category="bedroom")]
    later = scene.model_copy(update={"objects": objs, "rooms": rooms, "relations": []})
    assert resolve(later, h.latest()[0]) == "bottom_cabinet_7"
    ex, skipped = applies(h, later)
    assert [(e.object, e.receptacle, e.object_id) for e in ex] == [
        ("plate", "bottom_cabinet_7", "plate_0")]
    assert [s.object for s in skipped] == ["book"]
    h.remember(entry_for(scene, "book_0", "coffee_table_0", leave=False))
    h.answers.append(h.answers[0].__class__(object="mug", receptacle="counter_0",
                                            receptacle_category="counter", room="kitchen_0",
                                            room_category="kitchen"))
    ex, skipped = applies(h, later)  # no mug in the scene: nothing to correct
    assert [e.object for e in ex] == ["plate", "book"] and [s.object for s in skipped] == ["mug"]
    g = with_household(later, h)
    assert [(e.object_id, e.receptacle, e.source) for e in g.preferences.examples] == [
        ("plate_0", "bottom_cabinet_7", "correction"), ("book_0", "coffee_table_0", "correction")]
    # the same id of another category is not the same receptacle
    other = later.model_copy(update={"objects": [
        *later.objects, SceneObject(id="bottom_cabinet_0", category="shelf",
                                    room="kitchen_0", type="receptacle")]})
    assert resolve(other, h.latest()[0]) == "bottom_cabinet_7"


@pytest.mark.parametrize("text,where", [
    ("- 1\n", "$"),
    ("format: tidyscene.plan\n", "$.format"),
    ("version: 7\n", "$.version"),
    ("answers: 3\n", "$.answers"),
    ("answers:\n  - object: mug\n", "$.answers[0].receptacle"),
    ("answers:\n  - {object: mug, receptacle: shelf_0, receptacle_category: shelf, "
     "leave: maybe}\n", "$.answers[0].leave"),
    ("answers:\n  - {object: mug, receptacle: shelf_0, receptacle_category: shelf, "
     "colour: red}\n", "$.answers[0].colour"),
    ("answers:\n  - {object: '', receptacle: shelf_0, receptacle_category: shelf}\n",
     "$.answers[0].object"),
    ("colour: red\n", "$.colour"),
    ("answers: [\n", None),
    ("answers: []\nanswers: []\n", None),  # a key given twice: refused, as in every YAML
])
def test_bad_household_file_names_file_and_field(tmp_path, text, where):
    f = tmp_path / "home.yml"
    f.write_text(text)
    with pytest.raises(InputError) as e:
        load_household(f)
    assert e.value.file == str(f)
    assert e.value.path == where
    assert "\n" not in e.value.line()
