"""Category -> rearrangement type (carriable / receptacle / other).

The method treats the three classes differently (carriables are moved, receptacles receive them,
"other" objects are context only), so every importer and perception run needs the same answer
for the same category. The answer comes from, in order:

1. the user's override file (YAML mapping ``category: type``), if given;
2. :data:`OTHER_CATEGORIES` -- fixtures and decorations that neither move nor hold things
   (doors, windows, mirrors, pictures, plants, lamps, ...);
3. Housekeep's annotated receptacle categories (``annotations.json`` ``room_receptacles``) and
   the OVMM receptacle list -> receptacle;
4. the OVMM object list and Housekeep's annotated objects -> carriable;
5. for a category none of these knows, its **head noun** (the last word: ``coffee_table`` ->
   ``table``, ``table_lamp`` -> ``lamp``) against :data:`FURNITURE_WORDS` (-> receptacle) and
   :data:`OTHER_WORDS` (-> other), then any other word against :data:`FURNITURE_WORDS`
   (``bottom_cabinet_no_top`` -> receptacle); anything else is assumed carriable, since a
   household scene is mostly small things and a wrongly carriable fixture costs one bad
   suggestion while a wrongly fixed carriable is never tidied.

Names are normalised (case, spaces, hyphens -> underscores) so ``Coffee Table``,
``coffee-table`` and ``coffee_table`` agree.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from functools import lru_cache
from pathlib import Path
from typing import Any

from tidyscene import paths
from tidyscene.errors import InputError
from tidyscene.scene.model import REARRANGEMENT_TYPES

OTHER_CATEGORIES = frozenset({
    "door", "window", "mirror", "picture", "painting", "poster", "plant", "floor_lamp",
    "lamp", "range_hood", "heater", "radiator", "curtain", "blinds", "wall_mounted_tv",
    "standing_tv", "monitor", "television", "tv", "guitar", "ceiling_fan", "fan",
    "fireplace", "light", "chandelier", "switch", "outlet", "vent", "wall", "floor",
    "ceiling", "stairs", "railing", "column", "pillar", "towel_rack",
})

FURNITURE_WORDS = frozenset({
    "table", "desk", "counter", "countertop", "cabinet", "cupboard", "shelf", "shelves",
    "bookshelf", "bookcase", "rack", "bed", "sofa", "couch", "chair", "stool", "bench",
    "ottoman", "drawer", "drawers", "dresser", "nightstand", "wardrobe", "closet", "chest",
    "trunk", "sink", "bathtub", "tub", "toilet", "fridge", "refrigerator", "freezer", "oven",
    "stove", "cooktop", "microwave", "dishwasher", "washer", "dryer", "cart", "stand", "hamper",
    "basket", "bin", "trash_can", "carpet", "rug", "mat", "sideboard", "console", "island",
    "shower", "vanity", "pantry", "crib", "treadmill",
})

OTHER_WORDS = frozenset({
    "door", "window", "mirror", "picture", "painting", "poster", "frame", "plant", "lamp",
    "curtain", "blinds", "radiator", "heater", "vent", "switch", "outlet", "light", "fan",
    "wall", "floor", "ceiling", "stairs", "tv", "television", "monitor",
})


_CAMEL = re.compile(r"(?<=[a-z0-9]{2})(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])")


def spelled(category: str) -> str:
    """:func:`normalise` after splitting CamelCase (``SideTable`` -> ``side_table``), as the
    knowledge table reads AI2-THOR / ProcTHOR types."""
    return normalise(_CAMEL.sub("_", category))


def normalise(category: str) -> str:
    """``'Coffee Table'`` / ``'coffee-table'`` -> ``'coffee_table'``."""
    s = re.sub(r"[\s\-]+", "_", category.strip().lower())
    return re.sub(r"_+", "_", s).strip("_")


@lru_cache(maxsize=1)
def _ovmm() -> tuple[frozenset[str], frozenset[str]]:
    data = json.loads(paths.OVMM_CAT_MAP.read_text())
    objs = frozenset(normalise(k) for k in data["obj_category_to_obj_category_id"])
    recs = frozenset(normalise(k) for k in data["recep_category_to_recep_category_id"])
    return objs, recs


@lru_cache(maxsize=1)
def housekeep_annotations() -> Any:
    """The parsed Housekeep annotations file, or None when it is missing. It is 2 MB, read
    once per process for both its readers: the category names here and the benchmark's votes
    (``tidyscene.bench.annotations.load_annotations``), which a benchmark's worker needs in
    its first episode. Callers must not change what it returns."""
    from tidyscene.scene.io import read_json

    f = paths.HOUSEKEEP_DIR / "annotations.json"
    return read_json(f) if f.exists() else None


#: The annotations file's names and votes as arrays, so a process reads them without parsing
#: 2 MB of JSON: ``objects`` and ``room_receptacles`` as the file spells them, ``ranks`` (int8,
#: objects x places x annotators) and ``source_sha256``, the SHA-256 of the annotations file
#: they were made from. Built by ``python -m tidyscene.bench.annotations`` (from the file as
#: :func:`tidyscene.bench.annotations.load_annotations` checks it); a test checks the shipped
#: one against the file.
HOUSEKEEP_ARRAYS = paths.HOUSEKEEP_DIR / "annotations.npz"


@lru_cache(maxsize=1)
def housekeep_arrays() -> tuple[list[str], list[str], Any] | None:
    """``(objects, room_receptacles, ranks)`` of the shipped annotations from
    :data:`HOUSEKEEP_ARRAYS`, or None when that file is missing, unreadable or was made from
    another annotations file than the one beside it (then the JSON is read, as before).
    Callers must not change what it returns."""
    import hashlib

    import numpy as np

    src = paths.HOUSEKEEP_DIR / "annotations.json"
    try:
        sha = hashlib.sha256(src.read_bytes()).hexdigest()
        with np.load(HOUSEKEEP_ARRAYS, allow_pickle=False) as z:
            if str(z["source_sha256"]) != sha:
                return None
            objects, places, ranks = z["objects"], z["room_receptacles"], z["ranks"]
    except (OSError, ValueError, KeyError):
        return None
    if ranks.dtype != np.int8 or ranks.shape[:2] != (len(objects), len(places)):
        return None
    return [str(o) for o in objects], [str(p) for p in places], ranks


def housekeep_names() -> tuple[list[str], list[str]] | None:
    """The annotations' object names and ``room|receptacle`` places as the file spells them
    (from :data:`HOUSEKEEP_ARRAYS` when they are the file's), or None when the file is missing
    or is not a JSON object. Callers must not change what it returns."""
    arrays = housekeep_arrays()
    if arrays is not None:
        return arrays[0], arrays[1]
    data = housekeep_annotations()
    if not isinstance(data, dict):
        return None
    return data.get("objects") or [], data.get("room_receptacles") or []


@lru_cache(maxsize=1)
def _housekeep_names() -> tuple[frozenset[str], frozenset[str], frozenset[str]]:
    """Housekeep's object, receptacle and room categories, normalised."""
    names = housekeep_names()
    if names is None:
        return frozenset(), frozenset(), frozenset()
    objects, room_receptacles = names
    pairs = [rr.split("|", 1) for rr in room_receptacles]
    return (frozenset(normalise(o) for o in objects),
            frozenset(normalise(p[-1]) for p in pairs), frozenset(normalise(p[0]) for p in pairs))


def _housekeep() -> tuple[frozenset[str], frozenset[str]]:
    return _housekeep_names()[:2]


def load_overrides(path: str | Path) -> dict[str, str]:
    """Read a YAML mapping ``category: carriable|receptacle|other``."""
    p = Path(path)
    if not p.exists():
        raise InputError("no such file", file=str(p))
    import yaml

    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except yaml.YAMLError as e:
        raise InputError(f"invalid YAML: {str(e).splitlines()[0]}", file=str(p)) from None
    except UnicodeDecodeError:
        raise InputError("not UTF-8 text", file=str(p)) from None
    except OSError as e:
        raise InputError(f"cannot read: {e.strerror or e}", file=str(p)) from None
    except RecursionError:
        raise InputError("YAML nested too deeply", file=str(p)) from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise InputError(f"expected a mapping category: type, got {type(data).__name__}",
                         file=str(p), path="$")
    out: dict[str, str] = {}
    for k, v in data.items():
        if v not in REARRANGEMENT_TYPES:
            raise InputError(f"type must be one of {', '.join(REARRANGEMENT_TYPES)} (got {v!r})",
                             file=str(p), path=f"$.{k}")
        out[normalise(str(k))] = v
    return out


def rearrangement_type(category: str, overrides: Mapping[str, str] | None = None) -> str:
    """The rearrangement type of ``category``; see the module docstring for the rule order."""
    c = normalise(category)
    if overrides:
        norm = {normalise(k): v for k, v in overrides.items()}
        if c in norm:
            return norm[c]
    if c in OTHER_CATEGORIES:
        return "other"
    hk_objs, hk_recs = _housekeep()
    ov_objs, ov_recs = _ovmm()
    if c in hk_recs or c in ov_recs:
        return "receptacle"
    if c in ov_objs or c in hk_objs:
        return "carriable"
    words = c.split("_")
    head = words[-1]
    if c in FURNITURE_WORDS or head in FURNITURE_WORDS:
        return "receptacle"
    if c in OTHER_WORDS or head in OTHER_WORDS:
        return "other"
    if any(w in FURNITURE_WORDS for w in words):  # 'bottom_cabinet_no_top'
        return "receptacle"
    return "carriable"


def _housekeep_rooms() -> frozenset[str]:
    return _housekeep_names()[2]


@lru_cache(maxsize=1)
def known_categories() -> dict[str, tuple[str, ...]]:
    """The published vocabulary: every category the taxonomy and the learned prior know, by
    kind (``carriable``, ``receptacle``, ``other``, ``room``), sorted.

    Carriables and receptacles are the Housekeep-annotated and OVMM categories (the prior was
    trained on the Housekeep ones; other names are judged by their meaning alone, which is
    why ``graph check`` warns about them); ``room`` holds Housekeep's 17 room categories.
    """
    hk_objs, hk_recs = _housekeep()
    ov_objs, ov_recs = _ovmm()
    out: dict[str, set[str]] = {"carriable": set(), "receptacle": set(), "other": set()}
    for c in hk_objs | hk_recs | ov_objs | ov_recs | OTHER_CATEGORIES:
        out[rearrangement_type(c)].add(c)
    known = {k: tuple(sorted(v)) for k, v in out.items()}
    known["room"] = tuple(sorted(_housekeep_rooms()))
    return known


#: the household knowledge table's files (read as data: ``prior`` sits above ``scene``)
_PRIOR_DATA = Path(__file__).resolve().parents[1] / "prior" / "data"


@lru_cache(maxsize=1)
def table_spellings() -> dict[str, frozenset[str]]:
    """The names the judge's household knowledge table knows exactly, by kind: ``carriable``
    (its object kinds and aliases, and the public vocabularies' object aliases) and
    ``receptacle`` (its receptacle spellings, the spellings it reads by room and the
    vocabularies' receptacle aliases), normalised. ``graph check`` does not call these unknown:
    the judge reads them by the table, not by their meaning alone (``shower``,
    ``bottom_cabinet_no_top``)."""
    from tidyscene.datafiles import load_yaml_file

    def load(path: Path) -> dict:
        try:
            return load_yaml_file(path) or {}
        except OSError:
            return {}

    table = load(_PRIOR_DATA / "household_knowledge.yaml")
    extra = load(_PRIOR_DATA / "household_knowledge_additions.yaml")
    names = load(_PRIOR_DATA / "household_names.yaml")
    objs = {k for src in (table, extra, names) for k in (src.get("objects") or {})}
    objs |= {a for src in (table, extra, names) for e in (src.get("objects") or {}).values()
             for a in (e.get("aliases") or ())}
    objs |= {a for v in (extra.get("aliases") or {}).values() for a in v}
    recs = {s for v in (table.get("receptacles") or {}).values() for s in v}
    recs |= set(names.get("receptacles_by_room") or {})
    for f in sorted((_PRIOR_DATA / "vocabularies").glob("*.yaml")):
        vocab = load(f)
        objs |= set(vocab.get("objects") or {})
        recs |= set(vocab.get("receptacles") or {})
    return {"carriable": frozenset(map(normalise, objs)),
            "receptacle": frozenset(map(normalise, recs))}


def _words(c: str) -> set[str]:
    return {w for w in c.split("_") if len(w) > 2 and w not in ("the", "and", "top", "with")}


def nearest_known(category: str, kind: str, n: int = 3) -> list[str]:
    """Up to ``n`` known categories of ``kind`` closest to ``category``: close spellings first
    (``bookshelf`` -> ``shelf``), then those sharing a word (``kitchen_shelf`` -> ``shelf``)."""
    import difflib

    c = normalise(category)
    pool = known_categories().get(kind, ())
    out = list(difflib.get_close_matches(c, pool, n=n, cutoff=0.6))
    words = _words(c)
    for k in pool:
        if len(out) >= n:
            break
        if k not in out and words & _words(k):
            out.append(k)
    return out[:n]
