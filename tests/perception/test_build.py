"""End to end: render a known house, run ``tidyscene graph build``, compare with the layout."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from synth import make_house, write_frames

from tidyscene.cli import main
from tidyscene.scene.io import load_scene
from tidyscene.scene.taxonomy import rearrangement_type


def run_cli(args: list[str], capsys) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as e:
        main(args)
    out = capsys.readouterr()
    return int(e.value.code or 0), out.out, out.err


@pytest.fixture(scope="module")
def house():
    return make_house()


@pytest.fixture(scope="module")
def frames(house, tmp_path_factory) -> Path:
    return write_frames(tmp_path_factory.mktemp("house"), house)


def match(house, g) -> dict[str, str]:
    """Recovered object id -> true object id, by category and nearest centre."""
    out = {}
    for o in g.objects:
        cands = [t for t in house.objects if t.category == o.category]
        best = min(cands, key=lambda t: np.linalg.norm(t.expected_box()[0] - o.box.center))
        out[o.id] = best.id
    return out


def check_against_truth(house, g, centre_tol=0.05):
    truth = house.by_id()
    m = match(house, g)
    assert sorted(m.values()) == sorted(truth), "every object found exactly once"
    for o in g.objects:
        t = truth[m[o.id]]
        c, e = t.expected_box()
        assert np.linalg.norm(np.asarray(o.box.center) - c) < centre_tol, (o.id, o.box, c)
        assert o.room == t.room, o.id
        assert o.type == rearrangement_type(t.category)
    on = {(m[r.source], m[r.target]) for r in g.relations if r.kind == "on"}
    support = {(m[r.target], m[r.source]) for r in g.relations if r.kind == "support"}
    expected = {(t.id, t.on) for t in house.objects if t.on}
    assert on == expected
    assert support == expected
    return m


def test_build_recovers_the_house(house, frames, tmp_path, capsys):
    out = tmp_path / "scene.json"
    kf = tmp_path / "kf"
    code, stdout, err = run_cli(
        ["graph", "build", str(frames), "-o", str(out), "--keyframes", str(kf), "--json"], capsys)
    assert code == 0, err
    summary = json.loads(stdout)
    g = load_scene(out)  # the file passes the scene loader's checks
    m = check_against_truth(house, g)
    # Boxes: extents close too; the yawed table keeps its yaw (mod a quarter turn).
    truth = house.by_id()
    for o in g.objects:
        _, e = truth[m[o.id]].expected_box()
        ext = np.sort(np.asarray(o.box.extent[:2]))
        assert np.all(np.abs(ext - np.sort(e[:2])) < 0.06), (o.id, o.box.extent, e)
        assert abs(o.box.extent[2] - e[2]) < 0.06, (o.id, o.box.extent, e)
    t0 = next(o for o in g.objects if m[o.id] == "table_0")
    assert abs((t0.box.yaw - 0.3 + math.pi / 4) % (math.pi / 2) - math.pi / 4) < 0.03
    assert {r.id for r in g.rooms} == {"living_room_0", "kitchen_0"}
    assert {r.category for r in g.rooms} == {"living_room", "kitchen"}
    # Areas cover every object, one room each.
    members = [x for a in g.areas for x in a.members]
    assert sorted(members) == sorted(o.id for o in g.objects)
    # Key frames: a picture per object and per area, showing the object.
    for o in g.objects:
        assert o.keyframe and Path(o.keyframe).is_file()
        assert o.attributes["keyframe_frame"] in {d.name for d in (frames / "frames").iterdir()}
    assert all(a.keyframe and Path(a.keyframe).is_file() for a in g.areas)
    assert summary["objects"] == len(g.objects) == len(house.objects)
    assert summary["frames"]["total"] == summary["frames"]["used"] == len(house.views)
    assert summary["keyframes"] == len(g.objects) + len(g.areas)
    assert summary["counts"] == g.counts()
    assert set(summary["instances"]) >= {"fragments", "merged", "too_few_points",
                                         "single_frame", "empty_masks"}


def test_keyframe_shows_the_object_with_its_box(house, frames, tmp_path, capsys):
    """The drawn picture differs from the raw frame exactly around the object."""
    from PIL import Image

    out = tmp_path / "scene.json"
    code, _, err = run_cli(["graph", "build", str(frames), "-o", str(out), "--keyframes",
                            str(tmp_path / "kf"), "--keyframe-strategy", "max_self"], capsys)
    assert code == 0, err
    g = load_scene(out)
    obj = next(o for o in g.objects if o.category == "laptop")
    frame = frames / "frames" / obj.attributes["keyframe_frame"]
    raw = np.asarray(Image.open(frame / "rgb.png"), dtype=float)
    drawn = np.asarray(Image.open(obj.keyframe), dtype=float)
    diff = np.abs(drawn - raw).sum(-1) > 150  # box lines (jpeg noise is far smaller)
    inst = np.asarray(Image.open(frame / "instances.png"))
    assert diff.sum() > 20
    dy, dx = np.nonzero(diff)
    # all drawn pixels lie within a few pixels of the object's mask rectangle
    iid = {o.id: o.instance for o in house.objects}
    true = min((t for t in house.objects if t.category == obj.category),
               key=lambda t: np.linalg.norm(t.expected_box()[0] - obj.box.center))
    my, mx = np.nonzero(inst == iid[true.id])
    assert dx.min() >= mx.min() - 6 and dx.max() <= mx.max() + 6
    assert dy.min() >= my.min() - 6 and dy.max() <= my.max() + 6


def test_table_output_and_progress(frames, tmp_path, capsys):
    code, stdout, _ = run_cli(["graph", "build", str(frames), "-o", str(tmp_path / "s.json")],
                              capsys)
    assert code == 0
    flat = " ".join(stdout.split())
    assert "13 objects in 2 rooms" in flat
    assert "relations on │ 9" in flat
