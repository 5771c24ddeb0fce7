"""Room labels and key frames from a visible-pixel matrix, with known answers."""

import numpy as np
import pytest

from tidyscene.scene.keyframes import area_keyframes, keyframes, neighbours_from_graph, room_labels
from tidyscene.scene.model import Relation, SceneGraph, SceneObject

# objects: 0 mug, 1 table, 2 chair, 3 ghost (never seen); frames 0..3
V = np.array([
    [500, 300, 0, 150],
    [100, 2000, 50, 900],
    [0, 10, 3000, 800],
    [0, 0, 0, 0],
])
ROOMS = ["kitchen_0", "kitchen_0", "dining_0", "dining_0"]


def test_room_labels():
    assert room_labels(V, ROOMS) == ["kitchen_0", "kitchen_0", "dining_0", None]


def test_max_self():
    assert keyframes(V, strategy="max_self").tolist() == [0, 1, 2, -1]


def test_context_prefers_frame_with_neighbours():
    nb = [[1, 2], [0], [], []]
    # mug: frame0 500+100+0=600, frame1 300+2000+10=2310, frame3 150+900+800=1850 -> 1
    # table: frame1 2000+300 -> 1 ; chair alone -> 2 ; ghost -> -1
    assert keyframes(V, nb, "context").tolist() == [1, 1, 2, -1]


def test_context_never_picks_frame_without_the_object():
    v = np.array([[10, 0], [0, 10_000]])
    assert keyframes(v, [[1], [0]], "context").tolist() == [0, 1]


def test_random_respects_min_pixels_and_seed():
    a = keyframes(V, strategy="random", seed=3)
    assert a.tolist() == keyframes(V, strategy="random", seed=3).tolist()
    for o, f in enumerate(a.tolist()):
        if o == 3:
            assert f == -1
        else:
            assert V[o, f] >= 100
    # mug: only frames 0, 1, 3 have >= 100 px; over many seeds all three appear, never 2
    picks = {int(keyframes(V, strategy="random", seed=s)[0]) for s in range(60)}
    assert picks == {0, 1, 3}


def test_random_falls_back_to_any_visible_frame():
    v = np.array([[0, 5, 0]])
    assert keyframes(v, strategy="random").tolist() == [1]


def test_centering():
    off = np.array([[0.4, 0.1, 0.0, 0.3], [0.2, 0.3, 0.0, 0.1],
                    [0.5, 0.5, 0.2, 0.1], [0, 0, 0, 0]])
    # mug frame 2 has offset 0 but the mug is invisible there -> frame 1
    assert keyframes(V, strategy="centering", offsets=off).tolist() == [1, 2, 3, -1]


def test_area_keyframes():
    assert area_keyframes(V, [[0, 1], [2], [3], []]).tolist() == [1, 2, -1, -1]


def test_bad_arguments():
    with pytest.raises(ValueError):
        keyframes(V, strategy="context")
    with pytest.raises(ValueError):
        keyframes(V, strategy="centering")
    with pytest.raises(ValueError):
        keyframes(V, strategy="best")
    with pytest.raises(ValueError):
        room_labels(V, ROOMS[:2])
    with pytest.raises(ValueError):
        keyframes(-V, strategy="max_self")


def test_neighbours_from_graph():
    objs = [SceneObject(id=i, category="x", type="carriable") for i in "abc"]
    g = SceneGraph(objects=objs, relations=[Relation(kind="on", source="a", target="b"),
                                            Relation(kind="semantic", source="c", target="a",
                                                     text="t")])
    assert neighbours_from_graph(g, ["a", "b", "c"]) == [[1], [0], []]
