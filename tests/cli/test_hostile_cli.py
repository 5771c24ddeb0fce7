"""Hostile input, faults and conditions, as a user meets them: the installed console script.

Issue #16 found about 70 broken promises from 11 causes; every cause has cases here. Each case
asserts the exit code (2 bad input, 3 model unavailable, 4 unreadable replies, 130 interrupted),
one stderr line naming the file and the problem, no traceback, stdout empty on failure, and
that files the command read or had written before are byte for byte intact (no temp files
left). All cases run at once on a few threads; models are ``random`` or ``prior`` or a
loopback server, so the suite stays fast.
"""

from __future__ import annotations

import gzip
import json
import os
import shutil
import sqlite3
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hostile import (
    EPISODES,
    EXAMPLE,
    Case,
    Result,
    assert_case,
    closed_stdout,
    env_for,
    hostile_server,
    interrupt_after_first_item,
    run_all,
    run_process,
)
from PIL import Image

pytestmark = pytest.mark.timeout(600)

OLD = b"previous output, must survive\n"


# ---------------------------------------------------------------------------- input builders
def scene_data() -> dict[str, Any]:
    return json.loads(EXAMPLE.read_text(encoding="utf-8"))


def write_json(path: Path, data: Any) -> Path:
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def old_file(path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(OLD)
    return path


def scene(d: Path, mutate=None, name: str = "scene.json") -> Path:
    data = scene_data()
    if mutate is not None:
        mutate(data)
    return write_json(d / name, data)


def plan(d: Path, base: dict[str, Any], mutate=None, name: str = "plan.json") -> Path:
    data = json.loads(base["plan_text"])
    if mutate is not None:
        mutate(data)
    return write_json(d / name, data)


def first(data: dict[str, Any], kind: str) -> dict[str, Any]:
    return next(o for o in data["objects"] if o["type"] == kind)


def deep(n: int) -> str:
    return "[" * n + "]" * n


def _first_carriable_renamed(new_id: str, category: str | None = None):
    def mutate(data: dict[str, Any]) -> None:
        c = first(data, "carriable")
        old = c["id"]
        c["id"] = new_id
        if category is not None:
            c["category"] = category
        for r in data["relations"]:
            for end in ("source", "target"):
                if r[end] == old:
                    r[end] = new_id
        for a in data.get("areas", []):
            a["members"] = [new_id if m == old else m for m in a["members"]]

    return mutate


def frames_dir(d: Path, pose: str) -> Path:
    root = d / "frames_in"
    f = root / "frames" / "000000"
    f.mkdir(parents=True)
    write_json(root / "intrinsics.json", {"fx": 5.0, "fy": 5.0, "cx": 4.0, "cy": 3.0,
                                          "width": 8, "height": 6, "depth_scale": 1000})
    write_json(root / "instances.json", {"1": "mug"})
    Image.fromarray(np.full((6, 8, 3), 128, np.uint8)).save(f / "rgb.png")
    Image.fromarray(np.full((6, 8), 1500, np.uint16)).save(f / "depth.png")
    Image.fromarray(np.ones((6, 8), np.uint16)).save(f / "instances.png")
    (f / "pose.txt").write_text(pose)
    (f / "room.txt").write_text("kitchen_0")
    return root


def corrupt_cache(path: Path) -> Path:
    """A real reply cache with a few hundred rows, then one page overwritten (a torn write)."""
    from tidyscene.llm.cache import ReplyCache

    path.parent.mkdir(parents=True, exist_ok=True)
    store = ReplyCache(path)
    for i in range(400):
        store.put(f"key{i}", {"verb": "generate", "backend": "openai", "model": "m"},
                  {"text": "x" * 300}, prompt_tokens=1, completion_tokens=1, seconds=0.0)
    store._conn().execute("PRAGMA wal_checkpoint(TRUNCATE)")
    store.close()
    raw = bytearray(path.read_bytes())
    raw[4096 * 3: 4096 * 4] = b"\xab" * 4096
    path.write_bytes(bytes(raw))
    return path


def run_dir(d: Path, name: str, run: Any, items: str | None = None) -> Path:
    out = d / name
    out.mkdir()
    (out / "run.json").write_text(run if isinstance(run, str) else json.dumps(run))
    if items is not None:
        (out / "items.jsonl").write_text(items)
    return out


def bench_episode_file(d: Path) -> Path:
    """One Housekeep episode whose receptacle positions are cut short (a malformed episode)."""
    with gzip.open(EPISODES, "rt", encoding="utf-8") as f:
        ep = json.load(f)["episodes"][0]
    ep["recs_pos"] = ep["recs_pos"][:-1]
    p = d / "broken_episodes.json.gz"
    p.write_bytes(gzip.compress(json.dumps({"episodes": [ep]}).encode()))
    return p


# ---------------------------------------------------------------------------- extra checks
def wrote_png(name: str, absent: tuple[str, ...] = ()):
    def check(res: Result, d: Path) -> None:
        p = d / name
        assert p.is_file() and p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", res.err
        for a in absent:
            assert not (d / a).exists(), f"{a} written"
        assert name in res.err

    return check


def stdout_has(*texts: str, without: tuple[str, ...] = ("\x1b",)):
    def check(res: Result, d: Path) -> None:
        for t in texts:
            assert t in res.out, res.out[-2000:]
        for w in without:
            assert w not in res.out, repr(res.out[-2000:])

    return check


def cache_reset_then_empty(res: Result, d: Path) -> None:
    again = run_process(["cache", "stats", "--cache", str(d / "cache" / "replies.sqlite"),
                         "--json"], env_for(d), d)
    assert again.code == 0, again.err
    assert json.loads(again.out)["entries"] == 0


def interrupted(res: Result, d: Path) -> None:
    assert res.extra["sent"], "the run ended before Ctrl-C could be sent"
    lines = (d / "out" / "items.jsonl").read_text().splitlines()
    assert lines and all(json.loads(ln)["item"] for ln in lines)  # finished items intact


def no_weights_noise(res: Result, d: Path) -> None:
    assert "Loading weights" not in res.err
    assert (d / "plan.json").is_file()


def resume_refused(res: Result, d: Path) -> None:
    assert json.loads((d / "out" / "run.json").read_text())["settings"]["llm"] == "random"


# ---------------------------------------------------------------------------- the cases
def cases() -> list[Case]:
    S = "scene.json"
    c: list[Case] = []

    def add(name, cause, prepare, code=2, needles=(), **kw):
        c.append(Case(name, cause, prepare, code, tuple(needles), **kw))

    # 1. usage errors: exit 2, one line, whatever the typer/click version
    add("usage_missing_argument", "1", lambda d, b: ["tidy"], needles=("missing", "scene"))
    add("usage_bad_int", "1", lambda d, b: ["tidy", scene(d), "-o", d / "p.json", "--top-k",
                                            "abc"], needles=("--top-k",), keep=(S,))
    add("usage_unknown_command", "1", lambda d, b: ["frobnicate"], needles=("frobnicate",))
    add("usage_scenes_zero", "1", lambda d, b: ["bench", "housekeep", "--scenes", "0"],
        needles=("--scenes",))
    add("usage_unknown_option", "1", lambda d, b: ["graph", "check", scene(d), "--frob"],
        needles=("--frob",))
    add("usage_option_without_value", "1",
        lambda d, b: ["tidy", scene(d), "-o", d / "p.json", "--threshold"],
        needles=("--threshold",))
    add("usage_bad_choice", "1",
        lambda d, b: ["graph", "import", "nosuchkind", scene(d), "-o", d / "x.json"],
        needles=("nosuchkind",))
    add("usage_unreadable_input", "1",
        lambda d, b: ["graph", "check", "/proc/self/mem"], needles=("/proc/self/mem", "read"))
    add("usage_input_missing", "1", lambda d, b: ["graph", "check", d / "nope.json"],
        needles=("nope.json", "no such file"))

    # 2. output paths: checked before any work, one line
    add("out_parent_is_file", "2",
        lambda d, b: ["plot", scene(d), "-o", old_file(d / "afile") / "x.png"],
        needles=("afile", "is a file"), keep=("afile", S))
    add("out_is_directory", "2",
        lambda d, b: [*["tidy", scene(d), "--llm", "random", "-o"], (d / "adir").mkdir() or
                      d / "adir"], needles=("adir", "folder"), keep=(S,))
    add("out_empty_path", "2", lambda d, b: ["apply", plan(d, b), "-o", ""],
        needles=("-o",), keep=("plan.json",))
    add("out_unwritable_folder", "2",
        lambda d, b: ["apply", plan(d, b), "-o", "/proc/tidyscene-hostile/tidied.json"],
        needles=("/proc/tidyscene-hostile",), keep=("plan.json",))
    add("out_report_is_directory", "2",
        lambda d, b: ["report", plan(d, b), "-o", (d / "r").mkdir() or d / "r"],
        needles=("folder",), keep=("plan.json",))
    add("out_heatmap_parent_file", "2",
        lambda d, b: ["heatmap", scene(d), "--activity", "make coffee", "--llm", "random",
                      "-o", old_file(d / "f") / "h.png"], needles=("is a file",), keep=("f",))
    add("out_import_empty", "2",
        lambda d, b: ["graph", "import", "housekeep", EPISODES, "--episode", "0", "-o", ""],
        needles=("-o",))
    add("out_merge_is_file", "2",
        lambda d, b: ["bench", "merge", run_dir(d, "r1", {"bench": "tidybot", "settings": {}},
                                                ""), "-o", old_file(d / "merged")],
        needles=("merged", "not a folder"), keep=("merged",))
    add("out_bench_out_is_file", "2",
        lambda d, b: ["bench", "tidybot", "--llm", "random", "--limit", "1", "--quiet",
                      "--out", old_file(d / "res")], needles=("res", "not a folder"),
        keep=("res",))

    # 3. markup and control characters in data and model replies
    add("markup_ids_printed", "3",
        lambda d, b: ["tidy", scene(d, _first_carriable_renamed("[/]cup[bold]", "[/bold]mug")),
                      "--llm", "random", "-o", d / "p.json"], code=0,
        check=stdout_has("[/]cup[bold]", "[/bold]mug"))
    add("ansi_category_stripped", "3",
        lambda d, b: ["detect", scene(d, _first_carriable_renamed(
            "cup_9", "\x1b[2J\x1b[31mred cup\x07")), "--llm", "random"], code=0,
        check=stdout_has("red cup"))
    add("newline_key_one_line", "3",
        lambda d, b: ["graph", "check", scene(d, lambda s: first(s, "carriable").update(
            {"bad\nkey\x1b[31m": 1}))], needles=("scene.json", "unknown field", "\\n"))
    add("markup_scene_name_check", "3",
        lambda d, b: ["graph", "check", scene(d, lambda s: s.update(name="[/][red]house"))],
        code=0, check=stdout_has("[/][red]house"))
    add("markup_model_reply", "3",
        lambda d, b: ["llm", "check", "--llm", "openai:m", "--base-url",
                      b["server"] + "/markup/v1"], code=0,
        check=stdout_has("[/] [/bold]", "ready"))

    # 4. numbers that pass validation but crash later
    add("box_1e308_check", "4",
        lambda d, b: ["graph", "check", scene(d, lambda s: first(s, "receptacle")["box"].update(
            center=[1e308, 0.0, 0.0]))], needles=("scene.json", "center", "within"))
    add("box_1e308_plot", "4",
        lambda d, b: ["plot", plan(d, b, lambda p: first(p["aeg"], "receptacle")["box"].update(
            extent=[1e308, 1.0, 1.0])), "-o", old_file(d / "pic.png")],
        needles=("plan.json", "$.aeg.objects"), keep=("pic.png",))
    add("score_1e999_report", "4",
        lambda d, b: ["report", _raw(d / "plan.json", b["plan_text"].replace(
            '"score": ', '"score": 1e999, "x": ', 1)), "-o", old_file(d / "r.html")],
        needles=("plan.json", "1e999"), keep=("r.html", "plan.json"))
    add("timeout_env_inf", "4",
        lambda d, b: ["llm", "check", "--llm", "openai:m", "--base-url", b["server"] + "/slow/v1"],
        env={"TIDYSCENE_TIMEOUT": "inf"}, needles=("TIDYSCENE_TIMEOUT",))
    add("timeout_option_inf", "4",
        lambda d, b: ["llm", "check", "--llm", "random", "--timeout", "inf"],
        needles=("--timeout",))
    add("threshold_nan", "4",
        lambda d, b: ["tidy", scene(d), "--llm", "random", "-o", old_file(d / "p.json"),
                      "--threshold", "nan"], needles=("--threshold", "finite"), keep=("p.json",))
    add("threshold_out_of_range", "4",
        lambda d, b: ["detect", scene(d), "--llm", "random", "--threshold", "-1"],
        needles=("--threshold",))
    add("near_negative", "4",
        lambda d, b: ["graph", "import", "housekeep", EPISODES, "--episode", "0", "-o",
                      d / "s.json", "--near", "-5"], needles=("--near", "> 0"))
    add("nan_camera_pose", "4",
        lambda d, b: ["graph", "build", frames_dir(d, " ".join(["nan"] * 16)), "-o",
                      d / "s.json"], needles=("pose.txt", "nan"))
    add("version_true_scene", "4",
        lambda d, b: ["graph", "check", scene(d, lambda s: s.update(version=True))],
        needles=("scene.json", "$.version"))
    add("version_true_plan", "4",
        lambda d, b: ["report", plan(d, b, lambda p: p.update(version=True)), "-o",
                      d / "r.html"], needles=("plan.json", "$.version"))
    add("threads_99999", "4", lambda d, b: ["graph", "check", scene(d)],
        env={"TIDYSCENE_THREADS": "99999"}, needles=("TIDYSCENE_THREADS",))
    add("threads_5000", "4", lambda d, b: ["graph", "check", scene(d)],
        env={"TIDYSCENE_THREADS": "5000"}, needles=("TIDYSCENE_THREADS",))
    add("threads_abc", "4", lambda d, b: ["graph", "check", scene(d)],
        env={"TIDYSCENE_THREADS": "abc"}, needles=("TIDYSCENE_THREADS", "whole number"))
    add("category_million_chars", "4",
        lambda d, b: ["plot", scene(d, lambda s: first(s, "receptacle").update(
            category="x" * 1_000_000)), "-o", d / "p.png"],
        needles=("scene.json", "category", "256"))
    add("negative_extent", "4",
        lambda d, b: ["graph", "check", scene(d, lambda s: first(s, "carriable")["box"].update(
            extent=[-1.0, 1.0, 1.0]))], needles=("extent", ">= 0"))

    # 5. deep nesting
    add("deep_scene", "5", lambda d, b: ["graph", "check", _raw(d / "deep.json", deep(1000))],
        needles=("deep.json", "nested"))
    add("deep_meta_in_scene", "5",
        lambda d, b: ["graph", "check", _raw(d / "deep.json", json.dumps(scene_data())[:-1]
                                              + ', "meta": {"x": ' + deep(900) + "}}")],
        needles=("deep.json", "nested"))
    add("deep_plan_report", "5",
        lambda d, b: ["report", _raw(d / "plan.json", deep(5000)), "-o", d / "r.html"],
        needles=("plan.json", "nested"))
    add("deep_conceptgraphs", "5",
        lambda d, b: ["graph", "import", "conceptgraphs", _raw(d / "cg.json", '{"objects": '
                                                              + deep(2000) + "}"),
                      "-o", d / "s.json"], needles=("cg.json", "nested"))
    add("deep_run_json_merge", "5",
        lambda d, b: ["bench", "merge", run_dir(d, "r1", deep(3000)), "-o", d / "m"],
        needles=("run.json", "nested"))
    add("deep_episode_file", "5",
        lambda d, b: ["graph", "import", "housekeep", _raw(d / "ep.json", '{"episodes": '
                                                          + deep(1500) + "}"),
                      "--episode", "0", "-o", d / "s.json"], needles=("ep.json", "nested"))

    # 6. servers that answer 200 with something else
    for route, needle in (("html", "text"), ("foo", "without choices"),
                          ("notjson", "not an openai chat reply")):
        add(f"server_200_{route}", "6",
            lambda d, b, r=route: ["llm", "check", "--llm", "openai:m", "--base-url",
                                   f"{b['server']}/{r}/v1"], code=3, needles=(needle,))
    add("server_banana_detect", "6",
        lambda d, b: ["detect", scene(d), "--llm", "openai:m", "--base-url",
                      b["server"] + "/banana/v1", "--mode", "likelihood"], code=4,
        needles=("banana", "none of the"))
    add("server_banana_tidy_keeps_plan", "6",
        lambda d, b: ["tidy", scene(d), "--llm", "openai:m", "--base-url",
                      b["server"] + "/banana/v1", "--fast", "-o", old_file(d / "p.json")],
        code=4, needles=("banana",), keep=("p.json", S))
    add("server_bad_logprobs", "6",
        lambda d, b: ["detect", scene(d), "--llm", "openai:m", "--base-url",
                      b["server"] + "/badlogprobs/v1", "--mode", "likelihood", "--no-cache"],
        code=3, needles=("logprobs",))

    # 7. a damaged reply cache
    add("cache_stats_damaged", "7",
        lambda d, b: ["cache", "stats", "--cache", corrupt_cache(d / "cache" / "replies.sqlite")],
        needles=("replies.sqlite", "damaged", "cache clear"))
    add("cache_tidy_damaged", "7",
        lambda d, b: [corrupt_cache(d / "cache" / "replies.sqlite") and "tidy", scene(d),
                      "--llm", "openai:m", "--base-url", b["server"] + "/banana/v1", "--fast",
                      "-o", old_file(d / "p.json")],
        needles=("replies.sqlite", "damaged"), keep=("p.json",))
    add("cache_clear_damaged", "7",
        lambda d, b: ["cache", "clear", "--cache", corrupt_cache(d / "cache" / "replies.sqlite")],
        code=0, check=cache_reset_then_empty)
    add("cache_not_a_database", "7",
        lambda d, b: ["cache", "stats", "--cache", _raw(d / "junk.sqlite", "garbage " * 100)],
        needles=("junk.sqlite", "damaged"))

    # 8. benchmark folders: resume only the same run; broken run.json in merge
    add("bench_resume_other_llm", "8",
        lambda d, b: [shutil.copytree(b["bench_out"], d / "out") and "bench", "housekeep",
                      "--episodes", EPISODES, "--llm", "random:1", "--methods", "ours",
                      "--episodes-per-scene", "1", "--out", d / "out", "--quiet"],
        needles=("run.json", "llm='random'", "llm='random:1'"),
        keep=("out/run.json", "out/items.jsonl", "out/results.json"), check=resume_refused)
    add("bench_merge_garbled", "8",
        lambda d, b: ["bench", "merge", run_dir(d, "r1", '{"bench": "tidybot", "sett'), "-o",
                      d / "m"], needles=("run.json", "json"))
    add("bench_merge_empty_object", "8",
        lambda d, b: ["bench", "merge", run_dir(d, "r1", {}), "-o", d / "m"],
        needles=("run.json", "not a benchmark run"))
    add("bench_merge_bad_record", "8",
        lambda d, b: ["bench", "merge", run_dir(d, "r1", {"bench": "tidybot", "settings": {}},
                                                '{"x": 1}\n{"method": "ours"}\n'), "-o",
                      d / "m"], needles=("items.jsonl", "line 1"))
    add("bench_threshold_nan", "8",
        lambda d, b: ["bench", "housekeep", "--threshold", "nan", "--out", d / "o"],
        needles=("--threshold",))
    add("bench_error_names_user_file", "11",
        lambda d, b: ["bench", "housekeep", "--episodes", bench_episode_file(d), "--llm",
                      "random", "--methods", "ours", "--episodes-per-scene", "1", "--out",
                      d / "o", "--quiet"],
        needles=("broken_episodes.json.gz", "$.episodes[0].recs_pos"))

    # 9. apply validates the plan
    def move(p, obj, to, frm=None):
        p["moves"] = [{"object": obj, "from": frm, "to": to, "ranking": [to]}]

    def dup_id(p):
        objs = p["aeg"]["objects"]
        objs.insert(1, dict(objs[0]))

    def unknown_room(p):
        first(p["aeg"], "carriable")["room"] = "attic_9"

    def onto_itself(p):
        r = first(p["aeg"], "receptacle")["id"]
        move(p, r, r)

    def duplicated(p):
        aeg = p["aeg"]
        cid = first(aeg, "carriable")["id"]
        recs = [o["id"] for o in aeg["objects"] if o["type"] == "receptacle"]
        p["moves"] = [{"object": cid, "to": recs[0], "ranking": [recs[0]]},
                      {"object": cid, "to": recs[1], "ranking": [recs[1]]}]

    def to_carriable(p):
        cs = [o["id"] for o in p["aeg"]["objects"] if o["type"] == "carriable"]
        move(p, cs[0], cs[1])

    for name, mutate, needles in (
        ("apply_duplicate_ids", dup_id, ("duplicate object id", "$.aeg.objects[1].id")),
        ("apply_unknown_room", unknown_room, ("unknown room", "attic_9")),
        ("apply_version_99", lambda p: p.update(version=99), ("version", "99")),
        ("apply_onto_itself", onto_itself, ("itself", "$.moves[0]")),
        ("apply_duplicated_move", duplicated, ("twice", "$.moves[1]")),
        ("apply_target_not_receptacle", to_carriable, ("not a receptacle", "$.moves[0].to")),
    ):
        add(name, "9",
            lambda d, b, m=mutate: ["apply", plan(d, b, m), "-o", old_file(d / "tidied.json")],
            needles=("plan.json", *needles), keep=("plan.json", "tidied.json"))

    # 10. outputs never overwrite the command's inputs; PNG names are honest
    add("tidy_onto_its_scene", "10",
        lambda d, b: ["tidy", scene(d), "--llm", "random", "-o", d / S],
        needles=("overwrite the input",), keep=(S,))
    add("enhance_onto_its_scene", "10",
        lambda d, b: ["enhance", scene(d), "--llm", "random", "-o", d / S],
        needles=("overwrite the input",), keep=(S,))
    add("report_same_as_output", "10",
        lambda d, b: ["tidy", scene(d), "--llm", "random", "-o", old_file(d / "x.json"),
                      "--report", d / "x.json"], needles=("same file",), keep=("x.json", S))
    add("apply_onto_its_plan", "10",
        lambda d, b: ["apply", plan(d, b), "-o", d / "plan.json"],
        needles=("overwrite the input",), keep=("plan.json",))
    add("report_onto_its_plan", "10",
        lambda d, b: ["report", plan(d, b), "-o", d / "plan.json"],
        needles=("overwrite the input",), keep=("plan.json",))
    add("heatmap_onto_input", "10",
        lambda d, b: ["heatmap", _raw(d / "s.png", json.dumps(scene_data())), "--activity",
                      "cook", "--llm", "random", "-o", d / "s.png"],
        needles=("overwrite the input",), keep=("s.png",))
    add("import_truth_same_as_output", "10",
        lambda d, b: ["graph", "import", "housekeep", EPISODES, "--episode", "0", "-o",
                      d / "x.json", "--truth", d / "x.json"], needles=("same file",))
    add("plot_flag_json_name", "10",
        lambda d, b: ["tidy", scene(d), "--llm", "random", "-o", d / "p.json", "--plot",
                      d / "x.json"], needles=("--plot", ".png"))
    add("plot_bare_name_written_exactly", "10",
        lambda d, b: ["plot", scene(d), "-o", d / "picture"], code=0,
        check=wrote_png("picture", absent=("picture.png",)))
    add("plot_failure_keeps_old_png", "10",
        lambda d, b: ["plot", scene(d, lambda s: s.update(format="nope")), "-o",
                      old_file(d / "pic.png")], needles=("$.format",), keep=("pic.png",))

    # 11. signals, pipes, timeouts, noise
    add("ctrl_c_resumable", "11",
        lambda d, b: ["bench", "housekeep", "--episodes", EPISODES, "--llm", "random",
                      "--methods", "ours,random", "--episodes-per-scene", "40", "--out",
                      d / "out", "--quiet"],
        code=130, needles=("interrupted", "rerun resumes"), run=interrupt_after_first_item,
        check=interrupted)
    add("broken_pipe", "11", lambda d, b: ["graph", "check", scene(d)], code=0,
        run=closed_stdout)
    add("llm_check_honours_timeout_env", "11",
        lambda d, b: ["llm", "check", "--llm", "openai:m", "--base-url", b["server"] + "/slow/v1"],
        env={"TIDYSCENE_TIMEOUT": "0.5"}, code=3, needles=("0.5 s",))
    add("no_loading_weights_noise", "11",
        lambda d, b: ["tidy", scene(d), "--llm", "prior", "-o", d / "plan.json"], code=0,
        check=no_weights_noise)
    return c


def _raw(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


CASES = cases()


@pytest.fixture(scope="module")
def results(tmp_path_factory, sigint_default):
    """Every case's result, the commands started with Ctrl-C at its default (``sigint_default``)."""
    yield from _results(tmp_path_factory.mktemp("hostile"))


def _results(root: Path):
    with hostile_server() as url:
        made = root / "_base"
        made.mkdir()
        env = env_for(made)
        base_plan = run_process(["tidy", EXAMPLE, "--llm", "random", "-o", made / "plan.json"],
                                env, made)
        assert base_plan.code == 0, base_plan.err
        bench = run_process(["bench", "housekeep", "--episodes", EPISODES, "--llm", "random",
                             "--methods", "ours", "--episodes-per-scene", "1", "--out",
                             made / "bench", "--quiet"], env, made)
        assert bench.code == 0, bench.err
        base = {"server": url, "plan_text": (made / "plan.json").read_text(),
                "bench_out": made / "bench"}
        yield run_all(CASES, base, root, workers=min(6, (os.cpu_count() or 2) + 2)), root


def test_every_cause_is_covered():
    causes = {c.cause for c in CASES}
    assert causes == {str(i) for i in range(1, 12)}
    assert len(CASES) >= 60


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_hostile(case: Case, results):
    got, root = results
    res = got[case.name]
    assert_case(case, res)
    if case.check is not None:
        case.check(res, root / case.name)


def test_cache_file_sqlite_is_real():
    """The damaged-cache cases damage a real SQLite file (not a file that merely looks like one)."""
    import tempfile

    with tempfile.TemporaryDirectory() as t:
        p = corrupt_cache(Path(t) / "r.sqlite")
        with pytest.raises(sqlite3.DatabaseError):
            sqlite3.connect(p).execute("SELECT COUNT(*), MAX(reply) FROM replies").fetchall()
