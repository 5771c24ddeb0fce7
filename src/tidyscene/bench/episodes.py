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


class EpisodeFile:
    """The episodes of one file, counted at once and each parsed when it is asked for.

    A file holds up to 1,000 episodes (24 MB of JSON, 1.5-2 s to parse whole) and a benchmark
    runs a sample of them, so the file is scanned for where each episode starts and ends (the
    brackets outside strings, in numpy passes: a tenth of the parse) and only the episodes
    asked for are parsed, by the same strict parser as every other file
    (:func:`tidyscene.scene.io.parse_json_text`). The rest of the file is checked for what the
    scan sees -- balanced brackets, the top-level object with its list ``episodes``, depth --
    but the insides of the episodes not asked for are not parsed. Anything the scan does not
    expect (a backslash escape, an element that is not an object) and any error in an
    episode asked for falls back to the whole-file parse, so a broken file gets the error it
    gets from :func:`read_episode_file`, with the line and column in the file.
    """

    def __init__(self, path: str | Path):
        from tidyscene.scene.io import read_json_bytes

        self.path = Path(path)
        self.file = str(self.path)
        if not self.path.exists():
            raise InputError("no such episode file", file=self.file)
        self._raw = read_json_bytes(self.path)
        self._spans = _episode_spans(self._raw, self.file)
        self._parsed: list[dict] | None = None
        if self._spans is None:
            self._parsed = read_episode_file(self.path)

    def __len__(self) -> int:
        return len(self._parsed) if self._parsed is not None else len(self._spans or ())

    def __getitem__(self, i: int) -> dict:
        """Episode ``i`` of the file (a new dict at every call: the caller may keep it)."""
        if self._parsed is not None:
            return self._parsed[i]
        from tidyscene.scene.io import parse_json_text

        start, end = self._spans[i]  # type: ignore[index]
        try:
            return parse_json_text(self._raw[start:end].decode("utf-8"), self.file)
        except InputError:
            self._parsed = read_episode_file(self.path)  # the error as the whole parse says it
            return self._parsed[i]


#: bytes scanned at a time (the arrays of one chunk, not of the whole file, are in memory)
_SCAN_CHUNK = 1 << 22
_EPISODES_KEY = re.compile(rb'"episodes"\s*:\s*$')


def _episode_spans(raw: bytes, file: str) -> list[tuple[int, int]] | None:
    """Byte ranges of the elements of the top-level ``episodes`` list, or None when the file is
    not laid out as the scan expects (then the caller parses it whole)."""
    import numpy as np

    from tidyscene.scene.io import MAX_DEPTH, parse_json_text

    if b"\\" in raw:  # escapes inside strings: the quote count below would be wrong
        return None
    quotes, marks = [], []
    for start in range(0, len(raw), _SCAN_CHUNK):
        b = np.frombuffer(raw, dtype=np.uint8, count=min(_SCAN_CHUNK, len(raw) - start),
                          offset=start)
        quotes.append(np.flatnonzero(b == 34) + start)
        low = b | 32  # '[' -> '{' and ']' -> '}'
        marks.append(np.flatnonzero((low == 123) | (low == 125)) + start)
    q, pos = np.concatenate(quotes), np.concatenate(marks)
    if len(q) % 2 or not len(pos):
        return None
    pos = pos[np.searchsorted(q, pos) % 2 == 0]  # brackets outside strings
    char = np.frombuffer(raw, dtype=np.uint8)[pos]
    depth = np.cumsum(np.where((char | 32) == 123, 1, -1), dtype=np.int64)  # after each one
    first, last = len(raw) - len(raw.lstrip()), len(raw.rstrip()) - 1
    if (depth[-1] != 0 or depth[:-1].min(initial=1) < 1 or depth.max() > MAX_DEPTH
            or char[0] != 123 or pos[0] != first or pos[-1] != last):
        return None  # not one object with nothing around it
    lists = [int(k) for k in np.flatnonzero((depth == 2) & (char == 91))
             if _EPISODES_KEY.search(raw, max(0, int(pos[k]) - 64), int(pos[k]))]
    if len(lists) != 1:
        return None
    a = lists[0]
    z = a + 1 + int(np.argmax(depth[a + 1:] == 1))  # the list's closing bracket
    inner = slice(a + 1, z)
    opens = a + 1 + np.flatnonzero((depth[inner] == 3) & ((char[inner] | 32) == 123))
    closes = a + 1 + np.flatnonzero((depth[inner] == 2) & ((char[inner] | 32) == 125))
    if (char[z] != 93 or not len(opens) or len(opens) != len(closes)
            or (char[opens] != 123).any() or (char[closes] != 125).any()):
        return None  # not a list of objects (or an empty one: the whole parse says so)
    starts, ends = pos[opens].tolist(), (pos[closes] + 1).tolist()
    gaps = zip([int(pos[a]) + 1, *ends], [*starts, int(pos[z])], strict=True)
    seps = [raw[g0:g1].strip() for g0, g1 in gaps]
    if seps[0] or seps[-1] or any(x != b"," for x in seps[1:-1]):
        return None
    # everything but the list, parsed strictly: the top level's own keys and values
    try:
        top = parse_json_text(
            (raw[: int(pos[a])] + b"[]" + raw[int(pos[z]) + 1:]).decode("utf-8"), file)
    except InputError:
        return None
    if not isinstance(top, dict) or top.get("episodes") != []:
        return None
    return list(zip(starts, ends, strict=True))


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
