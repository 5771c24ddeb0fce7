"""SceneGraph.deep_copy: what model_copy(deep=True) gives, nothing shared that can change."""

from pathlib import Path

from tidyscene.scene.io import load_scene
from tidyscene.scene.model import Affordance

DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"


def test_deep_copy_equals_pydantic_deep_copy_and_shares_nothing_mutable():
    g = load_scene(DEMO)
    g.objects[0].attributes = {"tags": ["a", {"b": 1}], "n": 2}
    g.objects[1].affordance = Affordance(geometry="A shelf.")
    g.meta = {"aeg": {"lazy": ["x"]}}
    c = g.deep_copy()
    assert c == g.model_copy(deep=True)
    assert c.model_dump() == g.model_dump()
    assert [o.model_fields_set for o in c.objects] == [o.model_fields_set for o in g.objects]
    # every mutable part is a new object
    assert c.objects is not g.objects and c.objects[0] is not g.objects[0]
    assert c.objects[0].box is not g.objects[0].box
    assert c.objects[0].attributes["tags"][1] is not g.objects[0].attributes["tags"][1]
    assert c.objects[1].affordance is not g.objects[1].affordance
    assert c.meta["aeg"]["lazy"] is not g.meta["aeg"]["lazy"]
    assert c.relations[0] is not g.relations[0] and c.preferences is not g.preferences
    c.objects[1].affordance.geometry = "changed"
    c.objects[0].model_fields_set.add("keyframe")
    assert g.objects[1].affordance.geometry == "A shelf."
    assert "keyframe" not in g.objects[0].model_fields_set
