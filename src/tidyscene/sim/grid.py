"""The floor as an occupancy grid, and shortest collision-free paths over it.

A cell is free when the robot's centre may stand there: every static box that reaches below
the top of the robot (furniture, doors, plants, the outer walls -- not pictures or windows high
on a wall above nothing) is grown by the robot's radius plus a clearance, and the cells whose
centres fall inside are blocked. Carriable objects are not obstacles: the robot's links do not
collide with them (see ``assets/robot.xml``).

Paths are exact shortest paths on the 8-connected graph of free cells, computed by SciPy's
compiled Dijkstra (the A* answer with a zero heuristic; routing needs distances from every stop
to all cells anyway, so one multi-source call gives both the cost matrix and the paths). A grid
path is then shortened by line of sight (a waypoint is dropped when the straight segment past it
stays on free cells), which is the path the base drives and whose length is reported.

SciPy is imported by the functions that build and search the graph, not with the module: the
modules that only measure a path (:func:`polyline_length`) do not pay for importing it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from scipy import sparse

#: Grid resolution (metres per cell).
RESOLUTION = 0.05


@dataclass(frozen=True)
class Obstacle:
    """A footprint rectangle that blocks the floor (centre, half sizes, yaw)."""

    center: tuple[float, float]
    half: tuple[float, float]
    yaw: float = 0.0


@dataclass
class Grid:
    """Free cells of the floor and the graph of moves between neighbours."""

    origin: np.ndarray  # (x, y) of cell (0, 0)'s centre
    res: float
    free: np.ndarray  # bool (ny, nx)
    graph: sparse.csr_matrix = field(repr=False)
    component: np.ndarray = field(repr=False)  # connected-component label per flat cell

    @property
    def shape(self) -> tuple[int, int]:
        return self.free.shape  # type: ignore[return-value]

    def flat(self, ij: tuple[int, int]) -> int:
        return ij[0] * self.shape[1] + ij[1]

    def cell(self, xy: np.ndarray | tuple[float, float]) -> tuple[int, int]:
        """The (row, col) holding point ``xy``, clipped to the grid."""
        c = np.rint((np.asarray(xy, float) - self.origin) / self.res).astype(int)
        return (int(np.clip(c[1], 0, self.shape[0] - 1)), int(np.clip(c[0], 0, self.shape[1] - 1)))

    def xy(self, flat: int | np.ndarray) -> np.ndarray:
        r, c = np.divmod(np.asarray(flat), self.shape[1])
        return np.stack([self.origin[0] + c * self.res, self.origin[1] + r * self.res], -1)

    def free_xy(self) -> tuple[np.ndarray, np.ndarray]:
        """Flat indices and centres of all free cells."""
        idx = np.flatnonzero(self.free.ravel())
        return idx, self.xy(idx)

    def is_free(self, xy: np.ndarray) -> np.ndarray:
        """Whether points (..., 2) fall on free cells (outside the grid counts as blocked)."""
        c = np.rint((np.asarray(xy, float) - self.origin) / self.res).astype(int)
        ny, nx = self.shape
        ok = (c[..., 0] >= 0) & (c[..., 0] < nx) & (c[..., 1] >= 0) & (c[..., 1] < ny)
        out = np.zeros(ok.shape, bool)
        out[ok] = self.free[c[..., 1][ok], c[..., 0][ok]]
        return out

    def distances(self, sources: list[int]) -> tuple[np.ndarray, np.ndarray]:
        """Path lengths (k, cells) and predecessors from each source cell."""
        from scipy.sparse.csgraph import dijkstra

        dist, pred = dijkstra(self.graph, directed=False, indices=sources,
                              return_predecessors=True)
        return np.atleast_2d(dist), np.atleast_2d(pred)

    def path(self, pred_row: np.ndarray, source: int, target: int) -> np.ndarray | None:
        """The grid path source -> target as points (n, 2), from a predecessor row."""
        if source == target:
            return self.xy(np.array([source]))
        cells = [target]
        while cells[-1] != source:
            p = int(pred_row[cells[-1]])
            if p < 0:
                return None
            cells.append(p)
        return self.xy(np.array(cells[::-1]))

    def visible(self, a: np.ndarray, b: np.ndarray) -> bool:
        n = max(2, int(np.ceil(np.linalg.norm(b - a) / (self.res / 2))) + 1)
        pts = a + np.linspace(0, 1, n)[:, None] * (b - a)
        return bool(self.is_free(pts).all())

    def shorten(self, pts: np.ndarray) -> np.ndarray:
        """Drop waypoints the base can skip in a straight line over free cells."""
        if len(pts) <= 2:
            return pts
        out = [pts[0]]
        i = 0
        while i < len(pts) - 1:
            j = len(pts) - 1
            while j > i + 1 and not self.visible(pts[i], pts[j]):
                j -= 1
            out.append(pts[j])
            i = j
        return np.array(out)


def polyline_length(pts: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()) if len(pts) > 1 else 0.0


def build_grid(
    obstacles: list[Obstacle],
    bounds: tuple[float, float, float, float],
    inflate: float,
    res: float = RESOLUTION,
) -> Grid:
    """Rasterise ``obstacles`` grown by ``inflate`` inside ``bounds`` (x0, y0, x1, y1).

    Cells within ``inflate`` of the bounds are blocked too: the bounds are the outer walls.
    """
    x0, y0, x1, y1 = bounds
    nx = int(np.ceil((x1 - x0) / res)) + 1
    ny = int(np.ceil((y1 - y0) / res)) + 1
    xs = x0 + np.arange(nx) * res
    ys = y0 + np.arange(ny) * res
    gx, gy = np.meshgrid(xs, ys)
    free = (gx >= x0 + inflate) & (gx <= x1 - inflate) & (gy >= y0 + inflate) & (gy <= y1 - inflate)
    for ob in obstacles:
        c, s = np.cos(ob.yaw), np.sin(ob.yaw)
        dx, dy = gx - ob.center[0], gy - ob.center[1]
        u = np.abs(c * dx + s * dy) - ob.half[0]
        v = np.abs(-s * dx + c * dy) - ob.half[1]
        d = np.hypot(np.maximum(u, 0), np.maximum(v, 0))
        free &= d > inflate
    from scipy.sparse.csgraph import connected_components

    graph = _grid_graph(free, res)
    _, labels = connected_components(graph, directed=False)
    return Grid(np.array([x0, y0]), res, free, graph, labels)


def _grid_graph(free: np.ndarray, res: float) -> sparse.csr_matrix:
    """8-connected graph of free cells; a diagonal needs both side cells free (no corner cuts)."""
    from scipy import sparse

    ny, nx = free.shape
    idx = np.arange(ny * nx).reshape(ny, nx)
    rows, cols, w = [], [], []
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        a = free[max(0, -dr):ny - max(0, dr), max(0, -dc):nx - max(0, dc)]
        r0, c0 = max(0, -dr), max(0, -dc)
        sub = (slice(r0, r0 + a.shape[0]), slice(c0, c0 + a.shape[1]))
        sub2 = (slice(r0 + dr, r0 + dr + a.shape[0]), slice(c0 + dc, c0 + dc + a.shape[1]))
        ok = free[sub] & free[sub2]
        if dr and dc:  # diagonal: the two orthogonal neighbours must be free as well
            ok &= free[(sub[0], sub2[1])] & free[(sub2[0], sub[1])]
        rows.append(idx[sub][ok])
        cols.append(idx[sub2][ok])
        w.append(np.full(int(ok.sum()), res * (np.sqrt(2) if dr and dc else 1.0)))
    r, c, ww = np.concatenate(rows), np.concatenate(cols), np.concatenate(w)
    return sparse.csr_matrix((ww, (r, c)), shape=(ny * nx, ny * nx))
