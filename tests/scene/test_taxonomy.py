import pytest

from tidyscene.errors import InputError
from tidyscene.scene.taxonomy import load_overrides, normalise, rearrangement_type


def test_normalise():
    assert normalise("Coffee Table") == normalise("coffee-table") == "coffee_table"
    assert normalise("  Trash__Can ") == "trash_can"


@pytest.mark.parametrize("cat,want", [
    ("apple", "carriable"), ("action figure", "carriable"), ("table", "receptacle"),
    ("Bottom Cabinet", "receptacle"), ("basket", "receptacle"), ("door", "other"),
    ("window", "other"), ("mirror", "other"), ("picture", "other"), ("plant", "other"),
    ("chest_of_drawers", "receptacle"),
    # unknown categories: head noun, then any furniture word, else carriable
    ("marble side table", "receptacle"), ("bottom_cabinet_no_top", "receptacle"),
    ("reading lamp", "other"), ("zorblax", "carriable"), ("tablet", "carriable"),
])
def test_rules(cat, want):
    assert rearrangement_type(cat) == want


def test_overrides(tmp_path):
    f = tmp_path / "o.yaml"
    f.write_text("Plant: carriable\nzorblax: receptacle\n")
    ov = load_overrides(f)
    assert rearrangement_type("plant", ov) == "carriable"
    assert rearrangement_type("Zorblax", ov) == "receptacle"
    assert rearrangement_type("door", ov) == "other"


def test_bad_overrides(tmp_path):
    f = tmp_path / "o.yaml"
    f.write_text("plant: movable\n")
    with pytest.raises(InputError, match=r"\$\.plant"):
        load_overrides(f)
    f.write_text("- a\n- b\n")
    with pytest.raises(InputError, match="mapping"):
        load_overrides(f)
