"""Housekeep episode files as benchmark ground truth.

An episode file (``{split}__{scene}.json.gz``, Housekeep's format) holds many episodes of one
iGibson house: which carriables exist, which receptacle each *starts* on (``start_matrix``,
receptacles x objects) and every receptacle where it would be *correct* (``end_matrix``). This
module reads only what scoring needs -- the truth -- and leaves building a scene graph to
``tidyscene.scene.importers.housekeep``; ids here are Housekeep's own keys (``objs_keys`` and
``recs_keys``), which the importer keeps as object ids.

Two kinds of truth come from it:

* misplacement: an object is misplaced when its start receptacle is not among its correct ones;
* rearrangement relevance: for an object, each receptacle of the house gets a gain from the
  annotator votes for (room | receptacle category) -- see :mod:`tidyscene.bench.metrics`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from tidyscene.bench.annotations import Annotations, norm_name
from tidyscene.bench.metrics import gain_of
from tidyscene.errors import InputError
from tidyscene.paths import HOUSEKEEP_DIR

EPISODES_DIR = HOUSEKEEP_DIR / "episodes"
_ROOM_SUFFIX = re.compile(r"_\d+$")


def bundled_episode_files(splits: tuple[str, ...] = ("train", "val")) -> list[Path]:
    """The episode files shipped with the package, ``train`` before ``val``, sorted by scene."""
    return [p for s in splits for p in sorted(EPISODES_DIR.glob(f"{s}__*.json.gz"))]


def sample(path: Path, n: int, seed: int = 0, start: int = 0) -> list[int]:
    """``n`` episode indices of the episode file ``path``, seeded by its name and ``seed``
    (the same every run), sorted: the episodes the trust and ask benchmarks tidy. ``start``:
    the ``n`` from that position of the seeded order on (episodes a calibration on the first
    ones did not see)."""
    import random

    from tidyscene.scene.importers.housekeep import read_episodes

    idx = list(range(len(read_episodes(path)["episodes"])))
    random.Random(f"{path.name}:{seed}").shuffle(idx)
    return sorted(idx[start:start + n])


def scene_name(path: str | Path) -> str:
    """``val__Ihlen_1_int.json.gz`` -> ``Ihlen_1_int`` (the file name is all the format gives)."""
    name = Path(path).name
    for ext in (".json.gz", ".json"):
        if name.endswith(ext):
            name = name[: -len(ext)]
    return name.split("__", 1)[-1]


def room_of_key(rec_key: str) -> tuple[str | None, str | None]:
    """``bedroom_1-chair_18_0.urdf`` -> (``bedroom_1``, ``bedroom``); ``None-…`` -> (None, None)."""
    if "-" not in rec_key:
        return None, None
    inst = rec_key.split("-", 1)[0]
    if inst in ("", "None"):
        return None, None
    return inst, _ROOM_SUFFIX.sub("", inst)


@dataclass(frozen=True)
class Receptacle:
    key: str
    category: str
    room: str | None  # room instance, e.g. "bedroom_1"
    room_category: str | None  # e.g. "bedroom"


@dataclass(frozen=True)
class EpisodeTruth:
    """What one episode says is true, in Housekeep's keys."""

    scene: str
    episode: int  # index in the file (Housekeep's episode_id is kept in ``episode_id``)
    episode_id: int | str
    objects: tuple[str, ...]  # object keys
    object_categories: tuple[str, ...]
    receptacles: tuple[Receptacle, ...]
    start: dict[str, str]  # object key -> receptacle key it starts on
    correct: dict[str, frozenset[str]]  # object key -> receptacle keys where it belongs

    def misplaced(self, obj: str) -> bool:
        return self.start[obj] not in self.correct[obj]

    @property
    def misplaced_objects(self) -> list[str]:
        return [o for o in self.objects if self.misplaced(o)]

    def category(self, obj: str) -> str:
        return self.object_categories[self.objects.index(obj)]


def read_episode_file(path: str | Path) -> list[dict]:
    """All episodes of a file (``.json.gz`` or ``.json``), format checked at the top level."""
    p = Path(path)
    file = str(p)
    if not p.exists():
        raise InputError("no such episode file", file=file)
    from tidyscene.scene.io import read_json

    data = read_json(p)  # gzip or not; depth, NaN and syntax errors as one line naming p
    if not isinstance(data, dict) or not isinstance(data.get("episodes"), list):
        raise InputError("expected an object with a list 'episodes'", file=file, path="$.episodes")
    if not data["episodes"]:
        raise InputError("no episodes", file=file, path="$.episodes")
    return data["episodes"]


_REQUIRED = ("objs_keys", "objs_cats", "recs_keys", "recs_cats", "start_matrix", "end_matrix")


def episode_truth(ep: dict, *, scene: str, index: int, file: str = "") -> EpisodeTruth:
    """Truth of one episode dict; a malformed episode is an InputError naming its JSON path."""
    where = f"$.episodes[{index}]"
    if not isinstance(ep, dict):
        raise InputError("expected an object", file=file, path=where)
    for key in _REQUIRED:
        if not isinstance(ep.get(key), list):
            raise InputError("required list is missing", file=file, path=f"{where}.{key}")
    okeys, ocats = ep["objs_keys"], ep["objs_cats"]
    rkeys, rcats = ep["recs_keys"], ep["recs_cats"]
    if len(okeys) != len(ocats):
        raise InputError("objs_keys and objs_cats differ in length", file=file, path=where)
    if len(rkeys) != len(rcats):
        raise InputError("recs_keys and recs_cats differ in length", file=file, path=where)
    mats = {}
    for name in ("start_matrix", "end_matrix"):
        m = ep[name]
        if len(m) != len(rkeys) or any(
            not isinstance(row, list) or len(row) != len(okeys) for row in m
        ):
            problem = f"expected {len(rkeys)} rows (receptacles) of {len(okeys)} (objects)"
            raise InputError(problem, file=file, path=f"{where}.{name}")
        mats[name] = m
    start: dict[str, str] = {}
    correct: dict[str, frozenset[str]] = {}
    for j, ok in enumerate(okeys):
        on = [rkeys[i] for i in range(len(rkeys)) if mats["start_matrix"][i][j]]
        if len(on) != 1:
            problem = f"object {ok!r} starts on {len(on)} receptacles (expected 1)"
            raise InputError(problem, file=file, path=f"{where}.start_matrix")
        start[ok] = on[0]
        correct[ok] = frozenset(rkeys[i] for i in range(len(rkeys)) if mats["end_matrix"][i][j])
    recs = tuple(
        Receptacle(
            key=k, category=norm_name(c), room=room_of_key(k)[0], room_category=room_of_key(k)[1]
        )
        for k, c in zip(rkeys, rcats, strict=True)
    )
    return EpisodeTruth(
        scene=scene,
        episode=index,
        episode_id=ep.get("episode_id", index),
        objects=tuple(okeys),
        object_categories=tuple(norm_name(c) for c in ocats),
        receptacles=recs,
        start=start,
        correct=correct,
    )


def load_truths(path: str | Path, indices: list[int] | None = None) -> list[EpisodeTruth]:
    """Truth of the episodes ``indices`` (default: all) of one file."""
    eps = read_episode_file(path)
    scene = scene_name(path)
    if indices is None:
        indices = list(range(len(eps)))
    out = []
    for i in indices:
        if not 0 <= i < len(eps):
            raise InputError(f"episode {i} out of range (0..{len(eps) - 1})", file=str(path))
        out.append(episode_truth(eps[i], scene=scene, index=i, file=str(path)))
    return out


#: Receptacle categories of the iGibson scenes that Housekeep annotated under another name. With
#: this alias the >= 6 votes rule reproduces the episodes' ``end_matrix`` on 99.7 % of
#: (object, receptacle) pairs of the bundled files (first 30 episodes each); without it, 97 %.
RECEPTACLE_ALIASES = {"bottom_cabinet_no_top": "bottom_cabinet"}


def votes_at(
    ann: Annotations, obj_category: str, room_category: str | None, rec_category: str
) -> int:
    """Annotators (of 10) who called room|receptacle a correct place; 0 if never annotated."""
    if not room_category:
        return 0
    rec = norm_name(rec_category)
    j = ann.place_index(room_category, RECEPTACLE_ALIASES.get(rec, rec))
    i = ann.object_index.get(norm_name(obj_category))
    if j is None or i is None:
        return 0
    return int(ann.positive_votes[i, j])


def positive_votes(ann: Annotations, obj_category: str, rec: Receptacle) -> int:
    return votes_at(ann, obj_category, rec.room_category, rec.category)


def relevance(
    ann: Annotations,
    obj_category: str,
    receptacles: tuple[Receptacle, ...] | list[Receptacle],
    gain: str = "votes",
) -> dict[str, float]:
    """Gain of every receptacle of the house for one object (the NDCG truth)."""
    return {r.key: gain_of(positive_votes(ann, obj_category, r), gain) for r in receptacles}
