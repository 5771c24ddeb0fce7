"""Sanity checks for the commonsense development set (commonsense_dev.yaml)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

DEV_PATH = (
    Path(__file__).resolve().parents[2]
    / "src"
    / "tidyscene"
    / "prior"
    / "data"
    / "commonsense_dev.yaml"
)


def _load() -> dict:
    with DEV_PATH.open(encoding="utf-8") as fh:
        return yaml.safe_load(fh)


def _object_keys(house_name: str) -> list[str]:
    """Object keys of one house as written in the file (catches duplicates,
    which yaml.safe_load would silently merge)."""
    keys: list[str] = []
    in_house = False
    in_objects = False
    for line in DEV_PATH.read_text(encoding="utf-8").splitlines():
        stripped = line.strip()
        if stripped.startswith("- name:"):
            in_house = stripped.split(":", 1)[1].strip() == house_name
            in_objects = False
            continue
        if not in_house:
            continue
        if stripped == "objects:":
            in_objects = True
            continue
        if in_objects and stripped and not stripped.startswith("#"):
            indent = len(line) - len(line.lstrip())
            if indent <= 4:
                in_objects = False
                continue
            keys.append(stripped.split(":", 1)[0])
    return keys


def test_loads_with_three_houses() -> None:
    data = _load()
    houses = data["houses"]
    assert len(houses) == 3
    names = [h["name"] for h in houses]
    assert len(set(names)) == len(names)


@pytest.mark.parametrize("index", [0, 1, 2])
def test_places_are_rooms_and_receptacles_of_the_house(index: int) -> None:
    house = _load()["houses"][index]
    rooms = house["rooms"]
    assert rooms
    for room, receptacles in rooms.items():
        assert receptacles, room
        assert len(set(receptacles)) == len(receptacles), room
    objects = house["objects"]
    assert 50 <= len(objects) <= 70, house["name"]
    for obj, places in objects.items():
        assert isinstance(places, list) and 1 <= len(places) <= 3, obj
        assert len(set(places)) == len(places), obj
        for place in places:
            room, _, receptacle = place.partition("/")
            assert room in rooms, (house["name"], obj, place)
            assert receptacle in rooms[room], (house["name"], obj, place)


def test_total_object_count() -> None:
    total = sum(len(h["objects"]) for h in _load()["houses"])
    assert total >= 170


@pytest.mark.parametrize("index", [0, 1, 2])
def test_no_object_repeated_within_a_house(index: int) -> None:
    house = _load()["houses"][index]
    keys = _object_keys(house["name"])
    assert len(keys) == len(house["objects"])
    assert len(set(keys)) == len(keys)
