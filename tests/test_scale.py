"""Runs spread over Ray, against a real local Ray instance (one, shared by the module's tests).

A benchmark run with ``--ray`` leaves the results file of the same run without it; a worker
process killed mid-task is retried and the run completes; a resumed run does only what is
missing; a cluster address that does not answer is one line and exit 3; without ``--ray``,
Ray is not even imported.
"""

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from tidyscene.bench.episodes import bundled_episode_files
from tidyscene.bench.runs import ITEMS_FILE, Run, read_items
from tidyscene.cli import run_captured
from tidyscene.errors import InputError
from tidyscene.scale import (
    LOCAL,
    TasksFailed,
    expand_ray_flag,
    is_address,
    run_items,
    take_turns,
)

ray = pytest.importorskip("ray")

SRC = str(Path(__file__).resolve().parents[1] / "src")
TRAIN = [str(p) for p in bundled_episode_files(("train",))[:2]]
BENCH = ["bench", "housekeep", "--episodes", *TRAIN, "--episodes-per-scene", "2", "--messy", "2",
         "--methods", "random,housekeep-glove-cm", "--seed", "1", "--quiet", "--json"]


@pytest.fixture(scope="module")
def local_ray():
    """One Ray instance for the module (start-up costs seconds); ``--ray`` joins it."""
    ray.init(address="local", num_cpus=2, include_dashboard=False, logging_level="ERROR")
    yield
    ray.shutdown()


def _bench(out: Path, *extra: str):
    r = run_captured([*BENCH, "--out", str(out), *extra])
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def _sorted_items(out: Path) -> list[str]:
    return sorted(json.dumps(r, sort_keys=True) for r in read_items(out))


def test_ray_flag_takes_an_address_only_when_one_follows():
    assert expand_ray_flag(["tidy", "--ray", "a.json"]) == ["tidy", f"--ray={LOCAL}", "a.json"]
    assert expand_ray_flag(["x", "--ray", "--out", "d"]) == ["x", "--ray=local", "--out", "d"]
    assert expand_ray_flag(["x", "--ray"]) == ["x", "--ray=local"]
    assert expand_ray_flag(["x", "--ray", "auto"]) == ["x", "--ray", "auto"]
    assert expand_ray_flag(["x", "--ray", "10.1.2.3:6379"]) == ["x", "--ray", "10.1.2.3:6379"]
    assert expand_ray_flag(["--", "--ray"]) == ["--", "--ray"]
    for good in ("auto", "ray://head:10001", "127.0.0.1:6379", "[::1]:6379", "local"):
        assert is_address(good)
    for bad in ("scene.json", "x:y", "ray://", "plans/a.json"):
        assert not is_address(bad)


def test_ray_run_gives_the_same_results_file_and_resumes(tmp_path, local_ray):
    plain = _bench(tmp_path / "plain")
    on_ray = _bench(tmp_path / "ray", "--ray")
    assert on_ray["methods"] == plain["methods"]
    a = (tmp_path / "plain" / "results.json").read_bytes()
    assert a == (tmp_path / "ray" / "results.json").read_bytes()
    assert _sorted_items(tmp_path / "plain") == _sorted_items(tmp_path / "ray")
    assert len(_sorted_items(tmp_path / "ray")) == 2 * 2 * 2  # houses x episodes x methods
    # the folder where the workers shared the houses' prepared texts is gone with the run
    assert not list((tmp_path / "ray").glob(".prepared-*"))

    # an interrupted run: the first three records survived; the rerun does the other five only
    items = tmp_path / "ray" / ITEMS_FILE
    kept = items.read_text().splitlines()[:3]
    items.write_text("\n".join(kept) + "\n")
    _bench(tmp_path / "ray", "--ray")
    lines = items.read_text().splitlines()
    assert lines[:3] == kept and len(lines) == 8  # nothing finished was done (written) twice
    assert _sorted_items(tmp_path / "ray") == _sorted_items(tmp_path / "plain")
    assert (tmp_path / "ray" / "results.json").read_bytes() == a


def test_killed_worker_is_retried_and_the_run_completes(tmp_path, local_ray):
    marker = tmp_path / "killed-once"
    run = Run.open(tmp_path / "out", "test", {})

    def work(i: int) -> dict:
        if i == 2 and not marker.exists():  # first attempt: end this worker process
            marker.write_text(str(os.getpid()))
            os.kill(os.getpid(), signal.SIGKILL)
        return {"item": f"i{i}", "method_key": "square", "value": i * i, "pid": os.getpid()}

    tally = run_items(list(range(5)), work, lambda _, rec: run.put(rec), ray=LOCAL,
                      progress=False)
    assert marker.exists() and tally.done == 5 and not tally.failed
    recs = {r["item"]: r for r in read_items(tmp_path / "out")}
    assert [recs[f"i{i}"]["value"] for i in range(5)] == [0, 1, 4, 9, 16]
    assert recs["i2"]["pid"] != int(marker.read_text())  # done again, by another process


def test_a_task_that_keeps_dying_fails_alone(tmp_path, local_ray):
    got = []

    def work(i: int) -> int:
        if i == 1:
            os.kill(os.getpid(), signal.SIGKILL)
        return i

    with pytest.raises(TasksFailed, match="1 of 3 task"):
        run_items([0, 1, 2], work, lambda _, v: got.append(v), ray=LOCAL, progress=False,
                  max_retries=1)
    assert sorted(got) == [0, 2]


def _cli(*args: str, prelude: str = "") -> subprocess.CompletedProcess:
    code = f"{prelude}\nfrom tidyscene.cli import main\nmain({list(args)!r})"
    env = {**os.environ, "PYTHONPATH": SRC}
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=env, timeout=300)


LOOPBACK_PROBE = """
import json
from tidyscene.scale import run_items
def where(_):
    import ray  # in the worker: the driver imports Ray in run_items, as a command does
    return ray.util.get_node_ip_address()
got = []
run_items([0, 1], where, lambda _, ip: got.append(ip), ray="local", progress=False, cpus=1)
print(json.dumps(got))
"""


def test_a_local_instance_is_on_loopback_only():
    # Ray on Linux moves a node told 127.0.0.1 to the outward address; the instance --ray
    # starts is kept on loopback (scale.SINGLE_MACHINE), its tasks see 127.0.0.1
    env = {k: v for k, v in os.environ.items() if k != "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"}
    r = subprocess.run([sys.executable, "-c", LOOPBACK_PROBE], capture_output=True, text=True,
                       env={**env, "PYTHONPATH": SRC}, timeout=300)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout.strip().splitlines()[-1]) == ["127.0.0.1", "127.0.0.1"]


def test_bad_address_is_one_line_exit_3(tmp_path):
    r = _cli(*BENCH, "--out", str(tmp_path / "o"), "--ray", "127.0.0.1:9")
    assert r.returncode == 3, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and "127.0.0.1:9" in r.stderr


def test_without_ray_installed_ray_is_one_line_exit_2(tmp_path):
    # sys.modules["ray"] = None: what `import ray` meets where Ray is not installed
    r = _cli(*BENCH, "--out", str(tmp_path / "o"), "--ray", prelude="import sys\n"
             "sys.modules['ray'] = None")
    assert r.returncode == 2, r.stderr
    assert r.stderr.strip().splitlines() == [
        r.stderr.strip()] and "pip install 'tidyscene[ray]'" in r.stderr


def test_without_the_flag_ray_is_not_imported(tmp_path):
    prelude = "import atexit, sys\natexit.register(lambda: print('ray' in sys.modules))"
    r = _cli("bench", "housekeep", "--episodes", TRAIN[0], "--episodes-per-scene", "1",
             "--methods", "random", "--quiet", "--json", "--out", str(tmp_path / "o"),
             prelude=prelude)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1] == "False"


def test_batch_execute_on_ray_writes_what_it_writes_without(tmp_path, local_ray):
    examples = Path(__file__).resolve().parents[1] / "examples"
    r = run_captured(["tidy", examples / "two_rooms.json", examples / "merom_1_ep0.json",
                      "--out", tmp_path / "plans", "--ray", "--json"])
    assert r.returncode == 0, r.stderr
    plans = sorted((tmp_path / "plans").glob("*.plan.json"))
    assert len(plans) == 2
    for d, extra in (("plain", []), ("ray", ["--ray"])):
        r = run_captured(["execute", *plans, "--out", tmp_path / d, "--json", *extra])
        assert r.returncode == 0, r.stderr
    for name in ("two_rooms", "merom_1_ep0"):
        a, b = (json.loads((tmp_path / d / name / "result.json").read_text())
                for d in ("plain", "ray"))
        a.pop("wall_seconds"), b.pop("wall_seconds")
        assert a == b
        assert (tmp_path / "plain" / name / "tidied.json").read_bytes() == (
            tmp_path / "ray" / name / "tidied.json").read_bytes()


def test_keys_take_turns_each_in_its_order():
    """take_turns: the first tasks are of different keys (houses), each key's in its order."""
    items = ["a1", "a2", "a3", "b1", "c1", "c2"]
    assert take_turns(items, lambda x: x[0]) == ["a1", "b1", "c1", "a2", "c2", "a3"]
    assert take_turns([], str) == []


def test_progress_lines_where_no_bar_is_drawn(monkeypatch, capsys):
    from tidyscene import scale

    monkeypatch.setattr(scale, "LOG_EVERY", 0.0)
    log = scale._Log(10, "housekeep")
    tally = scale.Tally(10, done=4, failed=[("a", "died")])
    log.maybe(tally)
    line = capsys.readouterr().err.strip()
    assert line.startswith("housekeep: 4 of 10 done, 1 failed, about ") and line.endswith("s left")


def test_trace_writes_the_timeline_only_when_asked(tmp_path, monkeypatch):
    from tidyscene import scale

    file = tmp_path / "trace.jsonl"
    monkeypatch.delenv(scale.TRACE, raising=False)
    run_items([1, 2], lambda i: i, lambda *_: None, progress=False)
    assert not file.exists()

    monkeypatch.setenv(scale.TRACE, str(file))
    run_items([1, 2], lambda i: i * 2, lambda *_: None, progress=False, label=lambda i: f"n{i}")
    assert scale._call(lambda i: i + 1, 5, "another-host-so-no-cache", "n5")[0] == 6
    lines = [json.loads(x) for x in file.read_text().splitlines()]
    assert [(x["event"], x.get("item")) for x in lines] == [
        ("result", "n1"), ("result", "n2"), ("worker", None), ("task start", "n5"),
        ("task end", "n5")]
    assert all(x["pid"] == os.getpid() and x["t"] > 0 for x in lines)
    assert lines[2]["started"] is None or lines[2]["started"] <= lines[2]["t"]


def test_a_timeline_that_cannot_be_written_is_one_line_naming_it(tmp_path, monkeypatch):
    from tidyscene import scale

    (tmp_path / "afile").write_text("")
    monkeypatch.setenv(scale.TRACE, str(tmp_path / "afile" / "trace.jsonl"))
    with pytest.raises(InputError, match="cannot write the timeline .TIDYSCENE_TRACE.") as e:
        run_items([1], lambda i: i, lambda *_: None, progress=False)
    assert e.value.file == str(tmp_path / "afile" / "trace.jsonl")
