"""Second keys of the naming sets and the agreement counts (logic with deterministic judges)."""

from __future__ import annotations

import pytest

from tidyscene.errors import InputError
from tidyscene.judging import Judgement
from tidyscene.prior.agreement import agreement, second_keys
from tidyscene.prior.check import NAMING_SETS, load_check, load_key


class FirstChoiceJudge:
    """Scores 100 on one key's first place for each object, else 0."""

    name = "first-choice"

    def __init__(self, key):
        self.key = key

    def rate(self, requests):
        return [Judgement(score=100.0 if tuple(r.place_id.split("/", 1))
                          == self.key[r.subject_category][0] else 0.0) for r in requests]


def _keys(name):
    (house,) = load_check(NAMING_SETS[name]).houses
    return house, house.listed, load_key(second_keys()[name], house).listed


def test_every_second_key_covers_its_house_and_names_only_its_places():
    assert {"plain5", "mixed5", "plain6", "mixed6", "plain7", "mixed7"} <= set(second_keys())
    for name in second_keys():
        house, first, second = _keys(name)  # load_key checks objects and places
        assert set(second) == set(house.objects) == set(first)
        # written independently: not the first key copied (about half the objects have one
        # obvious place and the same list in both; 19-30 of 58-67 on the shipped keys)
        assert sum(first[o] == second[o] for o in house.objects) < 0.7 * len(house.objects)


@pytest.mark.parametrize("which", ["first", "second"])
def test_a_judge_that_follows_one_writer_is_counted_against_each(which):
    house, first, second = _keys("plain5")
    a = agreement(FirstChoiceJudge(first if which == "first" else second), "plain5")
    n = len(house.objects)
    mine, other = (first, second) if which == "first" else (second, first)
    follows = sum(mine[o][0] in other[o] for o in house.objects)
    assert a.objects == n
    assert getattr(a, f"judge_{which}") == n == a.judge_either
    assert a.judge_both == follows
    assert a.judge_misses == {}
    assert a.second_in_first == sum(second[o][0] in first[o] for o in house.objects)
    assert a.first_in_second == sum(first[o][0] in second[o] for o in house.objects)
    assert set(a.people_differ) == {o for o in house.objects if second[o][0] not in first[o]
                                    or first[o][0] not in second[o]}


def test_a_key_with_a_place_the_house_lacks_is_one_clear_error(tmp_path):
    house, first, _ = _keys("plain5")
    obj = next(iter(house.objects))
    bad = tmp_path / "key.yaml"
    bad.write_text(f"objects:\n  {obj}: [attic/trunk]\n")
    with pytest.raises(InputError, match="unknown place 'attic/trunk'"):
        load_key(bad, house)
    bad.write_text(f"objects:\n  {obj}: [{'/'.join(first[obj][0])}]\n")
    with pytest.raises(InputError, match="no places for"):
        load_key(bad, house)
    with pytest.raises(InputError, match="no second key for 'camelcase'"):
        agreement(FirstChoiceJudge(first), "camelcase")
