"""Housekeep benchmark logic with an oracle judge, the baselines, and one real CLI run."""

import json
import subprocess
import sys
from dataclasses import dataclass

import numpy as np
import pytest

from tidyscene.aeg.profiles import NoTextModel, Profile
from tidyscene.aeg.requests import Context
from tidyscene.aeg.scoring import EmbeddingJudge
from tidyscene.bench import housekeep
from tidyscene.bench.annotations import load_annotations
from tidyscene.bench.baselines import HousekeepJudge, orr_check
from tidyscene.bench.episodes import bundled_episode_files, votes_at
from tidyscene.bench.methods import ModelEnv, parse_methods
from tidyscene.judging import Judgement
from tidyscene.llm import embeddings

VAL = [p for p in bundled_episode_files(("val",)) if "Merom" in p.name]
ANN = load_annotations()


class OracleJudge:
    """Scores a place by the annotators' votes: a perfect judge, so NDCG must be 1."""

    name = "oracle"

    def __init__(self):
        self.calls = 0

    def rate(self, requests):
        self.calls += len(requests)
        return [
            Judgement(
                score=10.0 * votes_at(ANN, r.subject_category, r.room_category, r.place_category)
            )
            for r in requests
        ]


@dataclass
class FakeEnv(ModelEnv):
    judge_obj: OracleJudge | None = None

    def profile(self, choice=None):
        return Profile(self.spec, NoTextModel("fake"), self.judge_obj)


def test_ours_with_an_oracle_judge_is_perfect(tmp_path):
    oracle = OracleJudge()
    env = FakeEnv("fake", judge_obj=oracle)
    res = housekeep.run_housekeep(
        files=VAL,
        methods=parse_methods(["ours"], housekeep.METHODS, ()),
        llm="fake",
        out=tmp_path,
        per_scene=2,
        messy=2,
        progress=False,
        env=env,
    )
    m = res["methods"]["ours"]
    assert oracle.calls > 0
    assert m["ndcg"]["1"] == pytest.approx(1.0) and m["ndcg"]["8"] == pytest.approx(1.0)
    # votes >= 6 (score >= 60) is the truth of messy scenes; episodes agree with it up to quirks
    assert m["misplacement_messy"]["accuracy"] == pytest.approx(1.0)
    assert m["misplacement_episodes"]["accuracy"] >= 0.9
    assert m["counts"]["messy_scenes"] == 2


def test_messy_placement_is_seeded_and_true_to_votes():
    unit = housekeep.plan_units(VAL, None, 1, 1, 0)[0]
    ut = housekeep.unit_truth(unit)
    a = housekeep.messy_placement(ut, ANN, 0, unit, 0)
    assert a == housekeep.messy_placement(ut, ANN, 0, unit, 0)
    assert a != housekeep.messy_placement(ut, ANN, 1, unit, 0)
    for c, (rec, bad) in a.items():
        assert rec in ut.candidates
        assert bad == (not ut.correct_at(ANN, c, rec))
    g2 = housekeep.reseat(ut.g, {c: r for c, (r, _) in a.items()})
    for c, (rec, _) in a.items():
        assert g2.support_of(c) == rec
        assert c in g2.targets(rec, "support")
    assert len(g2.receptacles) == len(ut.g.receptacles)


def test_housekeep_judge_lookup_and_scale():
    j = HousekeepJudge.named("housekeep-roberta-cm")
    raw = j.raw("bowl", "kitchen", "counter")
    assert raw is not None and 0 <= raw <= 1
    assert j.raw("bowl", "no_such_room", "counter") is None
    unit = housekeep.plan_units(VAL, None, 1, 0, 0)[0]
    ut = housekeep.unit_truth(unit)
    from tidyscene.aeg.requests import Context

    ctx = Context(ut.g)
    c = ut.g.carriables[0]
    reqs = [ctx.request("place", c, ut.g.obj(r)) for r in ut.candidates]
    rated = j.rate(reqs)
    scores = [x.score for x in rated]
    assert all(0 <= s <= 100 for s in scores)
    # rank-preserving: distinct raw tensor scores keep their order (no saturation at 100)
    raw_scores = [x.extra["raw"] for x in rated]
    pairs = [(a, b) for a, b in zip(raw_scores, scores, strict=True) if a >= 0]
    for (ra, sa) in pairs:
        for (rb, sb) in pairs:
            if ra > rb:
                assert sa > sb
    assert sum(s == 100.0 for s in scores) <= 1


def test_housekeep_judge_scale_keeps_detection_threshold():
    j = HousekeepJudge.named("housekeep-roberta-cm")
    assert j.scale(j.tau) == pytest.approx(50.0)
    assert j.scale(1.0) == 100.0 and j.scale(0.0) == 0.0
    grid = [i / 1000 for i in range(1001)]
    vals = [j.scale(r) for r in grid]
    assert all(b > a for a, b in zip(vals, vals[1:], strict=False))
    assert all((v <= 50.0) == (r <= j.tau + 1e-12) for r, v in zip(grid, vals, strict=True))


def test_orr_data_check_reproduces_housekeep():
    r = orr_check()
    assert r["roberta-cm"] == pytest.approx(0.81, abs=0.01)
    assert r["glove-cm"] == pytest.approx(0.76, abs=0.01)


def _cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "tidyscene", *args], capture_output=True, text=True, timeout=600
    )


def test_cli_housekeep_real_run(tmp_path):
    p = _cli(
        "bench",
        "housekeep",
        "--llm",
        "embedding",
        "--scenes",
        "1",
        "--episodes-per-scene",
        "1",
        "--messy",
        "1",
        "--episodes",
        str(VAL[0]),
        "--methods",
        "ours,random,similarity,housekeep-glove-cm",
        "--out",
        str(tmp_path),
        "--json",
        "--quiet",
    )
    assert p.returncode == 0, p.stderr
    data = json.loads(p.stdout)
    for name in ("ours", "random", "similarity", "housekeep-glove-cm"):
        m = data["methods"][name]
        assert list(m["ndcg"]) == [str(k) for k in range(1, 9)]
        assert set(m["misplacement"]) == {"accuracy", "recall", "precision", "f1"}
        assert "usage" in m
    assert any("node templates" in n for n in data["notes"])
    for f in ("report.md", "results.json", "ndcg.png", "items.jsonl", "run.json"):
        assert (tmp_path / f).exists()


def test_cli_bad_episode_file_is_one_line_exit_2(tmp_path):
    p = _cli(
        "bench",
        "housekeep",
        "--episodes",
        str(tmp_path / "nope.json.gz"),
        "--llm",
        "embedding",
        "--out",
        str(tmp_path / "o"),
    )
    assert p.returncode == 2
    assert "nope.json.gz" in p.stderr and "Traceback" not in p.stderr
    p = _cli("bench", "housekeep", "--methods", "ours:top_k=zero", "--out", str(tmp_path / "o"))
    assert p.returncode == 2 and "top_k" in p.stderr


def test_a_house_is_prepared_once_per_sharing_folder(tmp_path, monkeypatch):
    """prepare_places: the similarity judge's place phrases of an episode's house computed
    once; a second process (an empty memo) with the same folder reads them, bit for bit."""
    monkeypatch.setattr(embeddings, "_memo", {})
    [u] = housekeep.plan_units(bundled_episode_files(("train",))[:1], None, 1, 0, 0)
    ut = housekeep.unit_truth(u)
    judge = EmbeddingJudge()
    ctx = Context(ut.g)
    texts = judge.place_texts([(r.id, ctx.room_category(r), r.category)
                               for r in ut.g.receptacles])
    assert "bed in the bedroom" in texts
    housekeep.prepare_places(judge, ut, tmp_path)
    first = embeddings.embed(texts)
    assert list(tmp_path.glob("prepared-*.npz"))
    monkeypatch.setattr(embeddings, "_memo", {})
    real = embeddings._encoder

    def no_model():
        raise AssertionError("the model was loaded")

    monkeypatch.setattr(embeddings, "_encoder", no_model)
    housekeep.prepare_places(judge, ut, tmp_path)
    monkeypatch.setattr(embeddings, "_encoder", real)
    assert np.array_equal(embeddings.embed(texts), first)


def test_files_read_side_by_side_give_the_units_read_one_after_another(monkeypatch):
    """plan_units reads its files in one thread per CPU: the same units and the same parsed
    episodes as one file after another; without ``keep`` the first file is the one left read."""
    files = bundled_episode_files(("train",))[:2]
    got = []
    for cpus in (1, 2):
        monkeypatch.setattr(housekeep.os, "cpu_count", lambda n=cpus: n)
        kept: dict = {}
        got.append((housekeep.plan_units(files, None, 3, 2, 0, keep=kept), kept))
    assert got[0] == got[1]
    units, kept = got[1]
    assert [u.scene for u in units] == [housekeep.scene_name(files[0])] * 3 + [
        housekeep.scene_name(files[1])] * 3
    assert sorted(kept) == sorted((str(u.file), u.episode) for u in units)
    assert kept[(str(units[4].file), units[4].episode)] == housekeep.EpisodeFile(files[1])[
        units[4].episode]
    housekeep.plan_units(files, None, 3, 0, 0)
    assert list(housekeep._episodes_memo) == [str(files[0].resolve())]
