"""The method's stages on the bundled real Housekeep scene, driven by a deterministic fake LM."""

from dataclasses import replace
from pathlib import Path

import pytest
from aeg_fakes import FakeLM

from tidyscene.aeg.apply import apply_plan
from tidyscene.aeg.detect import detect
from tidyscene.aeg.enhance import enhance
from tidyscene.aeg.pipeline import tidy
from tidyscene.aeg.plan import plan
from tidyscene.aeg.profiles import NoTextModel
from tidyscene.aeg.results import load_plan, save_plan
from tidyscene.aeg.scoring import LMJudge, RandomJudge
from tidyscene.aeg.settings import Settings
from tidyscene.scene.io import load_scene, save_scene

DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"
#: the paper's planner (every flagged object moves; safe moves are tests/aeg/test_trust.py's)
PAPER = Settings(threshold=60, safety=None, decision_margin=None)


def paper_plan(aeg, judgements, judge, lm, **settings):
    """The moves of the paper's planner with these settings."""
    return plan(aeg, judgements, (lm, judge), replace(PAPER, **settings), progress=False).moves


@pytest.fixture(scope="module")
def scene():
    return load_scene(DEMO)


@pytest.fixture(scope="module")
def aeg(scene):
    return enhance(scene, FakeLM(), progress=False)


def test_enhance_fills_every_field_of_the_method(scene, aeg):
    assert not scene.is_enhanced  # the input graph is not touched
    for o in aeg.objects:
        a = o.affordance
        assert a is not None and a.geometry and a.fine_category
        if o.type == "carriable":
            assert a.relationship is None and a.usage is None and a.updated is None
        else:
            assert a.relationship and a.usage and a.updated
    assert aeg.areas and all(a.name and a.description for a in aeg.areas)
    assert all(r.context for r in aeg.rooms if any(a.room == r.id for a in aeg.areas))
    assert aeg.meta["aeg"]["affordances"].startswith("local analysis + global")


def test_semantic_edges_link_existing_objects_of_the_same_room_and_count_the_invented(aeg):
    index = aeg.index()
    sem = [r for r in aeg.relations if r.kind == "semantic"]
    assert sem
    for r in sem:
        assert r.source in index and r.target in index and r.text
        assert index[r.source].type != "carriable"
        assert index[r.source].room == index[r.target].room
    counted = aeg.meta["aeg"]["semantic_edges"]
    assert counted["kept"] == len(sem)
    # the fake names one made-up object per prompt: each is dropped and counted
    hosts = [o for o in aeg.objects if o.type != "carriable"]
    assert counted["dropped_unknown_objects"] == len(hosts)


def test_every_reply_is_traced(aeg):
    stages = [p.stage for p in aeg.provenance]
    n_hosts = sum(o.type != "carriable" for o in aeg.objects)
    assert stages.count("enhance.local") == len(aeg.objects)
    assert stages.count("enhance.area") == len(aeg.areas)
    assert stages.count("enhance.semantic") == stages.count("enhance.update") == n_hosts
    assert all(p.prompt_id and p.backend == "fake" and p.cache_key for p in aeg.provenance)


def test_enhanced_graph_is_a_valid_scene_file(aeg, tmp_path):
    save_scene(aeg, tmp_path / "aeg.json")
    again = load_scene(tmp_path / "aeg.json")
    assert again.is_enhanced and len(again.relations) == len(aeg.relations)


def test_unreadable_local_reply_is_reasked_then_kept(scene):
    lm = FakeLM(garble={"local_carriable"})
    g = enhance(scene, lm, context="textual", progress=False)
    assert lm.calls.count("local_carriable:retry") == len(scene.carriables)
    assert all(o.affordance.fine_category == "thing" for o in g.carriables)


def test_a_model_that_cannot_write_gives_template_affordances(scene):
    g = enhance(scene, NoTextModel("embedding"), progress=False)
    assert "templates only" in g.meta["aeg"]["affordances"]
    assert all(o.affordance.geometry for o in g.objects) and not g.provenance


@pytest.mark.parametrize("context", ["vanilla", "visual", "textual", "visual+textual"])
def test_context_ablations(scene, context):
    lm = FakeLM()
    g = enhance(scene, lm, context=context, progress=False)
    assert g.meta["aeg"]["context"] == context
    assert not any(r.kind == "semantic" for r in g.relations)
    if context == "vanilla":
        assert not lm.calls and not g.is_enhanced
    else:
        assert lm.calls.count("local") + lm.calls.count("local_carriable") == len(g.objects)
        assert all(o.affordance.updated is None for o in g.objects)


def test_detect_is_ascending_and_flags_by_threshold(aeg):
    res = detect(aeg, RandomJudge(3), threshold=50)
    assert [m.object for m in res] and len(res) == len(aeg.carriables)
    assert [m.score for m in res] == sorted(m.score for m in res)
    assert all(m.misplaced == (m.score <= 50) for m in res)
    assert all(m.receptacle == aeg.support_of(m.object) for m in res)
    assert not any(m.misplaced for m in detect(aeg, RandomJudge(3), threshold=-1))


@pytest.mark.parametrize("top_k", [1, 3, 5])
def test_plan_invariants(aeg, top_k):
    lm = FakeLM()
    judgements = detect(aeg, RandomJudge(1), threshold=70)
    moves = paper_plan(aeg, judgements, RandomJudge(1), lm, top_k=top_k)
    misplaced = [m.object for m in judgements if m.misplaced]
    assert [mv.object for mv in moves] == misplaced  # worst first, only the detected ones
    recs = {r.id for r in aeg.receptacles}
    for mv in moves:
        assert mv.to in recs and mv.to != mv.from_
        assert mv.to in [c.receptacle for c in mv.candidates]
        assert len(mv.candidates) == min(top_k, len(recs) - 1)
        assert len(mv.ranking) <= 8 and mv.ranking[0] == mv.to
        assert len(set(mv.ranking)) == len(mv.ranking)
        # a move keeps the scores of its ranking and candidates (all with all_scores=True)
        assert set(mv.scores) == set(mv.ranking) | {c.receptacle for c in mv.candidates}
        assert all(mv.scores[c.receptacle] == c.score for c in mv.candidates)
        if top_k > 1:
            assert mv.analysis == "it fits."
    assert lm.calls.count("decide") == (len(moves) if top_k > 1 else 0)


def test_all_scores_on_request(aeg):
    judgements = detect(aeg, RandomJudge(1), threshold=70)
    moves = paper_plan(aeg, judgements, RandomJudge(1), FakeLM(), all_scores=True)
    recs = {r.id for r in aeg.receptacles}
    assert moves and all(set(mv.scores) == recs - {mv.from_} for mv in moves)


def test_a_decision_naming_only_the_category_is_repaired(aeg):
    lm = FakeLM(loose_choice=True)
    judgements = detect(aeg, RandomJudge(2), threshold=70)
    moves = paper_plan(aeg, judgements, RandomJudge(2), lm, top_k=3)
    for mv in moves:
        assert mv.to in [c.receptacle for c in mv.candidates]


def test_without_a_writer_the_top_scored_candidate_is_chosen(aeg):
    judgements = detect(aeg, RandomJudge(4), threshold=70)
    moves = paper_plan(aeg, judgements, RandomJudge(4), NoTextModel("random"), top_k=3)
    assert moves
    for mv in moves:
        assert mv.scores[mv.to] == max(mv.scores.values())
        assert mv.analysis.startswith("highest placement score")


@pytest.mark.parametrize("retrieval", ["similarity", "random"])
def test_retrieval_ablations_keep_the_invariants(aeg, retrieval):
    judgements = detect(aeg, RandomJudge(5), threshold=70)
    moves = paper_plan(aeg, judgements, RandomJudge(5), FakeLM(), retrieval=retrieval)
    recs = {r.id for r in aeg.receptacles}
    assert moves and all(mv.to in recs for mv in moves)


def test_tidy_apply_roundtrip(scene, tmp_path):
    lm = FakeLM()
    p = tidy(scene, (lm, LMJudge(lm, "generate", progress=False)), PAPER)
    s = p.summary()
    assert set(s) == {"misplaced", "moves", "unsure", "questions", "usage"}
    assert {m["object"] for m in s["misplaced"]} == {mv["object"] for mv in s["moves"]}
    assert all(set(mv) >= {"object", "from", "to", "ranking", "analysis"} for mv in s["moves"])
    assert "wall_seconds" in p.usage
    save_plan(p, tmp_path / "plan.json")
    p2 = load_plan(tmp_path / "plan.json")
    assert p2.summary()["moves"] == s["moves"]
    tidied = apply_plan(p2)
    save_scene(tidied, tmp_path / "tidied.json")
    g = load_scene(tmp_path / "tidied.json")
    for mv in p.moves:
        assert g.support_of(mv.object) == mv.to
        assert mv.object in g.targets(mv.to, "support")
        assert g.targets(mv.object, "on") == [mv.to]
        assert g.obj(mv.object).room == g.obj(mv.to).room
    unmoved = {c.id for c in scene.carriables} - {mv.object for mv in p.moves}
    for oid in unmoved:
        assert g.support_of(oid) == scene.support_of(oid)


def test_apply_sharing_unmoved_objects_gives_the_same_graph_and_leaves_the_input(scene):
    lm = FakeLM()
    p = tidy(scene, (lm, LMJudge(lm, "generate", progress=False)), PAPER)
    assert p.moves
    before = p.aeg.model_dump()
    shared = apply_plan(p, share_unmoved=True)
    assert shared.model_dump() == apply_plan(p).model_dump()
    assert p.aeg.model_dump() == before  # the moved objects were copies
    moved = {mv.object for mv in p.moves}
    idx = p.aeg.index()
    assert all((o is idx[o.id]) != (o.id in moved) for o in shared.objects)


def test_a_decision_that_stays_unreadable_takes_the_top_scored_and_says_so(aeg, scene):
    from tidyscene.aeg.plan import UNREADABLE_DECISION

    lm = FakeLM(garble_always={"decide"})
    judgements = detect(aeg, RandomJudge(6), threshold=70)
    moves = paper_plan(aeg, judgements, RandomJudge(6), lm, top_k=3)
    assert moves and lm.calls.count("decide:retry") == len(moves)
    for mv in moves:
        assert mv.to == mv.candidates[0].receptacle and mv.analysis == UNREADABLE_DECISION
    p = tidy(aeg, (lm, RandomJudge(6)), replace(PAPER, threshold=70), progress=False)
    assert p.usage["unreadable_decisions"] == len(p.moves)


def test_prose_naming_several_candidates_takes_the_first_named():
    from tidyscene.aeg.replies import parse_choice

    ids = ["top_cabinet_54_0", "sofa_chair_26_0", "shelf_58_0"]
    labels = {
        "top_cabinet_54_0": "top cabinet",
        "sofa_chair_26_0": "sofa chair",
        "shelf_58_0": "shelf",
    }
    text = "The top cabinet (top_cabinet_54_0) is in the kitchen, near the sofa chair."
    assert parse_choice(text, ids, labels)[0] == "top_cabinet_54_0"
    assert parse_choice("3. shelf_58_0 because plates go there", ids, labels)[0] == "shelf_58_0"
