"""Planning with the prior's vectorised place table gives what one request per pair gives."""

from pathlib import Path

import pytest

from tidyscene.aeg.detect import detect
from tidyscene.aeg.plan import plan
from tidyscene.aeg.profiles import NoTextModel
from tidyscene.scene.io import load_scene

DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"


class PerPair:
    """The same prior, seen without its place table: the plan falls back to per-pair requests."""

    def __init__(self, judge):
        self.judge, self.name = judge, judge.name

    def rate(self, requests):
        return self.judge.rate(requests)


@pytest.fixture(scope="module")
def prior():
    from tidyscene.prior.judge import PriorJudge

    return PriorJudge()


@pytest.mark.parametrize("all_scores", [False, True])
def test_table_and_per_pair_plans_agree(prior, all_scores):
    g = load_scene(DEMO)
    judgements = detect(g, prior, threshold=70)
    assert any(j.misplaced for j in judgements)
    lm = NoTextModel("prior")
    fast = plan(g, judgements, prior, lm, progress=False, all_scores=all_scores)
    slow = plan(g, judgements, PerPair(prior), lm, progress=False, all_scores=all_scores)
    assert [m.model_dump() for m in fast] == [m.model_dump() for m in slow]
    recs = {r.id for r in g.receptacles}
    for m in fast:
        assert (set(m.scores) == recs - {m.from_}) if all_scores else len(m.scores) <= 9
