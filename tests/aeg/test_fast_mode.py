"""The fast preset on the bundled real Housekeep scene with deterministic fake models: the plan
invariants of the full preset, lazy enhancement, hierarchical retrieval, compact prompts that
memoise across scenes, and options the preset refuses."""

import json
import math
import os
import subprocess
import sys
from dataclasses import dataclass, field, replace
from pathlib import Path

import pytest
from aeg_fakes import FakeLM

from tidyscene.aeg.enhance import analyse_lazily, enhance
from tidyscene.aeg.pipeline import tidy
from tidyscene.aeg.plan import retrieve
from tidyscene.aeg.profiles import NoTextModel
from tidyscene.aeg.requests import Context
from tidyscene.aeg.scoring import LMJudge, RandomJudge
from tidyscene.aeg.settings import Settings, configure
from tidyscene.errors import InputError
from tidyscene.llm.base import LanguageModel, Message, Scored
from tidyscene.scene.io import load_scene


def compact(lm) -> LMJudge:
    return LMJudge(lm, "likelihood", "compact", progress=False)

DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"


@pytest.fixture(scope="module")
def scene():
    return load_scene(DEMO)


@pytest.fixture(scope="module")
def fast_plan(scene):
    lm = FakeLM()
    choice, settings = configure("fast")
    assert (choice.auto_mode, choice.prompting) == ("likelihood", "compact")
    # the paper's planner: every flagged object moves (safe moves: tests/aeg/test_trust.py)
    settings = replace(settings, safety=None, decision_margin=None)
    p = tidy(scene, (lm, compact(lm)), settings, progress=False)
    return p, lm


def test_fast_plan_obeys_the_plan_invariants(scene, fast_plan):
    p, _ = fast_plan
    receptacles = {o.id for o in scene.receptacles}
    detected = {m.object for m in p.judgements if m.misplaced}
    assert len(p.judgements) == len(scene.carriables)
    assert p.moves, "the fake judge flags some carriables"
    assert {m.object for m in p.moves} <= detected  # only detected objects move
    for m in p.moves:
        assert m.to in receptacles and m.to != m.from_
        assert m.to in {c.receptacle for c in m.candidates}
        assert 1 <= len(m.ranking) <= 8 and m.ranking[0] == m.to
        assert len(set(m.ranking)) == len(m.ranking) and set(m.ranking) <= receptacles
    assert p.settings["retrieval"] == "score"  # flat by default (measured)
    assert p.settings["context"] == "lazy" and p.settings["decide_tokens"] == 32
    assert p.settings["judge"] == "fake/likelihood.compact"
    assert (p.settings["mode"], p.settings["prompting"]) == ("likelihood", "compact")
    assert "seed" not in p.settings and "rooms" not in p.settings  # only what ran


def test_fast_mode_generates_no_scores(fast_plan):
    _, lm = fast_plan
    assert "judge" not in lm.calls  # scoring by digit likelihoods, never a generated score
    assert "score" in lm.calls
    kinds = set(lm.calls) - {"score"}
    assert kinds <= {"local_carriable", "local", "decide"}  # no areas, edges or update


def test_lazy_enhancement_writes_exactly_the_nodes_the_decisions_read(scene, fast_plan):
    p, lm = fast_plan
    read = set()
    for m in p.moves:
        if len(m.candidates) > 1:
            read |= {m.object} | {c.receptacle for c in m.candidates}
    enhanced = {o.id for o in p.aeg.objects if o.affordance is not None}
    assert enhanced == read
    assert set(p.aeg.meta["aeg"]["lazy"]) == read
    assert lm.calls.count("decide") == sum(1 for m in p.moves if len(m.candidates) > 1)
    traced = {pr.subject for pr in p.aeg.provenance if pr.stage == "enhance.local"}
    assert traced == read
    assert not any(o.type == "other" for o in p.aeg.objects if o.id in read)
    assert not scene.is_enhanced and all(o.affordance is None for o in scene.objects)


def test_lazy_enhancement_skips_nodes_already_analysed(scene):
    g = scene.model_copy(deep=True)
    lm = FakeLM()
    ids = [g.carriables[0].id, g.receptacles[0].id]
    assert analyse_lazily(g, lm, ids, progress=False) == ids
    n = len(lm.calls)
    more = analyse_lazily(g, lm, ids + [g.receptacles[1].id], progress=False)
    assert more == [g.receptacles[1].id]
    assert len(lm.calls) == n + 1


def test_the_lazy_context_analyses_nothing_up_front(scene):
    lm = FakeLM()
    g = enhance(scene, lm, context="lazy", progress=False)
    assert lm.calls == [] and all(o.affordance is None for o in g.objects)
    assert g.meta["aeg"]["context"] == "lazy"
    assert not any(r.kind == "semantic" for r in g.relations)


def test_the_fast_preset_keeps_judges_that_are_not_language_models(scene):
    _, settings = configure("fast")
    p = tidy(scene, (NoTextModel("random"), RandomJudge(3)), settings, progress=False)
    assert p.settings["judge"] == "random:3" and "mode" not in p.settings
    assert all(o.affordance is None or o.affordance.text() for o in p.aeg.objects)


@pytest.mark.parametrize(
    "given, word",
    [
        ({"context": "full"}, "context"),
        ({"mode": "generate"}, "mode"),
        ({"prompting": "calibrated"}, "prompting"),
    ],
)
def test_the_fast_preset_refuses_options_it_decides(given, word):
    with pytest.raises(InputError, match=word):
        configure("fast", **given)


def test_settings_refuse_options_nothing_reads():
    with pytest.raises(InputError, match="seed"):
        Settings(seed=3).check()  # only random retrieval reads the seed
    with pytest.raises(InputError, match="rooms"):
        Settings(rooms=3).check()
    Settings(retrieval="random", seed=3).check()
    with pytest.raises(InputError, match="compact"):
        configure("full", prompting="compact")  # the compact prompt is read by likelihood
    configure("full", mode="likelihood", prompting="compact")


def test_hierarchical_retrieval_needs_a_judge_that_rates_rooms(scene):
    s = Settings(retrieval="hierarchical")
    with pytest.raises(InputError, match="hierarchical"):
        tidy(scene, (NoTextModel("random"), RandomJudge(1)), s, progress=False)


# ---------------------------------------------------------------------------- retrieval
@dataclass
class RoomLM(LanguageModel):
    """Puts all probability on one digit read from the prompt's place line: rooms by a table,
    receptacles by their category (so every score is known in advance)."""

    room_digit: dict[str, int]
    backend: str = "room"
    model: str = "room-1"
    can_generate: bool = True  # a judge model; retrieval never asks it to write
    supports_images: bool = False
    supports_scoring: bool = True
    places: list[str] = field(default_factory=list)

    def score_detailed(self, messages: list[Message], options: list[str]) -> Scored:
        line = messages[-1].content.splitlines()[-1]
        self.places.append(line)
        if "somewhere in the" in line:
            room = line.split("somewhere in the ")[1].rstrip(".")
            d = self.room_digit.get(room, 0)
        else:
            d = sum(map(ord, line)) % 10
        return Scored(tuple(0.0 if int(o) == d else -50.0 for o in options), "room", "room-1")

    def generate(self, messages, **kw):
        raise AssertionError("retrieval never asks the judge model to write")


def _rooms(scene):
    rooms = scene.room_index()
    by: dict[str, list] = {}
    for r in scene.receptacles:
        by.setdefault(rooms[r.room].category.replace("_", " "), []).append(r)
    return by


def test_hierarchical_retrieval_scores_only_the_receptacles_of_the_best_rooms(scene):
    by = _rooms(scene)
    cats = sorted(by, key=lambda c: (len(by[c]), c))
    best, second = cats[-1], cats[-2]
    digits = {c: 1 for c in by} | {best: 9, second: 8}
    lm = RoomLM(digits)
    ctx = Context(scene)
    subject = scene.carriables[0]
    places = [r for r in scene.receptacles if r.id != scene.support_of(subject.id)]
    got = retrieve(ctx, compact(lm), subject, places, hierarchical=True, rooms=2, min_scored=1)
    kept = {r.id for c in (best, second) for r in by[c] if r in places}
    assert set(got.scores) == kept  # only the two best rooms' receptacles were scored
    assert sorted(got.order) == sorted(p.id for p in places)  # every place still ranked
    assert set(got.order[: len(kept)]) == kept
    assert got.order[: len(kept)] == sorted(kept, key=lambda r: (-got.scores[r], r))
    n_room_prompts = sum("somewhere in the" in x for x in lm.places)
    assert n_room_prompts == len(by)  # one prompt per room category (same category = memo)
    # the rest follows room by room, best room first
    rest_rooms = [ctx.room_category(ctx.index[r]).replace("_", " ") for r in got.order[len(kept) :]]
    ranks = [-digits[c] for c in rest_rooms]
    assert ranks == sorted(ranks)


def test_hierarchical_retrieval_adds_rooms_until_enough_receptacles_are_scored(scene):
    by = _rooms(scene)
    smallest = min(by, key=lambda c: (len(by[c]), c))
    digits = {c: 1 for c in by} | {smallest: 9}
    lm = RoomLM(digits)
    subject = scene.carriables[0]
    got = retrieve(
        Context(scene), compact(lm), subject, scene.receptacles, hierarchical=True, rooms=1
    )
    assert len(got.scores) >= 8
    assert {r.id for r in by[smallest]} <= set(got.scores)
    flat = retrieve(Context(scene), compact(lm), subject, scene.receptacles)
    assert set(flat.scores) == {r.id for r in scene.receptacles}


def test_compact_prompts_hold_no_scene_ids_so_the_cache_memoises_across_scenes(scene):
    lm = FakeLM()
    judge = compact(lm)
    ctx = Context(scene)
    subject = scene.carriables[0]
    reqs = [ctx.request("place", subject, r) for r in scene.receptacles]
    for r in reqs:
        text = " ".join(m.content for m in judge.messages(r)[1])
        assert r.place_id not in text and r.subject_id not in text
    judge.rate(reqs)
    distinct = {(r.place_category, r.room_category) for r in reqs}
    assert lm.calls.count("score") == len(distinct) < len(reqs)
    # a second scene with other ids but the same categories costs nothing more
    renamed = [
        r.__class__(**{**r.__dict__, "subject_id": "x_9", "place_id": f"y_{i}"})
        for i, r in enumerate(reqs)
    ]
    a, b = judge.rate(reqs), judge.rate(renamed)
    assert lm.calls.count("score") == len(distinct)
    assert [j.score for j in a] == [j.score for j in b]
    assert all(0.0 <= j.score <= 100.0 and math.isfinite(j.score) for j in a)


def test_tidy_fast_cli_json(tmp_path):
    env = {**os.environ, "TIDYSCENE_CACHE_DIR": str(tmp_path / "cache"), "HF_HUB_OFFLINE": "1"}
    p = subprocess.run(
        [
            sys.executable,
            "-m",
            "tidyscene",
            "tidy",
            str(DEMO),
            "-o",
            str(tmp_path / "p.json"),
            "--llm",
            "random",
            "--fast",
            "--json",
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )
    assert p.returncode == 0, p.stderr[-2000:]
    out = json.loads(p.stdout)
    assert set(out) >= {"misplaced", "moves", "usage"}
    assert all(len(m["ranking"]) <= 8 for m in out["moves"])
