"""What cannot be a house: on cycles, two supports, things on carriables, millimetres."""

import json
from pathlib import Path

from tidyscene.scene.io import scene_from_data
from tidyscene.scene.plausible import plausibility_problems

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"


def _g(mutate=None):
    d = json.loads(EXAMPLE.read_text(encoding="utf-8"))
    if mutate:
        mutate(d)
    return scene_from_data(d)


def _ids(d, kind):
    return [o["id"] for o in d["objects"] if o["type"] == kind]


def test_the_shipped_example_is_plausible():
    assert plausibility_problems(_g()) == []


def test_a_longer_cycle_is_named_once():
    def m(d):
        a, b, c = _ids(d, "receptacle")[:3]
        d["relations"] = [r for r in d["relations"] if r["source"] not in (a, b, c)
                          and r["target"] not in (a, b, c)]
        d["relations"] += [{"kind": "on", "source": a, "target": b},
                           {"kind": "on", "source": b, "target": c},
                           {"kind": "on", "source": c, "target": a}]

    found = [p.problem for p in plausibility_problems(_g(m))]
    assert len(found) == 1 and "circle" in found[0]


def test_one_far_object_is_named_with_the_unit_hint():
    def m(d):
        d["objects"][3]["box"]["center"] = [3000.0, 1000.0, 1.0]

    [p] = plausibility_problems(_g(m))
    assert p.path == "$.objects[3].box.center" and "millimetres" in p.problem
