"""``bench housekeep --objects SPLIT`` judges only the carriables of that annotation split."""

from tidyscene.bench import housekeep
from tidyscene.bench.annotations import load_splits, norm_name
from tidyscene.paths import HOUSEKEEP_DIR

VAL_FILE = HOUSEKEEP_DIR / "episodes" / "val__Merom_1_int.json.gz"


def test_restrict_keeps_exactly_the_split_objects():
    units = housekeep.plan_units([VAL_FILE], None, 12, 0, 0)
    splits = load_splits()
    seen = {"val": 0, "train": 0}
    for unit in units:
        ut = housekeep.unit_truth(unit)
        idx = ut.g.index()
        for split in ("val", "train"):
            kept = housekeep.restrict_objects(ut, split)
            allowed = set(splits.objects[split])
            expect = {o for o in ut.misplaced if norm_name(idx[o].category) in allowed}
            assert set(kept.misplaced) == expect == set(kept.start)
            seen[split] += len(expect)
        assert housekeep.restrict_objects(ut, "all") is ut
    # Merom_1 (a val scene) mixes train and val objects: both filters keep something
    assert seen["val"] > 0 and seen["train"] > 0


def test_unknown_split_is_an_input_error(tmp_path):
    import pytest

    from tidyscene.errors import InputError

    with pytest.raises(InputError, match="--objects"):
        housekeep.run_housekeep(
            files=[VAL_FILE], methods=[], llm="prior", out=tmp_path, objects="everything"
        )
