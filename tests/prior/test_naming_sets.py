"""The naming check sets (``prior/data/naming``): a house each, named in one convention and
lacking some usual rooms, written before any judge ran on them. Their results are reported once
per shipped prior (``tidyscene prior check --set NAME``; ``docs/names.md``)."""

from __future__ import annotations

import pytest

from tidyscene.prior.check import NAMING_SETS, SETS, load_check
from tidyscene.prior.knowledge import knowledge

USUAL = {"kitchen", "living_room", "bedroom", "bathroom", "dining_room", "home_office",
         "corridor", "laundry_room", "garage", "childs_room"}


@pytest.mark.parametrize("name", sorted(NAMING_SETS))
def test_each_set_is_one_house_of_40_plus_objects_lacking_usual_rooms(name):
    assert SETS[name] == NAMING_SETS[name]
    (h,) = load_check(name).houses
    assert len(h.objects) >= 40
    kn = knowledge(3)
    rooms = {kn.room(r) for r, _ in h.places}
    assert None not in rooms and "kitchen" in rooms and "bedroom" in rooms
    assert USUAL - rooms  # some usual rooms are missing
    assert all(ok <= set(h.places) for ok in h.objects.values())


def test_the_sets_are_in_five_conventions_and_one_mix():
    names = {n: list(load_check(n).houses[0].objects) for n in NAMING_SETS}
    assert all(o[0].isupper() and " " not in o and "_" not in o for o in names["camelcase"])
    assert all(o == o.lower() and "_" not in o for o in names["freetext"])
    assert any("(" in o for o in names["freetext"])  # LVIS's senses in brackets
    assert all(o == o.lower() and "_" not in o for o in names["scannet"])
    assert all(" " not in o and o == o.lower() for o in names["snake_case"])
    # ReplicaCAD's assets and YCB's numbered objects, HSSD's furniture where ReplicaCAD has none
    numbered = [o for o in names["replicacad"] if o[:3].isdigit() or o.startswith("frl_")]
    assert len(numbered) >= 40
    # the mixed house: CamelCase types beside snake_case names, in its rooms too; six rooms
    # with a garage and a laundry room, no home office
    (mixed,) = load_check("mixed").houses
    camel = [o for o in names["mixed"] if o[0].isupper() and "_" not in o]
    snake = [o for o in names["mixed"] if o == o.lower() and " " not in o]
    assert len(camel) >= 20 and len(snake) >= 20 and len(camel) + len(snake) == len(mixed.objects)
    assert len(mixed.objects) >= 50
    rooms = {r for r, _ in mixed.places}
    assert any(r[0].isupper() for r in rooms) and any("_" in r for r in rooms)
    assert {knowledge(3).room(r) for r in rooms} == {"kitchen", "living_room", "bedroom",
                                                      "bathroom", "garage", "laundry_room"}
