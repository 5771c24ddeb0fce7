"""The activity heatmap: how relevant is each object of the house to "make coffee"?

The same judges as detection and planning, with ``wording="activity"``: the activity takes the
place of the carriable and every object of the house is the "place". The picture is drawn by
:func:`tidyscene.viz.floorplan.plot_heatmap` when the viz package has it, else by a plain
scatter of box centres coloured by score (so the command works on a bare install).
"""

from __future__ import annotations

from pathlib import Path

from tidyscene.aeg.judging import Judge
from tidyscene.aeg.requests import Context
from tidyscene.scene.model import SceneGraph


def relevance(aeg: SceneGraph, activity: str, judge: Judge) -> dict[str, float]:
    """``object id -> 0-100`` relevance to ``activity`` for every object of the graph."""
    text = " ".join(activity.split())
    if not text:
        raise ValueError("the activity text is empty")
    ctx = Context(aeg, text)
    objs = list(aeg.objects)
    judged = judge.rate([ctx.activity_request(text, o) for o in objs])
    return {o.id: round(j.score, 2) for o, j in zip(objs, judged, strict=True)}


def plot(aeg: SceneGraph, scores: dict[str, float], path: str | Path, title: str) -> Path:
    try:
        from tidyscene.viz.floorplan import plot_heatmap
    except ImportError:
        plot_heatmap = None
    if plot_heatmap is not None:
        return Path(plot_heatmap(aeg, scores, path, title=title))
    return _scatter(aeg, scores, Path(path), title)


def _scatter(aeg: SceneGraph, scores: dict[str, float], path: Path, title: str) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    pts = [
        (o.box.center[0], o.box.center[1], scores[o.id])
        for o in aeg.objects
        if o.box is not None and o.id in scores
    ]
    fig, ax = plt.subplots(figsize=(7, 6))
    if pts:
        xs, ys, cs = zip(*pts, strict=True)
        sc = ax.scatter(xs, ys, c=cs, cmap="cividis", vmin=0, vmax=100, s=30)
        fig.colorbar(sc, ax=ax, label="relevance (0-100)")
    ax.set_aspect("equal")
    ax.set_title(title)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return path
