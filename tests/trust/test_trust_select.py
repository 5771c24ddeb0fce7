"""The selection logic of :mod:`tidyscene.trust.select`: replaying the safe-move rules
on tabulated scores, and choosing the rule and its fixes floor (logic only; the real tables are
the benchmark's job)."""

from __future__ import annotations

import pytest

from tidyscene.aeg.safety import Rules
from tidyscene.trust import select


def _row(here: float, scores: dict[str, float], correct: list[str], misplaced: bool = True,
         detect: float | None = None) -> dict:
    return {"object": "o", "category": "mug", "room": "kitchen",
            "detect": here if detect is None else detect, "here": here, "scores": scores,
            "cats": dict.fromkeys(scores, "counter"), "rooms": dict.fromkeys(scores, "kitchen"),
            "misplaced": misplaced, "correct": correct}


def test_replay_counts_moves_by_the_planners_rules():
    rows = [
        _row(10, {"a": 90, "b": 40}, ["a"]),  # clear lead: moves to a, correct
        _row(10, {"a": 45, "b": 40}, ["a"]),  # below the bar: unsure, left
        _row(70, {"a": 99}, ["a"], misplaced=False),  # not flagged (detect 70 > 50)
        _row(20, {"a": 95, "b": 94}, ["b"]),  # moves to a: wrong
    ]
    n = select.replay(rows, 50.0, Rules(margin=30, target_bar=70, second="off"))
    assert n == {"moved": 2, "moved_misplaced": 2, "moved_correct": 1, "misplaced": 3,
                 "fixed": 1, "worse": 0}
    # no rules: every flagged object goes to the judge's best, the bar is not asked
    assert select.replay(rows, 50.0, None)["moved"] == 3


def _n(moved: int, correct: int, fixed: int, misplaced: int = 100) -> dict[str, int]:
    return {"moved": moved, "moved_misplaced": moved, "moved_correct": correct,
            "misplaced": misplaced, "fixed": fixed, "worse": 0}


BASE = (30.0, 50.0, "none", 0.0, 0.0, "off", 0.0, 0.0, False)
LOOSE = (50.0, 70.0, "none", 0.0, 10.0, "always", 20.0, 30.0, False)
STRICT = (50.0, 90.0, "none", 0.0, 30.0, "always", 20.0, 30.0, False)


def test_choose_keeps_the_fixes_floor():
    per = {"h": {BASE: _n(50, 30, 30), LOOSE: _n(40, 25, 25), STRICT: _n(20, 14, 14)}}

    def counts(st):
        return per["h"][st]

    # the strictest rule is the most precise (0.70), but fixes under 75 % of the base's 30
    assert select.choose([BASE, LOOSE, STRICT], counts) == LOOSE
    assert select.choose([BASE, LOOSE, STRICT], counts, share=0.45) == STRICT


def test_choose_share_takes_the_largest_floor_that_holds_out_of_house():
    settings = [BASE, LOOSE, STRICT]
    # on every house the loose rule is in-sample best at the 0.75 floor but below 60 % held out;
    # the strict one (allowed from a 0.5 floor on) holds
    cells = [(h, f) for h in ("a", "b", "c") for f in (0, 1, 2)]
    per = {c: {BASE: _n(50, 28, 28), LOOSE: _n(40, 23, 23), STRICT: _n(20, 13, 13)}
           for c in cells}
    share, scan = select.choose_share(settings, per, cells)
    assert share == 0.45  # 13 >= 0.5 * 28 only from 0.45 down (0.50 * 28 = 14 > 13)
    assert [r["share"] for r in scan] == list(select.SHARES)
    first = next(r for r in scan if r["meets"])
    assert first["share"] == share and first["moved_correct"] == 0.65
    assert not scan[0]["meets"] and scan[0]["moved_correct"] == 0.575


def test_choose_share_falls_back_to_the_best_held_out_precision():
    cells = [(h, f) for h in ("a", "b") for f in (0, 1)]
    per = {c: {BASE: _n(50, 20, 20), LOOSE: _n(40, 17, 17)} for c in cells}
    share, scan = select.choose_share([BASE, LOOSE], per, cells)
    assert not any(r["meets"] for r in scan)
    # LOOSE (0.425) is allowed from 0.85 of BASE's fixes down: every share in SHARES allows it
    assert share == select.SHARES[0]


def test_choose_share_holds_out_the_house_and_the_objects():
    """A rule that is best only on the held-out objects' own rows must not be chosen by them:
    cell (h, f) is scored with a choice made on the other houses' other folds."""
    seen = []

    def choose(settings, counts, share):
        seen.append(counts(BASE)["moved"])
        return BASE

    cells = [(h, f) for h in ("a", "b") for f in (0, 1)]
    # each cell's moves are its own signature: 1, 10, 100, 1000
    per = {c: {BASE: _n(10 ** i, 10 ** i, 10 ** i)} for i, c in enumerate(cells)}
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(select, "choose", choose)
        select.choose_share([BASE], per, cells)
    # (a,0) is chosen on (b,1) only, (a,1) on (b,0), (b,0) on (a,1), (b,1) on (a,0)
    assert seen[:4] == [1000, 100, 10, 1]
