"""aeg.rank: every carriable x every receptacle, with detect's own verdicts."""

from pathlib import Path

from tidyscene.aeg.detect import detect
from tidyscene.aeg.rank import rank
from tidyscene.aeg.scoring import RandomJudge
from tidyscene.scene.io import load_scene

DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"


def test_rank_covers_the_house_and_agrees_with_detect():
    g = load_scene(DEMO)
    judge = RandomJudge(3)
    res = rank(g, judge, threshold=60.0)
    found = detect(g, judge, threshold=60.0)
    assert [r.object for r in res] == [m.object for m in found]
    receptacles = {o.id for o in g.receptacles}
    for r, m in zip(res, found, strict=True):
        assert (r.misplaced, r.score, r.current) == (m.misplaced, m.score, m.receptacle)
        assert set(r.scores) == receptacles
        vals = list(r.scores.values())
        assert vals == sorted(vals, reverse=True)


def test_rank_of_a_house_without_carriables_is_empty():
    g = load_scene(DEMO)
    g = g.model_copy(update={"objects": [o for o in g.objects if o.type != "carriable"]})
    assert rank(g, RandomJudge(0)) == []


def _steep_prior():
    """The shipped prior with a steeper calibration (a = 3): credited places reach 100 at two
    decimals, the saturation that once let ties fall to place ids."""
    import numpy as np

    from tidyscene.prior.judge import PriorJudge
    from tidyscene.prior.model import CALIBRATION, PriorModel, load_model

    m = load_model()
    arrays = {**m.arrays, CALIBRATION: np.array([3.0, float(m.arrays[CALIBRATION][1])])}
    return PriorJudge(PriorModel(arrays=arrays, config=m.config))


def test_rank_and_printed_scores_follow_the_blended_score():
    """What ``rank --json`` prints orders every object's receptacles exactly as the judge's
    blended score does (ties only where the blended score ties, then by id), and the plan's
    target is the blended score's best place, even where rounded scores would saturate."""
    import json

    from tidyscene.aeg.plan import plan
    from tidyscene.aeg.profiles import NoTextModel
    from tidyscene.aeg.requests import Context
    from tidyscene.aeg.settings import Settings

    g = load_scene(DEMO)
    judge = _steep_prior()
    ctx = Context(g)
    res = rank(g, judge)
    printed = json.loads(json.dumps([r.as_dict() for r in res]))
    saturated = 0
    for r, p in zip(res, printed, strict=True):
        subject = ctx.index[r.object]
        logit = dict(zip(r.scores, judge.prior_logits(
            [ctx.request("place", subject, ctx.index[rid]) for rid in r.scores]), strict=True))
        assert list(p["scores"]) == sorted(logit, key=lambda k: (-logit[k], k))
        vals = list(p["scores"].items())
        for (a, sa), (b, sb) in zip(vals, vals[1:], strict=False):
            assert sa > sb or logit[a] == logit[b], (r.object, a, b)
        saturated += sum(round(v, 2) == 100.0 for v in p["scores"].values()) > 1
    assert saturated  # the case the test is about: rounding would have tied places at 100
    found = detect(g, judge, threshold=70)
    paper = Settings(safety=None, decision_margin=None)
    for m in plan(g, found, (NoTextModel("prior"), judge), paper, progress=False).moves:
        subject = ctx.index[m.object]
        others = [o for o in g.receptacles if o.id != m.from_]
        logit = judge.prior_logits([ctx.request("place", subject, o) for o in others])
        by = dict(zip((o.id for o in others), logit, strict=True))
        assert m.to == min(by, key=lambda k: (-by[k], k))
