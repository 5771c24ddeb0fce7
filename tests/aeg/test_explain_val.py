"""Every move of the default ``tidy`` on every val episode says the real reason for its target.

The plan records what chose each move: the scores of its ranking and candidates, the places the
safe-move rules took out above the target (``passed_over``, with the rule) and who decided. The
first sentence of its analysis must state that reason and nothing else:

* "the judge's best place for it" (or "them"): nothing was passed over, and no scored place
  beats the target;
* "the best place that passed the safe-move rules": every scored place above the target was
  taken out by a rule, and the sentence names the top one with its rule's reason;
* "The household knowledge table agrees" only where the table's match of the target is one of
  its places (its room and kind, or its kind in any room); "this house has none of them" only
  where no receptacle of the house gets any credit from the table.

The checks are ``explain_checks.reason_problems``, shared with the audit of the naming check
sets' houses (``test_explain_naming``).
"""

from __future__ import annotations

from pathlib import Path

import pytest
from explain_checks import reason_problems

from tidyscene.aeg.pipeline import tidy
from tidyscene.aeg.profiles import resolve_profile
from tidyscene.aeg.settings import Settings
from tidyscene.scene.importers.housekeep import import_episode_data, read_episodes

pytestmark = [pytest.mark.model, pytest.mark.slow, pytest.mark.timeout(3600)]

EPISODES = Path(__file__).resolve().parents[2] / "src/tidyscene/data/housekeep/episodes"
VAL = sorted(EPISODES.glob("val__*.json.gz"))


@pytest.fixture(scope="module")
def profile():
    return resolve_profile("prior")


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
            problems = reason_problems(plan, m, profile.judge)
            if problems:
                bad[f"{k}:{m.object}"] = problems
    assert moves > 100
    assert not bad, dict(list(bad.items())[:5])
