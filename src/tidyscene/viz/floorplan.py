"""Top-down floor plans as PNG: the scene, a plan's moves, and a relevance heatmap.

One drawing routine serves all three pictures so that a heatmap and a plan of the same house
look like the same house. matplotlib is imported lazily (Agg, without pyplot) to keep the CLI fast.
"""

from __future__ import annotations

import functools
import time
from pathlib import Path
from typing import TYPE_CHECKING

from tidyscene.aeg.results import Plan
from tidyscene.scene.model import SceneGraph
from tidyscene.viz import layout as L

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

LABEL_PT = 5.5  # receptacle labels: small, the picture is for a glance
DPI = 160


@functools.cache
def _canvas():
    """The canvas class of the pictures: Agg, with an opaque picture's PNG written as RGB.

    A floor plan is drawn on white, so its alpha channel is 255 everywhere; PNG-compressing
    that channel was a fifth of writing a 10,000-object house's picture. The decoded colours
    are the same; a picture with any transparent pixel is written as Agg writes it (RGBA).
    No pyplot: its figure manager is of no use to a file written and closed.
    """
    import matplotlib as mpl
    import numpy as np
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image
    from PIL.PngImagePlugin import PngInfo

    class OpaqueAgg(FigureCanvasAgg):
        def print_png(self, filename_or_obj, *, metadata=None, pil_kwargs=None, **_drawn):
            # (savefig's facecolor, dpi, ...: already applied to the figure, as Agg's own
            # print_png is told only after matplotlib drops them from its call)
            FigureCanvasAgg.draw(self)
            rgba = np.asarray(self.buffer_rgba())
            if not (rgba[..., 3] == 255).all():
                mpl.image.imsave(filename_or_obj, rgba, format="png", origin="upper",
                                 dpi=self.figure.dpi, metadata=metadata, pil_kwargs=pil_kwargs)
                return
            info = PngInfo()  # what Agg writes: matplotlib's name and the dpi
            text = {"Software": f"Matplotlib version{mpl.__version__}, https://matplotlib.org/",
                    **(metadata or {})}
            for k, v in text.items():
                if v is not None:
                    info.add_text(k, v)
            dpi = self.figure.dpi
            Image.fromarray(np.ascontiguousarray(rgba[..., :3])).save(
                filename_or_obj, **{"format": "png", "dpi": (dpi, dpi), "pnginfo": info,
                                    **(pil_kwargs or {})})

    return OpaqueAgg


def _figure(view: L.View, extra_width: float = 0.0) -> tuple[Figure, Axes]:
    from matplotlib.figure import Figure
    x0, y0, x1, y1 = view.bounds(margin=0.6)
    w, h = x1 - x0, y1 - y0
    # About 1.1 inch per metre, clamped so tiny or huge houses stay a sensible picture.
    scale = min(1.1, 13.0 / max(w, 1e-6), 13.0 / max(h, 1e-6))
    fw, fh = max(w * scale, 4.0) + extra_width, max(h * scale, 3.0) + 1.0
    fig = Figure(figsize=(fw, fh), dpi=DPI)
    _canvas()(fig)
    ax = fig.subplots()
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)", fontsize=7)
    ax.set_ylabel("y (m)", fontsize=7)
    ax.tick_params(labelsize=6)
    ax.grid(True, color="#EEEEEE", lw=0.5, zorder=0)
    ax.set_axisbelow(True)
    return fig, ax


def _draw_rooms(ax: Axes, view: L.View) -> None:
    from matplotlib.patches import Polygon

    for k, poly in enumerate(view.regions.values()):
        tint = L.ROOM_TINTS[k % len(L.ROOM_TINTS)]
        ax.add_patch(Polygon(poly, closed=True, fc=tint, ec="#8A8A8A", lw=0.8, alpha=0.55,
                             zorder=1))


def _draw_furniture(ax: Axes, view: L.View, colours: dict[str, tuple] | None = None) -> None:
    """Receptacles and 'other' objects as oriented rectangles (filled by ``colours`` if given)."""
    from matplotlib.collections import PolyCollection
    from matplotlib.colors import to_rgba

    targets = view.targets()
    polys, fcs, ecs, lws, lss = [], [], [], [], []
    # Largest first, so a table is drawn over the carpet it stands on. One collection, not a
    # patch per object: thousands of patches made a big house's picture take minutes.
    for p in sorted(view.placed.values(), key=lambda p: -_area(p)):
        o = p.obj
        if o.type == "carriable" or p.corners is None:
            continue
        if colours is not None:
            fc = colours.get(o.id, "#F2F2F2")
        else:
            fc = L.RECEPTACLE_FILL if o.type == "receptacle" else "white"
        if o.id in targets and colours is None:
            ec, lw, ls = L.TARGET, 1.8, "-"
        elif o.type == "receptacle":
            ec, lw, ls = L.RECEPTACLE_EDGE, 0.6, "-"
        else:
            ec, lw, ls = L.OTHER_EDGE, 0.5, (0, (2, 1.5))
        alpha = 0.95 if o.type == "receptacle" else 0.7
        polys.append(p.corners)
        fcs.append(to_rgba(fc, alpha))
        ecs.append(to_rgba(ec, alpha))
        lws.append(lw)
        lss.append(ls)
    if polys:
        ax.add_collection(PolyCollection(polys, closed=True, facecolors=fcs, edgecolors=ecs,
                                         linewidths=lws, linestyles=lss, zorder=3))


def _area(p: L.Placed) -> float:
    b = p.obj.box
    return b.extent[0] * b.extent[1] if b is not None and p.corners is not None else 0.0


def _draw_carriables(ax: Axes, view: L.View, colours: dict[str, tuple] | None = None) -> None:
    ok_xy, bad_xy, heat = [], [], []
    for p in view.placed.values():
        if p.obj.type != "carriable":
            continue
        if colours is not None:
            heat.append((p.xy, colours.get(p.obj.id, "#BBBBBB")))
        elif view.is_misplaced(p.obj.id):
            bad_xy.append(p.xy)
        else:
            ok_xy.append(p.xy)
    if ok_xy:
        xs, ys = zip(*ok_xy, strict=True)
        ax.scatter(xs, ys, s=16, c=L.CARRIABLE, marker="o", edgecolors="white", linewidths=0.5,
                   zorder=7)
    if bad_xy:
        xs, ys = zip(*bad_xy, strict=True)
        ax.scatter(xs, ys, s=46, c=L.MISPLACED, marker="D", edgecolors="black", linewidths=0.6,
                   zorder=9)
    for xy, c in heat:
        ax.scatter([xy[0]], [xy[1]], s=26, color=[c], marker="o", edgecolors="black",
                   linewidths=0.5, zorder=7)


#: Up to this many moves get curved arrow patches; more are drawn as one quiver of straight
#: arrows (one artist: thousands of patches made a big house's picture take minutes).
MAX_ARROW_PATCHES = 200
#: Labels drawn at most (by priority: rooms, targets, misplaced objects, big receptacles);
#: past a few hundred a floor plan's words are unreadable and only cost drawing time.
MAX_LABELS = 400


def _draw_moves(ax: Axes, view: L.View) -> None:
    from matplotlib.patches import FancyArrowPatch

    pairs = [(view.placed[oid].xy, view.placed[m.to].xy) for oid, m in view.moves.items()
             if oid in view.placed and m.to in view.placed]
    if len(pairs) > MAX_ARROW_PATCHES:
        import numpy as np

        a = np.array([p for p, _ in pairs])
        d = np.array([q for _, q in pairs]) - a
        ax.quiver(a[:, 0], a[:, 1], d[:, 0], d[:, 1], angles="xy", scale_units="xy", scale=1,
                  color=L.MISPLACED, width=0.0015, headwidth=4, headlength=5, alpha=0.8,
                  zorder=8)
        return
    for src, dst in pairs:
        ax.add_patch(FancyArrowPatch(src, dst, arrowstyle="-|>", mutation_scale=11,
                                     connectionstyle="arc3,rad=0.18", color=L.MISPLACED, lw=1.4,
                                     shrinkA=4, shrinkB=4, zorder=8, alpha=0.9))


def _draw_labels(ax: Axes, fig: Figure, view: L.View, carriable_text: dict[str, str],
                 scored: dict[str, str] | None = None) -> None:
    """Receptacle categories (small) and chosen carriable names, placed without overlap;
    ``scored`` (a heatmap's named scores, by object) come first and replace those objects'
    plain category labels."""
    scored = scored or {}
    ax.apply_aspect()  # the axes box as drawing will fix it, without drawing everything
    renderer = fig.canvas.get_renderer()
    inv = ax.transData.inverted()
    requests: list[L.LabelRequest] = []
    styles: dict[str, dict] = {}
    targets = view.targets()

    sizes: dict[tuple, tuple[float, float]] = {}

    def measure(text: str, **kw) -> tuple[float, float]:
        # the same words in the same style have the same size: houses repeat categories, and
        # a text extent costs a layout pass (thousands of receptacles, a dozen categories)
        key = (text, tuple(sorted(kw.items())))
        if key not in sizes:
            sizes[key] = _measure(text, **kw)
        return sizes[key]

    def _measure(text: str, **kw) -> tuple[float, float]:
        t = ax.text(0, 0, text, **kw)
        bb = t.get_window_extent(renderer)
        t.remove()
        (ax0, ay0), (ax1, ay1) = inv.transform([(bb.x0, bb.y0), (bb.x1, bb.y1)])
        return abs(ax1 - ax0) * 1.08, abs(ay1 - ay0) * 1.1

    for rid, poly in view.regions.items():
        text = L.room_label(view, rid).upper()
        kw = {"fontsize": 7.5, "fontweight": "bold", "color": "#444444"}
        w, h = measure(text, **kw)
        cx, _ = L.polygon_centroid(poly)
        requests.append(L.LabelRequest(f"room:{rid}", (cx, poly[:, 1].max() - h), w, h,
                                       priority=1000))
        styles[f"room:{rid}"] = {"text": text, **kw}
    for oid, text in scored.items():
        p = view.placed.get(oid)
        if p is None:
            continue
        kw = {"fontsize": 6.5, "fontweight": "bold", "color": "#000000"}
        w, h = measure(text, **kw)
        requests.append(L.LabelRequest(oid, (p.xy[0], p.xy[1] + 1.2 * h), w, h, priority=500))
        styles[oid] = {"text": text, **kw}
    for oid, text in carriable_text.items():
        p = view.placed.get(oid)
        if p is None or oid in scored:
            continue
        kw = {"fontsize": 6.5, "fontweight": "bold",
              "color": L.MISPLACED if view.is_misplaced(oid) else "#1A1A1A"}
        w, h = measure(text, **kw)
        requests.append(L.LabelRequest(oid, (p.xy[0], p.xy[1] + 1.2 * h), w, h, priority=100))
        styles[oid] = {"text": text, **kw}
    for p in view.placed.values():
        o = p.obj
        if o.type == "carriable" or p.corners is None or o.id in scored:
            continue
        if o.type == "other" and _area(p) < 0.15 and o.id not in targets:
            continue  # pictures, windows, doors: the dashed outline says enough
        text = L.pretty(o.category)
        kw = {"fontsize": LABEL_PT if o.type == "receptacle" else LABEL_PT - 0.5,
              "color": "#222222" if o.type == "receptacle" else "#777777",
              "style": "normal" if o.type == "receptacle" else "italic"}
        if o.id in targets:
            kw.update(color="#00573F", fontweight="bold")
        w, h = measure(text, **kw)
        area = o.box.extent[0] * o.box.extent[1] if o.box else 0.0
        prio = (50 if o.id in targets else 0) + (10 if o.type == "receptacle" else 0) + area
        requests.append(L.LabelRequest(o.id, p.xy, w, h, priority=prio))
        styles[o.id] = {"text": text, **kw}
    requests = sorted(requests, key=lambda r: -r.priority)[:MAX_LABELS]
    for key, (x, y) in L.place_labels(requests).items():
        st = dict(styles[key])
        text = st.pop("text")
        ax.text(x, y, text, ha="center", va="center", zorder=10, clip_on=True,
                bbox={"boxstyle": "square,pad=0.05", "fc": "white", "ec": "none", "alpha": 0.6},
                **st)


def _legend(ax: Axes, view: L.View, heat: bool) -> None:
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    h = [Patch(fc="#EDEDED", ec="#8A8A8A", label="room (hull of its objects)"),
         Patch(fc=L.RECEPTACLE_FILL, ec=L.RECEPTACLE_EDGE, label="receptacle"),
         Patch(fc="white", ec=L.OTHER_EDGE, ls="--", label="other (door, picture...)")]
    if not heat:
        h.append(Line2D([], [], ls="", marker="o", mfc=L.CARRIABLE, mec="white",
                        label="carriable"))
        if view.moves or view.judgements:
            h += [Line2D([], [], ls="", marker="D", mfc=L.MISPLACED, mec="black",
                         label="misplaced"),
                  Line2D([], [], color=L.MISPLACED, lw=1.4, marker=">", markevery=[1],
                         label="planned move"),
                  Patch(fc=L.RECEPTACLE_FILL, ec=L.TARGET, lw=1.8, label="move target")]
    else:
        h.append(Line2D([], [], ls="", marker="o", mfc="#BBBBBB", mec="black",
                        label="carriable (colour = score)"))
    if heat:  # the colourbar takes the right-hand side
        ax.legend(handles=h, loc="upper center", bbox_to_anchor=(0.5, -0.07), ncol=4, fontsize=7,
                  frameon=False)
    else:
        ax.legend(handles=h, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7,
                  frameon=False, borderaxespad=0)


def _title(view: L.View, title: str | None) -> str:
    g = view.graph
    name = g.name or "scene"
    if title:
        return title
    parts = [f"{len(g.rooms)} rooms", f"{len(g.receptacles)} receptacles",
             f"{len(g.carriables)} carriables"]
    if view.plan is not None:
        parts.append(f"{sum(1 for j in view.judgements.values() if j.misplaced)} misplaced")
        parts.append(f"{len(view.moves)} moves")
    return f"{name} \u2014 " + ", ".join(parts)


def _save(fig: Figure, path: str | Path, view: L.View) -> Path:
    from tidyscene.outputs import save_png

    if view.missing:
        fig.text(0.01, 0.005, f"{len(view.missing)} object(s) without a box or support not drawn",
                 fontsize=6, color="#777777")
    return save_png(fig, path, dpi=DPI, bbox_inches=_tight_box(fig), facecolor="white")


def _tight_box(fig: Figure):
    """What ``bbox_inches="tight"`` crops to: the figure's tight box, padded by
    ``savefig.pad_inches``. Given as a box, matplotlib draws the figure once; asked for
    "tight", it first draws everything a second time with drawing disabled to measure it
    (a quarter of a second for a 10k-object house's hundreds of labels). Every artist here
    is placed before drawing (the labels' axes box is applied in :func:`_draw_labels`), so
    the box is the same one (``tests/viz``: the same pixels)."""
    import matplotlib as mpl

    for ax in fig.axes:  # (a heatmap's colourbar is placed by its aspect too)
        ax.apply_aspect()
    return fig.get_tightbbox(fig.canvas.get_renderer()).padded(
        mpl.rcParams["savefig.pad_inches"])


def render(source: SceneGraph | Plan, path: str | Path, title: str | None = None,
           view: L.View | None = None) -> Path:
    """``view``: ``source``'s (:func:`~tidyscene.viz.layout.build_view`), when the caller has
    it (a report of the same plan drawn first)."""
    view = view if view is not None else L.build_view(source)
    fig, ax = _figure(view, extra_width=2.2)
    _draw_rooms(ax, view)
    _draw_furniture(ax, view)
    _draw_moves(ax, view)
    _draw_carriables(ax, view)
    carriable_text = {
        oid: L.pretty(view.placed[oid].obj.category)
        for oid in view.placed
        if view.placed[oid].obj.type == "carriable" and view.is_misplaced(oid)
    }
    _draw_labels(ax, fig, view, carriable_text)
    _legend(ax, view, heat=False)
    ax.set_title(_title(view, title), fontsize=9)
    return _save(fig, path, view)


def plot_scene(g: SceneGraph, path: str | Path, title: str | None = None) -> Path:
    """The house from above: rooms, receptacles (labelled by category), carriables."""
    return render(g, path, title)


def plot_plan(plan_or_graph: Plan | SceneGraph, path: str | Path, title: str | None = None,
              view: L.View | None = None) -> Path:
    """The scene plus the plan: misplaced objects in red, arrows to their planned targets
    (``view``: as :func:`render`'s)."""
    return render(plan_or_graph, path, title, view)


def heat_scale(scores: dict[str, float]) -> tuple[float, float]:
    """The colour scale of a heatmap: the scores' own range (within 0-100).

    A fixed 0-100 scale painted a house whose best score was 24 in one colour: what the map
    is for -- telling the relevant objects from the rest -- was lost. The colourbar shows the
    range, so a low map is still read as low.
    """
    vals = [max(0.0, min(100.0, float(s))) for s in scores.values()]
    if not vals:
        return 0.0, 100.0
    lo, hi = min(vals), max(vals)
    if hi - lo < 1.0:  # one value (or nearly): a band around it, within 0-100
        lo, hi = max(0.0, lo - 0.5), min(100.0, hi + 0.5)
        if hi - lo < 1.0:
            lo, hi = (0.0, 1.0) if hi < 1.0 else (99.0, 100.0)
    return lo, hi


def heatmap_figure(
    g: SceneGraph | Plan,
    scores: dict[str, float],
    title: str = "relevance",
    top: int = 8,
) -> tuple[Figure, Axes, L.View]:
    """The heatmap's figure, not yet saved (see :func:`plot_heatmap`)."""
    import matplotlib as mpl

    view = L.build_view(g)
    view.moves, view.judgements = {}, {}
    cmap = mpl.colormaps["cividis"]  # perceptually uniform and colour-blind safe
    lo, hi = heat_scale(scores)
    norm = mpl.colors.Normalize(vmin=lo, vmax=hi)
    colours = {oid: cmap(norm(max(lo, min(hi, float(s))))) for oid, s in scores.items()}
    fig, ax = _figure(view, extra_width=3.0)
    _draw_rooms(ax, view)
    _draw_furniture(ax, view, colours)
    _draw_carriables(ax, view, colours)
    best = sorted((s, oid) for oid, s in scores.items() if oid in view.placed)[::-1][:top]
    # the named scores are placed with the other labels, first, so none is drawn over another
    _draw_labels(ax, fig, view, {}, scored={
        oid: f"{L.pretty(view.placed[oid].obj.category)} {s:.0f}" for s, oid in best})
    sm = mpl.cm.ScalarMappable(norm=norm, cmap=cmap)
    cb = fig.colorbar(sm, ax=ax, fraction=0.03, pad=0.02)
    cb.set_label(f"relevance (this map: {lo:.0f}-{hi:.0f} of 0-100)", fontsize=7)
    cb.ax.tick_params(labelsize=6)
    _legend(ax, view, heat=True)
    ax.set_title(title, fontsize=9)
    return fig, ax, view


def plot_heatmap(
    g: SceneGraph | Plan,
    scores: dict[str, float],
    path: str | Path,
    title: str = "relevance",
    top: int = 8,
) -> Path:
    """Per-object relevance (0-100) on the floor plan, with a colourbar over the scores' range
    (:func:`heat_scale`).

    Objects without a score are grey. The ``top`` highest-scored objects are named with
    their score so the answer ("the coffee machine") can be read without the colourbar.
    """
    fig, _, view = heatmap_figure(g, scores, title, top)
    return _save(fig, path, view)


class PlotAside:
    """:func:`plot_plan` drawn by a forked child while this process writes the other outputs.

    A 10,000-object house's floor plan takes 3-4 s (matplotlib's import, 250 labels, the PNG),
    the plan file and the report as long again; on a machine with a free core the two overlap.
    :meth:`wait` gives the path once the child has written it; where the child failed (or the
    platform cannot fork) the plan is drawn in this process then, so an error is raised here
    as it would be without a child; a child killed by a signal is said on stderr first, as
    the drawing here will not repeat that.
    """

    def __init__(self, plan: Plan, path: str | Path):
        import os
        import sys

        self.plan, self.path, self.pid, self.read = plan, Path(path), 0, -1
        if not hasattr(os, "fork"):
            return
        r, w = os.pipe()
        sys.stdout.flush()
        sys.stderr.flush()
        self.pid = os.fork()
        if self.pid == 0:  # the child: draw, tell the seconds, leave without exit handlers
            os.close(r)
            code = 1
            try:
                t0 = time.perf_counter()
                plot_plan(plan, path)
                os.write(w, repr(time.perf_counter() - t0).encode())
                code = 0
            finally:
                os._exit(code)
        os.close(w)
        self.read = r

    def wait(self, seconds: dict[str, float] | None = None) -> Path:
        """The picture's path once it is written; ``seconds["plot"]``: the drawing's wall time."""
        import os

        got = b""
        if self.pid:
            with os.fdopen(self.read, "rb") as f:
                got = f.read()
            _, status = os.waitpid(self.pid, 0)
            code = os.waitstatus_to_exitcode(status)
            if code < 0:  # killed (the kernel's out-of-memory killer, a user): say so
                import signal
                import sys

                print(f"tidyscene: the floor plan's drawing process was killed "
                      f"({signal.Signals(-code).name}); drawing {self.path.name} here",
                      file=sys.stderr)
            if code != 0:  # an error in the child is raised by the drawing here
                got = b""
        t0 = time.perf_counter()
        if not got:
            plot_plan(self.plan, self.path)
        if seconds is not None:
            seconds["plot"] = float(got) if got else time.perf_counter() - t0
        return self.path
