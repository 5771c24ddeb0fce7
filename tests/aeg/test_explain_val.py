"""Every move of the default ``tidy`` on every val episode says the real reason for its target.

The plan records what chose each move: the scores of its ranking and candidates, the places the
safe-move rules took out above the target (``passed_over``, with the rule) and who decided. The
first sentence of its analysis must state that reason and nothing else:

* "the judge's best place for it": nothing was passed over, and no scored place beats the target;
* "the best place that passed the safe-move rules": every scored place above the target was
  taken out by a rule, and the sentence names the top one with its rule's reason;
* "The household knowledge table agrees" only where the table's match of the target is one of
  its places (its room and kind, or its kind in any room); "this house has none of them" only
  where no receptacle of the house gets any credit from the table.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tidyscene.aeg.pipeline import tidy
from tidyscene.aeg.profiles import resolve_profile
from tidyscene.aeg.safety import SAFE_MARGIN, TARGET_BAR
from tidyscene.aeg.settings import Settings
from tidyscene.scene.importers.housekeep import import_episode_data, read_episodes

pytestmark = [pytest.mark.model, pytest.mark.slow, pytest.mark.timeout(3600)]

EPISODES = Path(__file__).resolve().parents[2] / "src/tidyscene/data/housekeep/episodes"
VAL = sorted(EPISODES.glob("val__*.json.gz"))
BEST = "the judge's best place for it"
PASSED = "the best place that passed the safe-move rules"


@pytest.fixture(scope="module")
def profile():
    return resolve_profile("prior")


def _check_move(plan, m, judge) -> list[str]:
    g = plan.aeg
    idx, rooms = g.index(), g.room_index()
    # the first sentence is the move and its reason; the table's and the target's follow
    first, _, rest = m.analysis.partition(". The ")
    problems = []
    target = m.scores[m.to]
    above = {r for r, s in m.scores.items() if s > target and r != m.to}
    if BEST in first:
        if m.passed_over or above:
            problems.append(f"says best, but {sorted(above)} score higher")
    elif PASSED in first:
        if not m.passed_over:
            problems.append("says a rule passed over a place, but none was")
        if above - {p.receptacle for p in m.passed_over}:
            problems.append("a higher place is neither the target nor passed over")
        top = m.passed_over[0]
        if top.rule not in first or idx[top.receptacle].name not in first:
            problems.append("does not name the passed-over place and its rule")
    else:
        problems.append(f"no stated reason: {first!r}")
    if m.from_score is not None and (target < m.from_score + SAFE_MARGIN or target < TARGET_BAR):
        problems.append("the target does not pass the safe-move rules it claims")
    o, dst = idx[m.object], idx[m.to]
    house = tuple(sorted({r.category for r in g.rooms}))
    room = rooms[dst.room].category if dst.room in rooms else "house"
    if "table agrees" in rest:
        fit = judge.table_match(o.category, room, dst.category, house)
        if fit is None or fit[1] not in ("place", "any room"):
            problems.append(f"says the table agrees, but its match is {fit}")
    if "this house has none of them" in rest:
        credited = [r.id for r in g.receptacles if judge.table_credit(
            o.category, rooms[r.room].category if r.room in rooms else "house", r.category,
            house) > 0]
        if credited:
            problems.append(f"says no place of the table, but {credited[:3]} are credited")
    return problems


@pytest.mark.parametrize("path", VAL, ids=lambda p: p.name.split("__")[1].split("_int")[0])
def test_every_val_plan_states_the_reason_that_chose_each_move(profile, path):
    data = read_episodes(path)
    bad, moves, passed = {}, 0, 0
    for k, ep in enumerate(data["episodes"]):
        g, _ = import_episode_data(ep, k, str(path))
        plan = tidy(g, profile, Settings())
        for m in plan.moves:
            moves += 1
            passed += bool(m.passed_over)
            problems = _check_move(plan, m, profile.judge)
            if problems:
                bad[f"{k}:{m.object}"] = problems
    assert moves > 100
    assert not bad, dict(list(bad.items())[:5])
