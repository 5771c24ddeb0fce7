"""Validate the household knowledge table (prior/data/household_knowledge.yaml)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

import tidyscene

KNOWLEDGE = Path(tidyscene.__file__).parent / "prior" / "data" / "household_knowledge.yaml"
SNAKE = re.compile(r"^[a-z0-9]+(_[a-z0-9]+)*$")


@pytest.fixture(scope="module")
def table() -> dict:
    with KNOWLEDGE.open(encoding="utf-8") as fh:
        data = yaml.safe_load(fh)
    assert isinstance(data, dict)
    return data


def test_top_level_structure(table: dict) -> None:
    assert table["version"] == 1
    assert isinstance(table["rooms"], list) and table["rooms"]
    assert isinstance(table["receptacles"], dict) and table["receptacles"]
    assert isinstance(table["objects"], dict)
    assert len(set(table["rooms"])) == len(table["rooms"])


def test_receptacle_spellings_unique(table: dict) -> None:
    owner: dict[str, str] = {}
    for kind, spellings in table["receptacles"].items():
        assert SNAKE.match(kind), kind
        assert isinstance(spellings, list) and kind in spellings, kind
        for spelling in spellings:
            assert SNAKE.match(str(spelling)), (kind, spelling)
            assert owner.setdefault(spelling, kind) == kind, (
                f"spelling {spelling!r} maps to both {owner[spelling]!r} and {kind!r}"
            )


def test_object_aliases_unique(table: dict) -> None:
    owner: dict[str, str] = {}
    for kind, entry in table["objects"].items():
        assert SNAKE.match(kind), kind
        names = [kind, *entry.get("aliases", [])]
        assert len(set(names)) == len(names), f"duplicate alias within {kind!r}"
        for name in names:
            assert SNAKE.match(str(name)), (kind, name)
            assert owner.setdefault(name, kind) == kind, (
                f"alias {name!r} maps to both {owner[name]!r} and {kind!r}"
            )


def test_places_valid(table: dict) -> None:
    rooms = set(table["rooms"])
    kinds = set(table["receptacles"])
    parts = {k: v["spellings"] for k, v in (table.get("receptacle_parts") or {}).items()}
    for kind, entry in table["objects"].items():
        assert set(entry) <= {"aliases", "places", "rubbish"}, kind
        places = entry["places"]
        assert 1 <= len(places) <= 5, kind
        assert len(set(places)) == len(places), kind
        for place in places:
            room, _, receptacle = place.partition("/")
            receptacle, _, part = receptacle.partition(":")
            assert room == "*" or room in rooms, (kind, place)
            assert receptacle in kinds, (kind, place)
            if part:
                assert part in parts.get(receptacle, {}), (kind, place)
        if "rubbish" in entry:
            assert entry["rubbish"] is True, kind


def test_enough_object_kinds(table: dict) -> None:
    assert len(table["objects"]) >= 600
