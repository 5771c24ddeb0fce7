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
