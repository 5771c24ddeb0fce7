"""TidyBot benchmark methods with fake deterministic models, and one real CLI run."""

import json
import subprocess
import sys

from tidyscene.bench import tidybot
from tidyscene.bench.scenarios import load_scenarios
from tidyscene.judging import Judgement
from tidyscene.llm.base import LanguageModel, Reply, Scored

S = load_scenarios()


def test_match_receptacle_prefers_longest_name():
    recs = ("storage box", "left storage box", "right storage box")
    assert tidybot.match_receptacle("It goes in the Left storage box.", recs) == "left storage box"
    assert tidybot.match_receptacle("the storage box", recs) == "storage box"
    assert tidybot.match_receptacle("no idea", recs) is None


class FirstLetterJudge:
    name = "fake"

    def rate(self, requests):
        return [
            Judgement(score=100.0 if r.place_category[0] == r.subject_category[0] else 10.0)
            for r in requests
        ]


def test_commonsense_takes_the_best_scored_receptacle_ties_to_the_first():
    s = S[0]  # receptacles: storage box, coffee table
    pred = tidybot.predict_commonsense(s, FirstLetterJudge())
    assert pred["stuffed animal"] == "storage box"
    assert pred["orange"] == "storage box"  # a tie (both 10) goes to the first receptacle


class FakeLM(LanguageModel):
    backend, model = "fake", "fake"
    can_generate = supports_scoring = True
    supports_images = False

    def __init__(self):
        self.prompts = []

    def generate(self, messages, **kw):
        self.prompts.append(messages[-1].content)
        return Reply(
            text="Put fruit on the coffee table. Put toys in the storage box.",
            backend="fake",
            model="fake",
        )

    def score_detailed(self, messages, candidates):
        obj = messages[-1].content.split("where does the ")[1].split(" go?")[0]
        fruit = obj in ("orange", "peach")
        vals = [(-1.0 if ("table" in c) == fruit else -9.0) * len(c) for c in candidates]
        return Scored(tuple(vals), self.backend, self.model)


def test_summarisation_uses_the_seen_placements_then_places():
    lm = FakeLM()
    pred, rules = tidybot.predict_summarisation(S[0], lm)
    assert "banana -> coffee table" in lm.prompts[0]
    assert "Put fruit" in rules
    o = tidybot.evaluate(S[0], pred)
    assert (o.correct, o.total) == (4, 4)


def test_random_is_seeded():
    assert tidybot.predict_random(S[3], 1) == tidybot.predict_random(S[3], 1)


def test_cli_tidybot_real_run(tmp_path):
    p = subprocess.run(
        [
            sys.executable,
            "-m",
            "tidyscene",
            "bench",
            "tidybot",
            "--llm",
            "embedding",
            "--limit",
            "1",
            "--json",
            "--quiet",
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert p.returncode == 0, p.stderr
    data = json.loads(p.stdout)
    assert set(data["methods"]) == {"ours", "commonsense", "nearest-neighbour", "random"}
    for m in data["methods"].values():
        assert 0 <= m["accuracy"] <= 1 and "category" in m["by_criterion"] and "usage" in m
    assert any("summarisation" in n for n in data["notes"])
    assert (tmp_path / "accuracy.png").exists() and (tmp_path / "report.md").exists()


class GarbageLM(LanguageModel):
    backend, model = "garbage", "garbage"
    can_generate, supports_scoring, supports_images = True, False, False

    def generate(self, messages, **kw):
        return Reply(text="I like turtles.", backend="garbage", model="garbage")

    def score_detailed(self, messages, candidates):
        raise AssertionError("a judge that cannot score is never asked to")


class GivingUpLM(GarbageLM):
    def generate(self, messages, **kw):
        from tidyscene.errors import ModelReplyError

        if "stuffed animal" in messages[-1].content:
            raise ModelReplyError("unreadable, twice")
        return super().generate(messages, **kw)


def _scenario():
    from tidyscene.paths import TIDYBOT_SCENARIOS
    from tidyscene.scene.importers.tidybot import import_scenario

    g, truth = import_scenario(TIDYBOT_SCENARIOS, 0)
    return g, [t.object for t in truth.items]


def _ours(g, todo, judge, lm, top_k):
    """``ours`` as the benchmark runs it: tidy on the benchmark's objects, no detection."""
    from tidyscene.aeg.pipeline import tidy
    from tidyscene.aeg.settings import Settings

    # the plan step alone: no model analysis; the writer decides among all top-k (the fake
    # judge's 100-vs-10 lead would otherwise stand without asking it)
    s = Settings(context="vanilla", top_k=top_k, decision_margin=None)
    p = tidy(g, (lm, judge), s, objects=todo, detect=False, progress=False)
    fallbacks = [m.object for m in p.moves if m.decided_by == "fallback"]
    return p.moves, p.usage.get("failed_objects", []), fallbacks


def test_unreadable_decisions_fall_back_and_are_counted():
    g, todo = _scenario()
    moves, failed, fallbacks = _ours(g, todo, FirstLetterJudge(), GarbageLM(), top_k=2)
    assert failed == [] and len(moves) == len(todo)
    assert sorted(fallbacks) == sorted(todo)
    moves, failed, fallbacks = _ours(g, todo, FirstLetterJudge(), GarbageLM(), top_k=1)
    assert failed == fallbacks == [] and len(moves) == len(todo)  # top_k=1: no decision


def test_a_method_that_gives_up_costs_one_object_not_the_scene():
    g, todo = _scenario()
    moves, failed, _ = _ours(g, todo, FirstLetterJudge(), GivingUpLM(), top_k=2)
    assert failed == ["stuffed_animal"] and len(moves) == len(todo) - 1


OTHER = """\
- room: garage
  receptacles: [tool box, paint shelf]
  seen_objects: [hammer, paint can]
  seen_placements: [[hammer, tool box], [paint can, paint shelf]]
  unseen_objects: [screwdriver, spray paint]
  unseen_placements: [[screwdriver, tool box], [spray paint, paint shelf]]
  tags: [category]
- room: garage
  receptacles: [tool box, paint shelf]
  seen_objects: [wrench, paint roller]
  seen_placements: [[wrench, tool box], [paint roller, paint shelf]]
  unseen_objects: [pliers, paintbrush]
  unseen_placements: [[pliers, tool box], [paintbrush, paint shelf]]
  tags: [category]
"""


class GarageLM(FakeLM):
    """Scores the paint things onto the shelf; any decision it writes names no candidate."""

    def score(self, messages, candidates):
        obj = messages[-1].content.split("where does the ")[1].split(" go?")[0]
        paint = "paint" in obj
        return [(-1.0 if ("shelf" in c) == paint else -9.0) * len(c) for c in candidates]


def test_every_method_reads_the_scenarios_file_given(tmp_path):
    from tidyscene.aeg.profiles import Profile
    from tidyscene.aeg.settings import JudgeChoice
    from tidyscene.bench.methods import ModelEnv, parse_methods

    other = tmp_path / "garage.yml"
    other.write_text(OTHER)
    env = ModelEnv("fake", progress=False)
    env._profiles[JudgeChoice()] = Profile("fake", GarageLM(), FirstLetterJudge())
    labels = ["ours:context=vanilla", "summarisation", "commonsense", "nearest-neighbour",
              "random"]
    methods = parse_methods(labels, tidybot.METHODS, tidybot.METHODS)
    out = tmp_path / "run"
    res = tidybot.run_tidybot(methods=methods, llm="fake", out=out, scenarios_path=other,
                              progress=False, env=env)
    assert set(res["methods"]) == set(labels)
    records = [json.loads(x) for x in (out / "items.jsonl").read_text().splitlines()]
    tag = tidybot.file_tag(other)
    assert {r["item"] for r in records} == {f"{tag}/scenario/000", f"{tag}/scenario/001"}
    unseen = {"screwdriver", "spray paint", "pliers", "paintbrush"}
    for r in records:
        assert set(r["predictions"]) <= unseen and r["predictions"], r
        assert set(r["predictions"].values()) <= {"tool box", "paint shelf"}, r
    ours = res["methods"]["ours:context=vanilla"]
    assert ours["objects"] == 4 and ours["accuracy"] == 1.0  # the examples decide
    # the same --out with the bundled file: its records never mix with the garage ones
    res2 = tidybot.run_tidybot(methods=methods[3:], llm="fake", out=out, limit=2,
                               progress=False, env=env)
    assert res2["methods"]["random"]["objects"] == sum(len(s.unseen) for s in S[:2])
