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


def test_the_second_mixed_house_takes_every_name_from_the_public_lists_in_four_conventions():
    # mixed2: AI2-THOR CamelCase beside free text (LVIS, HSSD in words), ScanNet200 labels and
    # Objects365's Title Case, in a five-room flat with no hallway, garage or laundry room
    (h,) = load_check("mixed2").houses
    kn = knowledge(3)
    published = {v: set(kn.vocabularies[v]["names"])
                 for v in ("ai2thor", "lvis", "scannet200", "hssd", "objects365")}

    def lists(name: str) -> set[str]:
        return {v for v, names in published.items()
                if name in names or name.replace(" ", "_") in names}

    names = [*h.objects, *(rec for _, rec in h.places)]
    assert [n for n in names if not lists(n)] == []
    objs = list(h.objects)
    camel = [o for o in objs if "ai2thor" in lists(o) and " " not in o and o != o.lower()]
    title = [o for o in objs if lists(o) == {"objects365"} and o[0].isupper()]
    words = [o for o in objs if o == o.lower()]
    assert len(camel) >= 20 and len(words) >= 20 and len(title) >= 8
    assert len(camel) + len(words) + len(title) == len(objs) >= 50
    assert any("(" in o for o in words) and any(" " in o for o in words)
    assert {"scannet200", "lvis", "hssd"} <= set().union(*(lists(o) for o in words))
    rooms = {r for r, _ in h.places}
    assert any(r[0].isupper() for r in rooms) and any(" " in r for r in rooms)
    assert {kn.room(r) for r in rooms} == {"kitchen", "living_room", "bedroom", "bathroom",
                                           "home_office"}
