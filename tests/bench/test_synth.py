"""Synthetic train-house episodes: Housekeep's format, truth from the votes, train objects only."""

from __future__ import annotations

import gzip
import json

import numpy as np
import pytest

from tidyscene.bench.annotations import MIN_VOTES, load_annotations, load_splits, norm_name
from tidyscene.bench.synth import (
    MISPLACED,
    OBJECTS,
    SCENE_METADATA,
    SYNTH_HOUSES,
    house_receptacles,
    synthetic_episodes,
    write_synthetic,
)
from tidyscene.errors import InputError
from tidyscene.scene.importers.housekeep import import_episode_data, room_category


@pytest.fixture(scope="module")
def ann():
    return load_annotations()


@pytest.fixture(scope="module")
def train_objects(ann):
    names = [norm_name(o) for o in load_splits().objects["train"]]
    return [o for o in names if o in ann.object_index]


def test_every_synthetic_house_is_a_train_house_with_metadata():
    import yaml

    from tidyscene.paths import HOUSEKEEP_DIR

    train = yaml.safe_load((HOUSEKEEP_DIR / "splits.yaml").read_text())["scenes"]["train"]
    for h in SYNTH_HOUSES:
        assert (SCENE_METADATA / f"{h}.yaml").exists()
        assert any(s.endswith(f"/{h}.glb") for s in train)
        assert not list((HOUSEKEEP_DIR / "episodes").glob(f"*__{h}.json.gz"))


def test_truth_follows_the_votes_and_the_importer_reads_it(ann, train_objects):
    meta = SCENE_METADATA / "Rs_int.yaml"
    data = synthetic_episodes(meta, train_objects, ann, 20, seed=3)
    recs = house_receptacles(meta)
    pidx = {p: j for j, p in enumerate(ann.places)}
    pos = ann.positive_votes
    rooms = set()
    for e, ep in enumerate(data["episodes"]):
        k = len(ep["objs_keys"])
        assert OBJECTS[0] <= k <= OBJECTS[1]
        assert set(ep["objs_cats"]) <= set(train_objects)
        assert len(set(ep["objs_cats"])) == k
        g, truth = import_episode_data(ep, e, "synthetic.json")
        n_mis = sum(t.misplaced for t in truth.items)
        assert MISPLACED[0] <= n_mis <= MISPLACED[1]
        assert n_mis == ep["misplaced_count"]
        end = np.asarray(ep["end_matrix"])
        for j, cat in enumerate(ep["objs_cats"]):
            i = ann.object_index[cat]
            for r, rec in enumerate(recs):
                col = pidx.get(f"{room_category(rec['room']) if rec['room'] else None}|"
                               f"{norm_name(rec['category'])}")
                want = col is not None and pos[i, col] >= MIN_VOTES
                assert bool(end[r, j]) == want
        rooms |= {r.category for r in g.rooms}
        assert len(g.carriables) == k
    assert {"kitchen", "living_room"} <= rooms


def test_seeded_and_rewritten_only_on_change(tmp_path, ann, train_objects):
    a = synthetic_episodes(SCENE_METADATA / "Rs_int.yaml", train_objects, ann, 5, seed=1)
    b = synthetic_episodes(SCENE_METADATA / "Rs_int.yaml", train_objects, ann, 5, seed=1)
    c = synthetic_episodes(SCENE_METADATA / "Rs_int.yaml", train_objects, ann, 5, seed=2)
    assert a == b and a != c
    (p,) = write_synthetic(tmp_path, train_objects, ann, 5, houses=("Rs_int",), seed=1)
    assert json.loads(gzip.decompress(p.read_bytes())) == a
    before = p.stat().st_mtime_ns
    write_synthetic(tmp_path, train_objects, ann, 5, houses=("Rs_int",), seed=1)
    assert p.stat().st_mtime_ns == before


def test_unknown_object_is_an_input_error(ann):
    with pytest.raises(InputError, match="no annotations"):
        synthetic_episodes(SCENE_METADATA / "Rs_int.yaml", ["not_an_object"], ann, 1)


def test_malformed_metadata_names_the_field(tmp_path):
    bad = tmp_path / "House_int.yaml"
    bad.write_text("urdfs:\n  table_1.urdf: {type: receptacle, category: table, room: kitchen_0, "
                   "pos: [1, 2]}\n")
    with pytest.raises(InputError, match="3 numbers") as e:
        house_receptacles(bad)
    assert "urdfs.table_1.urdf.pos" in str(e.value) and "House_int.yaml" in str(e.value)


def test_metadata_reads_positions_as_tuples_and_runs_no_code(tmp_path):
    import yaml

    from tidyscene.bench.synth import _MetadataLoader

    for path in sorted(SCENE_METADATA.glob("*.yaml")):  # what PyYAML's full loader gave
        text = path.read_text(encoding="utf-8")
        assert yaml.load(text, Loader=_MetadataLoader) == yaml.unsafe_load(text)  # noqa: S506
    bad = tmp_path / "m.yaml"
    bad.write_text("urdfs: !!python/object/apply:os.system ['echo hi']\n")
    with pytest.raises(InputError, match="cannot read scene metadata"):
        house_receptacles(bad)
    bad.write_bytes(b"\xff\xfeurdfs: {}\n")
    with pytest.raises(InputError, match="cannot read scene metadata"):
        house_receptacles(bad)
