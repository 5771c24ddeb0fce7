"""The commonsense check set and its scoring (logic with deterministic judges; no model)."""

from __future__ import annotations

import pytest

from tidyscene.errors import InputError
from tidyscene.judging import Judgement
from tidyscene.prior.check import load_check, run_check


class TableJudge:
    """Scores 100 where ``good(object, (room, rec))`` holds, else 0."""

    name = "table"

    def __init__(self, good):
        self.good = good

    def rate(self, requests):
        return [
            Judgement(
                score=100.0 if self.good(r.subject_category, tuple(r.place_id.split("/"))) else 0.0
            )
            for r in requests
        ]


def test_check_set_is_a_plain_five_room_house_of_100_plus_objects():
    (c,) = load_check().houses
    assert len(c.objects) >= 100
    rooms = {r for r, _ in c.places}
    assert rooms == {"kitchen", "bathroom", "bedroom", "living_room", "home_office"}
    kitchen = {rec for r, rec in c.places if r == "kitchen"}
    assert {"fridge", "counter", "sink", "stove", "dishwasher"} <= kitchen
    assert all(ok and ok <= set(c.places) for ok in c.objects.values())


def test_scoring_counts_top_place_only():
    cs = load_check()
    (c,) = cs.houses
    oracle = run_check(TableJudge(lambda o, p: p in c.objects[o]), cs)
    assert (oracle.top1, oracle.passed, oracle.misses) == (1.0, len(c.objects), {})
    wrong = run_check(TableJudge(lambda o, p: p not in c.objects[o]), cs)
    assert wrong.passed == 0 and set(wrong.misses) == set(c.objects)
    # a tie between an acceptable and an unacceptable place is broken by place name, not luck
    tied = run_check(TableJudge(lambda o, p: True), cs)
    assert tied.passed == sum(1 for ok in c.objects.values() if min(c.places, key="/".join) in ok)


def test_bad_check_file_is_an_input_error(tmp_path):
    bad = tmp_path / "c.yaml"
    bad.write_text("house: {kitchen: [fridge]}\nobjects: {milk: [kitchen/oven]}\n")
    with pytest.raises(InputError, match="unknown place"):
        load_check(bad)


def test_multi_house_format_scores_each_object_in_its_own_house(tmp_path):
    f = tmp_path / "d.yaml"
    f.write_text(
        "houses:\n"
        "  - {name: a, rooms: {kitchen: [fridge, oven]}, objects: {milk: [kitchen/fridge]}}\n"
        "  - {name: b, rooms: {galley: [cooler, range]}, objects: {milk: [galley/cooler],"
        " pan: [galley/range]}}\n"
    )
    cs = load_check(f)
    assert [h.name for h in cs.houses] == ["a", "b"] and cs.total == 3
    # a judge that only likes fridges: right in house a; in house b every place ties, so the
    # first place id (galley/cooler) is the top place: right for milk, wrong for the pan
    res = run_check(TableJudge(lambda o, p: p[1] == "fridge"), cs)
    assert (res.passed, res.total) == (2, 3)
    assert res.misses == {"b/pan": "galley/cooler"}


def test_dev_set_resolves_by_name_and_loads():
    cs = load_check("dev")
    assert len(cs.houses) == 3 and cs.total == 201


def test_multi_house_bad_place_names_the_house(tmp_path):
    f = tmp_path / "d.yaml"
    f.write_text("houses:\n  - {name: a, rooms: {kitchen: [fridge]}, objects: {milk: [x/y]}}\n")
    with pytest.raises(InputError, match="unknown place"):
        load_check(f)


@pytest.mark.parametrize("name", ["camelcase", "freetext", "replicacad", "mixed2"])
def test_a_naming_set_house_becomes_a_scene_with_every_object_misplaced(name):
    """``house_scene``: the set's rooms and receptacles under their own names, each object on a
    receptacle that is not one of its places (by its inferred ``on`` relation), seeded."""
    from tidyscene.prior.check import NAMING_SETS, house_scene
    from tidyscene.scene.io import scene_from_data

    house = load_check(NAMING_SETS[name]).houses[0]
    g = house_scene(house, seed=3)
    rooms = g.room_index()
    assert [r.category for r in g.rooms] == list(dict.fromkeys(r for r, _ in house.places))
    assert sorted((rooms[o.room].category, o.category) for o in g.receptacles) == \
        sorted(house.places)
    assert sorted(o.category for o in g.carriables) == sorted(house.objects)
    idx = g.index()
    for o in g.carriables:
        on = g.targets(o.id, "on")
        assert len(on) == 1 and idx[on[0]].type == "receptacle", o.id
        rec = idx[on[0]]
        assert rec.room == o.room
        assert (rooms[rec.room].category, rec.category) not in house.objects[o.category], o.id
    # a valid scene file, the same for the same seed, another for another seed
    assert scene_from_data(g.model_dump(mode="json")) == g
    assert house_scene(house, seed=3) == g
    assert house_scene(house, seed=4).relations != g.relations


def test_a_check_file_or_key_that_is_not_utf8_is_an_input_error(tmp_path):
    from tidyscene.prior.check import load_key

    bad = tmp_path / "c.yaml"
    bad.write_bytes(b"\xff\xfehouse: {}\n")
    with pytest.raises(InputError, match="cannot read the check set"):
        load_check(bad)
    good = tmp_path / "g.yaml"
    good.write_text("house: {kitchen: [fridge]}\nobjects: {milk: [kitchen/fridge]}\n")
    with pytest.raises(InputError, match="cannot read the key"):
        load_key(bad, load_check(good).houses[0])
