"""``bench cost``: the JSON contract on a bounded real run, and the room cut that bounds it."""

import json
import os
import subprocess
import sys

import pytest

from tidyscene.bench.cost import KEYS, _truth, cut_rooms, ndcg3
from tidyscene.paths import HOUSEKEEP_DIR

EPISODES = HOUSEKEEP_DIR / "episodes" / "val__Merom_1_int.json.gz"


def run(*args, tmp_path):
    env = {**os.environ, "TIDYSCENE_CACHE_DIR": str(tmp_path / "cache"), "HF_HUB_OFFLINE": "1"}
    return subprocess.run(
        [sys.executable, "-m", "tidyscene", *map(str, args)],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )


@pytest.mark.model
def test_bench_cost_json_has_exactly_the_contract_keys(tmp_path):
    p = run(
        "bench",
        "cost",
        "--episodes",
        EPISODES,
        "--episode",
        "0",
        "--llm",
        "embedding",
        "--rooms",
        "2",
        "--quiet",
        "--json",
        tmp_path=tmp_path,
    )
    assert p.returncode == 0, p.stderr[-2000:]
    out = json.loads(p.stdout)
    assert set(out) == {"generate", "fast", "ratio"}
    for arm in ("generate", "fast"):
        assert set(out[arm]) == set(KEYS)
        assert out[arm]["calls"] == 0  # the embedding judge is no language model
        assert out[arm]["seconds"] >= 0
        assert 0.0 <= out[arm]["ndcg3"] <= 1.0
    # same judge, same objects: the fast arm must rank exactly as the generate arm does
    assert out["fast"]["ndcg3"] == out["generate"]["ndcg3"]
    assert set(out["ratio"]) == {"tokens", "seconds"}
    assert out["ratio"]["tokens"] is None  # no model tokens on either side


def test_bad_episode_number_is_one_line_exit_2(tmp_path):
    p = run("bench", "cost", "--episodes", EPISODES, "--episode", "99999", tmp_path=tmp_path)
    assert p.returncode == 2
    assert "Traceback" not in p.stderr and "--episode 99999" in p.stderr


def test_cut_rooms_keeps_a_consistent_graph_with_the_misplaced_objects():
    ut = _truth(EPISODES, 0, None)
    todo = sorted(o for o, m in ut.misplaced.items() if m)
    g = cut_rooms(ut.g, 1, [ut.start[todo[0]], todo[0]])
    ids = {o.id for o in g.objects}
    assert len(g.rooms) == 1 and {o.room for o in g.objects} == {g.rooms[0].id}
    assert ut.start[todo[0]] in ids
    assert all(r.source in ids and r.target in ids for r in g.relations)
    assert all(set(a.members) <= ids for a in g.areas)
    cut = _truth(EPISODES, 0, 2)
    assert len(cut.g.rooms) == 2 and set(cut.candidates) == {o.id for o in cut.g.receptacles}
    assert any(cut.misplaced.values())


def test_ndcg3_of_the_truth_ranking_is_one_and_of_a_wrong_ranking_lower():
    from tidyscene.bench.housekeep import _annotations

    ut = _truth(EPISODES, 0, None)
    ann = _annotations()
    best, worst = {}, {}
    for o in (o for o, m in ut.misplaced.items() if m):
        rel = ut.relevance(ann, o, "binary")
        best[o] = sorted(rel, key=lambda r: (-rel[r], r))[:8]
        worst[o] = sorted(rel, key=lambda r: (rel[r], r))[:8]
    assert ndcg3(ut, best) == 1.0
    assert ndcg3(ut, worst) < 1.0
