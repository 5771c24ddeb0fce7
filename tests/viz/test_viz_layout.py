import math

import numpy as np
import viz_fixtures as fx
from matplotlib.path import Path as MplPath

from tidyscene.scene.model import Box, Relation, Room, SceneGraph, SceneObject
from tidyscene.viz import layout as L


def test_footprint_of_a_turned_box_swaps_its_sides():
    fp = L.footprint(Box(center=(1, 2, 0), extent=(4, 2, 1), yaw=math.pi / 2))
    assert np.allclose(fp.min(0), [0, 0]) and np.allclose(fp.max(0), [2, 4])


def test_room_region_contains_every_object_of_the_room():
    g = fx.housekeep_scene()
    view = L.build_view(g)
    assert set(view.regions) == {r.id for r in g.rooms}
    for p in view.placed.values():
        if p.obj.room is None:
            continue
        path = MplPath(view.regions[p.obj.room])
        pts = p.corners if p.corners is not None else np.array([p.xy])
        assert path.contains_points(pts, radius=1e-6).all() or path.contains_points(
            pts, radius=-1e-6).all(), p.obj.id


def test_object_without_box_sits_on_its_support_or_is_reported_missing():
    g = SceneGraph(
        rooms=[Room(id="k", category="kitchen")],
        objects=[
            SceneObject(id="t", category="table", room="k", type="receptacle",
                        box=Box(center=(3, 4, 0.4), extent=(1, 1, 0.8))),
            SceneObject(id="cup", category="cup", room="k", type="carriable"),
            SceneObject(id="ghost", category="cup", room="k", type="carriable"),
        ],
        relations=[Relation(kind="on", source="cup", target="t")],
    )
    view = L.build_view(g)
    assert view.placed["cup"].xy == (3, 4) and not view.placed["cup"].boxed
    assert view.missing == ["ghost"]


def test_labels_never_overlap_and_priority_wins():
    reqs = [L.LabelRequest(str(i), (0.1 * i, 0.0), 1.0, 0.3, priority=i) for i in range(20)]
    placed = L.place_labels(reqs)
    assert "19" in placed and np.allclose(placed["19"], (1.9, 0.0))
    boxes = [(x - 0.5, y - 0.15, x + 0.5, y + 0.15) for x, y in placed.values()]
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            assert not L._overlap(a, b)
    assert len(placed) < 20  # some had nowhere to go


def test_carriables_on_one_spot_are_fanned_out():
    g = SceneGraph(
        rooms=[Room(id="k", category="kitchen")],
        objects=[
            SceneObject(id="t", category="table", room="k", type="receptacle",
                        box=Box(center=(0, 0, 0.4), extent=(1, 1, 0.8))),
            *[SceneObject(id=f"c{i}", category="cup", room="k", type="carriable")
              for i in range(3)],
        ],
        relations=[Relation(kind="on", source=f"c{i}", target="t") for i in range(3)],
    )
    view = L.build_view(g)
    xy = np.array([view.placed[f"c{i}"].xy for i in range(3)])
    d = np.hypot(*(xy[:, None] - xy[None]).transpose(2, 0, 1))
    assert d[np.triu_indices(3, 1)].min() > 0.2
    assert np.allclose(xy.mean(0), (0, 0), atol=1e-9)
