"""The Housekeep annotations, splits and baseline tensors are read as their authors meant."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tidyscene.bench.annotations import (
    BASELINE_NAMES,
    load_annotations,
    load_baseline,
    load_splits,
    norm_name,
)
from tidyscene.errors import InputError


@pytest.fixture(scope="module")
def ann():
    return load_annotations()


def test_shape_and_vote_counts(ann):
    assert len(ann.objects) == 269
    assert len(ann.places) == 128
    assert len(ann.rooms) == 17
    assert ann.ranks.shape == (269, 128, 10)
    # action_figure at bathroom|shelf: values [3,-1,3,-2,-1,3,2,2,0,0] -> 5 positive, 3 negative
    i = ann.object_index["action_figure"]
    j = ann.places.index("bathroom|shelf")
    assert ann.positive_votes[i, j] == 5
    assert ann.negative_votes[i, j] == 3
    assert not ann.correct()[i, j]
    assert ann.correct(5)[i, j]


def test_receptacles_per_room_follow_place_list(ann):
    per = ann.receptacles_per_room
    assert sum(len(v) for v in per.values()) == 128
    assert "counter" in per["kitchen"]
    assert ann.place_index("Kitchen", "counter") == ann.places.index("kitchen|counter")
    assert ann.place_index("kitchen", "piano") is None


def test_splits_are_disjoint_and_cover_annotations(ann):
    sp = load_splits()
    tr, va, te = (set(sp.objects[k]) for k in ("train", "val", "test"))
    assert (len(tr), len(va), len(te)) == (110, 27, 132)
    assert not (tr & va) and not (tr & te) and not (va & te)
    assert tr | va | te == set(ann.objects)


@pytest.mark.parametrize("name", BASELINE_NAMES)
def test_baselines_cover_every_annotated_place(ann, name):
    bl = load_baseline(name)
    s = bl.for_places(ann, list(ann.objects))
    assert s.shape == (269, 128)
    assert not np.isnan(s).any(), "a normalised name failed to match"


def test_norm_name():
    assert norm_name(" Coffee  table ") == "coffee_table"
    assert norm_name("coffee_table") == "coffee_table"


def test_bad_annotation_file_names_the_path(tmp_path):
    good = json.loads(load_annotations.__defaults__[0].read_text())
    obj = good["objects"][0]
    place = good["room_receptacles"][0]
    good["ranks"][obj][place] = [1, 2, 3]
    f = tmp_path / "a.json"
    f.write_text(json.dumps(good))
    with pytest.raises(InputError) as e:
        load_annotations(f)
    assert str(f) in str(e.value) and obj in str(e.value) and "10 integers" in str(e.value)


@pytest.mark.parametrize("vote", [True, 1.0, "1", None])
def test_a_vote_that_is_not_an_integer_names_its_row(tmp_path, vote):
    good = json.loads(load_annotations.__defaults__[0].read_text())
    obj, place = good["objects"][3], good["room_receptacles"][5]
    good["ranks"][obj][place][7] = vote
    f = tmp_path / "a.json"
    f.write_text(json.dumps(good))
    with pytest.raises(InputError) as e:
        load_annotations(f)
    assert f'$.ranks.{obj}["{place}"]' in str(e.value) and "must be integers" in str(e.value)


def test_missing_baseline_is_input_error(tmp_path):
    with pytest.raises(InputError, match="no such baseline"):
        load_baseline("nope", directory=tmp_path)


def test_shipped_file_read_once_gives_what_a_copy_gives(ann, tmp_path):
    """The shipped file comes from the parse the taxonomy's names share; a copy elsewhere is
    read on its own, checked, and gives the same tensor."""
    from tidyscene.bench.annotations import ANNOTATIONS_FILE
    from tidyscene.scene.taxonomy import housekeep_annotations

    copy = tmp_path / "annotations.json"
    copy.write_bytes(ANNOTATIONS_FILE.read_bytes())
    other = load_annotations(copy)
    assert (other.objects, other.places) == (ann.objects, ann.places)
    np.testing.assert_array_equal(other.ranks, ann.ranks)
    assert housekeep_annotations() == json.loads(copy.read_text())


def test_the_shipped_arrays_are_the_annotations_file(ann, tmp_path):
    """The arrays the shipped file is read from were made from it as it is (its SHA-256, the
    names as it spells them, every vote), and give the same tensor and the same taxonomy
    names as parsing the JSON; ``write_arrays`` makes them again from the file."""
    from tidyscene.bench.annotations import ANNOTATIONS_FILE, write_arrays
    from tidyscene.scene import taxonomy

    arrays = taxonomy.housekeep_arrays()
    assert arrays is not None, "annotations.npz is stale: python -m tidyscene.bench.annotations"
    data = json.loads(ANNOTATIONS_FILE.read_text())
    objects, places, ranks = arrays
    assert objects == data["objects"] and places == data["room_receptacles"]
    want = [[data["ranks"][o][p] for p in places] for o in objects]
    np.testing.assert_array_equal(ranks, np.array(want, dtype=np.int8))
    copy = tmp_path / "copy.json"  # elsewhere: parsed and checked, not read from the arrays
    copy.write_bytes(ANNOTATIONS_FILE.read_bytes())
    parsed = load_annotations(copy)
    assert (parsed.objects, parsed.places) == (ann.objects, ann.places)
    np.testing.assert_array_equal(parsed.ranks, ann.ranks)
    assert ann.ranks.dtype == parsed.ranks.dtype and ann.ranks.shape == parsed.ranks.shape
    rebuilt = write_arrays(out=tmp_path / "again.npz")
    with np.load(rebuilt) as z, np.load(taxonomy.HOUSEKEEP_ARRAYS) as shipped:
        assert sorted(z.files) == sorted(shipped.files)
        for k in z.files:
            np.testing.assert_array_equal(z[k], shipped[k])
    names, spelt = taxonomy._housekeep_names(), taxonomy.housekeep_names()
    assert spelt == (data["objects"], data["room_receptacles"])
    taxonomy._housekeep_names.cache_clear()
    try:
        taxonomy.housekeep_arrays.cache_clear()
        real = taxonomy.HOUSEKEEP_ARRAYS
        taxonomy.HOUSEKEEP_ARRAYS = tmp_path / "missing.npz"  # the JSON is parsed instead
        assert taxonomy.housekeep_arrays() is None
        assert taxonomy._housekeep_names() == names and taxonomy.housekeep_names() == spelt
    finally:
        taxonomy.HOUSEKEEP_ARRAYS = real
        taxonomy.housekeep_arrays.cache_clear()
        taxonomy._housekeep_names.cache_clear()


def test_arrays_of_another_annotations_file_are_not_read(tmp_path, monkeypatch):
    """Arrays made from another file than the one shipped (an edited annotations file) are
    not read: the JSON is."""
    from tidyscene.bench.annotations import ANNOTATIONS_FILE, write_arrays
    from tidyscene.scene import taxonomy

    data = json.loads(ANNOTATIONS_FILE.read_text())
    data["ranks"][data["objects"][0]][data["room_receptacles"][0]] = [1] * 10
    edited = tmp_path / "edited.json"
    edited.write_text(json.dumps(data))
    monkeypatch.setattr(taxonomy, "HOUSEKEEP_ARRAYS", write_arrays(edited, tmp_path / "e.npz"))
    taxonomy.housekeep_arrays.cache_clear()
    try:
        assert taxonomy.housekeep_arrays() is None
        shipped = json.loads(ANNOTATIONS_FILE.read_text())
        want = shipped["ranks"][shipped["objects"][0]][shipped["room_receptacles"][0]]
        assert want != [1] * 10
        assert load_annotations().ranks[0, 0].tolist() == want
    finally:
        taxonomy.housekeep_arrays.cache_clear()
