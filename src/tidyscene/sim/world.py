"""A MuJoCo world built from a scene graph, with our robot in it.

Choices (docs/sim.md says why in more words):

* **Static house.** Every receptacle and "other" object with a box becomes a static box geom
  in the world body, at its box. A receptacle's top face is where things are put: inner volumes
  (drawers, shelves) are not in the data. A receptacle whose top is beyond the gripper's reach
  (wall cabinets, fridges) is built instead as an open-fronted container -- floor, roof, back
  and sides of 2 cm board -- facing the most free floor, and things go on its inner floor or,
  in one tall enough for two levels, on a half-width shelf board halfway up, and on its top when
  the robot reaches that high (a 1.75 m shelf). Static geoms never
  touch each other (MuJoCo skips pairs within one body), so boxes that overlap because their
  heights are estimates do no harm.
* **Carriables** are free bodies (box geoms, mass from volume at a household density) resting
  on what the graph says they are on: each is dropped onto its ``on`` target's surface (else
  the highest top under it, else the floor); one overlapping a carriable placed there before
  it, or inside another static box, moves to the nearest free spot of that surface, or is
  stacked when there is none, or starts on the top of the box it would be inside, so no object
  starts inside another. The world then settles
  under gravity before the robot moves.
* **Floor and walls.** A floor plane, and outer walls around the bounding rectangle of every
  box (the data have no room outlines, so there are no inner walls; room labels stay labels).
* **Robot.** ``assets/robot.xml`` is merged in as written; one weld constraint per carriable
  ties it to the palm, inactive until a grasp switches it on.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field, replace

import numpy as np

from tidyscene.scene.model import SceneGraph, SceneObject
from tidyscene.scene.relations import BoxArrays, footprint_intersection
from tidyscene.sim.grid import Grid, Obstacle, build_grid
from tidyscene.sim.robot import ROBOT_XML, Envelope, envelope

#: Contact classes (bits), as documented in assets/robot.xml.
HOUSE, CARRIABLE, ROBOT = 1, 2, 4
#: Carriable density (kg/m^3): household things are mostly air and plastic.
DENSITY = 250.0
MASS_RANGE = (0.05, 3.0)
WALL_HEIGHT = 0.6
WALL_THICKNESS = 0.05
#: Thickness (m) of an open container's floor, roof, back and sides: cabinet board.
PANEL = 0.02
#: How far the walls stand outside the outermost box.
WALL_MARGIN = 0.05
#: Extra free space kept between the robot (base or stowed hand) and furniture.
CLEARANCE = 0.04
#: Boxes whose top is below this (m) are flat (carpets, mats): the base drives over them.
FLAT = 0.06
#: A receptacle whose top is within this of the gripper's highest point (or above) cannot take
#: things on its top; it is built as an open-fronted container (top cabinets, fridges).
TOP_OUT_OF_REACH = 0.3
#: A container this tall inside (m) twice over gets a half-width shelf halfway up.
LEVEL_MIN = 0.25
#: How far below the gripper's highest point a shelf board's top may be at most (m): the
#: release gap, the highest grasp point (8 cm) and the lowest approach above it.
SHELF_REACH = 0.02 + 0.08 + 0.04

_RGBA = {
    "receptacle": "0.78 0.74 0.68 1",
    "other": "0.62 0.64 0.68 1",
    "wall": "0.85 0.85 0.88 0.35",
    "floor": "0.55 0.55 0.58 1",
}
_CARRIABLE_COLOURS = [
    "0.90 0.62 0.00 1", "0.34 0.71 0.91 1", "0.00 0.62 0.45 1", "0.94 0.89 0.26 1",
    "0.84 0.37 0.00 1", "0.80 0.47 0.65 1", "0.00 0.45 0.70 1",
]


@dataclass
class Placed:
    """A box in the world: its geom name and the box's numbers.

    ``surface`` is the height things are put at: the top, or for an open container the top of
    its inner floor; ``opening`` is then the unit vector (x, y) out of its open front.

    A tall container has a half-width shelf (see :func:`build_world`); each surface things can
    be put on is a *level*, a copy of the box with its own ``surface``, ``area`` (the part of
    the footprint, in the box's frame, that level offers), ``roof`` (how high things put there
    may reach), ``band`` (how far above the surface an object's bottom may be to count as
    taking room there) and ``low`` (parts of the area under a lower ceiling: (area, height)).
    ``levels`` lists them, lowest first; a plain top is its own single level.
    """

    id: str
    geom: str
    center: np.ndarray
    half: np.ndarray
    yaw: float
    surface: float | None = None
    opening: np.ndarray | None = None
    panels: list[tuple[np.ndarray, np.ndarray]] | None = None  # a container's (centre, half)
    area: tuple[float, float, float, float] | None = None
    roof: float | None = None
    band: float = 1.0
    low: list[tuple[tuple[float, float, float, float], float]] = field(default_factory=list)
    level: int = 0
    levels: list[Placed] = field(default_factory=list, repr=False)

    def surfaces(self) -> list[Placed]:
        """The levels things can be put on, lowest first."""
        return self.levels or [self]

    @property
    def top(self) -> float:
        return float(self.center[2] + self.half[2])

    @property
    def put_z(self) -> float:
        return self.top if self.surface is None else self.surface

    @property
    def inner(self) -> tuple[float, float, float, float]:
        """Where things can stand, in the box's own frame (u0, u1, v0, v1): its whole top, or
        a container's floor inside its back and side panels."""
        if self.area is not None:
            return self.area
        hx, hy = float(self.half[0]), float(self.half[1])
        if self.opening is None:
            return -hx, hx, -hy, hy
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        fx = c * self.opening[0] + s * self.opening[1]
        fy = -s * self.opening[0] + c * self.opening[1]
        t = PANEL
        if abs(fx) > abs(fy):  # open on local +-x: the back panel is at the other x end
            u = (-hx + t, hx) if fx > 0 else (-hx, hx - t)
            return u[0], u[1], -hy + t, hy - t
        v = (-hy + t, hy) if fy > 0 else (-hy, hy - t)
        return -hx + t, hx - t, v[0], v[1]

    @property
    def ceiling(self) -> float:
        """How high something put here may reach: unlimited on a top, the roof inside."""
        if self.roof is not None:
            return self.roof
        return math.inf if self.opening is None else self.top - PANEL

    def inside(self, xy: np.ndarray, margin: float = 0.0) -> bool:
        """Is ``xy`` inside the footprint shrunk by ``margin``?"""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        d = np.asarray(xy, float) - self.center[:2]
        u, v = c * d[0] + s * d[1], -s * d[0] + c * d[1]
        return abs(u) <= self.half[0] - margin and abs(v) <= self.half[1] - margin


@dataclass
class World:
    """The compiled world and what the controller needs to find its parts."""

    xml: str
    static: dict[str, Placed]
    carriables: dict[str, Placed]  # initial resting boxes (geom ``obj:<id>``)
    bounds: tuple[float, float, float, float]
    grid: Grid
    start_xy: np.ndarray
    welds: dict[str, str] = field(default_factory=dict)  # object id -> equality name

    def compile(self):  # -> (mujoco.MjModel, mujoco.MjData)
        import mujoco

        model = mujoco.MjModel.from_xml_string(self.xml)
        return model, mujoco.MjData(model)


def _f(v) -> str:
    return " ".join(f"{float(x):.5g}" for x in np.atleast_1d(v))


def _obj_name(oid: str) -> str:
    return f"obj:{oid}"


def _overlaps(o: SceneObject, xy: np.ndarray, others: list[tuple[SceneObject, np.ndarray]],
              gap: float = 0.01) -> bool:
    """Does ``o`` centred at ``xy`` overlap (in footprint, grown by ``gap``) any of ``others``?"""
    if not others:
        return False
    boxes = [o.model_copy(update={"box": o.box.model_copy(update={
        "center": (float(xy[0]), float(xy[1]), o.box.center[2]),
        "extent": (o.box.extent[0] + gap, o.box.extent[1] + gap, o.box.extent[2])})})]
    for other, oxy in others:
        boxes.append(other.model_copy(update={"box": other.box.model_copy(update={
            "center": (float(oxy[0]), float(oxy[1]), other.box.center[2])})}))
    arr = BoxArrays.from_objects(boxes)
    j = np.arange(1, len(arr))
    return bool((footprint_intersection(arr, np.zeros(len(j), dtype=np.int64), j) > 1e-9).any())


def rects_overlap(centre: np.ndarray, half: np.ndarray, yaw: np.ndarray, c2: np.ndarray,
             h2: np.ndarray, yaw2: np.ndarray) -> np.ndarray:
    """(k, m): does rectangle i of the first set overlap rectangle j of the second? Separating
    axes: two rectangles are disjoint exactly when, on one of the four edge normals, their
    projections part."""
    a1 = np.stack([np.cos(yaw), np.sin(yaw)], -1)[:, None, :]  # (k, 1, 2)
    b1 = np.stack([-np.sin(yaw), np.cos(yaw)], -1)[:, None, :]
    a2 = np.stack([np.cos(yaw2), np.sin(yaw2)], -1)[None, :, :]  # (1, m, 2)
    b2 = np.stack([-np.sin(yaw2), np.cos(yaw2)], -1)[None, :, :]
    d = c2[None, :, :] - centre[:, None, :]  # (k, m, 2)
    h1x, h1y = half[:, 0][:, None], half[:, 1][:, None]
    h2x, h2y = h2[:, 0][None, :], h2[:, 1][None, :]
    apart = np.zeros(d.shape[:2], bool)
    for n in (a1, b1, a2, b2):
        r1 = h1x * np.abs((a1 * n).sum(-1)) + h1y * np.abs((b1 * n).sum(-1))
        r2 = h2x * np.abs((a2 * n).sum(-1)) + h2y * np.abs((b2 * n).sum(-1))
        apart |= np.abs((d * n).sum(-1)) >= r1 + r2
    return ~apart


def _rest_poses(scene: SceneGraph, static: dict[str, Placed]) -> dict[str, tuple[float, float,
                                                                                   float]]:
    """Where each carriable rests at the start: (x, y, bottom height).

    On its support's top (its ``on`` target), else on the highest static top under its centre
    that is not above it, else the floor. Two carriables whose boxes overlap on one surface
    (sizes are estimates) cannot both be there, and one cannot start inside another static box
    (a dishwasher's top under an estimated counter box: physics would throw it out): the later
    one in file order moves to the nearest spot of that surface free of both (a spiral of 5 cm
    steps), or, when there is none, is stacked, centred, on the highest carriable it overlaps
    if it overlaps one; else, inside a static box wherever it stands on its support, it starts
    on that box's top (an open container's inside is no solid: there it stays, and the house
    settling shows what comes of it).
    """
    out: dict[str, tuple[float, float, float]] = {}
    on_surface: dict[str | None, list[tuple[SceneObject, np.ndarray]]] = {}
    for o in scene.carriables:
        if o.box is None:
            continue
        xy = np.array(o.box.center[:2], float)
        support = scene.support_of(o.id)
        if support not in static:
            under = [
                p for p in static.values()
                if p.inside(xy) and p.top <= o.box.bottom + 0.05
            ]
            support = max(under, key=lambda p: p.top).id if under else None
        surface = static[support] if support is not None else None
        bottom = surface.put_z if surface is not None else 0.0
        others = on_surface.setdefault(support, [])

        def clash(at: np.ndarray, o=o, others=others, bottom=bottom, support=support) -> bool:
            return _overlaps(o, at, others) or _inside_solid(o, at, bottom, static, support)

        if clash(xy):
            spot = None
            for r in np.arange(0.05, 1.01, 0.05):
                for a in np.linspace(0, 2 * np.pi, max(8, int(2 * np.pi * r / 0.05)),
                                     endpoint=False):
                    cand = xy + r * np.array([np.cos(a), np.sin(a)])
                    margin = max(o.box.extent[:2]) / 2
                    if surface is not None and not surface.inside(cand, margin):
                        continue
                    if not clash(cand):
                        spot = cand
                        break
                if spot is not None:
                    break
            if spot is not None:
                xy = spot
            elif _overlaps(o, xy, others):  # centred on the highest object it overlaps
                other, oxy = max(others, key=lambda t: out[t[0].id][2] + t[0].box.extent[2])
                xy = oxy
                bottom = out[other.id][2] + other.box.extent[2]
            else:  # inside a static box wherever it goes on its support: on that box's top
                around = _solid_around(o, xy, bottom, static, support)
                while around is not None and around.opening is None:
                    support, bottom = around.id, around.top
                    around = _solid_around(o, xy, bottom, static, support)
                others = on_surface.setdefault(support, [])
        others.append((o, xy))
        out[o.id] = (float(xy[0]), float(xy[1]), float(bottom))
    return out


def _inside_solid(o: SceneObject, xy: np.ndarray, bottom: float, static: dict[str, Placed],
                  support: str | None) -> bool:
    """Would ``o``, centred at ``xy`` with its bottom at ``bottom``, be inside a static box
    other than its support?"""
    return _solid_around(o, xy, bottom, static, support) is not None


def _solid_around(o: SceneObject, xy: np.ndarray, bottom: float, static: dict[str, Placed],
                  support: str | None) -> Placed | None:
    """The static box other than ``support`` that ``o`` (centred at ``xy``, its bottom at
    ``bottom``) would be inside, the lowest-topped first; None when there is none."""
    b = o.box
    half = np.array([[b.extent[0] / 2, b.extent[1] / 2]])
    hits = [p for p in static.values()
            if p.id != support and p.center[2] - p.half[2] < bottom + b.extent[2] - 1e-3
            and p.top > bottom + 1e-3
            and rects_overlap(np.asarray(xy, float)[None, :2], half, np.array([b.yaw]),
                              p.center[None, :2], p.half[None, :2], np.array([p.yaw]))[0, 0]]
    return min(hits, key=lambda p: p.top) if hits else None


def build_world(scene: SceneGraph, *, render_size: tuple[int, int] = (320, 240)) -> World:
    """The MJCF of the house with the robot, and the occupancy grid for its base."""
    env = envelope()
    root = _robot_root(scene, render_size)
    world = root.find("worldbody")
    assert world is not None
    boxes = [o for o in scene.objects if o.box is not None]
    if not boxes:
        raise ValueError("the scene has no boxes to build a world from")
    bounds = _bounds(boxes)
    _add_house(world, bounds, render_size)
    static, grid = _add_furniture(world, boxes, bounds, env)
    carriables, welds = _add_carriables(root, world, scene, boxes, static)
    x0, y0, x1, y1 = bounds
    start = _start_cell(grid, np.array([(x0 + x1) / 2, (y0 + y1) / 2]))
    if start is None:
        raise ValueError("the scene leaves no free floor for the robot's base")
    xml = ET.tostring(root, encoding="unicode")
    return World(xml, static, carriables, bounds, grid, start, welds)


def _robot_root(scene: SceneGraph, render_size: tuple[int, int]) -> ET.Element:
    """The robot's MJCF with the visual settings and the floor's material added."""
    root = ET.parse(ROBOT_XML).getroot()
    root.set("model", f"tidyscene:{scene.name or 'scene'}")
    vis = ET.SubElement(root, "visual")
    ET.SubElement(vis, "global", offwidth=str(render_size[0]), offheight=str(render_size[1]))
    ET.SubElement(vis, "quality", shadowsize="0")
    ET.SubElement(vis, "headlight", ambient="0.35 0.35 0.35", diffuse="0.35 0.35 0.35")
    asset = ET.SubElement(root, "asset")
    ET.SubElement(asset, "texture", name="grid", type="2d", builtin="checker", width="256",
                  height="256", rgb1="0.62 0.62 0.64", rgb2="0.55 0.55 0.58")
    ET.SubElement(asset, "material", name="floor", texture="grid", texrepeat="1 1",
                  texuniform="true")
    return root


def _bounds(boxes: list[SceneObject]) -> tuple[float, float, float, float]:
    """The house's rectangle (x0, y0, x1, y1): every box's footprint, ``WALL_MARGIN`` around."""
    corners = []
    for o in boxes:
        b = o.box
        c, s = abs(math.cos(b.yaw)), abs(math.sin(b.yaw))
        hx = (c * b.extent[0] + s * b.extent[1]) / 2
        hy = (s * b.extent[0] + c * b.extent[1]) / 2
        corners.append((b.center[0] - hx, b.center[1] - hy, b.center[0] + hx, b.center[1] + hy))
    a = np.array(corners)
    x0, y0 = a[:, 0].min() - WALL_MARGIN, a[:, 1].min() - WALL_MARGIN
    x1, y1 = a[:, 2].max() + WALL_MARGIN, a[:, 3].max() + WALL_MARGIN
    return (float(x0), float(y0), float(x1), float(y1))


def _add_house(world: ET.Element, bounds: tuple[float, float, float, float],
               render_size: tuple[int, int]) -> None:
    """The light, the floor, the outer walls and the top-down camera."""
    x0, y0, x1, y1 = bounds
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    size = max(x1 - x0, y1 - y0)
    ET.SubElement(world, "light", pos=_f((cx, cy, 6)), dir="0.3 0.2 -1", directional="true",
                  diffuse="0.35 0.35 0.35", castshadow="false")
    ET.SubElement(world, "geom", name="floor", type="plane", material="floor",
                  size=_f((size, size, 0.1)), pos=_f((cx, cy, 0)),
                  contype=str(HOUSE), conaffinity=str(CARRIABLE | ROBOT))
    half_t = WALL_THICKNESS / 2
    walls = [
        ((cx, y0 - half_t), ((x1 - x0) / 2 + WALL_THICKNESS, half_t)),
        ((cx, y1 + half_t), ((x1 - x0) / 2 + WALL_THICKNESS, half_t)),
        ((x0 - half_t, cy), (half_t, (y1 - y0) / 2)),
        ((x1 + half_t, cy), (half_t, (y1 - y0) / 2)),
    ]
    for k, (c2, h2) in enumerate(walls):
        ET.SubElement(world, "geom", name=f"wall:{k}", type="box",
                      pos=_f((*c2, WALL_HEIGHT / 2)), size=_f((*h2, WALL_HEIGHT / 2)),
                      rgba=_RGBA["wall"], contype=str(HOUSE), conaffinity=str(CARRIABLE | ROBOT))
    # the top-down camera sees the whole rectangle, its long side across the picture
    fovy = 45.0
    aspect = render_size[0] / render_size[1]
    wide, narrow = (x1 - x0, y1 - y0) if x1 - x0 >= y1 - y0 else (y1 - y0, x1 - x0)
    span = max(narrow, wide / aspect) * 1.08
    height = span / 2 / math.tan(math.radians(fovy) / 2)
    axes = "1 0 0 0 1 0" if x1 - x0 >= y1 - y0 else "0 1 0 -1 0 0"
    ET.SubElement(world, "camera", name="top", pos=_f((cx, cy, height)), fovy=str(fovy),
                  xyaxes=axes)


def _add_furniture(world: ET.Element, boxes: list[SceneObject],
                   bounds: tuple[float, float, float, float], env: Envelope
                   ) -> tuple[dict[str, Placed], Grid]:
    """Every box that is not a carriable as static geoms (a tall receptacle as an open
    container with its levels), and the occupancy grid of what blocks the base."""
    static: dict[str, Placed] = {}
    obstacles: list[Obstacle] = []
    for o in boxes:
        if o.type == "carriable":
            continue
        b = o.box
        half = np.maximum(np.array(b.extent) / 2, 0.005)
        center = np.array(b.center, float)
        static[o.id] = Placed(o.id, f"static:{o.id}", center, half, float(b.yaw))
        # the base drives over flat things (carpets) and under things above the robot
        if center[2] - half[2] < env.robot_height and center[2] + half[2] > FLAT:
            obstacles.append(Obstacle((center[0], center[1]), (half[0], half[1]), b.yaw))
    grid = build_grid(obstacles, bounds, inflate=env.footprint_radius + CLEARANCE)
    for o in boxes:
        p = static.get(o.id)
        if p is None:
            continue
        attrs = dict(rgba=_RGBA[o.type], contype=str(HOUSE), conaffinity=str(CARRIABLE | ROBOT),
                     friction="1 0.02 0.001")
        if o.type == "receptacle" and p.top > env.grip_z_max - TOP_OUT_OF_REACH:
            p.opening = _open_side(p, grid)
            bottom = p.center[2] - p.half[2]
            if bottom < 0:  # an estimated box reaching below the floor: its floor is the floor
                top = p.top
                p.center = np.array([p.center[0], p.center[1], top / 2])
                p.half = np.array([p.half[0], p.half[1], top / 2])
            p.surface = p.center[2] - p.half[2] + PANEL
            p.panels = _shell(p)
            # a surface is usable when the hand can skim over an object's grasp point there
            _add_shelf(p, env.grip_z_max - SHELF_REACH)
            _add_top(p, env.grip_z_max - SHELF_REACH)
            for k, (pc, ph) in enumerate(p.panels):
                ET.SubElement(world, "geom", name=f"{p.geom}/{k}", type="box", pos=_f(pc),
                              size=_f(ph), euler=_f((0, 0, p.yaw)), **attrs)
        else:
            ET.SubElement(world, "geom", name=p.geom, type="box", pos=_f(p.center),
                          size=_f(p.half), euler=_f((0, 0, p.yaw)), **attrs)
    return static, grid


def _add_carriables(root: ET.Element, world: ET.Element, scene: SceneGraph,
                    boxes: list[SceneObject], static: dict[str, Placed]
                    ) -> tuple[dict[str, Placed], dict[str, str]]:
    """Every carriable as a free body where it comes to rest, and a grasp weld for each
    (off until a grasp)."""
    rest = _rest_poses(scene, static)
    carriables: dict[str, Placed] = {}
    equality = ET.SubElement(root, "equality")
    welds: dict[str, str] = {}
    for k, o in enumerate(o for o in boxes if o.type == "carriable"):
        b = o.box
        half = np.maximum(np.array(b.extent) / 2, 0.005)
        x, y, bottom = rest[o.id]
        center = np.array([x, y, bottom + half[2] + 0.001])
        mass = float(np.clip(DENSITY * 8 * half.prod(), *MASS_RANGE))
        body = ET.SubElement(world, "body", name=_obj_name(o.id), pos=_f(center),
                             euler=_f((0, 0, b.yaw)))
        ET.SubElement(body, "freejoint", name=f"free:{o.id}")
        ET.SubElement(body, "geom", name=_obj_name(o.id), type="box", size=_f(half),
                      mass=f"{mass:.4g}", rgba=_CARRIABLE_COLOURS[k % len(_CARRIABLE_COLOURS)],
                      contype=str(CARRIABLE), conaffinity=str(HOUSE | CARRIABLE),
                      friction="1 0.02 0.001", condim="4")
        carriables[o.id] = Placed(o.id, _obj_name(o.id), center, half, float(b.yaw))
        name = f"grasp:{o.id}"
        ET.SubElement(equality, "weld", name=name, body1="palm", body2=_obj_name(o.id),
                      active="false", solref="0.01 1")
        welds[o.id] = name
    if not welds:
        root.remove(equality)
    return carriables, welds


def _open_side(p: Placed, grid: Grid) -> np.ndarray:
    """The footprint side facing the most free floor within a metre: the container's front."""
    c, s = math.cos(p.yaw), math.sin(p.yaw)
    axes = [np.array([c, s]), np.array([-s, c])]
    idx, xy = grid.free_xy()
    best, score = axes[0], -1
    for k, ax in enumerate(axes):
        for sign in (1.0, -1.0):
            n = sign * ax
            other = axes[1 - k]
            d = xy - p.center[:2]
            out = d @ n - p.half[k]
            lateral = np.abs(d @ other)
            cnt = int(((out > 0) & (out < 1.0) & (lateral < p.half[1 - k])).sum())
            if cnt > score:
                best, score = n, cnt
    return best


def _shell(p: Placed) -> list[tuple[np.ndarray, np.ndarray]]:
    """Panels (centre, half size) of an open-fronted box: floor, roof, back and two sides."""
    t = PANEL / 2
    hx, hy, hz = p.half
    c, s = math.cos(p.yaw), math.sin(p.yaw)
    local_front = np.array([c * p.opening[0] + s * p.opening[1],
                            -s * p.opening[0] + c * p.opening[1]])
    along_x = abs(local_front[0]) > abs(local_front[1])
    sign = float(np.sign(local_front[0] if along_x else local_front[1]))
    panels: list[tuple[np.ndarray, np.ndarray]] = [
        (np.array([0, 0, -hz + t]), np.array([hx, hy, t])),
        (np.array([0, 0, hz - t]), np.array([hx, hy, t])),
    ]
    if along_x:  # opening on local +x or -x: back panel at the other end, sides along y
        panels.append((np.array([-sign * (hx - t), 0, 0]), np.array([t, hy, hz])))
        panels += [(np.array([0, k * (hy - t), 0]), np.array([hx, t, hz])) for k in (1, -1)]
    else:
        panels.append((np.array([0, -sign * (hy - t), 0]), np.array([hx, t, hz])))
        panels += [(np.array([k * (hx - t), 0, 0]), np.array([t, hy, hz])) for k in (1, -1)]
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    return [(p.center + rot @ lc, h) for lc, h in panels]


def _add_shelf(p: Placed, highest: float) -> None:
    """Give a container tall enough for two levels of ``LEVEL_MIN`` a shelf board halfway up
    (lower when halfway is above ``highest``, the highest surface the robot can put things
    on), over the half of its width on its local +side: the data have no inner shelves, real
    cabinets and fridges do, and half a width leaves room below for tall things. Sets
    ``p.levels``: the floor (under the board it is only as high as the board) and the board."""
    u0, u1, v0, v1 = p.inner
    floor, roof = float(p.surface), p.ceiling
    board_lo = min(floor + (roof - floor - PANEL) / 2, highest - PANEL)
    if board_lo - floor < LEVEL_MIN or roof - board_lo - PANEL < LEVEL_MIN:
        return
    c, s = math.cos(p.yaw), math.sin(p.yaw)
    fu = c * p.opening[0] + s * p.opening[1]
    fv = -s * p.opening[0] + c * p.opening[1]
    # open along u: the board spans the depth (u) and half the width (v); else the other way
    area = ((u0, u1, (v0 + v1) / 2, v1) if abs(fu) > abs(fv)
            else ((u0 + u1) / 2, u1, v0, v1))
    lc = np.array([(area[0] + area[1]) / 2, (area[2] + area[3]) / 2])
    centre = np.array([p.center[0] + c * lc[0] - s * lc[1], p.center[1] + s * lc[0] + c * lc[1],
                       board_lo + PANEL / 2])
    p.panels.append((centre, np.array([(area[1] - area[0]) / 2, (area[3] - area[2]) / 2,
                                       PANEL / 2])))
    top = board_lo + PANEL
    p.levels = [replace(p, band=top - floor - 0.03, low=[(area, board_lo)], levels=[]),
                replace(p, surface=top, area=area, level=1, levels=[])]


def _add_top(p: Placed, highest: float) -> None:
    """An open container whose roof is still within the robot's reach (``highest``, as for a
    shelf board) takes things on its top as well, its last level: a 1.75 m shelf is too tall to
    be only a top, but its top is where a person puts a small thing too."""
    if p.top > highest:
        return
    levels = p.levels or [replace(p, levels=[])]
    p.levels = levels + [replace(p, surface=None, opening=None, area=None, roof=None, band=1.0,
                                 low=[], level=len(levels), levels=[])]


def _start_cell(grid: Grid, centre: np.ndarray) -> np.ndarray | None:
    """The free cell nearest the house centre in the largest connected region of free floor."""
    idx, xy = grid.free_xy()
    if len(idx) == 0:
        return None
    labels = grid.component[idx]
    big = np.bincount(labels).argmax()
    keep = labels == big
    xy = xy[keep]
    return xy[np.argmin(np.linalg.norm(xy - centre, axis=1))]
