"""The Housekeep benchmark: misplacement detection and rearrangement ranking in real houses.

Each *unit* of work is one episode of one house (an episode file). For it:

* **misplacement**: every carriable is judged on the receptacle it starts on; truth is the
  episode's start vs end matrices (positive = misplaced);
* **rearrangement**: every *truly* misplaced carriable gets the method's 8-best receptacles
  (the current one excluded) and NDCG@1..8 against the annotator votes for each receptacle's
  room|category (see :mod:`tidyscene.bench.metrics` for the gain). Ranking the true misplaced
  objects, not the detected ones, keeps the two measurements apart;
* **messy scenes** (``--messy N`` per house): the carriables of the house's episodes are put on
  seeded random receptacles -- each one on a correct receptacle (>= 6 votes) with probability
  1/2, else on a wrong one -- and detection is scored again. The unit's AEG is reused as it is:
  only the carriables' ``on`` edges change, so receptacles are analysed once per episode.

Methods: ``ours`` (:func:`tidyscene.aeg.pipeline.tidy` with the ``--llm`` profile -- exactly
``tidyscene tidy`` -- planning the truly misplaced objects; ablations via
``ours:context=…,prompting=…,retrieval=…,top_k=…,mode=…`` and the fast preset via
``ours:fast=1``), ``random``, the three Housekeep
tensors (``housekeep-roberta-cm``, ``housekeep-glove-cm``, ``housekeep-zs-mlm``),
``similarity`` (MiniLM cosine of object and receptacle phrases) and ``prior`` (the learned
placement prior, when installed). Baselines rank by their judge's score; only ``ours`` adds the
top-k decision step.
"""

from __future__ import annotations

import os
import random
from dataclasses import dataclass, field, replace
from functools import lru_cache, partial
from pathlib import Path
from typing import Any

from tidyscene.aeg.detect import THRESHOLD
from tidyscene.aeg.plan import RANKING_SIZE
from tidyscene.bench.annotations import Annotations, load_annotations, norm_name
from tidyscene.bench.baselines import HOUSEKEEP_METHODS, HousekeepJudge
from tidyscene.bench.episodes import EpisodeFile, scene_name, votes_at
from tidyscene.bench.methods import (
    MethodSpec,
    ModelEnv,
    no_text_note,
    ours_config,
    run_ours,
    usage_delta,
    worker_env,
)
from tidyscene.bench.metrics import (
    CORRECT_VOTES,
    KS,
    Confusion,
    gain_of,
    mean_ndcg,
    misplacement_scores,
    ndcg_curve,
)
from tidyscene.bench.runs import Run, by_method, in_shard, latest, method_key, sum_usage
from tidyscene.errors import InputError, ModelUnavailable
from tidyscene.judging import EmbedsPlaces, Judge
from tidyscene.scale import preflight, run_items, trace
from tidyscene.scene.model import Relation, SceneGraph

METHODS = ("ours", "random", *HOUSEKEEP_METHODS, "similarity", "prior")
#: Every record also carries NDCG under the other gain, so reports can show both.
OTHER_GAIN = {"votes": "binary", "binary": "votes"}


_ann: list[Annotations] = []


def _annotations() -> Annotations:
    if not _ann:
        _ann.append(load_annotations())
    return _ann[0]


def default_methods() -> tuple[str, ...]:
    return METHODS


@dataclass(frozen=True)
class Unit:
    file: Path
    scene: str
    episode: int
    messy: tuple[int, ...] = ()  # messy-scene numbers built from this episode's graph

    @property
    def item(self) -> str:
        return f"{self.scene}/ep{self.episode:04d}"


def plan_units(
    files: list[Path], scenes: int | None, per_scene: int, messy: int, seed: int,
    *, keep: dict[tuple[str, int], dict] | None = None,
) -> list[Unit]:
    """The run's units in a fixed order: houses in the order given, seeded episode samples.

    Each file is read once per run, and of it only the chosen episodes are parsed
    (:class:`EpisodeFile`): ``keep`` (the Ray path, whose tasks are handed their episodes)
    receives every chosen episode; without it the first file is kept read
    (:func:`episodes_of`), the first the run works on. The files are read side by side, one
    thread per CPU (:func:`_read_samples`)."""
    if per_scene < 1:
        raise InputError("--episodes-per-scene must be >= 1")
    if messy < 0:
        raise InputError("--messy must be >= 0")
    chosen = files[:scenes] if scenes is not None else files
    samples: dict[str, list[int]] = {}
    for f, (idx, eps) in zip(chosen, _read_samples(chosen, per_scene, seed, keep is not None),
                             strict=True):
        samples[str(f)] = idx
        if keep is not None:
            keep.update({(str(f), e): ep for e, ep in zip(idx, eps, strict=True)})
    units: list[Unit] = []
    for f in chosen:
        idx = samples[str(f)]
        for pos, e in enumerate(idx):
            mine = tuple(j for j in range(messy) if j % len(idx) == pos)
            units.append(Unit(Path(f), scene_name(f), e, mine))
    return units


def _read_samples(
    files: list[Path], per_scene: int, seed: int, parse: bool
) -> list[tuple[list[int], list[dict]]]:
    """Per file, in order: its seeded sample and (``parse``) the sampled episodes, parsed.

    Why threads: most of reading a file -- gzip and the numpy scan for where its episodes
    lie, 0.15-0.2 s for a 24 MB file -- runs without the GIL, and before the first task is
    sent this process is all a run does (the workers and the second core wait): two files read
    side by side take 0.24 s instead of 0.35 s. The first file's :class:`EpisodeFile` is
    left in :func:`episodes_of`'s memo for the run without Ray."""
    from concurrent.futures import ThreadPoolExecutor

    def one(k: int) -> tuple[list[int], list[dict]]:
        eps = EpisodeFile(files[k])  # its bytes are let go on return, but the first's
        idx = _sample(files[k], len(eps), per_scene, seed)
        if k == 0 and not parse:
            first.append(eps)
        return idx, [eps[e] for e in idx] if parse else []

    first: list[EpisodeFile] = []
    threads = min(len(files), os.cpu_count() or 1)
    if threads > 1:
        with ThreadPoolExecutor(threads) as pool:
            read = list(pool.map(one, range(len(files))))
    else:
        read = [one(k) for k in range(len(files))]
    if first:
        _episodes_memo.clear()
        _episodes_memo[str(Path(files[0]).resolve())] = first[0]
    return read


def _sample(file: Path, n: int, per_scene: int, seed: int) -> list[int]:
    """The seeded episode sample of one house (the same for every run of these settings)."""
    rng = random.Random(f"episodes|{seed}|{scene_name(file)}")
    return sorted(rng.sample(range(n), min(per_scene, n)))


# ---------------------------------------------------------------------------- truth
@dataclass
class UnitTruth:
    """Truth of one episode in the imported graph's ids."""

    g: SceneGraph
    start: dict[str, str | None]
    misplaced: dict[str, bool]
    candidates: list[str]  # receptacle ids every method ranks
    room_cat: dict[str, str | None] = field(default_factory=dict)  # receptacle id -> room category

    def relevance(self, ann: Annotations, obj: str, gain: str) -> dict[str, float]:
        cat = self.g.obj(obj).category
        idx = self.g.index()
        return {
            r: gain_of(votes_at(ann, cat, self.room_cat[r], idx[r].category), gain)
            for r in self.candidates
            if r != self.start.get(obj)
        }

    def correct_at(self, ann: Annotations, obj: str, rec: str) -> bool:
        cat = self.g.obj(obj).category
        return votes_at(ann, cat, self.room_cat[rec], self.g.obj(rec).category) >= CORRECT_VOTES


_episodes_memo: dict[str, EpisodeFile] = {}


def episodes_of(path: Path) -> EpisodeFile:
    """The episodes of one file (:class:`EpisodeFile`: counted, each parsed when asked for),
    kept for the file being worked on: a run visits a file's episodes one after another."""
    key = str(Path(path).resolve())
    if key not in _episodes_memo:
        _episodes_memo.clear()
        _episodes_memo[key] = EpisodeFile(path)
    return _episodes_memo[key]


def import_unit(unit: Unit, ep: dict | None = None) -> tuple[SceneGraph, Any]:
    """The scene importer on one already-parsed episode (files are parsed once per run; a Ray
    task is handed its episode, ``ep``, so no worker reads the file); errors name the user's
    file and the episode's own index."""
    from tidyscene.scene.importers.housekeep import import_episode_data

    ep = episodes_of(unit.file)[unit.episode] if ep is None else ep
    g, truth = import_episode_data(ep, unit.episode, str(unit.file))
    src = {**g.source, "file": unit.file.name, "episode": unit.episode}
    name = f"{unit.scene}_ep{unit.episode}"
    return g.model_copy(update={"source": src, "name": name}), truth


def unit_truth(unit: Unit, ep: dict | None = None) -> UnitTruth:
    g, truth = import_unit(unit, ep)
    rooms = g.room_index()
    cands = [o.id for o in g.receptacles]
    room_cat = {o.id: (rooms[o.room].category if o.room in rooms else None) for o in g.objects}
    return UnitTruth(
        g=g,
        start={t.object: t.start for t in truth.items},
        misplaced={t.object: t.misplaced for t in truth.items},
        candidates=cands,
        room_cat=room_cat,
    )


def messy_placement(ut: UnitTruth, ann: Annotations, seed: int, unit: Unit, j: int):
    """Seeded placement of every carriable: a correct receptacle with p = 1/2, else a wrong one.

    Returns ``{carriable: (receptacle, truly_misplaced)}``. When an object has no correct (or
    no wrong) receptacle in the house, the other kind is used.
    """
    rng = random.Random(f"messy|{seed}|{unit.scene}|{unit.episode}|{j}")
    out: dict[str, tuple[str, bool]] = {}
    for c in sorted(ut.misplaced):
        good = [r for r in ut.candidates if ut.correct_at(ann, c, r)]
        bad = [r for r in ut.candidates if r not in set(good)]
        want_good = rng.random() < 0.5
        pool = good if (want_good and good) or not bad else bad
        rec = rng.choice(pool)
        out[c] = (rec, rec not in good)
    return out


def reseat(g: SceneGraph, placement: dict[str, str]) -> SceneGraph:
    """``g`` with carriables moved onto other receptacles; everything else (affordances,
    areas, semantic edges of receptacles) kept, so an AEG is reused without new analysis."""
    moved = set(placement)
    rels = [
        r
        for r in g.relations
        if not (
            (r.kind == "on" and r.source in moved)
            or (r.kind == "support" and r.target in moved)
            or (r.kind == "near" and (r.source in moved or r.target in moved))
        )
    ]
    for c, rec in sorted(placement.items()):
        rels.append(Relation(kind="on", source=c, target=rec))
        rels.append(Relation(kind="support", source=rec, target=c))
    index = g.index()
    objects = []
    for o in g.objects:
        if o.id in placement:
            target = index[placement[o.id]]
            upd: dict[str, Any] = {"room": target.room}
            if o.box is not None and target.box is not None:
                cx, cy, _ = target.box.center
                z = target.box.top + o.box.extent[2] / 2
                upd["box"] = o.box.model_copy(update={"center": (cx, cy, z)})
            o = o.model_copy(update=upd)
        objects.append(o)
    return g.model_copy(update={"objects": objects, "relations": rels})


# ---------------------------------------------------------------------------- methods
#: baselines that are judge-only kinds of the ``--llm`` table, by method name
JUDGE_SPECS = {"random": "random:{seed}", "similarity": "embedding", "prior": "prior"}


def baseline_judge(spec: MethodSpec, seed: int) -> Judge:
    from tidyscene.aeg.profiles import make_judge

    if spec.name in HOUSEKEEP_METHODS:
        return HousekeepJudge.named(spec.name)
    if spec.name in JUDGE_SPECS:
        return make_judge(JUDGE_SPECS[spec.name].format(seed=seed), None)
    raise ValueError(spec.name)


def rank_by_judge(ctx: Any, judge: Judge, obj: str, candidates: list[str], exclude: str | None):
    """The 8 best receptacles for ``obj`` by ``judge`` (ties by id, as ``plan`` breaks them)."""
    subject = ctx.index[obj]
    places = [ctx.index[r] for r in candidates if r != exclude]
    rated = judge.rate([ctx.request("place", subject, p) for p in places])
    scores = {p.id: j.score for p, j in zip(places, rated, strict=True)}
    return sorted(scores, key=lambda r: (-scores[r], r))[:RANKING_SIZE]


def _detect_confusion(g: SceneGraph, judge: Judge, truth: dict[str, bool], threshold: float):
    from tidyscene.aeg.detect import detect

    return _confusion(detect(g, judge, threshold), truth)


def _confusion(judgements, truth: dict[str, bool]) -> Confusion:
    c = Confusion()
    for m in judgements:
        if m.object in truth:
            c.add(truth[m.object], m.misplaced)
    return c


def run_unit(
    unit: Unit,
    ut: UnitTruth,
    spec: MethodSpec,
    env: ModelEnv,
    ann: Annotations,
    *,
    seed: int,
    gain: str,
    threshold: float,
    share: Path | None = None,
) -> dict[str, Any]:
    """One method on one episode (+ its messy scenes): the record written to items.jsonl.
    ``share``: where this run's processes share the house's prepared texts
    (:func:`prepare_places`)."""
    todo = sorted(o for o, m in ut.misplaced.items() if m)
    rankings: dict[str, list[str]] = {}
    failed: list[str] = []
    fallbacks: list[str] = []
    if spec.name == "ours":
        prepare_places(env.judge(ours_config(spec, threshold)[0]), ut, share)
        p, judge, failed, fallbacks = run_ours(ut.g, env, spec, todo, threshold=threshold)
        g = p.aeg
        rankings = {m.object: list(m.ranking) for m in p.moves}
        ep_conf = _confusion(p.judgements, ut.misplaced)
    else:
        from tidyscene.aeg.requests import Context

        g = ut.g
        judge = baseline_judge(spec, seed)
        prepare_places(judge, ut, share)
        ctx = Context(g)
        for o in todo:
            rankings[o] = rank_by_judge(ctx, judge, o, ut.candidates, ut.start[o])
        ep_conf = _detect_confusion(g, judge, ut.misplaced, threshold)
    other = OTHER_GAIN[gain]
    curves, other_curves = {}, {}
    for o in todo:
        for g_name, into in ((gain, curves), (other, other_curves)):
            c = ndcg_curve(rankings.get(o, []), ut.relevance(ann, o, g_name), KS)
            into[o] = None if c is None else [round(c[k], 6) for k in KS]
    messy_conf = Confusion()
    for j in unit.messy:
        placed = messy_placement(ut, ann, seed, unit, j)
        mg = reseat(g, {c: r for c, (r, _) in placed.items()})
        messy_conf = messy_conf + _detect_confusion(
            mg, judge, {c: bad for c, (_, bad) in placed.items()}, threshold
        )
    return {
        "ndcg": curves,
        f"ndcg_{other}": other_curves,
        "rankings": rankings,
        "episode_confusion": ep_conf.as_dict(),
        "messy_confusion": messy_conf.as_dict(),
        "messy": len(unit.messy),
        "failed": failed,
        "fallbacks": fallbacks,
    }


def prepare_places(judge: Judge, ut: UnitTruth, share: Path | None = None) -> None:
    """The texts ``judge`` embeds for the house's places (:class:`EmbedsPlaces`), embedded
    together before its first question (:func:`tidyscene.llm.embeddings.prepare`): once per
    house and process, and with ``share`` once per house and run.

    Why: they are most of a house's first episode (a few dozen MiniLM texts), and every Ray
    worker meets every house; the worker that prepares a house first leaves the vectors in
    ``share`` and the others read them. The set depends on the house alone, so the vectors
    are the same in every process and in a run without Ray."""
    if not isinstance(judge, EmbedsPlaces):
        return
    from tidyscene.aeg.requests import Context
    from tidyscene.llm.embeddings import prepare

    ctx = Context(ut.g)
    prepare(judge.place_texts([(r.id, ctx.room_category(r), r.category)
                               for r in ut.g.receptacles]), share)


def method_settings(
    spec: MethodSpec, llm: str, seed: int, gain: str, threshold: float, objects: str = "all"
):
    out = {
        "options": dict(spec.options),
        "llm": llm if spec.name == "ours" else None,
        "seed": seed,
        "gain": gain,
        "threshold": threshold,
    }
    if objects != "all":  # keeps the keys of earlier all-object runs valid for resume
        out["objects"] = objects
    return out


OBJECT_SPLITS = ("all", "train", "val", "test")


def restrict_objects(ut: UnitTruth, split: str) -> UnitTruth:
    """Judge and rank only the carriables of one Housekeep object split.

    The learned prior and Housekeep's RoBERTa/GloVe+CM were trained on the annotations of the
    train-split objects, and the benchmark's truth comes from the same annotations, so numbers
    over all objects flatter every learned method; ``test`` keeps only objects none of them saw.
    """
    if split == "all":
        return ut
    keep = set(_splits().objects[split])
    idx = ut.g.index()
    mis = {o: m for o, m in ut.misplaced.items() if norm_name(idx[o].category) in keep}
    return replace(ut, misplaced=mis, start={o: ut.start[o] for o in mis})


@lru_cache(maxsize=1)
def _splits():
    from tidyscene.bench.annotations import load_splits

    return load_splits()


def run_housekeep(
    *,
    files: list[Path],
    methods: list[MethodSpec],
    llm: str,
    out: Path,
    scenes: int | None = None,
    per_scene: int = 2,
    messy: int = 0,
    seed: int = 0,
    shard: tuple[int, int] = (1, 1),
    gain: str = "binary",
    threshold: float = THRESHOLD,
    progress: bool = True,
    env: ModelEnv | None = None,
    objects: str = "all",
    ray: str | None = None,
) -> dict[str, Any]:
    """Run (a shard of) the benchmark into ``out``: in this process, or one Ray task per
    episode with ``ray`` (an address, :mod:`tidyscene.scale`); returns the aggregate."""
    trace("housekeep start")
    preflight(ray)
    if not files:
        raise InputError("no episode files given")
    if objects not in OBJECT_SPLITS:
        raise InputError(f"--objects {objects!r}: choose one of {', '.join(OBJECT_SPLITS)}")
    kept: dict[tuple[str, int], dict] | None = {} if ray is not None else None
    units = plan_units(files, scenes, per_scene, messy, seed, keep=kept)
    trace("episodes read", units=len(units))
    mine = [u for pos, u in enumerate(units) if in_shard(pos, shard)]
    settings = {
        "llm": llm,
        "files": [str(f) for f in files],
        "scenes": scenes,
        "episodes_per_scene": per_scene,
        "messy": messy,
        "seed": seed,
        "gain": gain,
        "threshold": threshold,
        "objects": objects,
        "methods": [m.label for m in methods],
        "shard": f"{shard[0]}/{shard[1]}",
    }
    settings["episode_files"] = episode_provenance(out, units)
    run = Run.open(out, "housekeep", settings)
    job = UnitJob(tuple(methods), llm, seed, gain, threshold, objects)
    todo = []
    for unit in mine:
        pending = tuple(m.label for m in methods if not run.get(job.key(m), unit.item))
        if pending:
            todo.append((unit, pending))
    share = None
    if ray is None:
        env = env or ModelEnv(llm, seed=seed, progress=progress)
        work = partial(unit_records, job, env=env, put=run.put)
    else:
        import socket
        import tempfile

        # the task is handed its episode: workers need neither the file nor its parse
        todo = [(u, p, kept[(str(u.file), u.episode)]) for u, p in todo]
        share = Path(tempfile.mkdtemp(prefix=".prepared-", dir=out))  # this run's alone
        job = replace(job, share=str(share), share_host=socket.gethostname())
        work = partial(unit_records, job)
        env = env or ModelEnv(llm, seed=seed, progress=False)

    def put(_, records: list[dict[str, Any]]) -> None:
        run.put_many(records)

    try:
        # the houses take turns: each is prepared by one worker, which leaves it to the
        # others (prepare_places), not by every worker at once
        run_items(todo, work, put, ray=ray, desc="housekeep", progress=progress,
                  label=lambda t: t[0].item, turns=lambda t: t[0].scene)
    finally:
        if share is not None:
            import shutil

            shutil.rmtree(share, ignore_errors=True)
    trace("items done")
    # only this run's houses and episodes: a folder resumed with other --episodes also holds
    # the other houses' items, which must not be averaged into what this run reports
    wanted = {u.item for u in units}
    records = [r for r in latest(run.done.values()) if r["item"] in wanted]
    result = aggregate_housekeep(records, [m.label for m in methods])
    result["notes"] = run_notes(methods, env)
    trace("housekeep end")
    return result


@dataclass(frozen=True)
class UnitJob:
    """What every unit of one run shares: methods and the settings that make their keys."""

    methods: tuple[MethodSpec, ...]
    llm: str
    seed: int
    gain: str
    threshold: float
    objects: str
    #: where the run's processes on the host named ``share_host`` share the houses' prepared
    #: texts (:func:`prepare_places`); a worker on another host has no such folder
    share: str | None = None
    share_host: str = ""

    def shared(self) -> Path | None:
        """The sharing folder, on the host that has it."""
        import socket

        if self.share is None or socket.gethostname() != self.share_host:
            return None
        return Path(self.share)

    def key(self, spec: MethodSpec) -> str:
        return method_key(
            spec.label,
            method_settings(spec, self.llm, self.seed, self.gain, self.threshold, self.objects),
        )


def unit_records(
    job: UnitJob, todo: tuple, env: ModelEnv | None = None, put: Any = None
) -> list[dict[str, Any]]:
    """The records of one episode for the methods it still lacks: ``todo`` is ``(unit,
    pending method labels[, parsed episode])``. The same function runs the loop without Ray
    and every Ray task (which makes its model once per worker process: :func:`worker_env`).

    ``put`` (the loop without Ray) stores each record the moment its method finishes, so a
    killed run keeps the methods done on its last episode; a task returns its records."""
    unit, pending, *ep = todo
    env = env if env is not None else worker_env(job.llm, job.seed)
    ann = _annotations()
    ut = restrict_objects(unit_truth(unit, ep[0] if ep else None), job.objects)
    out = []
    share = job.shared()
    for spec in (m for m in job.methods if m.label in pending):
        before = env.usage()
        rec = run_unit(
            unit, ut, spec, env, ann, seed=job.seed, gain=job.gain, threshold=job.threshold,
            share=share,
        )
        rec.update(
            item=unit.item,
            method=spec.label,
            method_key=job.key(spec),
            usage=usage_delta(before, env.usage()) if spec.name == "ours" else {},
        )
        if put is not None:
            put(rec)
        else:
            out.append(rec)
    return out


def _digest(path: Path) -> str:
    import hashlib

    try:
        return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]
    except OSError as e:
        raise InputError(f"cannot read: {e.strerror or e}", file=str(path)) from None


def episode_provenance(out: str | Path, units: list[Unit]) -> dict[str, dict[str, str]]:
    """``scene -> {"file", "sha256"}`` of the episode files whose items ``out`` holds, with
    this run's files added; InputError when ``out`` holds items of a house of the same name
    from another episode file.

    Items are named ``<scene>/ep<N>`` after the file name, so a resume with a changed (or
    another user's) file of the same name would otherwise take the old file's results as its
    own. A folder written before digests were kept is checked by file path instead.
    """
    from tidyscene.bench.runs import RUN_FILE, read_run

    mine: dict[str, dict[str, str]] = {}
    for u in units:
        if u.scene not in mine:
            mine[u.scene] = {"file": str(u.file), "sha256": _digest(u.file)}
    old = Path(out) / RUN_FILE
    if not old.is_file():
        return mine
    prev = read_run(old)["settings"]
    held = prev.get("episode_files")
    if not isinstance(held, dict):  # an older folder: its files, by path
        held = {scene_name(f): {"file": str(f)} for f in prev.get("files") or []}
    for scene, now in mine.items():
        was = held.get(scene)
        if not isinstance(was, dict):
            continue
        same = was.get("sha256") == now["sha256"] if "sha256" in was else \
            Path(str(was.get("file"))).resolve() == Path(now["file"]).resolve()
        if not same:
            raise InputError(
                f"this folder holds results for house {scene!r} from another episode file "
                f"({was.get('file')}, sha256 {was.get('sha256', 'unknown')}); this run reads "
                f"{now['file']} (sha256 {now['sha256']}): their items would be mixed; use "
                "another --out", file=str(old))
    return {**{k: v for k, v in held.items() if isinstance(v, dict)}, **mine}


def run_notes(methods: list[MethodSpec], env: ModelEnv) -> list[str]:
    notes = []
    if any(m.name == "ours" for m in methods):
        try:
            writes = env.can_generate
        except ModelUnavailable:
            writes = True
        if not writes:
            notes.append(no_text_note(env.spec))
    return notes


def aggregate_housekeep(records: list[dict[str, Any]], order: list[str]) -> dict[str, Any]:
    methods: dict[str, Any] = {}
    for name, recs in by_method(records, order):
        curves = [
            None if v is None else dict(zip(KS, v, strict=True))
            for r in recs
            for _, v in sorted(r["ndcg"].items())
        ]
        alt = {}
        for g_name in OTHER_GAIN:
            key = f"ndcg_{g_name}"
            if recs and all(key in r for r in recs):
                alt[key] = mean_ndcg(
                    [
                        None if v is None else dict(zip(KS, v, strict=True))
                        for r in recs
                        for _, v in sorted(r[key].items())
                    ],
                    KS,
                )
        ep = sum((Confusion(**r["episode_confusion"]) for r in recs), Confusion())
        me = sum((Confusion(**r["messy_confusion"]) for r in recs), Confusion())
        allc = ep + me
        methods[name] = {
            "ndcg": mean_ndcg(curves, KS),
            **alt,
            "misplacement": misplacement_scores(allc),
            "misplacement_episodes": misplacement_scores(ep),
            "misplacement_messy": misplacement_scores(me) if me.n else None,
            "counts": {
                "episodes": len(recs),
                "ranked_objects": sum(1 for c in curves if c is not None),
                "messy_scenes": sum(r["messy"] for r in recs),
                "unreadable_decisions": sum(len(r.get("failed", [])) for r in recs),
                "decision_fallbacks": sum(len(r.get("fallbacks", [])) for r in recs),
                "judged": allc.as_dict(),
            },
            "usage": sum_usage(r.get("usage", {}) for r in recs),
        }
    return {"methods": methods}
