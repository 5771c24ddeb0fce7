"""Housekeep's human placement annotations, their object splits and their baseline tensors.

Housekeep (Kant et al., 2022) asked 10 annotators, for each of 269 object categories and each of
128 room|receptacle pairs, to rank the places where the object belongs (> 0), the places where
it would be misplaced (< 0) and to leave implausible places at 0. Their evaluation counts a place
as *correct* when at least 6 of the 10 annotators ranked it positively; this module keeps the raw
ranks and derives the vote counts so callers can pick another threshold.

Names differ between files (``coffee table`` vs ``coffee_table``), so every name is normalised
with :func:`norm_name` before lookup, exactly as Housekeep's own evaluator does.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from functools import cached_property
from itertools import chain
from pathlib import Path
from typing import Any

import numpy as np

from tidyscene.errors import InputError
from tidyscene.paths import HOUSEKEEP_DIR
from tidyscene.scene.io import read_json
from tidyscene.scene.taxonomy import HOUSEKEEP_ARRAYS, housekeep_annotations, housekeep_arrays

ANNOTATIONS_FILE = HOUSEKEEP_DIR / "annotations.json"
SPLITS_FILE = HOUSEKEEP_DIR / "annotation_splits.yaml"
BASELINES_DIR = HOUSEKEEP_DIR / "baselines"
BASELINE_NAMES = ("roberta-cm", "glove-cm", "zs-mlm")
#: Housekeep's threshold: a place is correct when this many annotators ranked it positively.
MIN_VOTES = 6
N_ANNOTATORS = 10


def norm_name(name: str) -> str:
    """One spelling for every file: lower case, trimmed, underscores for spaces."""
    return "_".join(str(name).strip().lower().split())


@dataclass(frozen=True)
class Annotations:
    """The rank tensor with its axes named.

    ``ranks[i, j, a]`` is annotator ``a``'s value for object ``objects[i]`` at place
    ``places[j]`` (a ``room|receptacle`` string).
    """

    objects: tuple[str, ...]
    places: tuple[str, ...]
    ranks: np.ndarray  # (n_objects, n_places, 10) int8
    object_index: dict[str, int] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "object_index", {o: i for i, o in enumerate(self.objects)})

    @property
    def place_rooms(self) -> tuple[str, ...]:
        return tuple(p.split("|", 1)[0] for p in self.places)

    @property
    def place_receptacles(self) -> tuple[str, ...]:
        return tuple(p.split("|", 1)[1] for p in self.places)

    @cached_property
    def rooms(self) -> tuple[str, ...]:
        """Rooms in first-seen order of the place list."""
        return tuple(dict.fromkeys(self.place_rooms))

    @cached_property
    def receptacles_per_room(self) -> dict[str, tuple[str, ...]]:
        out: dict[str, list[str]] = {}
        for room, rec in zip(self.place_rooms, self.place_receptacles, strict=True):
            out.setdefault(room, []).append(rec)
        return {k: tuple(v) for k, v in out.items()}

    @cached_property
    def positive_votes(self) -> np.ndarray:
        """(n_objects, n_places): how many annotators put the object there as a correct place."""
        return (self.ranks > 0).sum(-1).astype(np.int16)

    @cached_property
    def negative_votes(self) -> np.ndarray:
        """(n_objects, n_places): how many annotators called the place a misplacement."""
        return (self.ranks < 0).sum(-1).astype(np.int16)

    def correct(self, min_votes: int = MIN_VOTES) -> np.ndarray:
        """(n_objects, n_places) bool: Housekeep's ground truth of correct places."""
        return self.positive_votes >= min_votes

    def rows(self, objects: list[str] | tuple[str, ...]) -> np.ndarray:
        """Row indices of ``objects`` (normalised names); unknown names are an InputError."""
        idx = []
        for o in objects:
            key = norm_name(o)
            if key not in self.object_index:
                raise InputError(f"object {o!r} is not in the Housekeep annotations")
            idx.append(self.object_index[key])
        return np.asarray(idx, dtype=np.int64)

    def place_index(self, room: str, receptacle: str) -> int | None:
        key = f"{norm_name(room)}|{norm_name(receptacle)}"
        return self._place_index.get(key)

    @cached_property
    def _place_index(self) -> dict[str, int]:
        return {p: j for j, p in enumerate(self.places)}


def load_annotations(path: str | Path = ANNOTATIONS_FILE) -> Annotations:
    """Read ``annotations.json`` (``objects``, ``room_receptacles``, ``ranks``) and check it.
    The shipped file is read from its arrays (:data:`~tidyscene.scene.taxonomy.HOUSEKEEP_ARRAYS`,
    made from it as checked here) when they were made from the file as it is: a benchmark's
    worker reads the votes in its first episode, and parsing the JSON was a tenth of a second."""
    same = Path(path).resolve() == ANNOTATIONS_FILE.resolve()
    arrays = housekeep_arrays() if same else None
    if arrays is not None:
        objects, places, ranks = arrays
        return _annotations(objects, places, ranks.copy())
    return _annotations(*_read_checked(path, same))


def _annotations(objects: list[str], places: list[str], ranks: np.ndarray) -> Annotations:
    return Annotations(
        objects=tuple(norm_name(o) for o in objects),
        places=tuple("|".join(norm_name(x) for x in p.split("|")) for p in places),
        ranks=ranks,
    )


def write_arrays(path: str | Path = ANNOTATIONS_FILE, out: str | Path = HOUSEKEEP_ARRAYS) -> Path:
    """Write the arrays :func:`load_annotations` reads for the shipped file (names as the file
    spells them, the votes, the file's SHA-256), from the file as :func:`load_annotations`
    checks it: ``python -m tidyscene.bench.annotations`` after the file changes."""
    raw = Path(path).read_bytes()
    objects, places, ranks = _read_checked(path, False)
    out = Path(out)
    tmp = out.with_name(f"{out.stem}.tmp.npz")
    np.savez_compressed(tmp, objects=np.array(objects), room_receptacles=np.array(places),
                        ranks=ranks, source_sha256=np.array(hashlib.sha256(raw).hexdigest()))
    tmp.replace(out)
    return out


def _read_checked(path: str | Path, shipped: bool) -> tuple[list[str], list[str], np.ndarray]:
    """The file's object names, places and votes as it spells them, checked."""
    file = str(path)
    # the shipped file is parsed once per process, for the taxonomy's names too
    data = housekeep_annotations() if shipped else None
    if data is None:
        data = read_json(path)
    if not isinstance(data, dict):
        raise InputError("expected a JSON object", file=file, path="$")
    for key in ("objects", "room_receptacles", "ranks"):
        if key not in data:
            raise InputError("required field is missing", file=file, path=f"$.{key}")
    objects = _str_list(data["objects"], file, "$.objects")
    places = _str_list(data["room_receptacles"], file, "$.room_receptacles")
    for j, p in enumerate(places):
        if p.count("|") != 1:
            where = f"$.room_receptacles[{j}]"
            raise InputError("expected 'room|receptacle'", file=file, path=where)
    ranks_in = data["ranks"]
    if not isinstance(ranks_in, dict):
        raise InputError("expected an object of objects", file=file, path="$.ranks")
    rows: list[list] = []
    for obj in objects:
        per = ranks_in.get(obj)
        if not isinstance(per, dict):
            raise InputError("missing or not an object", file=file, path=f"$.ranks.{obj}")
        for place in places:
            vals = per.get(place)
            if not isinstance(vals, list) or len(vals) != N_ANNOTATORS:
                problem = f"expected a list of {N_ANNOTATORS} integers"
                raise InputError(problem, file=file, path=f'$.ranks.{obj}["{place}"]')
            rows.append(vals)
    # the types of all 344k votes at once (a loop over each one was most of the load); the
    # row with a bool, a float, a string or a null is looked for only when there is one
    flat = list(chain.from_iterable(rows))
    if set(map(type, flat)) != {int}:
        k = next(k for k, vals in enumerate(rows) if any(type(v) is not int for v in vals))
        where = f'$.ranks.{objects[k // len(places)]}["{places[k % len(places)]}"]'
        raise InputError("annotator values must be integers", file=file, path=where)
    ranks = np.array(flat, dtype=np.int8).reshape(len(objects), len(places), N_ANNOTATORS)
    return objects, places, ranks


def _str_list(value: Any, file: str, where: str) -> list[str]:
    if not isinstance(value, list) or not value:
        raise InputError("expected a non-empty list of names", file=file, path=where)
    for k, v in enumerate(value):
        if not isinstance(v, str) or not v.strip():
            raise InputError("expected a name", file=file, path=f"{where}[{k}]")
    if len(set(value)) != len(value):
        raise InputError("names repeat", file=file, path=where)
    return value


@dataclass(frozen=True)
class Splits:
    """Housekeep's object and scene splits of the annotations."""

    objects: dict[str, tuple[str, ...]]  # "train" | "val" | "test" -> object names (normalised)
    scenes: dict[str, tuple[str, ...]]


def load_splits(path: str | Path = SPLITS_FILE) -> Splits:
    file = str(path)
    p = Path(path)
    if not p.exists():
        raise InputError("no such file", file=file)
    import yaml  # here: a benchmark's worker reads the votes, never the splits

    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except yaml.YAMLError as e:
        raise InputError(f"invalid YAML: {e}".splitlines()[0], file=file) from None
    if not isinstance(data, dict) or not isinstance(data.get("objects"), dict):
        raise InputError("expected a mapping with 'objects'", file=file, path="$.objects")
    out: dict[str, dict[str, tuple[str, ...]]] = {}
    for kind in ("objects", "scenes"):
        section = data.get(kind) or {}
        if not isinstance(section, dict):
            raise InputError("expected a mapping of split -> names", file=file, path=f"$.{kind}")
        out[kind] = {
            str(split): tuple(norm_name(n) for n in _str_list(names, file, f"$.{kind}.{split}"))
            for split, names in section.items()
        }
    for split in ("train", "val", "test"):
        if split not in out["objects"]:
            raise InputError("required split is missing", file=file, path=f"$.objects.{split}")
    return Splits(objects=out["objects"], scenes=out["scenes"])


@dataclass(frozen=True)
class BaselineScores:
    """One of Housekeep's precomputed object x room x receptacle score tensors."""

    name: str
    scores: np.ndarray  # (n_objects, n_rooms, n_receptacles)
    objects: tuple[str, ...]
    rooms: tuple[str, ...]
    receptacles: tuple[str, ...]

    def for_places(self, ann: Annotations, objects: list[str] | tuple[str, ...]) -> np.ndarray:
        """Scores laid out like the annotations: (len(objects), len(ann.places)).

        A name the tensor lacks becomes NaN, so a caller notices instead of ranking on zeros.
        """
        oi = {o: i for i, o in enumerate(self.objects)}
        ri = {r: i for i, r in enumerate(self.rooms)}
        ci = {c: i for i, c in enumerate(self.receptacles)}
        out = np.full((len(objects), len(ann.places)), np.nan, dtype=np.float64)
        cols = [
            (j, ri.get(room), ci.get(rec))
            for j, (room, rec) in enumerate(
                zip(ann.place_rooms, ann.place_receptacles, strict=True)
            )
        ]
        for a, obj in enumerate(objects):
            i = oi.get(norm_name(obj))
            if i is None:
                continue
            for j, r, c in cols:
                if r is not None and c is not None:
                    out[a, j] = self.scores[i, r, c]
        return out


def load_baseline(name: str, directory: str | Path = BASELINES_DIR) -> BaselineScores:
    """Load ``baselines/NAME.npz`` (``scores``, ``objects``, ``rooms``, ``receptacles``)."""
    path = Path(directory) / f"{name}.npz"
    file = str(path)
    if not path.exists():
        raise InputError("no such baseline file", file=file)
    try:
        with np.load(path, allow_pickle=False) as z:
            arrays = {k: z[k] for k in ("scores", "objects", "rooms", "receptacles")}
    except KeyError as e:
        raise InputError(f"array {e} is missing", file=file) from None
    except (OSError, ValueError) as e:
        raise InputError(f"not a readable .npz file ({e})", file=file) from None
    scores = np.asarray(arrays["scores"], dtype=np.float64)
    names = {k: tuple(norm_name(x) for x in arrays[k]) for k in ("objects", "rooms", "receptacles")}
    shape = tuple(len(names[k]) for k in ("objects", "rooms", "receptacles"))
    if scores.shape != shape:
        raise InputError(f"scores shape {scores.shape} does not match names {shape}", file=file)
    return BaselineScores(name=name, scores=scores, **names)


if __name__ == "__main__":
    print(f"wrote {write_arrays()}")
