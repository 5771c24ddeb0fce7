"""End to end with real models on small real Housekeep scenes cut from the demo house.

Bounded for 2 shared cores: the paper-faithful full-context run (every node analysed, areas,
semantic edges, updates) on a three-node cut of the dining room; the fast mode of the prior
judge with SmolLM2 writing and the openai backend on the whole dining room without its pictures
and plants (2 carriables, 5 receptacles).
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tidyscene.scene.io import load_scene, save_scene
from tidyscene.scene.model import SceneGraph

DEMO = Path(__file__).resolve().parents[2] / "examples" / "merom_1_ep0.json"


def one_room(g: SceneGraph, room: str, only: set[str] | None = None) -> SceneGraph:
    keep = {o.id for o in g.objects if o.room == room and o.type != "other"}
    if only is not None:
        keep &= only
    return g.model_copy(
        update={
            "name": f"{g.name} ({room})",
            "rooms": [r for r in g.rooms if r.id == room],
            "objects": [o for o in g.objects if o.id in keep],
            "relations": [r for r in g.relations if r.source in keep and r.target in keep],
            "areas": [],
            "provenance": [],
            "meta": {},
        }
    )


@pytest.fixture(scope="module")
def tiny_scene(tmp_path_factory):
    path = tmp_path_factory.mktemp("real") / "dining3.json"
    g = one_room(
        load_scene(DEMO), "dining_room_0", {"xylitol_sweetener_1", "chair_21_0", "table_20_0"}
    )
    assert len(g.objects) == 3 and g.support_of("xylitol_sweetener_1") == "chair_21_0"
    save_scene(g, path)
    return path, g


@pytest.fixture(scope="module")
def small_scene(tmp_path_factory):
    path = tmp_path_factory.mktemp("real") / "dining.json"
    g = one_room(load_scene(DEMO), "dining_room_0")
    assert g.carriables and g.receptacles
    save_scene(g, path)
    return path, g


def tidy_cli(scene, out, *args, cache):
    # a generous per-request timeout: the loopback server shares 2 cores with the client
    env = {
        **os.environ,
        "TIDYSCENE_CACHE_DIR": str(cache),
        "HF_HUB_OFFLINE": "1",
        "TIDYSCENE_TIMEOUT": "600",
    }
    p = subprocess.run(
        [sys.executable, "-m", "tidyscene", "tidy", str(scene), "-o", str(out), "--json", *args],
        capture_output=True,
        text=True,
        env=env,
        timeout=1800,
    )
    assert p.returncode == 0, p.stderr[-3000:]
    return json.loads(p.stdout)


def check_invariants(out, g: SceneGraph, plan_file: Path):
    recs = {r.id for r in g.receptacles}
    misplaced = {m["object"] for m in out["misplaced"]}
    moved, unsure = {mv["object"] for mv in out["moves"]}, {u["object"] for u in out["unsure"]}
    assert moved | unsure == misplaced and not moved & unsure  # only detected objects move
    for mv in out["moves"]:
        assert mv["to"] in recs and mv["to"] != mv["from"]
        assert len(mv["ranking"]) <= 8 and mv["ranking"][0] == mv["to"]
    plan = json.loads(plan_file.read_text())
    ids = {o.id for o in g.objects}
    for r in plan["aeg"]["relations"]:
        assert r["source"] in ids and r["target"] in ids  # semantic edges link existing objects
    for mv in plan["moves"]:
        assert mv["to"] in [c["receptacle"] for c in mv["candidates"]]
    assert out["usage"]["calls"] > 0


@pytest.mark.slow
@pytest.mark.model
@pytest.mark.timeout(2400)
def test_tidy_embedded_full_context_offline(tiny_scene, tmp_path):
    scene, g = tiny_scene
    plan = tmp_path / "plan.json"
    out = tidy_cli(scene, plan, "--llm", "embedded", "--mode", "likelihood", cache=tmp_path)
    check_invariants(out, g, plan)
    aeg = json.loads(plan.read_text())["aeg"]
    assert aeg["meta"]["aeg"]["affordances"].startswith("local analysis + global")
    assert all(o["affordance"]["geometry"] for o in aeg["objects"])
    assert {p["backend"] for p in aeg["provenance"]} == {"embedded"}
    # a rerun is served from the reply cache: nothing reaches the model
    again = tidy_cli(
        scene, tmp_path / "plan2.json", "--llm", "embedded", "--mode", "likelihood", cache=tmp_path
    )
    assert again["usage"]["calls"] == 0 and again["moves"] == out["moves"]


@pytest.mark.slow
@pytest.mark.model
@pytest.mark.timeout(1800)
def test_tidy_prior_judge_smollm2_writer_fast_offline(small_scene, tmp_path):
    """--llm embedded (prior judge, SmolLM2 writer) in fast mode, the paper's planner (every
    flagged object moves, SmolLM2 decides among the top k)."""
    scene, g = small_scene
    plan = tmp_path / "plan.json"
    out = tidy_cli(scene, plan, "--llm", "embedded", "--fast", "--unsafe", cache=tmp_path)
    check_invariants(out, g, plan)
    saved = json.loads(plan.read_text())
    assert saved["settings"]["judge"] == "prior"
    lazy = set(saved["aeg"]["meta"]["aeg"]["lazy"])
    moved = {m["object"] for m in out["moves"]}
    assert moved <= lazy  # every moved object was analysed by the writer
    assert {p["backend"] for p in saved["aeg"]["provenance"]} == {"embedded"}


@pytest.mark.slow
@pytest.mark.model
@pytest.mark.timeout(2400)
def test_tidy_through_openai_backend_against_loopback_server(small_scene, tmp_path):
    testing = pytest.importorskip("tidyscene.llm.testing")
    scene, g = small_scene
    with testing.local_server() as server:
        plan = tmp_path / "plan.json"
        out = tidy_cli(
            scene,
            plan,
            "--llm",
            f"openai:{server.model}",
            "--base-url",
            server.base_url,
            "--fast",
            "--unsafe",
            "--concurrency",
            "2",
            cache=tmp_path,
        )
    check_invariants(out, g, plan)
    aeg = json.loads(plan.read_text())["aeg"]
    assert {p["backend"] for p in aeg["provenance"]} == {"openai"}
