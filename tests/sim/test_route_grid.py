"""Order of moves (OR-Tools) and paths over the occupancy grid."""

from __future__ import annotations

import itertools

import numpy as np

from tidyscene.sim.grid import Obstacle, build_grid, polyline_length
from tidyscene.sim.route import solve_order


def _length(order, start, cost):
    return start[order[0]] + sum(cost[a, b] for a, b in zip(order, order[1:], strict=False))


def test_order_matches_brute_force_on_asymmetric_instances():
    rng = np.random.default_rng(3)
    for _ in range(3):
        n = 6
        start = rng.uniform(1, 10, n)
        cost = rng.uniform(1, 10, (n, n))
        got = solve_order(start, cost)
        assert sorted(got) == list(range(n))
        best = min(_length(list(p), start, cost) for p in itertools.permutations(range(n)))
        assert _length(got, start, cost) <= best + 1e-3


def test_order_of_zero_and_one_move():
    assert solve_order(np.zeros(0), np.zeros((0, 0))) == []
    assert solve_order(np.ones(1), np.zeros((1, 1))) == [0]


def test_path_goes_around_a_wall_and_is_shortened():
    # a wall across the middle of a 4 x 4 m room, with a gap at the top
    wall = Obstacle(center=(2.0, 1.5), half=(0.05, 1.5))
    g = build_grid([wall], (0.0, 0.0, 4.0, 4.0), inflate=0.3)
    a, b = g.flat(g.cell((1.0, 1.0))), g.flat(g.cell((3.0, 1.0)))
    dist, pred = g.distances([a])
    pts = g.path(pred[0], a, b)
    assert pts is not None
    assert g.is_free(pts).all()
    # it must climb over the wall's end (y > 3.0 + inflation) and back
    assert pts[:, 1].max() > 3.3
    short = g.shorten(pts)
    assert len(short) < len(pts) and g.is_free(short).all()
    assert polyline_length(short) <= polyline_length(pts) + 1e-9
    assert abs(dist[0, b] - polyline_length(pts)) < 1e-6
    # a cell enclosed by the wall and the border is not reachable from the other side
    closed = build_grid([Obstacle((2.0, 2.0), (0.05, 2.5))], (0.0, 0.0, 4.0, 4.0), 0.3)
    d2, _ = closed.distances([closed.flat(closed.cell((1.0, 1.0)))])
    assert not np.isfinite(d2[0, closed.flat(closed.cell((3.0, 1.0)))])
