"""RGB-D frames -> scene graph: the perception stage as one pure-ish function.

Order of work, and why:

1. per frame: instance ids (``instances.png``, or the user's segmenter), visible pixels per
   instance (the object x frame matrix), depth back-projected with the pose into per-instance
   voxel sums -- frames are read one at a time so memory follows the house, not the sequence;
2. fragments of one object merged (same label, 3D overlap) -- per-frame segmenter masks are
   associated online, then one pass over everything;
3. fragments too small or seen in one frame only are dropped (counted);
4. boxes; rooms from the visibility matrix; relations from boxes; rearrangement types from the
   taxonomy; areas; key frames (which need the relations: an object's key frame also counts
   its neighbours' pixels) and their pictures.

Nothing here prints: counts of everything skipped come back in :class:`BuildReport`.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from tidyscene.errors import InputError
from tidyscene.perception import frames as fr
from tidyscene.perception.boxes import fit_box
from tidyscene.perception.fusion import Fragment, points_to_voxels
from tidyscene.perception.geometry import backproject, flying_pixels
from tidyscene.perception.merge import Associator, MergeRule, merge_fragments
from tidyscene.perception.segmenter import Segmenter, masks_to_instances
from tidyscene.scene.model import Room, SceneGraph, SceneObject
from tidyscene.scene.relations import NEAR_DISTANCE

#: Labels a simulator's semantic sensor gives to the building itself, not to objects.
STRUCTURE_LABELS = frozenset({
    "wall", "floor", "ceiling", "background", "void", "unlabeled", "unlabelled", "unknown",
    "misc", "objects", "beam", "column",
})


@dataclass(frozen=True)
class BuildOptions:
    voxel: float = 0.02            # fusion voxel edge (m)
    min_points: int = 10           # voxels an object needs to be kept
    min_frames: int = 2            # frames an object must be seen in to be kept
    max_depth: float = 10.0        # readings beyond are ignored (m)
    edge_jump: float = 0.1         # relative depth jump that marks flying pixels (0: off)
    trim: float = 1.0              # percent of points ignored on each side of a box
    near: float = NEAR_DISTANCE    # "near" threshold between boxes (m)
    stride: int = 1                # use every n-th frame
    pixel_step: int = 0            # fuse every n-th pixel per axis (0: auto, width // 320)
    contact_tol: float = 0.02      # vertical overlaps up to this are sensor noise (m)
    min_score: float = 0.3         # segmenter detections below are dropped
    ignore: frozenset[str] = STRUCTURE_LABELS
    keyframe_strategy: str = "context"  # see tidyscene.scene.keyframes.STRATEGIES
    merge: MergeRule = field(default_factory=MergeRule)


@dataclass
class BuildReport:
    """What was used and what was skipped, for the command's table and ``--json``."""

    frames: Counter = field(default_factory=Counter)
    instances: Counter = field(default_factory=Counter)
    rooms: int = 0
    objects: int = 0
    keyframes: int = 0

    def to_dict(self) -> dict[str, Any]:
        f = {k: int(self.frames.get(k, 0)) for k in (
            "total", "used", "stride_skipped", "no_depth", "no_pose", "no_instances",
            "segmented", "no_room")}
        i = {k: int(self.instances.get(k, 0)) for k in (
            "fragments", "merged", "kept", "too_few_points", "single_frame", "empty_masks",
            "unlabelled", "ignored_labels", "low_score", "contacts_settled")}
        return {"frames": f, "instances": i, "rooms": self.rooms, "objects": self.objects,
                "keyframes": self.keyframes}


def room_category(room_id: str) -> str:
    """``'living_room_0'`` -> ``'living_room'`` (the Housekeep room-id habit)."""
    head, sep, tail = room_id.rpartition("_")
    return head if sep and tail.isdigit() else room_id


@lru_cache(maxsize=2)
def _grid_index(height: int, width: int, step: int) -> np.ndarray:
    """Full-image flat index of each pixel of the ``step``-sampled grid, in grid order."""
    return np.arange(height * width).reshape(height, width)[::step, ::step].ravel()


@lru_cache(maxsize=2)
def _pixel_coords(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """Flat x and y pixel coordinates, for mask centroids by bincount."""
    return (np.tile(np.arange(width, dtype=np.float64), height),
            np.repeat(np.arange(height, dtype=np.float64), width))


def _labels_for(f: fr.FrameRef, fs: fr.FrameSet) -> tuple[dict[int, str], bool]:
    """The id -> label map for frame ``f`` and whether its ids are per-frame."""
    if f.labels is not None:
        return f.labels, True
    if fs.labels is not None:
        return fs.labels, False
    raise InputError(f"no instances.json naming the ids in {f.instances} (expected "
                     f"{fs.root / 'instances.json'} or {f.dir / 'instances.json'})",
                     file=str(fs.root / "instances.json"))


@dataclass
class _Loaded:
    inst: np.ndarray | None
    depth: np.ndarray | None
    pose: np.ndarray | None
    rgb: np.ndarray | None


def _load(f: fr.FrameRef, intr: fr.Intrinsics, want_rgb: bool) -> _Loaded:
    """Decode one frame's files (run ahead in a thread: image decoding releases the GIL)."""
    inst = fr.read_instances(f, intr)
    rgb = fr.read_rgb(f) if inst is None and want_rgb else None
    return _Loaded(inst, fr.read_depth(f, intr), fr.read_pose(f), rgb)


def _prefetched(frames: list[fr.FrameRef], intr: fr.Intrinsics, want_rgb: bool,
                ahead: int = 2) -> Iterator[tuple[fr.FrameRef, _Loaded]]:
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=1, thread_name_prefix="tidyscene-frames") as pool:
        futs = [pool.submit(_load, f, intr, want_rgb) for f in frames[:ahead]]
        for k, f in enumerate(frames):
            loaded = futs[k].result()
            if k + ahead < len(frames):
                futs.append(pool.submit(_load, frames[k + ahead], intr, want_rgb))
            futs[k] = None  # type: ignore[call-overload]  # free the decoded images
            yield f, loaded


def _fuse_frame(f: fr.FrameRef, data: _Loaded, fs: fr.FrameSet, opt: BuildOptions,
                segmenter: Segmenter | None, report: BuildReport,
                shared: dict[int, Fragment], assoc: Associator) -> None:
    intr = fs.intrinsics
    inst = data.inst
    if inst is None:
        if segmenter is None:
            report.frames["no_instances"] += 1
            return
        rgb = data.rgb
        if rgb is None:
            report.frames["no_instances"] += 1
            return
        if rgb.shape[:2] != (intr.height, intr.width):
            from PIL import Image

            rgb = np.asarray(Image.fromarray(rgb).resize((intr.width, intr.height)))
        dets = segmenter.segment(rgb)
        inst, labels, dropped = masks_to_instances(dets, (intr.height, intr.width),
                                                   opt.min_score)
        report.instances["low_score"] += dropped
        report.frames["segmented"] += 1
        per_frame = True
    else:
        labels, per_frame = _labels_for(f, fs)
    report.frames["used"] += 1
    if f.room is None:
        report.frames["no_room"] += 1

    flat = inst.ravel()
    counts = np.bincount(flat)
    # Mask centroids (for the "centering" key-frame strategy): coordinate sums per id.
    if opt.keyframe_strategy == "centering":
        px, py = _pixel_coords(intr.width, intr.height)
        sum_x = np.bincount(flat, weights=px, minlength=len(counts))
        sum_y = np.bincount(flat, weights=py, minlength=len(counts))
    else:
        sum_x = sum_y = np.zeros(len(counts))
    present = np.flatnonzero(counts)
    present = present[present > 0]
    keep = np.zeros(len(counts), dtype=bool)
    frags: dict[int, Fragment] = {}
    for iid in present.tolist():
        label = labels.get(iid)
        if label is None:
            report.instances["unlabelled"] += 1
            continue
        if label.lower() in opt.ignore:
            report.instances["ignored_labels"] += 1
            continue
        keep[iid] = True
        if per_frame:
            frag = Fragment(label=label, voxel=opt.voxel)
            report.instances["fragments"] += 1
        else:
            frag = shared.get(iid)
            if frag is None:
                frag = shared[iid] = Fragment(label=label, voxel=opt.voxel)
                report.instances["fragments"] += 1
        frag.see(f.index, int(counts[iid]), float(sum_x[iid]), float(sum_y[iid]))
        frag.ids.add((f.index if per_frame else -1, iid))
        frags[iid] = frag
    depth, pose = data.depth, data.pose
    if depth is None:
        report.frames["no_depth"] += 1
    if pose is None:
        report.frames["no_pose"] += 1
    if depth is not None and pose is not None and frags:
        step = opt.pixel_step or max(1, intr.width // 320)
        bad = flying_pixels(depth, opt.edge_jump) if opt.edge_jump > 0 else None
        # Work on the sampled grid only; map back to full-image flat indices at the end.
        d_s, i_s = depth[::step, ::step], inst[::step, ::step]
        ok = keep[i_s] & (d_s > 0) & (d_s < opt.max_depth)
        if bad is not None:
            ok &= ~bad[::step, ::step]
        sel_s = np.flatnonzero(ok)
        ids = i_s.ravel()[sel_s]
        sel = _grid_index(intr.height, intr.width, step)[sel_s]
        order = np.argsort(ids, kind="stable")
        sel, ids = sel[order], ids[order]
        pts = backproject(depth, sel, intr, pose)
        cuts = np.flatnonzero(np.diff(ids)) + 1
        starts = np.concatenate([[0], cuts])
        ends = np.concatenate([cuts, [len(ids)]])
        with_points = set()
        for a, b in zip(starts.tolist(), ends.tolist(), strict=True):
            if b <= a:
                continue
            iid = int(ids[a])
            frags[iid].add(*points_to_voxels(pts[a:b], opt.voxel))
            with_points.add(iid)
        report.instances["empty_masks"] += len(set(frags) - with_points)
    if per_frame:
        for frag in frags.values():
            if frag.n_voxels:
                assoc.add(frag)
            else:
                report.instances["too_few_points"] += 1


def build_scene(
    frames_dir: str | Path,
    options: BuildOptions = BuildOptions(),
    *,
    segmenter: Segmenter | None = None,
    keyframes_dir: str | Path | None = None,
    type_overrides: Mapping[str, str] | None = None,
    on_frame: Callable[[int, int], None] | None = None,
) -> tuple[SceneGraph, BuildReport]:
    """Build the scene graph of the frame folder ``frames_dir`` (layout: docs/frames.md)."""
    fs = fr.discover(frames_dir)
    opt = options
    report = BuildReport()
    report.frames["total"] = len(fs.frames)
    if opt.voxel <= 0:
        raise InputError(f"--voxel must be > 0 (got {opt.voxel})")
    if segmenter is None and all(f.instances is None for f in fs.frames):
        raise InputError("no frame has instances.png; give instance masks or a segmenter "
                         "(--segmenter MODULE:CLASS)", file=str(fs.root / "frames"))
    shared: dict[int, Fragment] = {}
    assoc = Associator(opt.merge)
    used = fs.frames[:: max(opt.stride, 1)]
    report.frames["stride_skipped"] = len(fs.frames) - len(used)
    for k, (f, data) in enumerate(_prefetched(used, fs.intrinsics, segmenter is not None)):
        _fuse_frame(f, data, fs, opt, segmenter, report, shared, assoc)
        if on_frame:
            on_frame(k + 1, len(used))

    frags, merges = merge_fragments([*shared.values(), *assoc.objects], opt.merge)
    report.instances["merged"] = merges + assoc.merges
    kept: list[Fragment] = []
    for fg in frags:
        if fg.n_voxels < opt.min_points:
            report.instances["too_few_points"] += 1
        elif fg.n_frames < opt.min_frames:
            report.instances["single_frame"] += 1
        else:
            kept.append(fg)
    if not kept and report.frames["used"] == 0:
        raise InputError("no usable frame (each lacked instances or a segmenter)",
                         file=str(fs.root / "frames"))
    # Stable ids: per category, in order of first sight.
    kept.sort(key=lambda g: (min(g.pixels), min(i for _, i in g.ids)))
    g = _assemble(fs, kept, opt, report, type_overrides)
    ids = [o.id for o in g.objects]
    vis = _visibility(kept, len(fs.frames))
    g = _choose_keyframes(g, kept, vis, fs, opt)
    if keyframes_dir is not None:
        g = _write_keyframes(g, dict(zip(ids, kept, strict=True)), vis, fs,
                             Path(keyframes_dir), report)
    report.objects = len(g.objects)
    report.rooms = len(g.rooms)
    return g, report


def _visibility(kept: list[Fragment], n_frames: int) -> np.ndarray:
    """The object x frame visible-pixel matrix."""
    vis = np.zeros((len(kept), n_frames), dtype=np.int64)
    for row, fg in enumerate(kept):
        for fi, n in fg.pixels.items():
            vis[row, fi] = n
    return vis


def _offsets(kept: list[Fragment], vis: np.ndarray, intr: fr.Intrinsics) -> np.ndarray:
    """Distance of each object's mask centroid from the image centre, per frame (inf: unseen)."""
    off = np.full(vis.shape, np.inf)
    diag = float(np.hypot(intr.width, intr.height))
    for row, fg in enumerate(kept):
        for fi, (sx, sy) in fg.centroid_sums.items():
            n = fg.pixels.get(fi, 0)
            if n > 0:
                off[row, fi] = np.hypot(sx / n - (intr.width - 1) / 2,
                                        sy / n - (intr.height - 1) / 2) / diag
    return off


def _assemble(fs: fr.FrameSet, kept: list[Fragment], opt: BuildOptions, report: BuildReport,
              type_overrides: Mapping[str, str] | None) -> SceneGraph:
    from tidyscene.perception.contacts import settle
    from tidyscene.scene.hierarchy import build_areas
    from tidyscene.scene.keyframes import room_labels
    from tidyscene.scene.relations import infer_relations
    from tidyscene.scene.taxonomy import normalise, rearrangement_type

    per_cat: Counter = Counter()
    objects: list[SceneObject] = []
    for fg in kept:
        cat = normalise(fg.label)
        oid = f"{cat}_{per_cat[cat]}"
        per_cat[cat] += 1
        box = fit_box(fg.points(), trim=opt.trim)
        objects.append(SceneObject(
            id=oid, category=cat, type=rearrangement_type(cat, type_overrides), box=box,
            attributes={"points": fg.n_voxels, "frames": fg.n_frames,
                        "pixels": int(sum(fg.pixels.values()))}))
    report.instances["kept"] = len(objects)
    frame_rooms = [f.room for f in fs.frames]
    # A frame without a room label cannot vote: the object's room is then the label of the
    # labelled frame where it is most visible.
    vis = _visibility(kept, len(fs.frames))
    vis[:, [r is None for r in frame_rooms]] = 0
    rooms_of = room_labels(vis, frame_rooms)
    room_ids = sorted({r for r in frame_rooms if r} | {r for r in rooms_of if r})
    objects = [o.model_copy(update={"room": r}) for o, r in zip(objects, rooms_of, strict=True)]
    objects, settled = settle(objects, opt.contact_tol)
    report.instances["contacts_settled"] = settled
    relations = infer_relations(objects, near_threshold=opt.near)
    g = SceneGraph(
        name=fs.root.name,
        source={"kind": "frames", "path": str(fs.root), "frames": len(fs.frames)},
        rooms=[Room(id=r, category=room_category(r)) for r in room_ids],
        objects=objects, relations=relations,
        meta={"perception": {"voxel": opt.voxel, "keyframe_strategy": opt.keyframe_strategy,
                             "frames": [f.name for f in fs.frames]}},
    )
    return build_areas(g)


def _choose_keyframes(g: SceneGraph, kept: list[Fragment], vis: np.ndarray,
                      fs: fr.FrameSet, opt: BuildOptions) -> SceneGraph:
    """Key frame of each object and area, by name, in ``attributes["keyframe_frame"]``."""
    from tidyscene.scene.keyframes import area_keyframes, keyframes, neighbours_from_graph

    ids = [o.id for o in g.objects]
    offsets = _offsets(kept, vis, fs.intrinsics) if opt.keyframe_strategy == "centering" else None
    best = keyframes(vis, neighbours_from_graph(g, ids), opt.keyframe_strategy,
                     offsets=offsets)
    objs = []
    for o, fi in zip(g.objects, best.tolist(), strict=True):
        if fi >= 0:
            o = o.model_copy(update={"attributes": {**o.attributes,
                                                    "keyframe_frame": fs.frames[fi].name}})
        objs.append(o)
    row = {oid: i for i, oid in enumerate(ids)}
    abest = area_keyframes(vis, [[row[m] for m in a.members if m in row] for a in g.areas])
    meta = dict(g.meta)
    meta["perception"] = {**meta.get("perception", {}), "area_keyframe_frames": {
        a.id: fs.frames[fi].name for a, fi in zip(g.areas, abest.tolist(), strict=True)
        if fi >= 0}}
    return g.model_copy(update={"objects": objs, "meta": meta})


def _write_keyframes(g: SceneGraph, by_id: dict[str, Fragment], vis: np.ndarray,
                     fs: fr.FrameSet, out: Path, report: BuildReport) -> SceneGraph:
    """Draw each object's (and area's) key frame with its box(es) and set ``keyframe``."""
    from tidyscene.perception.keyframe_images import draw_keyframe

    by_name = {f.name: f for f in fs.frames}
    index = g.index()

    def picture(frame_name: str, oids: list[str], path: Path) -> str | None:
        f = by_name[frame_name]
        rgb = fr.read_rgb(f)
        if rgb is None:
            return None
        pose = fr.read_pose(f)
        masks = None
        if pose is None:
            inst = fr.read_instances(f, fs.intrinsics)
            if inst is None:
                return None
            masks = [np.isin(inst, [i for (fidx, i) in by_id[oid].ids if fidx in (-1, f.index)])
                     for oid in oids]
        boxes = [index[oid].box for oid in oids]
        draw_keyframe(rgb, fs.intrinsics, pose, boxes, masks, path)
        report.keyframes += 1
        return str(path)

    objs = []
    for o in g.objects:
        name = o.attributes.get("keyframe_frame")
        p = picture(name, [o.id], out / f"{o.id}.jpg") if name and o.box else None
        objs.append(o.model_copy(update={"keyframe": p}) if p else o)
    area_frames = g.meta.get("perception", {}).get("area_keyframe_frames", {})
    areas = []
    for a in g.areas:
        name = area_frames.get(a.id)
        members = [m for m in a.members if m in index and index[m].box is not None]
        p = (picture(name, members, out / f"{a.id.replace('/', '__')}.jpg")
             if name and members else None)
        areas.append(a.model_copy(update={"keyframe": p}) if p else a)
    return g.model_copy(update={"objects": objs, "areas": areas})
