import numpy as np
import pytest
import viz_fixtures as fx
from PIL import Image

from tidyscene.viz.floorplan import plot_heatmap, plot_plan, plot_scene


def _rgb(path):
    return np.asarray(Image.open(path).convert("RGB")).astype(int)


def _count_near(img, colour, tol=30):
    return int((np.abs(img - np.array(colour)).sum(-1) < tol).sum())


RED = (0xD7, 0x26, 0x1E)


@pytest.fixture(scope="module")
def plan():
    return fx.housekeep_plan()


def test_plan_png_shows_misplaced_objects_in_red_and_scene_png_does_not(plan, tmp_path):
    a = plot_plan(plan, tmp_path / "plan.png")
    b = plot_scene(plan.aeg, tmp_path / "scene.png")
    img_a, img_b = _rgb(a), _rgb(b)
    assert img_a.shape[1] >= 1000 and img_a.shape[0] >= 1000
    assert _count_near(img_b, RED) == 0
    assert _count_near(img_a, RED) > 300  # markers, arrows, labels


def test_red_grows_with_the_number_of_moves(plan, tmp_path):
    one = plan.model_copy(update={"moves": plan.moves[:1],
                                  "judgements": [j.model_copy(update={"misplaced": j.object
                                                                      == plan.moves[0].object})
                                                 for j in plan.judgements]})
    n_one = _count_near(_rgb(plot_plan(one, tmp_path / "one.png")), RED)
    n_all = _count_near(_rgb(plot_plan(plan, tmp_path / "all.png")), RED)
    assert 0 < n_one < n_all


def test_heatmap_colours_follow_the_scores(plan, tmp_path):
    g = plan.aeg
    recs = [o.id for o in g.receptacles]
    hot = plot_heatmap(g, {r: 100.0 for r in recs}, tmp_path / "hot.png", title="all 100")
    cold = plot_heatmap(g, {r: 0.0 for r in recs}, tmp_path / "cold.png", title="all 0")
    import matplotlib as mpl

    top = tuple(int(255 * c) for c in mpl.colormaps["cividis"](1.0)[:3])
    low = tuple(int(255 * c) for c in mpl.colormaps["cividis"](0.0)[:3])
    h, c = _rgb(hot), _rgb(cold)
    # Colourbar shows both ends in either picture; the furniture only in its own colour.
    assert _count_near(h, top) > 5 * _count_near(c, top)
    assert _count_near(c, low) > 5 * _count_near(h, low)


def test_plot_accepts_a_bare_scene_graph_for_a_plan(plan, tmp_path):
    out = plot_plan(plan.aeg, tmp_path / "sub" / "g.png")
    assert out.exists() and Image.open(out).format == "PNG"


def test_the_tight_box_given_is_matplotlibs_own(plan, tmp_path, monkeypatch):
    """The pictures are cropped to the box matplotlib's "tight" measures by drawing twice:
    the same pixels, the plan, the scene and a heatmap (with its colourbar)."""
    import tidyscene.viz.floorplan as F

    g = plan.aeg
    scores = {o.id: float(i % 7) * 10 for i, o in enumerate(g.objects)}

    def draw(tag):
        return [_rgb(plot_plan(plan, tmp_path / f"plan{tag}.png")),
                _rgb(plot_scene(g, tmp_path / f"scene{tag}.png")),
                _rgb(plot_heatmap(g, scores, tmp_path / f"heat{tag}.png"))]

    ours = draw("")
    monkeypatch.setattr(F, "_tight_box", lambda fig: "tight")
    for a, b in zip(ours, draw("-tight"), strict=True):
        assert a.shape == b.shape
        assert np.array_equal(a, b)


def test_an_opaque_picture_is_written_as_rgb_with_agg_s_pixels(plan, tmp_path, monkeypatch):
    """The floor plan's PNG is RGB (its alpha was 255 everywhere) and decodes to the pixels
    matplotlib's own Agg writer gives; a figure with transparent pixels stays RGBA."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    import tidyscene.viz.floorplan as F

    ours = plot_plan(plan, tmp_path / "ours.png")
    monkeypatch.setattr(F, "_canvas", lambda: FigureCanvasAgg)
    agg = plot_plan(plan, tmp_path / "agg.png")
    monkeypatch.undo()
    assert Image.open(ours).mode == "RGB" and Image.open(agg).mode == "RGBA"
    assert np.array_equal(np.asarray(Image.open(ours).convert("RGBA")),
                          np.asarray(Image.open(agg)))
    assert Image.open(ours).info["dpi"] == Image.open(agg).info["dpi"]

    from matplotlib.figure import Figure

    from tidyscene.outputs import save_png

    fig = Figure(figsize=(2, 2))
    F._canvas()(fig)
    fig.subplots().plot([0, 1], [0, 1])
    save_png(fig, tmp_path / "clear.png", transparent=True)
    assert Image.open(tmp_path / "clear.png").mode == "RGBA"


def test_a_plan_drawn_aside_is_the_same_picture(plan, tmp_path, monkeypatch):
    """PlotAside: the forked child's PNG has plot_plan's pixels; where the child cannot draw
    it (a path under a file), the error is raised by wait(), in this process; without fork
    the plan is drawn in this process."""
    import os

    from tidyscene.viz.floorplan import PlotAside

    seconds: dict[str, float] = {}
    aside = PlotAside(plan, tmp_path / "aside.png")
    assert aside.pid > 0
    got = aside.wait(seconds)
    assert seconds["plot"] > 0
    assert np.array_equal(_rgb(got), _rgb(plot_plan(plan, tmp_path / "here.png")))
    (tmp_path / "file").write_text("x")
    from tidyscene.errors import InputError

    with pytest.raises(InputError, match="cannot write"):
        PlotAside(plan, tmp_path / "file" / "p.png").wait()
    monkeypatch.delattr(os, "fork")
    aside = PlotAside(plan, tmp_path / "nofork.png")
    assert aside.pid == 0 and aside.wait().exists()


def test_a_killed_drawing_child_is_said_and_drawn_here(plan, tmp_path, monkeypatch, capsys):
    """A child ended by a signal (as the out-of-memory killer does) is named on stderr and the
    plan is drawn in this process; a child's error is not said twice (wait raises it)."""
    import os
    import signal
    import time

    from tidyscene.errors import InputError
    from tidyscene.viz import floorplan

    parent, draw = os.getpid(), floorplan.plot_plan

    def slow_in_child(p, path):
        if os.getpid() != parent:
            time.sleep(60)
        return draw(p, path)

    monkeypatch.setattr(floorplan, "plot_plan", slow_in_child)
    aside = floorplan.PlotAside(plan, tmp_path / "killed.png")
    os.kill(aside.pid, signal.SIGKILL)
    got = aside.wait()
    assert np.array_equal(_rgb(got), _rgb(draw(plan, tmp_path / "here.png")))
    err = capsys.readouterr().err
    assert "drawing process was killed (SIGKILL); drawing killed.png here" in err
    monkeypatch.undo()
    (tmp_path / "file").write_text("x")
    with pytest.raises(InputError, match="cannot write"):
        floorplan.PlotAside(plan, tmp_path / "file" / "p.png").wait()
    assert capsys.readouterr().err == ""
