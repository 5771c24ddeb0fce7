"""The heatmap: its colours span the scores it shows, and its named scores never overlap."""

import json
from pathlib import Path

from tidyscene.scene.io import scene_from_data
from tidyscene.viz.floorplan import heat_scale, heatmap_figure

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"


def test_the_colour_scale_is_the_scores_range():
    assert heat_scale({"a": 3.0, "b": 24.0}) == (3.0, 24.0)
    lo, hi = heat_scale({"a": 50.0})
    assert lo < 50.0 < hi
    assert heat_scale({}) == (0.0, 100.0)


def test_named_scores_are_not_drawn_over_each_other():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    g = scene_from_data(json.loads(EXAMPLE.read_text(encoding="utf-8")))
    # the eight best close together: one room's objects, scores low as a real map's (max 24)
    room = g.objects[0].room
    near = [o.id for o in g.objects if o.room == room and o.box is not None][:8]
    scores = {o.id: 1.0 for o in g.objects}
    scores.update({oid: 24.0 - i for i, oid in enumerate(near)})
    fig, ax, _ = heatmap_figure(g, scores, top=8)
    try:
        cb = fig.axes[-1]
        assert cb.get_ylim() == (1.0, 24.0)
        fig.canvas.draw()
        r = fig.canvas.get_renderer()
        named = [t for t in ax.texts if t.get_text().rsplit(" ", 1)[-1].isdigit()]
        assert len(named) >= 6, [t.get_text() for t in ax.texts]
        boxes = [t.get_window_extent(r) for t in ax.texts]
        for i, a in enumerate(boxes):
            for b in boxes[i + 1:]:
                assert not a.overlaps(b) or a.width == 0 or b.width == 0
    finally:
        plt.close(fig)
