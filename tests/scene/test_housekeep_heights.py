"""Housekeep importer: where receptacle boxes sit in height (measured on the shipped episodes:
positions are box centres, chests and stools stand on theirs, counters are 5 cm boards) and
carriables resting on their start receptacle."""

import numpy as np
import pytest

from tidyscene.paths import HOUSEKEEP_DIR
from tidyscene.scene.importers.housekeep import (
    import_episode,
    position_anchor,
    read_episodes,
    receptacle_center,
)

EPISODES = HOUSEKEEP_DIR / "episodes"


def _bottom(box):
    return box.center[2] - box.extent[2] / 2


def _top(box):
    return box.center[2] + box.extent[2] / 2


def test_anchor_by_category():
    assert position_anchor("chest") == position_anchor("stool") == "bottom"
    assert position_anchor("Step Stool") == "bottom"  # head noun
    for c in ("counter", "table", "bottom_cabinet", "bottom_cabinet_no_top", "top_cabinet",
              "shelf", "bed"):
        assert position_anchor(c) == "centre"
    assert receptacle_center([1.0, 0.9, 2.0], "counter", 0.05) == pytest.approx((1.0, -2.0, 0.9))
    assert receptacle_center([1.0, 0.0, 2.0], "stool", 0.2) == pytest.approx((1.0, -2.0, 0.1))
    assert receptacle_center([1.0, 0.4, 2.0], "table", 0.75) == pytest.approx((1.0, -2.0, 0.4))


def test_counters_are_boards_at_their_position():
    """Ihlen_1: the kitchen counters at y 0.91 are boards 0.885-0.935 m (the old 0.9 m box
    centred there spanned 0.46-1.36 m); counters 64/65 (y 2.01 / 1.66) and 81/82 (0.88 / 0.44)
    share a footprint, so their boxes must not overlap (the old ones did, 82's reached below the
    floor)."""
    f = EPISODES / "val__Ihlen_1_int.json.gz"
    raw = read_episodes(f)["episodes"][0]
    g, _ = import_episode(f, 0)
    pos = {k.split("-", 1)[1].removesuffix(".urdf"): p
           for k, p in zip(raw["recs_keys"], raw["recs_pos"], strict=True)}
    counters = {o.id: o for o in g.receptacles if o.category == "counter"}
    for cid in ("counter_78_0", "counter_79_0"):
        box = counters[cid].box
        assert pos[cid][1] == pytest.approx(0.91, abs=0.005)
        assert _top(box) == pytest.approx(pos[cid][1] + 0.025)
        assert _bottom(box) == pytest.approx(pos[cid][1] - 0.025)
        assert "height 0.05 m measured" in box.source
    for hi, lo in (("counter_64_0", "counter_65_0"), ("counter_81_0", "counter_82_0")):
        assert _bottom(counters[hi].box) > _top(counters[lo].box) + 0.25
    assert _bottom(counters["counter_82_0"].box) > 0.3
    table = next(o for o in g.receptacles if o.category == "table")
    assert table.box.center[2] == pytest.approx(pos[table.id][1])  # tables stay centred


def test_carriables_that_start_on_a_counter_rest_on_its_top():
    """Pomaria_0, episodes 0-29: every carriable whose start is the home-office counter has its
    box bottom within 9 cm of the counter box's top (the spread is the size table's guess of the
    carriable's own height: a tablet 'is' 15 cm); the old 0.9 m box buried them 0.45 m deep."""
    f = EPISODES / "train__Pomaria_0_int.json.gz"
    gaps = []
    for ep in range(30):
        g, _ = import_episode(f, ep)
        idx = g.index()
        for o in g.carriables:
            s = g.support_of(o.id)
            if s is not None and idx[s].category == "counter":
                gaps.append(_bottom(o.box) - _top(idx[s].box))
    assert len(gaps) >= 10
    assert max(abs(x) for x in gaps) < 0.09
    assert abs(float(np.median(gaps))) < 0.05


def test_stool_and_chests_stand_on_the_floor():
    g, _ = import_episode(EPISODES / "val__Merom_1_int.json.gz", 0)
    stool = g.obj("stool_5_0")
    assert abs(_bottom(stool.box)) < 0.01 and _top(stool.box) == pytest.approx(0.2, abs=0.01)
    assert "measured" in stool.box.source
    g, _ = import_episode(EPISODES / "val__Ihlen_1_int.json.gz", 0)
    chests = [o for o in g.receptacles if o.category == "chest"]
    assert len(chests) == 4
    assert all(abs(_bottom(o.box)) < 0.02 for o in chests)


def test_carriable_positions_are_centres():
    """A tennis ball (YCB: 6.4 cm) that starts on a carpet (y ~0.005, the carpet's centre) is
    its radius (3.2 cm) plus 0.5-2 cm above the carpet, not at the carpet's height: carriable
    positions are centres, and the importer centres the carriable's box there."""
    f = EPISODES / "val__Ihlen_1_int.json.gz"
    seen = 0
    for ep in range(20):
        raw = read_episodes(f)["episodes"][ep]
        start = np.asarray(raw["start_matrix"])
        for j, (cat, p) in enumerate(zip(raw["objs_cats"], raw["objs_pos"], strict=True)):
            r = np.flatnonzero(start[:, j] > 0)
            if cat == "tennis_ball" and len(r) and raw["recs_cats"][r[0]] == "carpet":
                assert p[1] - raw["recs_pos"][r[0]][1] == pytest.approx(0.045, abs=0.02)
                g, _ = import_episode(f, ep)
                box = g.obj(raw["objs_keys"][j]).box
                assert box.center[2] == pytest.approx(p[1])
                assert "centred at the episode's position" in box.source
                seen += 1
    assert seen >= 1
