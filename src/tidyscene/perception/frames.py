"""Reading an RGB-D frame folder (layout in docs/frames.md).

The folder follows ScanNet / Habitat export habits: one sub-folder per frame holding the colour
image, a uint16 depth image in millimetres (or a float ``.npy`` in metres), a uint16 instance
image, a 4x4 camera-to-world pose and a room label. Frames are *discovered* up front (cheap: only
file names) and *read* one at a time, so a long sequence never sits in memory at once.

Every unusable file becomes an :class:`~tidyscene.errors.InputError` naming it; recoverable gaps
(no depth, no pose, tracking lost) are reported as ``None`` so the pipeline can count and skip.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tidyscene.errors import InputError
from tidyscene.scene.io import read_json

RGB_NAMES = ("rgb.png", "rgb.jpg", "color.png", "color.jpg")
DEPTH_NAMES = ("depth.png", "depth.npy")
INSTANCE_NAMES = ("instances.png", "instances.npy")


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics of the depth (and instance) images.

    ``depth_scale`` is the number of depth-image units per metre (1000 for millimetre PNGs,
    the ScanNet and Habitat-export convention).
    """

    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int
    depth_scale: float = 1000.0

    def matrix(self) -> np.ndarray:
        return np.array([[self.fx, 0, self.cx], [0, self.fy, self.cy], [0, 0, 1.0]])


@dataclass
class FrameRef:
    """Where one frame's files are; nothing is read yet."""

    name: str
    index: int
    dir: Path
    rgb: Path | None
    depth: Path | None
    instances: Path | None
    pose: Path | None
    room: str | None
    labels: dict[int, str] | None = None  # per-frame instance labels (ids not shared by frames)
    labels_file: Path | None = None


@dataclass
class FrameSet:
    root: Path
    intrinsics: Intrinsics
    frames: list[FrameRef]
    labels: dict[int, str] | None  # dataset-wide instance id -> category
    labels_file: Path | None
    notes: list[str] = field(default_factory=list)


def _num(d: dict[str, Any], key: str, file: Path, *, positive: bool = True) -> float:
    if key not in d:
        raise InputError("required field is missing", file=str(file), path=f"$.{key}")
    v = d[key]
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
        raise InputError(f"must be a finite number (got {v!r})", file=str(file), path=f"$.{key}")
    if positive and v <= 0:
        raise InputError(f"must be > 0 (got {v!r})", file=str(file), path=f"$.{key}")
    return float(v)


def load_intrinsics(root: Path) -> Intrinsics:
    p = root / "intrinsics.json"
    if not p.exists():
        raise InputError("no intrinsics.json (fx, fy, cx, cy, width, height, depth_scale)",
                         file=str(p))
    d = read_json(p)
    if not isinstance(d, dict):
        raise InputError(f"expected a JSON object, got {type(d).__name__}", file=str(p), path="$")
    w, h = _num(d, "width", p), _num(d, "height", p)
    if w != int(w) or h != int(h):
        raise InputError("width and height must be whole pixels", file=str(p), path="$.width")
    return Intrinsics(
        fx=_num(d, "fx", p), fy=_num(d, "fy", p),
        cx=_num(d, "cx", p, positive=False), cy=_num(d, "cy", p, positive=False),
        width=int(w), height=int(h),
        depth_scale=_num(d, "depth_scale", p) if "depth_scale" in d else 1000.0,
    )


def load_labels(p: Path) -> dict[int, str]:
    """``{"12": "mug", ...}`` -> ``{12: "mug"}``; id 0 is the background and may not be named."""
    d = read_json(p)
    if not isinstance(d, dict):
        raise InputError(f"expected an object of instance id -> category, got "
                         f"{type(d).__name__}", file=str(p), path="$")
    out: dict[int, str] = {}
    for k, v in d.items():
        if not re.fullmatch(r"\d+", k):
            raise InputError(f"instance ids must be whole numbers (got {k!r})", file=str(p),
                             path=f"$.{k}")
        if not isinstance(v, str) or not v.strip():
            raise InputError(f"category must be a non-empty string (got {v!r})", file=str(p),
                             path=f"$.{k}")
        out[int(k)] = v.strip()
    return out


def _first(d: Path, names: tuple[str, ...]) -> Path | None:
    for n in names:
        if (d / n).is_file():
            return d / n
    return None


def _sort_key(name: str) -> tuple[int, str]:
    m = re.search(r"\d+", name)
    return (int(m.group()) if m else -1, name)


def discover(root: str | Path) -> FrameSet:
    """List the frames of ``root`` and read the small files (intrinsics, labels, rooms)."""
    root = Path(root)
    if not root.exists():
        raise InputError("no such folder", file=str(root))
    if not root.is_dir():
        raise InputError("expected a frames folder, got a file", file=str(root))
    intr = load_intrinsics(root)
    fdir = root / "frames"
    if not fdir.is_dir():
        raise InputError("no frames/ folder (one sub-folder per frame)", file=str(fdir))
    subdirs = sorted((d for d in fdir.iterdir() if d.is_dir()), key=lambda d: _sort_key(d.name))
    if not subdirs:
        raise InputError("no frames (expected frames/000000/, frames/000001/, ...)",
                         file=str(fdir))
    labels_file = root / "instances.json"
    labels = load_labels(labels_file) if labels_file.exists() else None
    rooms_file = root / "rooms.json"
    rooms: dict[str, Any] = {}
    if rooms_file.exists():
        rooms = read_json(rooms_file)
        if not isinstance(rooms, dict):
            raise InputError("expected an object of frame name -> room label",
                             file=str(rooms_file), path="$")
    frames: list[FrameRef] = []
    for i, d in enumerate(subdirs):
        room: str | None = None
        room_txt = d / "room.txt"
        if room_txt.is_file():
            room = room_txt.read_text(encoding="utf-8", errors="replace").strip() or None
        elif d.name in rooms:
            r = rooms[d.name]
            if r is not None and not isinstance(r, str):
                raise InputError(f"room label must be a string (got {r!r})",
                                 file=str(rooms_file), path=f"$.{d.name}")
            room = r.strip() if r else None
        own = d / "instances.json"
        frames.append(FrameRef(
            name=d.name, index=i, dir=d,
            rgb=_first(d, RGB_NAMES), depth=_first(d, DEPTH_NAMES),
            instances=_first(d, INSTANCE_NAMES),
            pose=d / "pose.txt" if (d / "pose.txt").is_file() else None,
            room=room,
            labels=load_labels(own) if own.is_file() else None,
            labels_file=own if own.is_file() else None,
        ))
    return FrameSet(root=root, intrinsics=intr, frames=frames, labels=labels,
                    labels_file=labels_file if labels is not None else None)


# ---- per-frame readers ------------------------------------------------------------------

def _open_image(p: Path) -> np.ndarray:
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(p) as im:
            im.load()
            if im.mode in ("I;16", "I;16B", "I;16L"):
                return np.asarray(im, dtype=np.uint16)
            if im.mode in ("P", "LA", "RGBA", "CMYK", "YCbCr", "1"):
                im = im.convert("RGB") if im.mode != "1" else im.convert("L")
            return np.asarray(im)
    except (UnidentifiedImageError, OSError, ValueError) as e:
        raise InputError(f"unreadable image ({e.__class__.__name__}: {e})", file=str(p)) from None


def _open_npy(p: Path) -> np.ndarray:
    try:
        return np.load(p, allow_pickle=False)
    except (OSError, ValueError, EOFError) as e:
        raise InputError(f"unreadable .npy array ({e})", file=str(p)) from None


def _check_size(a: np.ndarray, intr: Intrinsics, p: Path) -> None:
    if a.ndim != 2:
        raise InputError(f"expected a single-channel image, got shape {a.shape}", file=str(p))
    if a.shape != (intr.height, intr.width):
        raise InputError(f"image is {a.shape[1]}x{a.shape[0]} but intrinsics.json says "
                         f"{intr.width}x{intr.height}", file=str(p))


def read_depth(f: FrameRef, intr: Intrinsics) -> np.ndarray | None:
    """Depth in metres as float32 (0 = no reading), or None when the frame has no depth."""
    if f.depth is None:
        return None
    if f.depth.suffix == ".npy":
        a = _open_npy(f.depth)
        _check_size(a, intr, f.depth)
        # Float arrays are metres; integer arrays use the same units as the PNGs.
        a = a.astype(np.float32) if a.dtype.kind == "f" else a.astype(np.float32) / intr.depth_scale
    else:
        a = _open_image(f.depth)
        _check_size(a, intr, f.depth)
        a = a.astype(np.float32) / np.float32(intr.depth_scale)
    a[~np.isfinite(a) | (a < 0)] = 0
    return a


def read_instances(f: FrameRef, intr: Intrinsics) -> np.ndarray | None:
    """Instance ids as int32 (0 = background), or None when the frame has no instance image."""
    if f.instances is None:
        return None
    a = _open_npy(f.instances) if f.instances.suffix == ".npy" else _open_image(f.instances)
    if a.dtype.kind not in "ui":
        raise InputError(f"instance ids must be integers (got {a.dtype})", file=str(f.instances))
    _check_size(a, intr, f.instances)
    return a.astype(np.int32)


def read_rgb(f: FrameRef) -> np.ndarray | None:
    """Colour as uint8 HxWx3, or None when the frame has no colour image."""
    if f.rgb is None:
        return None
    a = _open_image(f.rgb)
    if a.ndim == 2:
        a = np.repeat(a[..., None], 3, axis=2)
    if a.dtype != np.uint8:
        a = (a.astype(np.float64) / max(float(a.max()), 1.0) * 255).astype(np.uint8)
    return a[..., :3]


def read_pose(f: FrameRef) -> np.ndarray | None:
    """The 4x4 camera-to-world matrix, or None when missing or marked invalid.

    ScanNet writes ``-inf`` poses where tracking was lost; those, and matrices whose rotation
    part is not a rotation, count as "no pose" rather than as an error. NaN is no such marker:
    it is refused (one line naming the file) rather than silently dropping the frame.
    """
    if f.pose is None:
        return None
    text = f.pose.read_text(encoding="utf-8", errors="replace")
    try:
        vals = [float(x) for x in text.split()]
    except ValueError:
        raise InputError("pose must be 16 numbers (a 4x4 camera-to-world matrix)",
                         file=str(f.pose)) from None
    if len(vals) != 16:
        raise InputError(f"pose must be 16 numbers (a 4x4 camera-to-world matrix), got "
                         f"{len(vals)}", file=str(f.pose))
    m = np.array(vals, dtype=np.float64).reshape(4, 4)
    if np.isnan(m).any():  # not a tracking-lost marker (that is -inf): a broken file
        raise InputError("pose holds NaN; a lost pose is written as 16 times -inf",
                         file=str(f.pose))
    if not np.all(np.isfinite(m)):
        return None
    r = m[:3, :3]
    if not np.allclose(r @ r.T, np.eye(3), atol=1e-3) or np.linalg.det(r) < 0:
        return None
    return m
