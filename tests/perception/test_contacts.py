from __future__ import annotations

import pytest

from tidyscene.perception.contacts import settle
from tidyscene.scene.model import Box, SceneObject
from tidyscene.scene.relations import infer_relations


def obj(oid, bottom, top, xy=(0, 0), size=(1, 1)):
    return SceneObject(id=oid, category=oid, type="receptacle",
                       box=Box(center=(*xy, (bottom + top) / 2), extent=(*size, top - bottom)))


def on(objs):
    return {(r.source, r.target) for r in infer_relations(objs) if r.kind == "on"}


def test_noise_overlap_is_settled_and_contact_found():
    table = obj("table", 0.0, 0.7503)
    mug = obj("mug", 0.7498, 0.85, size=(0.1, 0.1))
    assert on([table, mug]) == set()  # the paper's rule: any interpenetration breaks contact
    out, n = settle([table, mug], tol=0.02)
    assert n == 1
    assert out[0].box.top == pytest.approx(out[1].box.bottom, abs=1e-9)
    assert on(out) == {("mug", "table")}


def test_deep_overlap_is_real_and_kept():
    shelf = obj("shelf", 0.0, 1.6, size=(0.8, 0.3))
    book = obj("book", 0.8, 1.05, size=(0.2, 0.2))
    out, n = settle([shelf, book], tol=0.02)
    assert n == 0 and out[0] is shelf and out[1] is book


def test_side_by_side_boxes_untouched():
    a = obj("a", 0.0, 0.5)
    b = obj("b", 0.49, 0.9, xy=(3, 0))
    assert settle([a, b], tol=0.02)[1] == 0
