"""Top-down geometry shared by the PNG floor plan and the HTML report's SVG.

Both pictures must agree on where things are, so the projection, the room regions and the
label placement live here, free of any drawing library.

Room regions: Housekeep (and most scene graphs built from detections) give rooms no outline,
only a label on each object. A room's region is therefore *derived*: the convex hull of the
footprints of the room's objects, each footprint grown by ``pad`` metres so a room with one
wall-mounted picture still gets an area. Convex hulls of non-convex rooms (an L-shaped hall)
can overlap their neighbours; the pictures draw regions translucent for that reason. Objects
without a room (Housekeep's doors and windows) belong to no region.

Objects without a box are drawn at the centre of what they rest on (their ``on`` target), if
that has a box; otherwise they are left out of the picture (and counted as such). Carriables
sharing one spot are fanned out on a 16 cm circle so each stays visible and clickable.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tidyscene.aeg.results import Move, Plan
from tidyscene.scene.model import Box, SceneGraph, SceneObject
from tidyscene.scene.text import in_words, room_words

#: Okabe & Ito (2008) colour-blind-safe palette.
OKABE_ITO = {
    "orange": "#E69F00",
    "sky_blue": "#56B4E9",
    "bluish_green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "reddish_purple": "#CC79A7",
    "black": "#000000",
}
MISPLACED = "#D7261E"  # a plain red: "misplaced" must read as red; shape and size also differ
CARRIABLE = OKABE_ITO["blue"]
TARGET = OKABE_ITO["bluish_green"]
RECEPTACLE_FILL = "#D9D9D9"
RECEPTACLE_EDGE = "#555555"
OTHER_EDGE = "#9A9A9A"
#: Light tints for room regions (Okabe-Ito hues mixed with white), cycled.
ROOM_TINTS = ["#F9E3B3", "#CDE8F8", "#B3E2D5", "#FAF6C2", "#B3D4E8", "#F2CFB3", "#EFD7E5",
              "#E0E0E0"]


def footprint(box: Box, pad: float = 0.0) -> np.ndarray:
    """The 4 floor-plane corners (x, y) of an oriented box, counter-clockwise; ``pad``: of
    the box grown by that much on every side."""
    cx, cy, _ = box.center
    hx, hy = (box.extent[0] + 2 * pad) / 2, (box.extent[1] + 2 * pad) / 2  # pad 0: exact
    c, s = np.cos(box.yaw), np.sin(box.yaw)
    local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    rot = np.array([[c, -s], [s, c]])
    return local @ rot.T + np.array([cx, cy])


def _hull(points: np.ndarray) -> np.ndarray:
    """Convex hull (Andrew's monotone chain), counter-clockwise, no repeated end point."""
    pts = sorted({(float(x), float(y)) for x, y in points})
    if len(pts) <= 2:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[tuple[float, float]] = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list[tuple[float, float]] = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def polygon_centroid(poly: np.ndarray) -> tuple[float, float]:
    x, y = poly[:, 0], poly[:, 1]
    a = x * np.roll(y, -1) - np.roll(x, -1) * y
    area = a.sum() / 2
    if abs(area) < 1e-12:
        return float(x.mean()), float(y.mean())
    return float(((x + np.roll(x, -1)) * a).sum() / (6 * area)), float(
        ((y + np.roll(y, -1)) * a).sum() / (6 * area)
    )


@dataclass
class Placed:
    """One object as the pictures see it."""

    obj: SceneObject
    xy: tuple[float, float]
    corners: np.ndarray | None  # footprint when the object has its own box
    boxed: bool  # False: drawn at its support's centre


@dataclass
class View:
    """Everything a picture needs, computed once from a scene graph or a plan."""

    graph: SceneGraph
    placed: dict[str, Placed]
    regions: dict[str, np.ndarray]  # room id -> hull polygon
    missing: list[str]  # objects that could not be placed
    judgements: dict[str, object] = field(default_factory=dict)  # object id -> Misplacement
    moves: dict[str, Move] = field(default_factory=dict)  # object id -> Move
    plan: Plan | None = None

    def bounds(self, margin: float = 0.5) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of everything drawn."""
        pts = [p.corners for p in self.placed.values() if p.corners is not None]
        pts += [np.array([p.xy]) for p in self.placed.values()]
        pts += list(self.regions.values())
        if not pts:
            return (-1.0, -1.0, 1.0, 1.0)
        allp = np.vstack(pts)
        lo, hi = allp.min(0) - margin, allp.max(0) + margin
        return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])

    def is_misplaced(self, oid: str) -> bool:
        j = self.judgements.get(oid)
        return bool(getattr(j, "misplaced", False)) or oid in self.moves

    def targets(self) -> set[str]:
        return {m.to for m in self.moves.values()}


def room_regions(
    g: SceneGraph, placed: dict[str, Placed], pad: float = 0.35
) -> dict[str, np.ndarray]:
    """Each room's region: the hull of its objects' footprints grown by ``pad`` metres."""
    corners: dict[str, list[np.ndarray]] = {}
    for p in placed.values():
        if p.obj.room is None:
            continue
        if p.corners is not None:  # (a grown copy of each box cost a model copy)
            corners.setdefault(p.obj.room, []).append(footprint(p.obj.box, pad))
        else:
            x, y = p.xy
            sq = np.array([[x - pad, y - pad], [x + pad, y - pad], [x + pad, y + pad],
                           [x - pad, y + pad]])
            corners.setdefault(p.obj.room, []).append(sq)
    out: dict[str, np.ndarray] = {}
    for room in g.rooms:  # file order keeps colours stable
        if room.id in corners:
            hull = _hull(np.vstack(corners[room.id]))
            if len(hull) >= 3:
                out[room.id] = hull
    return out


def build_view(source: SceneGraph | Plan) -> View:
    """Project a scene graph (or a plan's AEG) to the floor and gather the plan's verdicts."""
    plan = source if isinstance(source, Plan) else None
    g = plan.aeg if plan is not None else source
    index = g.index()
    placed: dict[str, Placed] = {}
    for o in g.objects:
        if o.box is not None:
            placed[o.id] = Placed(o, (o.box.center[0], o.box.center[1]), footprint(o.box), True)
    missing: list[str] = []
    support: dict[str, str] = {}
    for r in g.relations:  # g.support_of per object would scan every relation each time
        if r.kind == "on":
            support.setdefault(r.source, r.target)
    for o in g.objects:
        if o.box is not None:
            continue
        sup = support.get(o.id)
        if sup is not None and sup in index and index[sup].box is not None:
            b = index[sup].box
            placed[o.id] = Placed(o, (b.center[0], b.center[1]), None, False)
        else:
            missing.append(o.id)
    _spread_stacked(placed)
    view = View(g, placed, room_regions(g, placed), missing, plan=plan)
    if plan is not None:
        view.judgements = {j.object: j for j in plan.judgements}
        view.moves = {m.object: m for m in plan.moves}
    return view


def _spread_stacked(placed: dict[str, Placed], near: float = 0.1, radius: float = 0.16) -> None:
    """Carriables at (nearly) one point are fanned out on a small circle, display only.

    Two objects on one shelf often share a position (always so when drawn at their support's
    centre); stacked markers would hide one and make it unclickable in the report.
    """
    groups: list[list[Placed]] = []
    # groups by the grid cell of their first member: a point can only join a group whose
    # first member is in its own or a neighbouring cell (linear, where scanning every group
    # for every carriable was quadratic); the earliest such group wins, as in a full scan
    cells: dict[tuple[int, int], list[int]] = {}
    for p in placed.values():
        if p.obj.type != "carriable":
            continue
        cx, cy = int(np.floor(p.xy[0] / near)), int(np.floor(p.xy[1] / near))
        near_groups = sorted(g for i in (-1, 0, 1) for j in (-1, 0, 1)
                             for g in cells.get((cx + i, cy + j), ()))
        for gi in near_groups:
            first = groups[gi][0]
            if np.hypot(first.xy[0] - p.xy[0], first.xy[1] - p.xy[1]) < near:
                groups[gi].append(p)
                break
        else:
            cells.setdefault((cx, cy), []).append(len(groups))
            groups.append([p])
    for grp in groups:
        if len(grp) < 2:
            continue
        cx = float(np.mean([p.xy[0] for p in grp]))
        cy = float(np.mean([p.xy[1] for p in grp]))
        for k, p in enumerate(grp):
            a = np.pi / 2 + 2 * np.pi * k / len(grp)
            p.xy = (cx + radius * float(np.cos(a)), cy + radius * float(np.sin(a)))


@dataclass
class LabelRequest:
    """A label to place: anchor point, size (same units as the anchor), higher priority first."""

    key: str
    anchor: tuple[float, float]
    width: float
    height: float
    priority: float = 0.0


def place_labels(
    requests: list[LabelRequest],
    offsets: tuple[tuple[float, float], ...] = ((0, 0), (0, 1.1), (0, -1.1), (1.1, 0), (-1.1, 0)),
    blocked: list[tuple[float, float, float, float]] | None = None,
) -> dict[str, tuple[float, float]]:
    """Greedy placement: each label (by priority) takes the first offset not overlapping others.

    Offsets are in label heights (dy) and half-widths (dx). Labels that fit nowhere are
    dropped rather than drawn on top of each other: a floor plan with 80 overlapping words
    is unreadable, and the object is still drawn (and named in the report's detail panel).
    Returns key -> label centre.
    """
    reqs = sorted(requests, key=lambda r: -r.priority)
    sizes = sorted(max(r.width, r.height) for r in reqs) or [1.0]
    taken = _BoxGrid(max(sizes[len(sizes) // 2], 1e-6))
    for b in blocked or []:
        taken.add(b)
    out: dict[str, tuple[float, float]] = {}
    for r in reqs:
        for dx, dy in offsets:
            cx = r.anchor[0] + dx * r.width / 2
            cy = r.anchor[1] + dy * r.height
            box = (cx - r.width / 2, cy - r.height / 2, cx + r.width / 2, cy + r.height / 2)
            if not taken.hits(box):
                taken.add(box)
                out[r.key] = (cx, cy)
                break
    return out


class _BoxGrid:
    """Placed label boxes bucketed on a uniform grid, so an overlap test looks only at the
    boxes in the cells it covers (linear in the labels, where a list was quadratic: 4,000
    receptacle labels took the floor plan of a 10k-object house tens of seconds). Boxes
    spanning very many cells (a title) are kept apart and always tested."""

    MAX_CELLS = 4096

    def __init__(self, cell: float):
        self.cell = cell
        self.cells: dict[tuple[int, int], list[tuple[float, float, float, float]]] = {}
        self.big: list[tuple[float, float, float, float]] = []
        self.all: list[tuple[float, float, float, float]] = []

    def _keys(self, box: tuple[float, float, float, float]) -> list[tuple[int, int]] | None:
        c = self.cell
        x0, y0, x1, y1 = (int(v // c) for v in box)
        if (x1 - x0 + 1) * (y1 - y0 + 1) > self.MAX_CELLS:
            return None
        return [(i, j) for i in range(x0, x1 + 1) for j in range(y0, y1 + 1)]

    def add(self, box: tuple[float, float, float, float]) -> None:
        self.all.append(box)
        keys = self._keys(box)
        if keys is None:
            self.big.append(box)
            return
        for k in keys:
            self.cells.setdefault(k, []).append(box)

    def hits(self, box: tuple[float, float, float, float]) -> bool:
        keys = self._keys(box)
        if keys is None:
            return any(_overlap(box, t) for t in self.all)
        if any(_overlap(box, t) for t in self.big):
            return True
        return any(_overlap(box, t) for k in keys for t in self.cells.get(k, ()))


def _overlap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def room_label(view: View, rid: str) -> str:
    rooms = view.graph.room_index()
    if rid not in rooms:
        return rid
    r = rooms[rid]
    name = room_words(r.category)  # "child's room", as every text shown names a room
    # Two rooms of one category are told apart by id ("bedroom_1").
    same = [x for x in view.graph.rooms if x.category == r.category]
    return f"{name} ({rid})" if len(same) > 1 else name


def pretty(category: str) -> str:
    """A category as every text shown spells it (:func:`tidyscene.scene.text.in_words`)."""
    return in_words(category)
