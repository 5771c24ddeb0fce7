"""Relations from boxes on hand-built scenes with known answers."""

import math

import numpy as np

from tidyscene.scene.model import Box, SceneObject
from tidyscene.scene.relations import (
    BoxArrays,
    box_distance,
    distance_matrix,
    footprint_intersection,
    infer_relations,
)


def obj(oid, center, extent, yaw=0.0, typ="receptacle"):
    return SceneObject(id=oid, category=oid, type=typ,
                       box=Box(center=center, extent=extent, yaw=yaw))


def rels(objects, **kw):
    return {(r.kind, r.source, r.target) for r in infer_relations(objects, **kw)}


TABLE = obj("table", (0, 0, 0.375), (1.2, 0.8, 0.75))


def test_mug_on_table_both_halves():
    mug = obj("mug", (0.3, 0.1, 0.80), (0.1, 0.1, 0.1), typ="carriable")  # bottom 0.75
    r = rels([TABLE, mug])
    assert ("on", "mug", "table") in r and ("support", "table", "mug") in r
    assert ("near", "mug", "table") not in r  # already linked by support
    assert ("on", "table", "mug") not in r


def test_small_gap_on_but_large_gap_not():
    hover = obj("a", (0, 0, 0.75 + 0.15 + 0.05), (0.1, 0.1, 0.1))  # gap 0.15 m
    high = obj("b", (0.3, 0, 0.75 + 0.25 + 0.05), (0.1, 0.1, 0.1))  # gap 0.25 m
    r = rels([TABLE, hover, high])
    assert ("on", "a", "table") in r
    assert ("on", "b", "table") not in r
    assert ("near", "b", "table") in r and ("near", "table", "b") in r


def test_interpenetrating_is_not_on():
    sunk = obj("a", (0, 0, 0.76), (0.1, 0.1, 0.1))  # bottom 0.71 < top 0.75: 3D IoU > 0
    assert ("on", "a", "table") not in rels([TABLE, sunk])


def test_overhanging_footprint_not_on():
    # 50% of the box hangs over the table edge: overlap / smaller footprint = 0.5
    edge = obj("a", (0.6, 0, 0.80), (0.2, 0.2, 0.1))
    r = rels([TABLE, edge])
    assert ("on", "a", "table") not in r
    assert ("near", "a", "table") in r


def test_stacked_books_point_at_what_they_touch():
    b1 = obj("b1", (0, 0, 0.765), (0.2, 0.3, 0.03))
    b2 = obj("b2", (0.01, 0, 0.795), (0.2, 0.3, 0.03), yaw=0.1)
    b3 = obj("b3", (0, 0.01, 0.825), (0.2, 0.3, 0.03))
    r = rels([TABLE, b1, b2, b3])
    on = {(s, t) for k, s, t in r if k == "on"}
    assert on == {("b1", "table"), ("b2", "b1"), ("b3", "b2")}


def test_nested_containment_innermost():
    cab = obj("cab", (3, 0, 0.5), (0.6, 0.6, 1.0))
    drawer = obj("drawer", (3, 0, 0.5), (0.5, 0.5, 0.3))
    cup = obj("cup", (3, 0, 0.5), (0.1, 0.1, 0.1))
    r = rels([cab, drawer, cup])
    on = {(s, t) for k, s, t in r if k == "on"}
    assert on == {("drawer", "cab"), ("cup", "drawer")}
    assert ("support", "cab", "drawer") in r and ("support", "drawer", "cup") in r


def test_half_inside_is_not_contained():
    basket = obj("basket", (0, 0, 0.2), (0.4, 0.4, 0.4))
    stick = obj("stick", (0, 0, 0.4), (0.05, 0.05, 0.4))  # z 0.2..0.6: half inside
    assert not any(k in ("on", "support") for k, _, _ in rels([basket, stick]))


def test_equal_boxes_do_not_hold_each_other():
    a = obj("a", (0, 0, 0.5), (1, 1, 1))
    b = obj("b", (0, 0, 0.5), (1, 1, 1))
    r = rels([a, b])
    assert not any(k in ("on", "support") for k, _, _ in r)
    assert ("near", "a", "b") in r


def test_touching_side_by_side_is_near_not_on():
    a = obj("a", (0, 0, 0.5), (1, 1, 1))
    b = obj("b", (1, 0, 0.5), (1, 1, 1))  # faces touch at x = 0.5
    r = rels([a, b])
    assert r == {("near", "a", "b"), ("near", "b", "a")}


def test_touching_on_top_exactly():
    a = obj("a", (0, 0, 0.5), (1, 1, 1))
    b = obj("b", (0, 0, 1.25), (0.5, 0.5, 0.5))  # bottom 1.0 == top 1.0
    assert ("on", "b", "a") in rels([a, b])


def test_far_apart_nothing_and_threshold_configurable():
    a = obj("a", (0, 0, 0.5), (1, 1, 1))
    b = obj("b", (3, 0, 0.5), (1, 1, 1))  # 2 m gap
    assert rels([a, b]) == set()
    assert rels([a, b], near_threshold=2.5) == {("near", "a", "b"), ("near", "b", "a")}


def test_rotated_mug_on_rotated_tray():
    tray = obj("tray", (0, 0, 0.05), (0.6, 0.4, 0.1), yaw=math.pi / 3)
    mug = obj("mug", (0.05, 0.05, 0.15), (0.08, 0.08, 0.1), yaw=0.4)
    assert ("on", "mug", "tray") in rels([tray, mug])


def test_footprint_intersection_exact():
    objs = [obj("a", (0, 0, 0), (1, 1, 1)), obj("b", (0, 0, 0), (1, 1, 1), yaw=math.pi / 4),
            obj("c", (0.5, 0, 0), (1, 1, 1)), obj("d", (5, 5, 0), (1, 1, 1))]
    b = BoxArrays.from_objects(objs)
    got = footprint_intersection(b, np.array([0, 0, 0, 1]), np.array([1, 2, 3, 3]))
    np.testing.assert_allclose(got, [2 * (math.sqrt(2) - 1), 0.5, 0.0, 0.0], atol=1e-12)


def test_box_distance_exact():
    objs = [obj("a", (0, 0, 0.5), (1, 1, 1)), obj("b", (2, 2, 0.5), (1, 1, 1)),
            obj("c", (0, 0, 3.0), (1, 1, 1)), obj("d", (0.2, 0.2, 0.5), (0.2, 0.2, 0.2))]
    b = BoxArrays.from_objects(objs)
    d = box_distance(b, np.array([0, 0, 0]), np.array([1, 2, 3]))
    np.testing.assert_allclose(d, [math.hypot(1, 1), 1.5, 0.0], atol=1e-12)
    m = distance_matrix(b)
    assert m.shape == (4, 4) and np.allclose(m, m.T) and np.all(np.diag(m) == 0)


def test_objects_without_box_are_skipped():
    loose = SceneObject(id="x", category="thing", type="carriable")
    assert rels([TABLE, loose]) == set()


def test_deterministic_order():
    objs = [TABLE, obj("mug", (0.3, 0.1, 0.80), (0.1, 0.1, 0.1)),
            obj("chair", (0, 1.0, 0.45), (0.5, 0.5, 0.9))]
    first = [r.model_dump() for r in infer_relations(objs)]
    assert first == [r.model_dump() for r in infer_relations(objs)]


def test_broad_phase_misses_nothing():
    """k-d tree candidates + exact distances == exact distances over all pairs."""
    from tidyscene.scene.relations import near_pairs

    rng = np.random.default_rng(1)
    objs = [obj(f"o{k}", tuple(rng.uniform([0, 0, 0], [6, 6, 2])),
                tuple(rng.uniform(0.05, [3.0, 0.5, 1.0])), yaw=float(rng.uniform(0, 3)))
            for k in range(150)]
    b = BoxArrays.from_objects(objs)
    full = distance_matrix(b)
    for thr in (0.3, 1.0):
        i, j = near_pairs(b, thr)
        got = set(zip(i.tolist(), j.tolist(), strict=True))
        want = {(a, c) for a in range(150) for c in range(a + 1, 150) if full[a, c] < thr}
        assert got == want


def test_broad_phase_all_pairs_equals_kd_tree(monkeypatch):
    """The all-pairs broad phase of small houses lets through exactly the pairs the k-d tree
    of large ones does, in the same order, so relations do not depend on a house's size."""
    from tidyscene.scene import relations

    rng = np.random.default_rng(3)
    n = 300
    b = BoxArrays([f"o{k}" for k in range(n)], rng.uniform(0, 12, (n, 3)),
                  rng.uniform(0.05, 1.5, (n, 3)), rng.uniform(0, math.pi, n))
    for reach in (0.0, 0.3):
        dense = relations._candidates(b, reach)
        monkeypatch.setattr(relations, "DENSE_MAX", 0)
        tree = relations._candidates(b, reach)
        monkeypatch.undo()
        assert len(dense[0]) > n
        np.testing.assert_array_equal(dense[0], tree[0])
        np.testing.assert_array_equal(dense[1], tree[1])
    monkeypatch.setattr(relations, "DENSE_MAX", 0)
    with_tree = (relations.near_pairs(b, 0.3), relations.support_pairs(b))
    monkeypatch.undo()
    near = relations.near_pairs(b, 0.3)
    np.testing.assert_array_equal(near[0], with_tree[0][0])
    np.testing.assert_array_equal(near[1], with_tree[0][1])
    assert relations.support_pairs(b) == with_tree[1]
