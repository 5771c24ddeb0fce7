"""The order of the moves that minimises driving: an open travelling-salesman path.

Each move is one stop made of two base poses, pick then place; the drive between them is the
same whatever the order, so only the legs *between* moves (the place pose of one to the pick
pose of the next, and the start to the first pick) depend on the order. That is an asymmetric
open TSP starting at the robot's start, solved with OR-Tools' routing solver: cheapest-arc
first solution, then guided local search within a small time budget (optimal on the
brute-force checks in the tests). The caller keeps the plan's order if the solver's is not
shorter, so the result is never worse than the baseline.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from tidyscene.sim.grid import Grid, polyline_length

#: Milliseconds the local search may spend improving the first solution: a base plus a little
#: per move (plans have a handful to a few dozen moves).
TIME_BASE_MS, TIME_PER_MOVE_MS = 200, 40


def solve_order(start_cost: np.ndarray, cost: np.ndarray) -> list[int]:
    """Indices of the moves in the order that minimises ``start_cost`` + the between-move legs.

    ``cost[i, j]`` is the drive from move i's place pose to move j's pick pose (metres, finite).
    """
    n = len(start_cost)
    if n <= 1:
        return list(range(n))
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    scale = 1000.0  # millimetres: the solver wants integers
    arc = np.zeros((n + 1, n + 1), dtype=np.int64)
    arc[0, 1:] = np.rint(np.asarray(start_cost) * scale)
    arc[1:, 1:] = np.rint(np.asarray(cost) * scale)
    arc[1:, 0] = 0  # open path: ending anywhere is free
    manager = pywrapcp.RoutingIndexManager(n + 1, 1, 0)
    routing = pywrapcp.RoutingModel(manager)
    table = arc.tolist()

    def transit(i: int, j: int) -> int:
        return table[manager.IndexToNode(i)][manager.IndexToNode(j)]

    routing.SetArcCostEvaluatorOfAllVehicles(routing.RegisterTransitCallback(transit))
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PATH_CHEAPEST_ARC
    params.local_search_metaheuristic = (
        routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH)
    params.time_limit.FromMilliseconds(TIME_BASE_MS + TIME_PER_MOVE_MS * n)
    sol = routing.SolveWithParameters(params)
    if sol is None:
        return list(range(n))
    order = []
    idx = routing.Start(0)
    while not routing.IsEnd(idx):
        node = manager.IndexToNode(idx)
        if node:
            order.append(node - 1)
        idx = sol.Value(routing.NextVar(idx))
    return order


class Legs:
    """The base's drives between stops over the occupancy grid.

    ``stops``: (pick cell, place cell) of every move, in rows 0..n-1; the shortest paths are
    computed once from the start and from every pick and place pose, and each leg is shortened
    to straight runs where the grid is free (:meth:`Grid.shorten`). ``start_cost[i]``,
    ``within[i]`` and ``cost[i, j]`` are grid distances: start to stop i's pick, stop i's pick
    to its place, stop i's place to stop j's pick.
    """

    def __init__(self, grid: Grid, start_cell: int, stops: Sequence[tuple[int, int]]):
        self.grid, self.stops = grid, list(stops)
        n = self.n = len(self.stops)
        picks = [a for a, _ in self.stops]
        self.sources = [start_cell] + picks + [b for _, b in self.stops]
        dist, self.pred = grid.distances(self.sources)
        self.start_cost = np.array([dist[0, a] for a in picks]).reshape(n)
        self.within = np.array([dist[1 + i, b] for i, (_, b) in enumerate(self.stops)]).reshape(n)
        self.cost = np.array([[dist[1 + n + i, a] for a in picks] for i in range(n)]).reshape(n, n)

    def reachable(self) -> np.ndarray:
        """Per stop: can the base drive from the start to its pick and on to its place?"""
        return np.isfinite(self.start_cost) & np.isfinite(self.within)

    def _path(self, row: int, cell: int) -> np.ndarray:
        pts = self.grid.path(self.pred[row], self.sources[row], cell)
        return self.grid.shorten(pts) if pts is not None else np.zeros((0, 2))

    def from_start(self, cell: int) -> np.ndarray:
        return self._path(0, cell)

    def from_pick(self, i: int, cell: int) -> np.ndarray:
        return self._path(1 + i, cell)

    def from_place(self, i: int, cell: int) -> np.ndarray:
        return self._path(1 + self.n + i, cell)

    def to_pick(self, after: int | None, i: int) -> np.ndarray:
        """The drive to stop ``i``'s pick pose from the start (``after`` None) or from stop
        ``after``'s place pose."""
        cell = self.stops[i][0]
        return self.from_start(cell) if after is None else self.from_place(after, cell)

    def driven(self, order: Sequence[int]) -> float:
        """Length of the shortened paths the base drives for the stops in ``order``."""
        total, prev = 0.0, None
        for i in order:
            total += polyline_length(self.to_pick(prev, i))
            total += polyline_length(self.from_pick(i, self.stops[i][1]))
            prev = i
        return total

    def order(self, rows: Sequence[int], optimise: bool) -> tuple[list[int], float, float]:
        """The order to do the stops ``rows`` in: the solver's (``optimise``) unless its
        shortened paths come out longer than the given order's. Returns (the rows in order,
        its driving, the given order's driving)."""
        rows = list(rows)
        baseline = list(range(len(rows)))
        idx = np.asarray(rows, dtype=int)
        picked = (solve_order(self.start_cost[idx], self.cost[np.ix_(idx, idx)])
                  if optimise else baseline)
        travel = self.driven([rows[i] for i in picked])
        base_travel = self.driven(rows)
        if travel > base_travel:  # the grid-distance optimum lost to the shortened paths
            picked, travel = baseline, base_travel
        return [rows[i] for i in picked], travel, base_travel
