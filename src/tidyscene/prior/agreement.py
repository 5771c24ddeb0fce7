"""Two people's keys for one house: how far they agree, and the judge against each.

A naming set's acceptable places (``data/naming/NAME.yaml``) are one writer's. Whether a judge
that misses 1 object in 5 on a new house is far from people, or whether the writer was strict,
one key cannot say. ``data/naming/second/NAME.yaml`` is a second key for the same house, written
blind from what the judge sees (the rooms, receptacles and object names; not the first key, the
set's header, the knowledge table or any judge output), best place first.

:func:`agreement` reports, per house: how often each writer's first choice is acceptable to the
other (the people's top-1, the bar a judge can fairly be held to), and the judge's top-1 against
the first key (what ``prior check`` prints), the second, either and both. Both writers are
developers of this project, so they share a background: their agreement is an upper estimate of
two households'.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path

from tidyscene.errors import InputError
from tidyscene.judging import Judge
from tidyscene.prior.check import (
    DATA,
    NAMING_SETS,
    house_requests,
    load_check,
    load_key,
    top_places,
)

SECOND = DATA / "naming" / "second"


def second_keys() -> dict[str, Path]:
    """The naming sets with a second key, by ``--set`` name."""
    return {n: SECOND / f"{n}.yaml" for n in NAMING_SETS if (SECOND / f"{n}.yaml").is_file()}


@dataclass
class Agreement:
    set: str
    objects: int
    #: the second writer's first choice is acceptable to the first, and the other way round
    second_in_first: int
    first_in_second: int
    #: the judge's top place is acceptable to the first writer (``prior check``), the second,
    #: either, both
    judge_first: int
    judge_second: int
    judge_either: int
    judge_both: int
    #: object -> (its first choice, the other writer's places) where a writer's first is not
    #: acceptable to the other; object -> the judge's top where neither writer accepts it
    people_differ: dict[str, dict[str, object]] = field(default_factory=dict)
    judge_misses: dict[str, str] = field(default_factory=dict)

    def as_dict(self) -> dict[str, object]:
        return asdict(self)


def agreement(judge: Judge, name: str) -> Agreement:
    """The two keys of naming set ``name`` against each other and against ``judge``."""
    keys = second_keys()
    if name not in keys:
        raise InputError(f"no second key for {name!r} (there is one for "
                         f"{', '.join(keys) or 'no set'})")
    (house,) = load_check(NAMING_SETS[name]).houses
    other = load_key(keys[name], house)
    first, second = house.listed, other.listed
    top = top_places(house, [j.score for j in judge.rate(house_requests(house))])
    differ: dict[str, dict[str, object]] = {}
    for o in house.objects:
        for who, mine, theirs in (("first", first, second), ("second", second, first)):
            if mine[o][0] not in theirs[o]:
                differ.setdefault(o, {})[who] = "/".join(mine[o][0])
    for o in differ:
        differ[o] |= {"first places": ["/".join(p) for p in first[o]],
                      "second places": ["/".join(p) for p in second[o]]}

    def count(ok) -> int:
        return sum(bool(ok(top[o] in first[o], top[o] in second[o])) for o in house.objects)

    return Agreement(
        set=name, objects=len(house.objects),
        second_in_first=sum(second[o][0] in first[o] for o in house.objects),
        first_in_second=sum(first[o][0] in second[o] for o in house.objects),
        judge_first=count(lambda a, b: a), judge_second=count(lambda a, b: b),
        judge_either=count(lambda a, b: a or b), judge_both=count(lambda a, b: a and b),
        people_differ=differ,
        judge_misses={o: "/".join(top[o]) for o in house.objects
                      if top[o] not in first[o] and top[o] not in second[o]},
    )
