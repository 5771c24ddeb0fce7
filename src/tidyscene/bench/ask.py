"""``tidyscene bench ask``: how much a few questions per tidy-up fix, house by house.

For each house (a Housekeep episode file) its episodes are tidied **in order**, with one
household memory per house and per arm, the answers from each episode's own truth
(:func:`tidyscene.ask.answers.truth_answer`), at most K questions per episode. Each plan is
scored against the same truth by :func:`tidyscene.bench.plan_score.score_plan`. An *arm* is
one (K, question rule): the value rule at every K of ``ks``, and the rules it is compared with
(``list``, ``random``, ``naive``) at K = 1 -- same episodes, same answers.

Per arm, pooled over the episodes: questions asked, misplaced objects fixed (share of the
truly misplaced), moves to a correct place (share of the moves), moves to a worse place (a
target the plan's own judge scored below the current place: ``score``'s ``worse_moves``),
moved though already correct (the truth counted the start correct), of which broken (moved to
a place the truth does not count correct).

Episodes are the seeded sample of :func:`tidyscene.bench.episodes.sample` (the same 100 per
val house as the trust benchmark's ``val --per-house 100``), so K = 0 is exactly the default
``tidy`` it scores.
Every finished episode is one record in ``--out``/items.jsonl with the memory after it, so a
killed run resumes where it stopped, memory included.
"""

from __future__ import annotations

import random
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

from tidyscene.ask.questions import RULES, AskParams
from tidyscene.bench.episodes import sample

KS = (0, 1, 2, 3, 5)
COMPARED = ("list", "random", "naive")
COUNTS = ("misplaced", "moved", "moved_misplaced", "moved_correct", "fixed", "unsure",
          "worse_moves", "carriables")


def arms(ks: tuple[int, ...], compared: tuple[str, ...]) -> list[tuple[int, str]]:
    out = [(k, "value") for k in ks]
    out += [(1, r) for r in compared if r != "value"]
    return out


def arm_label(k: int, rule: str) -> str:
    return f"{rule}@{k}"


#: the paired comparison (``--paired``): every rule asks one question per episode from the
#: value rule's memory
PAIRED = "paired"


def paired_label(rule: str) -> str:
    return f"{PAIRED}-{rule}@1"


def episode_record(p, score) -> dict[str, Any]:
    """The numbers of one plan (:class:`~tidyscene.bench.plan_score.PlanScore`)."""
    rows = score.objects
    already = [r for r in rows if r.to is not None and not r.misplaced]
    q = p.usage.get("questions") or {}
    return {
        **{k: getattr(score, k) for k in COUNTS},
        "moved_already_correct": len(already),
        "broken": sum(1 for r in already if r.to not in r.correct),
        "questions": int(q.get("asked", 0)),
        "answered": int(q.get("answered", 0)),
        "leave": int(q.get("leave", 0)),
        "asked": [{"object": i["object"], "kind": i["kind"], "answer": i["answer"]}
                  for i in q.get("items", [])],
    }


@dataclass(frozen=True)
class ChainJob:
    """What every chain of one run shares: the settings that make its records and keys."""

    llm: str
    seed: int
    params: AskParams

    def key(self, label: str) -> str:
        from tidyscene.bench.runs import method_key

        return method_key(label, {"llm": self.llm, "seed": self.seed,
                                  "params": asdict(self.params)})


@dataclass(frozen=True)
class Chain:
    """One (house, arm) chain still to do: its episodes from ``episodes`` on, starting from
    the memory the chain had after its last finished episode. ``data`` (a Ray task's) holds
    the parsed episodes, so no worker reads the file."""

    file: str
    k: int
    rule: str  # a rule, or PAIRED: every rule of ``rules`` from the value rule's memory
    episodes: tuple[int, ...]
    memory: tuple[dict[str, Any], ...] = ()
    data: tuple[Any, ...] | None = None
    rules: tuple[str, ...] = ()
    #: a paired chain whose value records are also the value rule's K = 1 arm (``value@1``):
    #: that arm's chain would ask the same questions from the same memory, so it is not run
    also_k1: bool = False

    @property
    def house(self) -> str:
        return Path(self.file).name.split(".")[0]

    @property
    def label(self) -> str:
        return f"{self.house}/{arm_label(self.k, self.rule)}"


_profiles: dict[str, Any] = {}


def _profile(llm: str):
    """The run's models and settings, made once per process (a Ray worker keeps them for its
    next chains, as a run without Ray does)."""
    if llm not in _profiles:
        from tidyscene.aeg.profiles import resolve_profile
        from tidyscene.aeg.settings import DEFAULT_PRESET, configure

        choice, s = configure(DEFAULT_PRESET)
        _profiles[llm] = (resolve_profile(llm, choice=choice, progress=False), s)
    return _profiles[llm]


def _one(job: ChainJob, file: str, e: int, ep: Any, memory, k: int, rule: str, label: str):
    """One episode of a chain: its record (with the memory after it, which ``memory`` is
    extended to)."""
    from tidyscene.ask.answers import truth_answer
    from tidyscene.ask.household import with_household
    from tidyscene.ask.loop import Asking, tidy_asking
    from tidyscene.bench.plan_score import score_plan
    from tidyscene.scene.hierarchy import build_areas
    from tidyscene.scene.importers.housekeep import import_episode, import_episode_data

    prof, s = _profile(job.llm)
    g, truth = (import_episode(file, e) if ep is None else import_episode_data(ep, e, file))
    g = with_household(build_areas(g), memory)
    asking = Asking(n=k, answer=truth_answer(truth), rule=rule, params=job.params,
                    seed=job.seed, household=memory)
    p = tidy_asking(g, prof, s, asking, progress=False, explain=False)
    rec = episode_record(p, score_plan(p, truth))
    house = Path(file).name.split(".")[0]
    rec.update(item=f"{house}/ep{e:04d}", house=house, method=label,
               method_key=job.key(label), k=k, rule=rule,
               memory=[a.to_data() for a in memory.answers])
    return rec


def chain_records(job: ChainJob, chain: Chain, put: Any = None) -> list[dict[str, Any]]:
    """The records of a chain's episodes, in order, each with the memory after it. The same
    function runs the loop without Ray and every Ray task. ``put`` (without Ray) stores each
    record the moment its episode finishes, so a killed run keeps the chain's finished
    episodes; a task returns its records (one task per chain: a chain's episodes depend on
    each other through the memory, so they cannot run apart).

    A ``paired`` chain asks every rule of ``chain.rules`` one question per episode from the
    *same* memory -- the value rule's chain's -- so the rules' records of an episode differ by
    the question asked only (records ``paired-RULE@1``; the value rule's last). With
    ``chain.also_k1`` each value record is kept a second time as the ``value@1`` arm's, just
    before it."""
    from tidyscene.ask.household import Household, Remembered

    _profile(job.llm)
    memory = Household([Remembered(**d) for d in chain.memory])
    out = []

    def keep(rec: dict[str, Any]) -> None:
        if put is not None:
            put(rec)
        else:
            out.append(rec)

    for pos, e in enumerate(chain.episodes):
        ep = None if chain.data is None else chain.data[pos]
        if chain.rule != PAIRED:
            keep(_one(job, chain.file, e, ep, memory, chain.k, chain.rule,
                      arm_label(chain.k, chain.rule)))
            continue
        for rule in [r for r in chain.rules if r != "value"] + ["value"]:
            mine = memory if rule == "value" else Household(list(memory.answers))
            rec = _one(job, chain.file, e, ep, mine, 1, rule, paired_label(rule))
            if rule == "value" and chain.also_k1:
                label = arm_label(1, "value")
                keep({**rec, "method": label, "method_key": job.key(label)})
            keep(rec)
    return out


def run_ask(
    *,
    files: list[Path],
    out: Path,
    per_house: int = 100,
    ks: tuple[int, ...] = KS,
    compared: tuple[str, ...] = COMPARED,
    llm: str | None = None,
    seed: int = 0,
    params: AskParams | None = None,
    progress: bool = True,
    shard: tuple[int, int] = (1, 1),
    ray: str | None = None,
    paired: bool = False,
    start: int = 0,
) -> dict[str, Any]:
    """Run the arms (module docstring) into ``out``; ``shard`` (i, n) runs every n-th
    (house, arm) chain only -- a chain's episodes depend on each other through the memory, so
    chains, not episodes, are split. Shards written to separate folders and gathered into one
    (their items.jsonl concatenated) resume there to the whole result. ``ray`` (an address,
    :mod:`tidyscene.scale`): one Ray task per chain, its records written here as it ends.
    ``paired``: the rules of ``compared`` run in one paired chain per house
    (:func:`chain_records`) -- against the value rule at K = 1 from the same memory, episode
    by episode -- instead of in chains of their own. ``start``: each house's episodes from
    that position of the seeded order on (:func:`~tidyscene.bench.episodes.sample`)."""
    from functools import partial

    from tidyscene.aeg.profiles import DEFAULT_LLM
    from tidyscene.bench.runs import Run, in_shard
    from tidyscene.errors import InputError
    from tidyscene.scale import preflight, run_items

    preflight(ray)
    if not files:
        raise InputError("no episode files given")
    for r in compared:
        if r not in RULES:
            raise InputError(f"--compare {r!r}: choose among {', '.join(RULES)}")
    if any(k < 0 for k in ks):
        raise InputError("--k: every K must be >= 0")
    params = params or AskParams()
    llm = llm or DEFAULT_LLM
    todo = arms(tuple(ks), tuple(compared))
    settings = {"llm": llm, "seed": seed, "files": [str(f) for f in files],
                "episodes_per_house": per_house, "arms": [arm_label(*a) for a in todo],
                "params": asdict(params), "shard": f"{shard[0]}/{shard[1]}"}
    if paired:
        settings["paired"] = True
    if start:
        settings["episodes_from"] = start
    run = Run.open(out, "ask", settings)
    job = ChainJob(llm, seed, params)
    chains = []
    if paired:  # the compared rules run from the value rule's memory, not in chains of their own
        todo = [(k, r) for k, r in todo if r == "value"]
    # the paired chain's value records are the value rule's K = 1 arm too (Chain.also_k1)
    also_k1 = paired and (1, "value") in todo
    chained = [a for a in todo if not (also_k1 and a == (1, "value"))]
    chained += [(1, PAIRED)] if paired else []
    rules = ("value", *[r for r in compared if r != "value"])
    for i, (f, (k, rule)) in enumerate((f, a) for f in files for a in chained):
        if not in_shard(i, shard):
            continue
        house = Path(f).name.split(".")[0]
        # a paired episode is done when its value record is (written last)
        keys = [job.key(paired_label("value") if rule == PAIRED else arm_label(k, rule))]
        if rule == PAIRED and also_k1:
            keys.append(job.key(arm_label(1, "value")))
        eps = sample(Path(f), per_house, seed, start)
        # resumed: from the first episode not done, with the memory as it was before it
        first = next((n for n, e in enumerate(eps)
                      if any(run.get(key, f"{house}/ep{e:04d}") is None for key in keys)),
                     len(eps))
        if first == len(eps):
            continue
        before = run.get(keys[0], f"{house}/ep{eps[first - 1]:04d}") if first else None
        memory = tuple(before["memory"]) if before else ()
        chains.append(Chain(str(f), k, rule, tuple(eps[first:]), memory,
                            rules=rules if rule == PAIRED else (),
                            also_k1=rule == PAIRED and also_k1))
    if ray is None:
        _profile(llm)  # a bad --llm before the first chain
        work = partial(chain_records, job, put=run.put)
    else:
        from tidyscene.scene.importers.housekeep import read_episodes

        # each task is handed its episodes: workers need neither the files nor their parse
        chains = [replace(c, data=tuple(read_episodes(c.file)["episodes"][e]
                                        for e in c.episodes)) for c in chains]
        work = partial(chain_records, job)

    def put(_, records: list[dict[str, Any]]) -> None:
        run.put_many(records)

    run_items(chains, work, put, ray=ray, desc="bench ask", progress=progress,
              label=lambda c: c.label)
    return aggregate(list(run.done.values()), todo, files,
                     paired=rules if paired else ())


def _sum(recs: list[dict[str, Any]]) -> dict[str, Any]:
    keys = (*COUNTS, "moved_already_correct", "broken", "questions", "answered", "leave")
    t = {k: sum(r[k] for r in recs) for k in keys}

    def share(a: str, b: str) -> float | None:
        return round(t[a] / t[b], 4) if t[b] else None

    net = t["fixed"] - t["broken"]
    return {
        "episodes": len(recs),
        "questions_asked": t["questions"],
        "fixed_share": share("fixed", "misplaced"),
        "correct_share": share("moved_correct", "moved"),
        "worse": t["worse_moves"],
        "moved_already_correct": t["moved_already_correct"],
        "broken": t["broken"],
        "misplaced": t["misplaced"],
        "fixed": t["fixed"],
        "moved": t["moved"],
        "moved_correct": t["moved_correct"],
        "moved_misplaced": t["moved_misplaced"],
        "unsure": t["unsure"],
        "answered": t["answered"],
        "leave": t["leave"],
        # objects ending in a correct place (docs/ask.md): the change the plans make, and the
        # share after them
        "net": net,
        "objects": t["carriables"],
        "correct_after": t["carriables"] - t["misplaced"] + net,
        "correct_after_share": round((t["carriables"] - t["misplaced"] + net) / t["carriables"],
                                     4) if t["carriables"] else None,
    }


def aggregate(records: list[dict[str, Any]], todo: list[tuple[int, str]],
              files: list[Path], paired: tuple[str, ...] = ()) -> dict[str, Any]:
    """``{"k": {"K": numbers of the value rule}, "compare": {rule: numbers at K = 1},
    "houses": {house: {"k": ...}}}``, from the records of the episodes asked for; with
    ``paired`` rules also ``"paired": {rule: numbers}`` and ``"paired_diff": {rule: the value
    rule's per-episode differences against it}`` (:func:`paired_diff`)."""
    houses = [Path(f).name.split(".")[0] for f in files]
    by: dict[tuple[str, str], list[dict]] = {}
    for r in sorted(records, key=lambda r: r["item"]):
        if r.get("house") in houses:
            by.setdefault((r["method"], r["house"]), []).append(r)

    def pooled(label: str, hs: list[str]) -> dict[str, Any]:
        return _sum([r for h in hs for r in by.get((label, h), [])])

    out: dict[str, Any] = {"k": {}, "compare": {}, "houses": {}}
    for k, rule in todo:
        label = arm_label(k, rule)
        if rule == "value":
            out["k"][str(k)] = pooled(label, houses)
        if k == 1:
            out["compare"][rule] = pooled(label, houses)
    for h in houses:
        out["houses"][h] = {"k": {str(k): pooled(arm_label(k, r), [h])
                                  for k, r in todo if r == "value"}}
    if paired:
        out["paired"] = {r: pooled(paired_label(r), houses) for r in paired}
        value = {x["item"]: x for h in houses for x in by.get((paired_label("value"), h), [])}
        out["paired_diff"] = {
            r: paired_diff(value, {x["item"]: x for h in houses
                                   for x in by.get((paired_label(r), h), [])})
            for r in paired if r != "value"}
    return out


def paired_diff(a: dict[str, dict], b: dict[str, dict], resamples: int = 2000,
                seed: int = 0) -> dict[str, Any]:
    """Per-episode differences ``a - b`` over the episodes both have: objects fixed, wrong
    moves (moves to a place the truth does not count correct), broken, and ``net`` (fixed -
    broken: the difference in objects left in a correct place, docs/ask.md); for each the total,
    the episodes where ``a`` is better and worse, a 95 % bootstrap interval of the total
    (episodes resampled, seeded) and the two-sided sign test's p."""
    from math import comb

    items = sorted(set(a) & set(b))

    def wrong(r: dict) -> int:
        return r["moved"] - r["moved_correct"]

    out: dict[str, Any] = {"episodes": len(items)}
    for name, f, up in (("fixed", lambda r: r["fixed"], True), ("wrong_moves", wrong, False),
                        ("broken", lambda r: r["broken"], False),
                        ("net", lambda r: r["fixed"] - r["broken"], True)):
        d = [f(a[i]) - f(b[i]) for i in items]
        better = sum(1 for x in d if (x > 0) == up and x != 0)
        worse = sum(1 for x in d if x != 0) - better
        rng = random.Random(seed)
        n = len(d)
        boot = sorted(sum(d[rng.randrange(n)] for _ in range(n)) for _ in range(resamples)) \
            if n else [0]
        m = better + worse
        p = min(1.0, 2 * sum(comb(m, j) for j in range(min(better, worse) + 1)) / 2 ** m) \
            if m else 1.0
        out[name] = {"total": sum(d), "better": better, "worse": worse,
                     "ci95": [boot[int(0.025 * len(boot))], boot[int(0.975 * len(boot)) - 1]],
                     "sign_p": round(p, 6)}
    return out


def running(records: list[dict[str, Any]], label: str) -> list[tuple[int, float]]:
    """``(questions so far, misplaced fixed so far / misplaced so far)`` after each round of
    an arm's episodes: round n is every house's n-th episode (the houses' chains run side by
    side, each in its own order)."""
    by: dict[str, list[dict]] = {}
    for r in sorted((r for r in records if r["method"] == label), key=lambda r: r["item"]):
        by.setdefault(r["house"], []).append(r)
    out, q, fixed, mis = [], 0, 0, 0
    for n in range(max((len(v) for v in by.values()), default=0)):
        for chain in by.values():
            if n < len(chain):
                q += chain[n]["questions"]
                fixed += chain[n]["fixed"]
                mis += chain[n]["misplaced"]
        out.append((q, fixed / mis if mis else 0.0))
    return out


def plot_curve(result: dict[str, Any], path: Path,
               records: list[dict[str, Any]] | None = None) -> Path:
    """Misplaced fixed (share) against the questions asked in all (one point per K), and the
    compared rules at K = 1 (the paired ones too); with ``records``, a second panel: for each
    K, the share fixed so far against the questions asked so far, episode by episode
    (:func:`running`)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tidyscene.outputs import save_png

    fig, axes = plt.subplots(1, 2 if records else 1, figsize=(11 if records else 6, 4),
                             squeeze=False)
    ax = axes[0][0]
    ks = sorted(result["k"], key=int)
    xs = [result["k"][k]["questions_asked"] for k in ks]
    ys = [100 * (result["k"][k]["fixed_share"] or 0) for k in ks]
    ax.plot(xs, ys, "o-", label="value rule")
    for k, x, y in zip(ks, xs, ys, strict=True):
        ax.annotate(f"K={k}", (x, y), textcoords="offset points", xytext=(4, -12), fontsize=8)
    marks = {"list": "s", "random": "^", "naive": "v"}
    for how, rules in (("", result["compare"]), (", same memory", result.get("paired", {}))):
        for rule, d in rules.items():
            if rule == "value":
                continue
            ax.plot([d["questions_asked"]], [100 * (d["fixed_share"] or 0)],
                    marks.get(rule, "x"), label=f"{rule} (K=1{how})")
    ax.set_xlabel("questions asked (all episodes)")
    ax.set_ylabel("misplaced objects fixed (%)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if records:
        ax2 = axes[0][1]
        for k in ks:
            pts = running(records, arm_label(int(k), "value"))
            if pts:
                ax2.plot([p[0] for p in pts], [100 * p[1] for p in pts], "-",
                         label=f"K={k} ({len(pts)} rounds)")
        ax2.set_xlabel("questions asked so far (episodes in order)")
        ax2.set_ylabel("misplaced objects fixed so far (%)")
        ax2.grid(alpha=0.3)
        ax2.legend(fontsize=8)
    fig.tight_layout()
    save_png(fig, path)
    plt.close(fig)
    return path
