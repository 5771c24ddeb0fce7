"""A small synthetic house and an exact ray-box caster that renders it to RGB-D frames.

Test support, not library code: it writes the frame layout of docs/frames.md so the tests can
run ``tidyscene graph build`` on pictures whose true scene graph is known exactly.

World: metres, z up. Camera: OpenCV (x right, y down, z forward), pose = camera-to-world.
Each object is one or more yawed boxes ("parts") sharing an instance id; walls and the floor
are instance 0 (background).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

COLOURS = {  # flat category colours; the test segmenter thresholds on these
    "table": (150, 90, 40), "shelf": (60, 60, 200), "counter": (200, 200, 200),
    "mug": (230, 30, 30), "book": (30, 200, 30), "laptop": (20, 20, 20),
    "wall": (235, 225, 200), "floor": (120, 110, 100),
}


@dataclass
class Part:
    center: tuple[float, float, float]
    extent: tuple[float, float, float]
    yaw: float = 0.0


@dataclass
class Obj:
    id: str
    category: str
    room: str
    parts: list[Part]
    on: str | None = None  # the object it rests on (ground truth "on" relation)
    yaw: float = 0.0  # the box frame the expected box is given in
    instance: int = 0

    def expected_box(self) -> tuple[np.ndarray, np.ndarray]:
        """Centre and extent of the envelope of the parts, in the object's yaw frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        pts = []
        for p in self.parts:
            pc, ps = math.cos(p.yaw), math.sin(p.yaw)
            for dx in (-0.5, 0.5):
                for dy in (-0.5, 0.5):
                    for dz in (-0.5, 0.5):
                        lx, ly = dx * p.extent[0], dy * p.extent[1]
                        wx = p.center[0] + lx * pc - ly * ps
                        wy = p.center[1] + lx * ps + ly * pc
                        z = p.center[2] + dz * p.extent[2]
                        pts.append((wx * c + wy * s, -wx * s + wy * c, z))
        a = np.array(pts)
        lo, hi = a.min(0), a.max(0)
        mid = (lo + hi) / 2
        center = np.array([mid[0] * c - mid[1] * s, mid[0] * s + mid[1] * c, mid[2]])
        return center, hi - lo


@dataclass
class House:
    objects: list[Obj]
    structure: list[Part]
    rooms: dict[str, tuple[float, float, float, float]]  # id -> x0, y0, x1, y1
    views: list[tuple[str, tuple[float, float, float], tuple[float, float, float]]] = field(
        default_factory=list)  # (room, eye, target)

    def room_at(self, x: float, y: float) -> str:
        for rid, (x0, y0, x1, y1) in self.rooms.items():
            if x0 <= x < x1 and y0 <= y < y1:
                return rid
        raise ValueError((x, y))

    def by_id(self) -> dict[str, Obj]:
        return {o.id: o for o in self.objects}


def _table(oid, room, cx, cy, w, d, h, yaw=0.0, top=0.04, leg=0.05) -> Obj:
    c, s = math.cos(yaw), math.sin(yaw)
    parts = [Part((cx, cy, h - top / 2), (w, d, top), yaw)]
    for sx in (-1, 1):
        for sy in (-1, 1):
            lx, ly = sx * (w / 2 - leg), sy * (d / 2 - leg)
            parts.append(Part((cx + lx * c - ly * s, cy + lx * s + ly * c, (h - top) / 2),
                              (leg, leg, h - top), yaw))
    return Obj(oid, "table", room, parts, yaw=yaw)


def _item(oid, cat, room, on: Obj, x, y, ext, z=None, yaw=0.0) -> Obj:
    base = max(p.center[2] + p.extent[2] / 2 for p in on.parts) if z is None else z
    return Obj(oid, cat, room, [Part((x, y, base + ext[2] / 2), ext, yaw)], on=on.id, yaw=yaw)


def make_house() -> House:
    """Two rooms: a living room (yawed table, a bookshelf) and a kitchen (counter, table)."""
    lr, kit = "living_room_0", "kitchen_0"
    table0 = _table("table_0", lr, 2.0, 2.4, 1.2, 0.8, 0.75, yaw=0.3)
    # Bookshelf against the back wall (y = 5): sides, back, bottom/middle/top boards.
    sx, sy, sw, sd, sh, t = 3.6, 4.80, 0.8, 0.3, 1.6, 0.02
    shelf = Obj("shelf_0", "shelf", lr, [
        Part((sx - sw / 2 + t / 2, sy, sh / 2), (t, sd, sh)),
        Part((sx + sw / 2 - t / 2, sy, sh / 2), (t, sd, sh)),
        Part((sx, sy + sd / 2 - t / 2, sh / 2), (sw, t, sh)),
        Part((sx, sy, t / 2), (sw, sd, t)),
        Part((sx, sy, 0.8), (sw, sd, t)),
        Part((sx, sy, sh - t / 2), (sw, sd, t)),
    ])
    counter = Obj("counter_0", "counter", kit, [Part((8.65, 2.5, 0.45), (0.6, 2.4, 0.9))])
    table1 = _table("table_1", kit, 6.8, 1.6, 1.0, 0.7, 0.72)
    c, s = math.cos(0.3), math.sin(0.3)

    def on_t0(lx, ly):
        return 2.0 + lx * c - ly * s, 2.4 + lx * s + ly * c

    objs = [
        table0, shelf, counter, table1,
        _item("mug_0", "mug", lr, table0, *on_t0(-0.35, 0.15), (0.08, 0.08, 0.10)),
        _item("book_0", "book", lr, table0, *on_t0(0.05, -0.15), (0.22, 0.16, 0.04), yaw=0.3),
        _item("laptop_0", "laptop", lr, table0, *on_t0(0.35, 0.12), (0.34, 0.24, 0.03), yaw=0.3),
        _item("book_1", "book", lr, shelf, sx - 0.15, sy - 0.02, (0.16, 0.22, 0.24), z=0.81),
        _item("book_2", "book", lr, shelf, sx + 0.1, sy - 0.03, (0.22, 0.16, 0.05)),
        _item("mug_1", "mug", kit, counter, 8.6, 1.8, (0.08, 0.08, 0.10)),
        _item("mug_2", "mug", kit, counter, 8.6, 3.1, (0.09, 0.09, 0.11)),
        _item("mug_3", "mug", kit, table1, 6.55, 1.45, (0.08, 0.08, 0.10)),
        _item("laptop_1", "laptop", kit, table1, 6.95, 1.7, (0.34, 0.24, 0.03)),
    ]
    for i, o in enumerate(objs):
        o.instance = 10 + i
    H, T = 2.6, 0.1
    structure = [
        Part((4.5, 2.5, -0.05), (9.4, 5.4, 0.1)),  # floor
        Part((4.5, -T / 2, H / 2), (9.2, T, H)), Part((4.5, 5 + T / 2, H / 2), (9.2, T, H)),
        Part((-T / 2, 2.5, H / 2), (T, 5.2, H)), Part((9 + T / 2, 2.5, H / 2), (T, 5.2, H)),
        # dividing wall at x = 5 with a door for y in [0.3, 1.2]
        Part((5.0, 0.15, H / 2), (T, 0.3, H)), Part((5.0, 3.1, H / 2), (T, 3.8, H)),
    ]
    house = House(objs, structure, {lr: (0.0, 0.0, 5.0, 5.0), kit: (5.0, 0.0, 9.0, 5.0)})
    eye_h = 1.55
    # Views: several eyes per piece of furniture, each looking at its top centre.
    plans = [
        (table0, [(0.6, 1.0), (3.4, 1.0), (3.6, 3.6), (0.6, 3.8), (2.0, 0.6), (1.0, 2.4)], 0.75),
        (shelf, [(3.0, 3.0), (3.6, 2.9), (4.3, 3.1), (3.3, 3.4)], 0.9),
        (counter, [(7.0, 1.2), (7.2, 2.5), (7.0, 3.8), (7.6, 3.0), (7.5, 1.8)], 0.95),
        (table1, [(5.6, 0.5), (8.0, 0.6), (8.0, 2.8), (5.7, 2.7), (6.8, 3.2)], 0.72),
    ]
    for obj, eyes, tz in plans:
        cx = float(np.mean([p.center[0] for p in obj.parts]))
        cy = float(np.mean([p.center[1] for p in obj.parts]))
        for ex, ey in eyes:
            house.views.append((house.room_at(ex, ey), (ex, ey, eye_h), (cx, cy, tz)))
    return house


# ---- camera -----------------------------------------------------------------------------

def look_at(eye, target) -> np.ndarray:
    """Camera-to-world pose (OpenCV axes) at ``eye`` looking at ``target``, z-up world."""
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    f = target - eye
    f /= np.linalg.norm(f)
    r = np.cross(f, [0.0, 0.0, 1.0])
    r /= np.linalg.norm(r)
    d = np.cross(f, r)  # image down
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = r, d, f, eye
    return m


def intrinsics(width: int, height: int, hfov_deg: float = 70.0) -> dict:
    fx = width / 2 / math.tan(math.radians(hfov_deg) / 2)
    return {"fx": fx, "fy": fx, "cx": (width - 1) / 2, "cy": (height - 1) / 2,
            "width": width, "height": height, "depth_scale": 1000.0}


# ---- the caster ---------------------------------------------------------------------------

def _all_parts(house: House):
    out = []
    for p in house.structure:
        out.append((p, 0, COLOURS["floor" if p.center[2] < 0 else "wall"]))
    for o in house.objects:
        for p in o.parts:
            out.append((p, o.instance, COLOURS[o.category]))
    return out


def render(house: House, K: dict, pose: np.ndarray):
    """Exact ray casting: depth (float metres, 0 = miss), instance ids (uint16), rgb (uint8).

    For each box only the rays inside its projected screen rectangle are tested (slab test in
    the box frame); a z-buffer keeps the nearest hit. Shading by face normal makes the
    colours realistic enough for the colour-threshold segmenter to have to work.
    """
    W, H = K["width"], K["height"]
    u, v = np.meshgrid(np.arange(W, dtype=np.float64), np.arange(H, dtype=np.float64))
    dcam = np.stack([(u - K["cx"]) / K["fx"], (v - K["cy"]) / K["fy"], np.ones_like(u)], -1)
    R, o = pose[:3, :3], pose[:3, 3]
    dirs = dcam @ R.T  # (H, W, 3), z-component in camera = 1 so t = depth
    depth = np.full((H, W), np.inf)
    inst = np.zeros((H, W), dtype=np.uint16)
    rgb = np.zeros((H, W, 3), dtype=np.float64)
    w2c = np.linalg.inv(pose)
    for part, iid, col in _all_parts(house):
        c, s = math.cos(part.yaw), math.sin(part.yaw)
        half = np.asarray(part.extent) / 2
        # screen rectangle of the box
        corners = np.array([[sx * half[0], sy * half[1], sz * half[2]]
                            for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        wc = np.column_stack([corners[:, 0] * c - corners[:, 1] * s,
                              corners[:, 0] * s + corners[:, 1] * c, corners[:, 2]])
        wc += part.center
        cc = wc @ w2c[:3, :3].T + w2c[:3, 3]
        if np.all(cc[:, 2] <= 1e-6):
            continue
        if np.all(cc[:, 2] > 1e-6):
            px = K["fx"] * cc[:, 0] / cc[:, 2] + K["cx"]
            py = K["fy"] * cc[:, 1] / cc[:, 2] + K["cy"]
            x0, x1 = max(int(math.floor(px.min())), 0), min(int(math.ceil(px.max())) + 1, W)
            y0, y1 = max(int(math.floor(py.min())), 0), min(int(math.ceil(py.max())) + 1, H)
            if x0 >= x1 or y0 >= y1:
                continue
        else:
            x0, x1, y0, y1 = 0, W, 0, H
        d = dirs[y0:y1, x0:x1]
        # into the box frame (rotate by -yaw about z)
        lo = np.array([(o[0] - part.center[0]) * c + (o[1] - part.center[1]) * s,
                       -(o[0] - part.center[0]) * s + (o[1] - part.center[1]) * c,
                       o[2] - part.center[2]])
        ld = np.stack([d[..., 0] * c + d[..., 1] * s, -d[..., 0] * s + d[..., 1] * c,
                       d[..., 2]], -1)
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / ld
            t1 = (-half - lo) * inv
            t2 = (half - lo) * inv
        tmin = np.minimum(t1, t2)
        tmax = np.maximum(t1, t2)
        tmin = np.where(np.isnan(tmin), -np.inf, tmin)
        tmax = np.where(np.isnan(tmax), np.inf, tmax)
        tn = tmin.max(-1)
        tf = tmax.min(-1)
        hit = (tn <= tf) & (tn > 1e-6)
        sub = depth[y0:y1, x0:x1]
        closer = hit & (tn < sub)
        if not closer.any():
            continue
        sub[closer] = tn[closer]
        inst[y0:y1, x0:x1][closer] = iid
        face = tmin.argmax(-1)  # 0/1: a side face, 2: top or bottom
        shade = np.choose(face, [0.8, 0.65, 1.0])
        rgb[y0:y1, x0:x1][closer] = shade[closer][:, None] * np.asarray(col, float)
    depth[~np.isfinite(depth)] = 0.0
    return depth, inst, np.clip(rgb, 0, 255).astype(np.uint8)


# ---- writing a frame folder -------------------------------------------------------------

def write_frames(root: Path, house: House, width: int = 160, height: int = 120,
                 views: list | None = None, depth_format: str = "png",
                 with_instances: bool = True, with_labels: bool = True) -> Path:
    """Render ``house`` from its views into the docs/frames.md layout under ``root``."""
    from PIL import Image

    root = Path(root)
    (root / "frames").mkdir(parents=True, exist_ok=True)
    K = intrinsics(width, height)
    (root / "intrinsics.json").write_text(json.dumps(K))
    if with_labels:
        labels = {str(o.instance): o.category for o in house.objects}
        (root / "instances.json").write_text(json.dumps(labels))
    for i, (room, eye, target) in enumerate(views if views is not None else house.views):
        pose = look_at(eye, target)
        depth, inst, rgb = render(house, K, pose)
        d = root / "frames" / f"{i:06d}"
        d.mkdir(exist_ok=True)
        Image.fromarray(rgb).save(d / "rgb.png")
        if depth_format == "png":
            Image.fromarray(np.round(depth * 1000).astype(np.uint16)).save(d / "depth.png")
        else:
            np.save(d / "depth.npy", depth.astype(np.float32))
        if with_instances:
            Image.fromarray(inst).save(d / "instances.png")
        np.savetxt(d / "pose.txt", pose)
        (d / "room.txt").write_text(room + "\n")
    return root


def many_views(house: House, n: int, seed: int = 0) -> list:
    """``n`` views along the furniture fans of :func:`make_house`, jittered (for benchmarks).

    Eyes are interpolated between neighbouring eyes of one fan (all inside one room, above
    the furniture), so every view is a plausible hand-held camera pose.
    """
    rng = np.random.default_rng(seed)
    fans: dict[tuple, list] = {}
    for room, eye, target in house.views:
        fans.setdefault(target, []).append((room, eye))
    keys = list(fans)
    out = []
    for k in range(n):
        target = keys[k % len(keys)]
        fan = fans[target]
        t = rng.uniform(0, len(fan) - 1)
        a, b = fan[int(t)], fan[min(int(t) + 1, len(fan) - 1)]
        f = t - int(t)
        eye = tuple((1 - f) * np.asarray(a[1]) + f * np.asarray(b[1])
                    + rng.normal(0, 0.03, 3))
        tgt = tuple(np.asarray(target) + rng.normal(0, 0.1, 3))
        out.append((house.room_at(eye[0], eye[1]), eye, tgt))
    return out
