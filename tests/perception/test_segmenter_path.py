"""The segmenter protocol path: frames without instances.png, masks from a user's segmenter."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from colour_segmenter import ColourSegmenter
from synth import make_house, write_frames
from test_build import check_against_truth, run_cli

from tidyscene.perception.segmenter import Segmenter, masks_to_instances


def test_colour_segmenter_meets_the_protocol():
    assert isinstance(ColourSegmenter(), Segmenter)


def test_masks_to_instances_paints_confident_masks_on_top():
    a = np.zeros((4, 4), bool)
    a[:2] = True
    b = np.zeros((4, 4), bool)
    b[1:3] = True
    empty = np.zeros((4, 4), bool)
    inst, labels, dropped = masks_to_instances(
        [(a, "mug", 0.9), (b, "book", 0.5), (empty, "cup", 0.9), (a, "x", 0.1)], (4, 4), 0.3)
    assert dropped == 2
    assert labels == {1: "mug", 2: "book"}
    assert (inst[1] == 1).all() and (inst[2] == 2).all() and (inst[3] == 0).all()


def test_build_through_a_segmenter(monkeypatch, tmp_path, capsys):
    house = make_house()
    root = write_frames(tmp_path / "seg", house, with_instances=False, with_labels=False)
    assert not list(Path(root).glob("frames/*/instances.png"))
    monkeypatch.syspath_prepend(str(Path(__file__).parent))
    out = tmp_path / "scene.json"
    code, stdout, err = run_cli(["graph", "build", str(root), "-o", str(out), "--json",
                                 "--segmenter", "colour_segmenter:ColourSegmenter"], capsys)
    assert code == 0, err
    s = json.loads(stdout)
    assert s["frames"]["segmented"] == len(house.views)
    # per-frame masks carry no identity: many fragments, merged down to the 13 objects
    assert s["instances"]["fragments"] > 3 * 13
    assert s["instances"]["merged"] > 0
    from tidyscene.scene.io import load_scene

    check_against_truth(house, load_scene(out))
