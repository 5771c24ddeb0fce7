"""Housekeep-format episodes for the train houses that ship none.

Housekeep ships episodes for only three of its eight train houses (Benevolence_2, Pomaria_0,
Pomaria_2), and none of the three has a kitchen, a living room or a dining room. A rule or a
judge setting chosen on them never meets the rooms where most household knowledge applies,
while the val houses are full of them (the knowledge table credits some receptacle
of the house for 4.4 % of train carriables against 67.6 % of val ones). The other five train
houses (Beechwood_0, Pomaria_1, Rs, Wainscott_0, Wainscott_1) do have these rooms, and their
``scene_metadata`` files list every receptacle with its room and position.

:func:`synthetic_episodes` builds episodes for such a house the way Housekeep's episodes are
made, from what the shipped ones show (checked on all 3,000 train and 400 val episodes):

* every receptacle of the house is in the episode (the shipped files keep 93-100 %);
* 7 to 10 carriables of the given objects (pass train-split objects only), 3 to 5 of them
  misplaced, uniformly drawn, as the shipped files' ``objects_count`` / ``misplaced_count``;
* ``end_matrix``: an object is correct on a receptacle when at least 6 of the 10 annotators
  ranked that (room | receptacle) place positively -- the shipped end matrices agree with this
  on every annotated place;
* a misplaced object starts on a receptacle whose place is annotated, is not correct, and was
  called a misplacement by at least one annotator; a placed one starts on a correct receptacle.
  Only objects with both kinds of receptacle in the house are drawn.

Positions are the receptacle's position lifted by 0.3 m with a small seeded offset: the
benchmarks read positions only for ``near`` relations. The output is a dict in Housekeep's
format, readable by :func:`tidyscene.scene.importers.housekeep.import_episode_data`.
"""

from __future__ import annotations

import gzip
import json
import random
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from tidyscene.bench.annotations import MIN_VOTES, Annotations, norm_name
from tidyscene.errors import InputError
from tidyscene.outputs import write_bytes
from tidyscene.paths import HOUSEKEEP_DIR

SCENE_METADATA = HOUSEKEEP_DIR / "scene_metadata"


class _MetadataLoader(yaml.SafeLoader):
    """Safe YAML plus the one Python tag the scene_metadata files carry (``!!python/tuple``,
    their positions): a metadata file can build tuples, never run code."""


_MetadataLoader.add_constructor(
    "tag:yaml.org,2002:python/tuple",
    lambda loader, node: tuple(loader.construct_sequence(node, deep=True)))
#: the train houses of Housekeep's split that ship no episodes
SYNTH_HOUSES = ("Beechwood_0_int", "Pomaria_1_int", "Rs_int", "Wainscott_0_int",
                "Wainscott_1_int")
OBJECTS = (7, 10)  # carriables per episode, inclusive, as in the shipped episodes
MISPLACED = (3, 5)


def house_receptacles(meta_path: str | Path) -> list[dict[str, Any]]:
    """The receptacles of a ``scene_metadata`` file: key (``room-urdf``), category, room
    (``None`` for doors and windows, as in the shipped episodes) and position, by key."""
    file = str(meta_path)
    try:
        meta = yaml.load(Path(meta_path).read_text(encoding="utf-8"),  # noqa: S506
                         Loader=_MetadataLoader)
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as e:
        raise InputError(f"cannot read scene metadata: {e}", file=file) from None
    urdfs = meta.get("urdfs") if isinstance(meta, dict) else None
    if not isinstance(urdfs, dict):
        raise InputError("expected a mapping 'urdfs'", file=file, path="urdfs")
    out = []
    for urdf, v in sorted(urdfs.items()):
        if not isinstance(v, dict) or v.get("type") != "receptacle":
            continue
        room, cat, pos = v.get("room"), v.get("category"), v.get("pos")
        if not isinstance(cat, str) or not cat:
            raise InputError("expected a category name", file=file, path=f"urdfs.{urdf}.category")
        if not (isinstance(pos, list) and len(pos) == 3
                and all(isinstance(x, int | float) for x in pos)):
            raise InputError("expected 3 numbers", file=file, path=f"urdfs.{urdf}.pos")
        out.append({"key": f"{room}-{urdf}", "category": cat, "room": room,
                    "pos": [float(x) for x in pos]})
    return out


def _room_category(room: str | None) -> str | None:
    from tidyscene.scene.importers.housekeep import room_category

    return room_category(room) if room else None


def synthetic_episodes(
    meta_path: str | Path, objects: list[str], ann: Annotations, n: int, seed: int = 0
) -> dict[str, Any]:
    """``n`` seeded episodes of the house ``meta_path`` with carriables drawn from ``objects``
    (normalised names; keep them to one split) and truth from ``ann``'s votes."""
    recs = house_receptacles(meta_path)
    scene = Path(meta_path).name.removesuffix(".yaml")
    pidx = {p: j for j, p in enumerate(ann.places)}
    col = [pidx.get(f"{_room_category(r['room'])}|{norm_name(r['category'])}") for r in recs]
    pos, neg = ann.positive_votes, ann.negative_votes
    correct: dict[str, list[int]] = {}
    wrong: dict[str, list[int]] = {}
    for o in sorted(set(objects)):
        if o not in ann.object_index:
            raise InputError(f"object {o!r} has no annotations", file=str(meta_path))
        i = ann.object_index[o]
        correct[o] = [k for k, j in enumerate(col) if j is not None and pos[i, j] >= MIN_VOTES]
        wrong[o] = [k for k, j in enumerate(col)
                    if j is not None and pos[i, j] < MIN_VOTES and neg[i, j] >= 1]
    usable = [o for o in sorted(correct) if correct[o] and wrong[o]]
    if len(usable) < OBJECTS[1]:
        raise InputError(f"only {len(usable)} objects have both a correct and a misplaced "
                         "receptacle in this house", file=str(meta_path))
    rng = random.Random(f"{scene}:{seed}")
    episodes = []
    for e in range(n):
        k = rng.randint(*OBJECTS)
        m = min(rng.randint(*MISPLACED), k)
        cats = rng.sample(usable, k)
        start = np.zeros((len(recs), k))
        end = np.zeros((len(recs), k))
        objs_pos = []
        for j, o in enumerate(cats):
            r = rng.choice(wrong[o] if j < m else correct[o])
            start[r, j] = 1.0
            end[correct[o], j] = 1.0
            x, y, z = recs[r]["pos"]
            objs_pos.append([x + rng.uniform(-0.1, 0.1), y + 0.3, z + rng.uniform(-0.1, 0.1)])
        order = list(range(k))
        rng.shuffle(order)  # the misplaced ones are not always first
        episodes.append({
            "episode_id": e, "scene_id": f"synthetic/{scene}",
            "objs_keys": [f"{cats[j]}_{q + 1}" for q, j in enumerate(order)],
            "objs_cats": [cats[j] for j in order],
            "objs_pos": [objs_pos[j] for j in order],
            "recs_keys": [r["key"] for r in recs],
            "recs_cats": [r["category"] for r in recs],
            "recs_pos": [r["pos"] for r in recs],
            "start_matrix": start[:, order].tolist(), "end_matrix": end[:, order].tolist(),
            "misplaced_count": float(m), "objects_count": k,
        })
    return {"episodes": episodes}


def write_synthetic(out_dir: str | Path, objects: list[str], ann: Annotations, n: int,
                    houses: tuple[str, ...] = SYNTH_HOUSES, seed: int = 0) -> list[Path]:
    """One ``train__{house}.json.gz`` per house in ``out_dir`` (rewritten only when its
    content changes, so readers' caches stay valid)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for h in houses:
        data = synthetic_episodes(SCENE_METADATA / f"{h}.yaml", objects, ann, n, seed)
        raw = json.dumps(data, sort_keys=True).encode()
        p = out_dir / f"train__{h}.json.gz"
        if not p.exists() or gzip.decompress(p.read_bytes()) != raw:
            write_bytes(p, gzip.compress(raw, mtime=0))
        paths.append(p)
    return paths
