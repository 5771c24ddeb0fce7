"""The preference judge keeps the abilities of the judge it wraps: with preferences in the
scene, the default's second opinion still applies and its vectorised place table still
serves planning, with the very numbers ``rate`` gives."""

from pathlib import Path

import pytest

from tidyscene.aeg.detect import detect
from tidyscene.aeg.pipeline import tidy
from tidyscene.aeg.plan import PlaceTable, plan
from tidyscene.aeg.profiles import NoTextModel
from tidyscene.aeg.requests import Context
from tidyscene.aeg.settings import Settings
from tidyscene.judging import KnowsPlaces, RatesPlacesAtOnce, ReportsParts
from tidyscene.prefs.judge import PreferenceJudge, with_preferences
from tidyscene.scene.io import load_scene
from tidyscene.scene.model import Placement, Preferences

pytestmark = pytest.mark.model  # MiniLM

DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"
#: "plate" names the scene's plate_1 (pinned); the others speak for objects like them
EXAMPLES = [("plate", "dishwasher_52_0"), ("bowl", "top_cabinet_55_0"),
            ("speaker", "shelf_61_0"), ("sugar", "bottom_cabinet_12_0")]


class PerPair:
    """The same judge without its place table: planning asks it one pair at a time."""

    def __init__(self, judge):
        self.judge, self.name, self.parts = judge, judge.name, judge.parts

    def rate(self, requests):
        return self.judge.rate(requests)


@pytest.fixture(scope="module")
def prior():
    from tidyscene.prior.judge import PriorJudge

    return PriorJudge()


@pytest.fixture(scope="module")
def scene():
    g = load_scene(DEMO)
    prefs = Preferences(examples=[Placement(object=o, receptacle=r) for o, r in EXAMPLES])
    return g.model_copy(update={"preferences": prefs})


def test_the_wrapper_declares_the_abilities_of_the_prior(prior, scene):
    j = with_preferences(prior, scene)
    assert isinstance(j, PreferenceJudge)
    assert isinstance(j, ReportsParts) and j.parts == prior.parts
    assert isinstance(j, RatesPlacesAtOnce) and isinstance(j, KnowsPlaces)
    assert j.table_places("plate") == prior.table_places("plate")
    assert PlaceTable.of(j, Context(scene), scene.receptacles, 9) is not None


def test_the_place_table_gives_what_rate_gives(prior, scene):
    j = with_preferences(prior, scene)
    ctx = Context(scene)
    recs = scene.receptacles
    table = j.place_table([(r.id, ctx.room_category(r), r.category) for r in recs],
                          ctx.house_rooms)
    for c in scene.carriables:
        rated = [x.score for x in j.rate([ctx.request("place", c, r) for r in recs])]
        assert list(table(c.id, c.category)) == rated, c.id
    assert list(table("plate_1", "plate")).count(100.0) == 1  # pinned


def test_with_preferences_the_second_opinion_applies(prior, scene):
    p = tidy(scene, (NoTextModel("prior"), prior), Settings(), progress=False)
    assert p.usage["second_opinion"] == "applied"
    assert {m.object: m.to for m in p.moves}.get("plate_1") == "dishwasher_52_0"
    # every move passes the second opinion on the judge's own parts
    j = with_preferences(prior, scene)
    ctx = Context(scene)
    rules = Settings().safety
    for m in p.moves:
        subject = ctx.index[m.object]
        here, there = j.rate([ctx.request("place", subject, ctx.index.get(m.from_)),
                              ctx.request("place", subject, ctx.index[m.to])])
        assert there.extra["towers"] >= here.extra["towers"] + rules.agree, m.object
        assert there.extra["towers"] >= rules.agree_bar, m.object


def test_planning_with_preferences_by_table_and_per_pair_agree(prior, scene):
    j = with_preferences(prior, scene)
    judgements = detect(scene, j, threshold=70)
    lm = NoTextModel("prior")
    runs = []
    for judge in (j, PerPair(j)):
        got = plan(scene, judgements, (lm, judge), Settings(), progress=False)
        runs.append(([m.model_dump() for m in got.moves], [u.model_dump() for u in got.unsure]))
    assert runs[0] == runs[1]
    assert runs[0][0]
