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

import numpy as np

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
