"""The TidyBot benchmark: place each scenario's unseen objects given the user's seen examples.

Methods (``--methods``):

* ``ours`` -- :func:`tidyscene.aeg.pipeline.tidy` on the scenario imported (from the scenarios
  file given) as a scene graph: the seen placements are the scene's preferences (pinned
  examples: context, never moved), the unseen objects are planned (the paper's setting; no
  detection is run, as nothing measures it here).
* ``summarisation`` -- TidyBot's recipe with our prompts: the model summarises rules from the
  seen placements, then picks a receptacle for each unseen object under those rules (by the
  likelihood of each receptacle name where the backend scores, else by a generated answer).
* ``commonsense`` -- the ``--llm`` judge rates every receptacle for the object without any seen
  placement; the best one wins.
* ``nearest-neighbour`` -- MiniLM: copy the receptacle of the most similar seen object.
* ``random`` -- a seeded uniform choice.
"""

from __future__ import annotations

import random
import re
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any

from tidyscene.bench.methods import (
    MethodSpec,
    ModelEnv,
    no_text_note,
    run_ours,
    usage_delta,
    worker_env,
)
from tidyscene.bench.metrics import ScenarioOutcome, tidybot_accuracy
from tidyscene.bench.runs import Run, by_method, in_shard, latest, method_key, sum_usage
from tidyscene.bench.scenarios import Scenario, load_scenarios
from tidyscene.errors import ModelUnavailable
from tidyscene.judging import JudgeRequest
from tidyscene.paths import TIDYBOT_SCENARIOS
from tidyscene.scale import preflight, run_items

METHODS = ("ours", "summarisation", "commonsense", "nearest-neighbour", "random")
PROMPTS = Path(__file__).resolve().parent / "prompts"


def _prompt(name: str) -> str:
    return (PROMPTS / f"{name}.txt").read_text(encoding="utf-8")


def _norm(text: str) -> str:
    return " ".join(re.sub(r"[^a-z0-9 ]+", " ", text.lower()).split())


def match_receptacle(answer: str, receptacles: tuple[str, ...]) -> str | None:
    """The receptacle a free-text answer names: the longest name found in it, else None.

    Longest first so that "left storage box" wins over a bare "storage box"; the earliest
    mention breaks ties between names of equal length.
    """
    a = f" {_norm(answer)} "
    found = [(len(r), -a.find(f" {_norm(r)} "), r) for r in receptacles if f" {_norm(r)} " in a]
    return max(found)[2] if found else None


# ---------------------------------------------------------------------------- methods
Predictor = Callable[[Scenario], dict[str, str | None]]


def predict_random(s: Scenario, seed: int = 0) -> dict[str, str | None]:
    rng = random.Random(f"tidybot|{seed}|{s.index}")
    return {o: rng.choice(s.receptacles) for o, _ in s.unseen}


def predict_nearest(s: Scenario) -> dict[str, str | None]:
    """Copy the receptacle of the most similar seen object (cosine of MiniLM embeddings)."""
    from tidyscene.llm.embeddings import embed

    seen_objs = [o for o, _ in s.seen]
    if not seen_objs:
        return {o: None for o, _ in s.unseen}
    sv = embed(seen_objs)
    uv = embed([o for o, _ in s.unseen])
    sims = uv @ sv.T
    return {o: s.seen[int(sims[i].argmax())][1] for i, (o, _) in enumerate(s.unseen)}


def _place_request(s: Scenario, obj: str, rec: str) -> JudgeRequest:
    room = s.room or "room"
    return JudgeRequest(
        wording="place",
        subject_id=obj,
        subject_category=obj,
        subject_text=f"a {obj}",
        place_id=rec,
        place_category=rec,
        room_category=room,
        place_text=f"a {rec} in the {room}",
    )


def predict_commonsense(s: Scenario, judge: Any) -> dict[str, str | None]:
    reqs = [_place_request(s, o, r) for o, _ in s.unseen for r in s.receptacles]
    scores = [j.score for j in judge.rate(reqs)]
    n = len(s.receptacles)
    out: dict[str, str | None] = {}
    for i, (o, _) in enumerate(s.unseen):
        row = scores[i * n : (i + 1) * n]
        out[o] = s.receptacles[max(range(n), key=lambda k: (row[k], -k))]
    return out


def summarise_messages(s: Scenario) -> list:
    from tidyscene.llm.base import Message

    examples = "\n".join(f"- {o} -> {r}" for o, r in s.seen)
    text = _prompt("tidybot_summarise").format(
        room=s.room or "room", receptacles=", ".join(s.receptacles), examples=examples
    )
    return [Message("user", text)]


def place_messages(s: Scenario, obj: str, rules: str | None) -> list:
    from tidyscene.llm.base import Message

    heading = "The person's rules:" if rules else "Use common sense about where things belong."
    text = _prompt("tidybot_place").format(
        room=s.room or "room",
        receptacles=", ".join(s.receptacles),
        rules_heading=heading,
        rules=(rules or "").strip(),
        object=obj,
    )
    return [Message("user", text.replace("\n\n\n", "\n\n"))]


def choose(lm: Any, messages: list, options: tuple[str, ...]) -> str | None:
    """One option: by length-normalised log-likelihood when the backend scores, else generated.

    Normalising by characters is lm-evaluation-harness's ``acc_norm``: without it the shorter
    receptacle names win for being short.
    """
    if lm.supports_scoring:
        cands = [" " + o for o in options]
        ll = lm.score(messages, cands)
        best = max(range(len(options)), key=lambda k: (ll[k] / max(1, len(cands[k])), -k))
        return options[best]
    reply = lm.generate(messages, max_tokens=24)
    return match_receptacle(reply.text, options)


def predict_summarisation(s: Scenario, lm: Any) -> tuple[dict[str, str | None], str]:
    if not lm.can_generate:
        raise ModelUnavailable(f"summarisation needs a model that writes text, not {lm.backend}")
    rules = lm.generate(summarise_messages(s), max_tokens=160).text.strip()
    return {o: choose(lm, place_messages(s, o, rules), s.receptacles) for o, _ in s.unseen}, rules


def predict_ours(
    s: Scenario, env: ModelEnv, spec: MethodSpec, scenarios_path: Path = TIDYBOT_SCENARIOS
) -> tuple[dict[str, str | None], list]:
    """The pipeline on the scenario imported from ``scenarios_path``: predictions by receptacle
    *name*, and the objects whose decision the model never answered readably (they count as
    wrong)."""
    from tidyscene.scene.importers.tidybot import import_scenario

    g, truth = import_scenario(scenarios_path, s.index)
    p, _, failed, fallbacks = run_ours(g, env, spec, [t.object for t in truth.items], detect=False)
    aeg = p.aeg
    index = aeg.index()
    moves = p.moves
    names = {o.id: _scenario_name(o) for o in aeg.objects}
    by_obj = {m.object: m.to for m in moves}
    pred = {
        names[t.object]: names.get(by_obj.get(t.object, ""))
        for t in truth.items
        if t.object in index
    }
    return pred, [names[o] for o in failed], [names[o] for o in fallbacks]


def _scenario_name(o: Any) -> str:
    """The scenario's own name of a node (importers keep it; fall back to the category)."""
    return str(o.attributes.get("name") or o.category.replace("_", " "))


# ---------------------------------------------------------------------------- running
def evaluate(s: Scenario, predictions: dict[str, str | None]) -> ScenarioOutcome:
    truth = dict(s.unseen)
    correct = sum(1 for o, r in truth.items() if predictions.get(o) == r)
    return ScenarioOutcome(correct=correct, total=len(truth), tags=s.tags)


def file_tag(path: Path) -> str:
    """``NAME@HASH`` of a scenarios file: result records are keyed by file *and* scenario, so a
    run resumed (or merged) with another file never mixes their results."""
    import hashlib

    digest = hashlib.sha256(Path(path).read_bytes()).hexdigest()[:10]
    return f"{Path(path).name}@{digest}"


def method_settings(spec: MethodSpec, llm: str, seed: int) -> dict[str, Any]:
    """What the result of a method depends on (model-free baselines do not depend on --llm)."""
    needs_llm = spec.name in ("ours", "summarisation", "commonsense")
    return {"options": dict(spec.options), "llm": llm if needs_llm else None, "seed": seed}


def run_tidybot(
    *,
    methods: list[MethodSpec],
    llm: str,
    out: Path,
    limit: int | None = None,
    shard: tuple[int, int] = (1, 1),
    seed: int = 0,
    scenarios_path: Path = TIDYBOT_SCENARIOS,
    progress: bool = True,
    env: ModelEnv | None = None,
    ray: str | None = None,
) -> dict[str, Any]:
    """Run (a shard of) the benchmark into ``out`` -- in this process, or one Ray task per
    scenario with ``ray`` (:mod:`tidyscene.scale`); returns the aggregate of what is there."""
    preflight(ray)
    scenarios = load_scenarios(scenarios_path)
    if limit is not None:
        scenarios = scenarios[:limit]
    mine = [s for pos, s in enumerate(scenarios) if in_shard(pos, shard)]
    settings = {
        "llm": llm,
        "limit": limit,
        "seed": seed,
        "scenarios": str(scenarios_path),
        "methods": [m.label for m in methods],
        "shard": f"{shard[0]}/{shard[1]}",
    }
    tag = file_tag(scenarios_path)
    settings["scenarios_file"] = tag
    run = Run.open(out, "tidybot", settings)
    env = env or ModelEnv(llm, seed=seed, progress=progress)
    notes: list[str] = []
    active: list[MethodSpec] = []
    for spec in methods:
        if spec.name in ("ours", "summarisation", "commonsense"):
            note = _capability_note(spec, env)
            if note:
                notes.append(note)
                if note.startswith("skipped"):
                    continue
        active.append(spec)
    bundled = Path(scenarios_path).resolve() == TIDYBOT_SCENARIOS.resolve()
    job = ScenarioJob(tuple(active), llm, seed, tag, None if bundled else Path(scenarios_path))

    def put(_, records: list[dict[str, Any]]) -> None:
        run.put_many(records)

    def pending(s: Scenario, specs: list[MethodSpec]) -> tuple[str, ...]:
        return tuple(m.label for m in specs if not run.get(job.key(m), job.item(s)))

    if ray is None:  # method by method, as before Ray: one bar per method
        for spec in active:
            todo = [(s, (spec.label,)) for s in mine if pending(s, [spec])]
            run_items(todo, partial(scenario_records, job, env=env), put,
                      desc=f"tidybot {spec.label}", progress=progress)
    else:  # one task per scenario, doing every method it lacks
        todo = [(s, p) for s in mine if (p := pending(s, active))]
        run_items(todo, partial(scenario_records, job), put, ray=ray, desc="tidybot",
                  progress=progress, label=lambda t: job.item(t[0]))
    mine_items = {f"{tag}/scenario/{s.index:03d}" for s in scenarios}
    records = [r for r in latest(run.done.values()) if r["item"] in mine_items]
    result = aggregate_tidybot(records, [m.label for m in methods])
    result["notes"] = notes
    return result


@dataclass(frozen=True)
class ScenarioJob:
    """What every scenario of one run shares: methods, model, seed and the file's tag and path
    (None: the bundled file, which a worker finds in its own installation)."""

    methods: tuple[MethodSpec, ...]
    llm: str
    seed: int
    tag: str
    scenarios_path: Path | None

    def key(self, spec: MethodSpec) -> str:
        return method_key(spec.label, method_settings(spec, self.llm, self.seed))

    def item(self, s: Scenario) -> str:
        return f"{self.tag}/scenario/{s.index:03d}"


def scenario_records(job: ScenarioJob, todo: tuple, env: ModelEnv | None = None) -> list[dict]:
    """The records of one scenario for the methods it lacks (``todo``: scenario, labels): the
    function of the loop without Ray and of every Ray task alike."""
    s, labels = todo
    env = env if env is not None else worker_env(job.llm, job.seed)
    path = job.scenarios_path or TIDYBOT_SCENARIOS
    out = []
    for spec in (m for m in job.methods if m.label in labels):
        before = env.usage()
        extra: dict[str, Any] = {}
        if spec.name == "random":
            pred = predict_random(s, job.seed)
        elif spec.name == "nearest-neighbour":
            pred = predict_nearest(s)
        elif spec.name == "commonsense":
            pred = predict_commonsense(s, env.judge())
        elif spec.name == "summarisation":
            pred, extra["rules"] = predict_summarisation(s, env.lm)
        else:
            pred, extra["failed"], extra["fallbacks"] = predict_ours(s, env, spec, path)
        o = evaluate(s, pred)
        out.append(
            {
                "item": job.item(s),
                "method": spec.label,
                "method_key": job.key(spec),
                "correct": o.correct,
                "total": o.total,
                "tags": list(o.tags),
                "predictions": pred,
                "usage": usage_delta(before, env.usage()),
                **extra,
            }
        )
    return out


def _scenario_index(item: str) -> int:
    return int(item.rsplit("/", 1)[1])


def _capability_note(spec: MethodSpec, env: ModelEnv) -> str | None:
    if spec.name == "summarisation" and not env.can_generate:
        return f"skipped summarisation: --llm {env.spec} cannot write text"
    if spec.name == "ours" and not env.can_generate:
        return no_text_note(env.spec)
    return None


def aggregate_tidybot(records: list[dict[str, Any]], order: list[str]) -> dict[str, Any]:
    methods: dict[str, Any] = {}
    def accuracy_of(recs: list[dict[str, Any]]) -> dict[str, Any]:
        return tidybot_accuracy(
            [ScenarioOutcome(r["correct"], r["total"], tuple(r["tags"])) for r in recs]
        )

    for name, recs in by_method(records, order):
        acc = accuracy_of(recs)
        halves = {}
        for half, rest in (("even", 0), ("odd", 1)):
            part = [r for r in recs if _scenario_index(r["item"]) % 2 == rest]
            if part:
                a = accuracy_of(part)
                halves[half] = {k: a[k] for k in ("accuracy", "by_criterion", "scenarios")}
        methods[name] = {
            "accuracy": acc["accuracy"],
            "by_criterion": acc["by_criterion"],
            # designs are chosen on even-numbered scenarios; odd ones are the held-out half
            "by_half": halves,
            "scenarios": acc["scenarios"],
            "objects": acc["objects"],
            "unreadable_decisions": sum(len(r.get("failed", [])) for r in recs),
            "decision_fallbacks": sum(len(r.get("fallbacks", [])) for r in recs),
            "usage": sum_usage(r.get("usage", {}) for r in recs),
        }
    return {"methods": methods}
