"""More hostile input through the installed console script: start-up and stream faults,
silently wrong results, nonsense scenes, the vector cache, narrow terminals, odd servers.

Same harness and promises as ``test_hostile_cli.py`` (exit code, one error line naming the
file and the problem, no traceback, inputs intact); every case runs at once on a few threads.
"""

from __future__ import annotations

import gzip
import json
import os
import re
import shutil
import signal
import subprocess
import time
from pathlib import Path
from typing import Any

import pytest
from hostile import (
    EPISODES,
    EXAMPLE,
    EXE,
    ROOT,
    ROUTES,
    Case,
    Result,
    assert_case,
    env_for,
    hostile_server,
    run_all,
    run_process,
)

pytestmark = pytest.mark.timeout(2400)  # the module fixture runs every case at once

TRUTH = ROOT / "examples" / "merom_1_ep0.truth.json"
OTHER_HOUSE = EPISODES.with_name("train__Pomaria_0_int.json.gz")

# servers that answer with what no chat reply holds
ROUTES["/nullneg"] = ("application/json", json.dumps({
    "id": "x", "object": "chat.completion", "created": 0, "model": "m",
    "choices": [{"index": 0, "finish_reason": "stop",
                 "message": {"role": "assistant", "content": None}}],
    "usage": {"prompt_tokens": -5, "completion_tokens": -2, "total_tokens": -7}}).encode(), 0.0)
ROUTES["/null"] = ("application/json", json.dumps({
    "id": "x", "object": "chat.completion", "created": 0, "model": "m",
    "choices": [{"index": 0, "finish_reason": "stop",
                 "message": {"role": "assistant", "content": None}}],
    "usage": {"prompt_tokens": 5, "completion_tokens": 0, "total_tokens": 5}}).encode(), 0.0)


# ---------------------------------------------------------------------------- builders
def data() -> dict[str, Any]:
    return json.loads(EXAMPLE.read_text(encoding="utf-8"))


def write(path: Path, obj: Any) -> Path:
    path.write_text(obj if isinstance(obj, str) else json.dumps(obj), encoding="utf-8")
    return path


def scene(d: Path, mutate=None, name: str = "scene.json") -> Path:
    g = data()
    if mutate is not None:
        mutate(g)
    return write(d / name, g)


def ids(g: dict[str, Any], kind: str) -> list[str]:
    return [o["id"] for o in g["objects"] if o["type"] == kind]


def obj(g: dict[str, Any], oid: str) -> dict[str, Any]:
    return next(o for o in g["objects"] if o["id"] == oid)


def unsupported(g: dict[str, Any], *oids: str) -> None:
    """Drop every on/support edge of ``oids`` (so a test adds exactly the edges it means)."""
    g["relations"] = [r for r in g["relations"] if not (
        r["kind"] in ("on", "support") and (r["source"] in oids or r["target"] in oids))]


def rests_on(g: dict[str, Any], a: str, b: str) -> None:
    g["relations"].append({"kind": "on", "source": a, "target": b})


def renamed(old: str, new: str):
    def mutate(g: dict[str, Any]) -> None:
        obj(g, old)["id"] = new
        for r in g["relations"]:
            for end in ("source", "target"):
                if r[end] == old:
                    r[end] = new
        for a in g.get("areas", []):
            a["members"] = [new if m == old else m for m in a["members"]]

    return mutate


def first_carriable() -> str:
    return ids(data(), "carriable")[0]


def receptacles() -> list[str]:
    return ids(data(), "receptacle")


def with_examples(*pairs: tuple[str, str]):
    def mutate(g: dict[str, Any]) -> None:
        g["preferences"] = {"examples": [{"object": o, "receptacle": r} for o, r in pairs]}

    return mutate


def episodes_changed(d: Path) -> Path:
    """A file named like the bundled Merom episodes, with one episode fewer: another file."""
    with gzip.open(EPISODES, "rt", encoding="utf-8") as f:
        eps = json.load(f)
    eps["episodes"] = eps["episodes"][:-1]
    p = d / EPISODES.name
    p.write_bytes(gzip.compress(json.dumps(eps).encode()))
    return p


def truth_without_moved(d: Path, plan_text: str) -> Path:
    moved = {m["object"] for m in json.loads(plan_text)["moves"]}
    t = json.loads(TRUTH.read_text(encoding="utf-8"))
    assert moved & {i["object"] for i in t["items"]}, "the plan moves nothing the truth holds"
    t["items"] = [i for i in t["items"] if i["object"] not in moved]
    return write(d / "truth.json", t)


def prior_tidy_first(d: Path, *extra: str) -> None:
    """A ``tidy --llm prior`` in this case's folder, to fill its cache with vectors."""
    r = run_process(["tidy", scene(d), "--llm", "prior", "-o", d / "first.json", *extra],
                    env_for(d), d, timeout=1800)  # MiniLM on a loaded machine
    assert r.code == 0, r.err


# ---------------------------------------------------------------------------- runners
def importtime_lines(err: str) -> tuple[list[str], str]:
    lines = err.splitlines()
    return [ln for ln in lines if ln.startswith("import time:")], \
        "\n".join(ln for ln in lines if not ln.startswith("import time:"))


def ctrl_c_once_imported(module: str):
    """Ctrl-C as soon as ``module`` has been imported (``-X importtime`` says when, on
    stderr): inside the command's start-up, at a known point instead of a guessed delay."""

    def run(args: list[str], env: dict[str, str], cwd: Path) -> Result:
        t0 = time.monotonic()
        p = subprocess.Popen([str(EXE), *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env={**env, "PYTHONPROFILEIMPORTTIME": "1"}, cwd=cwd)
        seen: list[str] = []
        sent = False
        assert p.stderr is not None
        for line in p.stderr:
            seen.append(line)
            if not sent and re.search(rf"\|\s+{re.escape(module)}\s*$", line):
                p.send_signal(signal.SIGINT)
                sent = True
        out = p.stdout.read() if p.stdout else ""
        p.wait(timeout=300)
        _, err = importtime_lines("".join(seen))
        return Result(p.returncode, out, err, time.monotonic() - t0, extra={"sent": sent})

    return run


def stderr_closed(args: list[str], env: dict[str, str], cwd: Path) -> Result:
    """``tidyscene ... 2>&-``: the command starts with no descriptor 2 at all."""
    t0 = time.monotonic()
    p = subprocess.run([str(EXE), *args], stdout=subprocess.PIPE, text=True, env=env, cwd=cwd,
                       timeout=600, preexec_fn=lambda: os.close(2))  # noqa: PLW1509
    return Result(p.returncode, p.stdout, "", time.monotonic() - t0)


def stderr_on_a_terminal(size: tuple[int, int] | None):
    """The command with its stderr on a pseudo-terminal, as a person at a terminal sees it
    (progress bars are drawn on a terminal only): ``size`` (columns, lines) set as a terminal
    window sets it, or None for a terminal that reports no size (0 x 0: ``docker run -t``,
    ``script``), which once made every bar invisible."""

    def run(args: list[str], env: dict[str, str], cwd: Path) -> Result:
        return _on_a_terminal(args, env, cwd, size)

    return run


def _on_a_terminal(args: list[str], env: dict[str, str], cwd: Path,
                   size: tuple[int, int] | None) -> Result:
    import fcntl
    import pty
    import struct
    import termios

    t0 = time.monotonic()
    master, slave = pty.openpty()
    if size is not None:
        fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", size[1], size[0], 0, 0))
    env = {k: v for k, v in env.items() if k not in ("COLUMNS", "LINES")}  # the terminal's
    p = subprocess.Popen([str(EXE), *args], stdout=subprocess.PIPE, stderr=slave, text=True,
                         env=env, cwd=cwd)
    os.close(slave)
    chunks: list[bytes] = []
    while True:
        try:
            got = os.read(master, 65536)
        except OSError:  # the terminal's other end closed: the command ended
            break
        if not got:
            break
        chunks.append(got)
    out = p.stdout.read() if p.stdout else ""
    p.wait(timeout=600)
    os.close(master)
    err = b"".join(chunks).decode("utf-8", "replace")
    return Result(p.returncode, out, err, time.monotonic() - t0)


def many_examples(n: int):
    def mutate(g: dict[str, Any]) -> None:
        recs = ids(g, "receptacle")
        g["preferences"] = {"examples": [
            {"object": f"keepsake number {i} of set {i % 37}", "receptacle": recs[i % len(recs)]}
            for i in range(n)]}

    return mutate


# ---------------------------------------------------------------------------- checks
def was_sent(res: Result, d: Path) -> None:
    assert res.extra["sent"], "the module was never imported: the signal was not sent"


def plan_written(name: str = "plan.json"):
    def check(res: Result, d: Path) -> None:
        assert json.loads((d / name).read_text(encoding="utf-8"))["moves"] is not None

    return check


def ascii_plan(res: Result, d: Path) -> None:
    plan_written()(res, d)
    assert "tasse" in res.out and "\\xe0" in res.out  # the id, escaped on an ASCII stdout


def ascii_json(res: Result, d: Path) -> None:
    doc = json.loads(res.out)  # valid JSON on an ASCII stdout: \\u escapes, not \\x ones
    assert "tasse_\u00e0_caf\u00e9" in json.dumps(doc, ensure_ascii=False)


def one_house(res: Result, d: Path) -> None:
    got = json.loads((d / "out" / "results.json").read_text())
    assert got["methods"]["ours"]["counts"]["episodes"] == 1, got["methods"]["ours"]["counts"]
    run = json.loads((d / "out" / "run.json").read_text())
    assert set(run["settings"]["episode_files"]) == {"Merom_1_int", "Pomaria_0_int"}


def vectors_reported(res: Result, d: Path) -> None:
    v = json.loads(res.out)["vectors"]
    assert v["files"] >= 1 and v["texts"] >= 1 and v["bytes"] > 0, v
    assert Path(v["folder"]) == d / "cache"


def vectors_cleared(res: Result, d: Path) -> None:
    assert json.loads(res.out)["vectors"]["removed_files"] >= 1
    assert not list((d / "cache").glob("*.npz"))
    again = run_process(["cache", "stats", "--json"], env_for(d), d)
    assert json.loads(again.out)["vectors"]["files"] == 0


def vectors_bounded(res: Result, d: Path) -> None:
    files = list((d / "cache").glob("*.npz"))
    assert files
    # padded to the longest text, the 100,000-character one made every text 400 kB
    assert sum(f.stat().st_size for f in files) < 3_000_000, [f.stat().st_size for f in files]


def warned_unusable_cache(res: Result, d: Path) -> None:
    assert "cache folder" in res.err and "cannot be used" in res.err, res.err[-2000:]
    assert res.err.count("cannot be used") == 1
    assert (d / "plan.json").is_file()


def progress_shown(res: Result, d: Path) -> None:
    bars = re.findall(r"embedding preference examples:\s+\d+%\|", res.err)
    assert bars, res.err[-2000:]  # drawn (with its share done), not just named
    assert (d / "plan.json").is_file()


def narrow_table(res: Result, d: Path) -> None:
    assert "objects: carriable" in res.out and "rooms" in res.out, res.out


def heat_scale(res: Result, d: Path) -> None:
    doc = json.loads(res.out)
    scores = list(doc["scores"].values())
    lo, hi = doc["scale"]
    assert lo == pytest.approx(min(scores)) and hi == pytest.approx(max(scores)), doc["scale"]


def no_even_claim(res: Result, d: Path) -> None:
    text = (d / "out" / "report.md").read_text(encoding="utf-8")
    assert "designs are chosen" not in text
    assert "mine.yml" in text


def output(*texts: str, absent: tuple[str, ...] = ()):
    def check(res: Result, d: Path) -> None:
        for t in texts:
            assert t in res.out, res.out[-2000:]
        for a in absent:
            assert a not in res.out + res.err

    return check


def readme_relate_args(d: Path) -> list[str]:
    """The user docs' own ``graph relate scene.json ...`` example, run as written in a folder
    that has the ``scene.json`` it names."""
    scene(d)
    docs = [d for d in (ROOT / "README.md", ROOT / "docs" / "usage.md") if d.is_file()]
    lines = [ln for doc in docs for ln in doc.read_text(encoding="utf-8").splitlines()
             if ln.strip().startswith("tidyscene graph relate scene.json")]
    assert lines, "the docs no longer show graph relate on scene.json"
    return lines[0].split("#", 1)[0].split()[1:]


def own_scenarios(d: Path) -> Path:
    import yaml

    from tidyscene.paths import TIDYBOT_SCENARIOS

    every = yaml.safe_load(TIDYBOT_SCENARIOS.read_text(encoding="utf-8"))
    p = d / "mine.yml"
    p.write_text(yaml.safe_dump(every[:2]), encoding="utf-8")
    return p


# ---------------------------------------------------------------------------- the cases
def cases() -> list[Case]:
    c: list[Case] = []
    S = "scene.json"
    cup = first_carriable()
    r0, r1 = receptacles()[:2]

    def add(name, cause, prepare, code=2, needles=(), **kw):
        kw.setdefault("timeout", 1800.0)  # several run MiniLM, all at once
        c.append(Case(name, cause, prepare, code, tuple(needles), **kw))

    # 3. tracebacks: Ctrl-C while starting, an ASCII terminal, a closed stderr
    for module in ("typer", "tidyscene.cli.common"):  # typer: this module; common: subcommands
        add(f"ctrl_c_importing_{module.replace('.', '_')}", "3",
            lambda d, b: ["graph", "check", scene(d)], code=130, needles=("interrupted",),
            run=ctrl_c_once_imported(module), check=was_sent, keep=(S,))
    add("ascii_terminal_non_ascii_id", "3",
        lambda d, b: ["tidy", scene(d, renamed(cup, "tasse_\u00e0_caf\u00e9")), "--llm",
                      "random", "-o", d / "plan.json"], code=0,
        env={"PYTHONIOENCODING": "ascii"}, check=ascii_plan)
    add("ascii_terminal_json", "3",
        lambda d, b: ["detect", scene(d, renamed(cup, "tasse_\u00e0_caf\u00e9")), "--llm",
                      "random", "--json"], code=0, env={"PYTHONIOENCODING": "ascii"},
        check=ascii_json)
    add("stderr_closed_still_plans", "3",
        lambda d, b: ["tidy", scene(d), "--llm", "random", "-o", d / "plan.json"], code=0,
        run=stderr_closed, check=plan_written())

    # 6. silently wrong results
    add("bench_resume_other_house", "6",
        lambda d, b: [shutil.copytree(b["bench_out"], d / "out") and "bench", "housekeep",
                      "--episodes", OTHER_HOUSE, "--llm", "random", "--methods", "ours",
                      "--episodes-per-scene", "1", "--out", d / "out", "--quiet"], code=0,
        check=one_house)
    add("bench_resume_changed_file", "6",
        lambda d, b: [shutil.copytree(b["bench_out"], d / "out") and "bench", "housekeep",
                      "--episodes", episodes_changed(d), "--llm", "random", "--methods",
                      "ours", "--episodes-per-scene", "1", "--out", d / "out", "--quiet"],
        needles=("run.json", "Merom_1_int", "another episode file"),
        keep=("out/run.json", "out/items.jsonl", "out/results.json"))
    add("score_truth_lacks_moved", "6",
        lambda d, b: ["score", write(d / "plan.json", b["plan_text"]), "--truth",
                      truth_without_moved(d, b["plan_text"])],
        needles=("truth.json", "says nothing about"), keep=("plan.json", "truth.json"))

    # 7. nonsense scenes
    def centre(v):
        return lambda g: obj(g, r0)["box"].update(center=v)

    add("coordinate_boolean", "7", lambda d, b: ["graph", "check", scene(d, centre(
        [True, 0.0, 0.0]))], needles=("scene.json", "center", "number", "bool"))
    add("coordinate_string", "7", lambda d, b: ["graph", "check", scene(d, lambda g: obj(
        g, r0)["box"].update(extent=["1", 1, 1]))], needles=("scene.json", "extent", "str"))
    add("category_spaces", "7", lambda d, b: ["graph", "check", scene(d, lambda g: obj(
        g, cup).update(category="   "))], needles=("scene.json", "category", "spaces"))
    add("room_category_empty_spaces", "7", lambda d, b: ["graph", "check", scene(
        d, lambda g: g["rooms"][0].update(category=" \t"))], needles=("$.rooms[0].category",))
    add("zero_width_id", "7", lambda d, b: ["graph", "check", scene(d, renamed(
        cup, cup[:3] + "\u200b" + cup[3:]))], needles=("scene.json", "U+200B", "alike"))

    def cycle(g):
        unsupported(g, r0, r1)
        rests_on(g, r0, r1)
        rests_on(g, r1, r0)

    def two_supports(g):
        now = next(r["target"] for r in g["relations"] if r["kind"] == "on"
                   and r["source"] == cup)
        rests_on(g, cup, r1 if now != r1 else r0)

    def receptacle_on_carriable(g):
        unsupported(g, r0)
        rests_on(g, r0, cup)

    def carriable_on_carriable(g):
        a, b2 = ids(g, "carriable")[:2]
        unsupported(g, b2)
        rests_on(g, b2, a)

    add("on_cycle_check", "7", lambda d, b: ["graph", "check", scene(d, cycle)],
        needles=("scene.json", "circle", r0, r1))
    add("on_cycle_tidy", "7", lambda d, b: ["tidy", scene(d, cycle), "--llm", "random", "-o",
                                            d / "p.json"], needles=("circle",), keep=(S,))
    add("two_supports", "7", lambda d, b: ["graph", "check", scene(d, two_supports)],
        needles=("rests on both", cup))
    add("receptacle_on_carriable", "7",
        lambda d, b: ["graph", "check", scene(d, receptacle_on_carriable)],
        needles=("carriables hold nothing", r0))
    add("carriable_on_carriable_tidy", "7",
        lambda d, b: ["tidy", scene(d, carriable_on_carriable), "--llm", "random", "-o",
                      d / "p.json"], needles=("carriables hold nothing",))
    add("house_in_millimetres", "7",
        lambda d, b: ["graph", "check", scene(d, centre([3000.0, 1000.0, 1.0]))],
        needles=("scene.json", r0, "wide", "metres"))
    add("house_in_millimetres_tidy", "7",
        lambda d, b: ["tidy", scene(d, centre([3000.0, 1000.0, 1.0])), "--llm", "random", "-o",
                      d / "p.json"], needles=(r0, "metres"))
    add("contradictory_examples", "7",
        lambda d, b: ["graph", "check", scene(d, with_examples(("toy car", r0),
                                                              ("Toy car", r1)))],
        needles=("$.preferences.examples[1]", "contradicts", r0, r1))
    add("duplicate_json_key", "7",
        lambda d, b: ["graph", "check", write(d / S, json.dumps(data())[:-1]
                                              + ', "name": "again"}')],
        needles=("scene.json", "duplicate key", "'name'"), keep=(S,))
    add("duplicate_yaml_key", "7",
        lambda d, b: ["tidy", scene(d), "--llm", "random", "-o", d / "p.json", "--preferences",
                      write(d / "prefs.yaml", f"examples:\n  - {{object: mug, receptacle: {r0}}}"
                            f"\nexamples:\n  - {{object: cup, receptacle: {r1}}}\n")],
        needles=("prefs.yaml", "duplicate key", "'examples'", "line 3"))

    # 8. the vector cache
    add("cache_stats_vectors", "8",
        lambda d, b: [prior_tidy_first(d) or "cache", "stats", "--json"], code=0,
        check=vectors_reported)
    add("cache_clear_vectors", "8",
        lambda d, b: [prior_tidy_first(d) or "cache", "clear", "--json"], code=0,
        check=vectors_cleared)
    add("vector_cache_not_padded", "8",
        lambda d, b: ["tidy", scene(d, with_examples(("x" * 100_000, r0), ("toy car", r1))),
                      "--llm", "prior", "-o", d / "plan.json"], code=0, check=vectors_bounded)
    add("cache_folder_unusable", "8",
        lambda d, b: [(d / "afile").write_text("x") and "tidy", scene(d), "--llm", "prior",
                      "-o", d / "plan.json", "--no-cache"], code=0,
        env={"TIDYSCENE_CACHE_DIR": "{case}/afile/cache"}, check=warned_unusable_cache)

    # 9. progress for long preference work (on a sized terminal and on one that reports no
    # size); tables at any width
    for label, size in (("sized", (100, 30)), ("sizeless", None)):
        add(f"progress_bar_on_a_{label}_terminal", "9",
            lambda d, b: ["tidy", scene(d, many_examples(300)), "--llm", "prior", "-o",
                          d / "plan.json"], code=0, run=stderr_on_a_terminal(size),
            check=progress_shown)
    add("columns_10", "9", lambda d, b: ["graph", "check", scene(d)], code=0,
        env={"COLUMNS": "10"}, check=narrow_table)

    # 10. minor
    add("llm_check_null_negative", "10",
        lambda d, b: ["llm", "check", "--llm", "openai:m", "--base-url",
                      b["server"] + "/nullneg/v1"], code=3, needles=("usage", "-5"))
    add("llm_check_null_content", "10",
        lambda d, b: ["llm", "check", "--llm", "openai:m", "--base-url",
                      b["server"] + "/null/v1"], code=3, needles=("no text",))
    add("is_a_other", "10",
        lambda d, b: ["prefer", scene(d), ids(data(), "other")[0], r0],
        needles=("neither a carriable nor a receptacle",), keep=(S,))

    # newcomer: the README's example, the heatmap's scale, a user's own TidyBot file
    add("readme_relate_example", "new", lambda d, b: readme_relate_args(d), code=0,
        keep=(S,))
    add("heatmap_scale_is_the_scores", "new",
        lambda d, b: ["heatmap", scene(d), "--activity", "make coffee", "--llm", "prior",
                      "-o", d / "h.png", "--json"], code=0, check=heat_scale)
    add("bench_tidybot_own_file", "new",
        lambda d, b: ["bench", "tidybot", "--scenarios", own_scenarios(d), "--llm", "random",
                      "--methods", "ours", "--out", d / "out", "--quiet"], code=0,
        check=no_even_claim)
    return c


CASES = cases()


@pytest.fixture(scope="module")
def results(tmp_path_factory, sigint_default):
    """Every case's result, the commands started with Ctrl-C at its default (``sigint_default``)."""
    root = tmp_path_factory.mktemp("hostile_input")
    with hostile_server() as url:
        made = root / "_base"
        made.mkdir()
        env = env_for(made)
        base_plan = run_process(["tidy", EXAMPLE, "--llm", "random", "-o",
                                 made / "plan.json"], env, made)
        assert base_plan.code == 0, base_plan.err
        bench = run_process(["bench", "housekeep", "--episodes", EPISODES, "--llm",
                             "random", "--methods", "ours", "--episodes-per-scene", "1",
                             "--out", made / "bench", "--quiet"], env, made)
        assert bench.code == 0, bench.err
        base = {"server": url, "plan_text": (made / "plan.json").read_text(),
                "bench_out": made / "bench"}
        for case in CASES:  # a case's folder in its environment
            case.env = {k: v.replace("{case}", str(root / case.name))
                        for k, v in case.env.items()}
        yield run_all(CASES, base, root, workers=min(6, (os.cpu_count() or 2) + 2)), root


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_hostile_input(case: Case, results):
    got, root = results
    res = got[case.name]
    assert_case(case, res)
    if case.check is not None:
        case.check(res, root / case.name)


def test_every_cause_has_cases():
    assert {c.cause for c in CASES} == {"3", "6", "7", "8", "9", "10", "new"}
