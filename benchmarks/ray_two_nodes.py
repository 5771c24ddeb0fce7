"""A Ray cluster of two nodes on this machine runs the batch and the benchmark; their merge is
the run without Ray.

Starts two ``ray start --block`` processes on loopback (a head and a worker node, 1 CPU each,
free ports), then, as subprocesses of the real command line:

1. ``bench housekeep`` (two train houses, model-free methods) without Ray, on the cluster
   unsharded, and on the cluster as ``--shard 1/2`` and ``--shard 2/2`` joined by
   ``bench merge``: the cluster's results.json must equal the plain one byte for byte, the
   merge's per-method numbers and sorted records must equal the plain ones;
2. ``execute PLAN... --out DIR`` of a batch of plans without Ray and on the cluster: every
   result.json equal but for wall_seconds, every tidied.json byte-identical;
3. a probe that the tasks ran on both nodes (the node id of each task).

Prints one line per check and ``N passed, M failed``; ends the two Ray processes it started
(by their process groups). Usage: ``python benchmarks/ray_two_nodes.py [--plans N]``.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
TIDY = [str(BIN / "tidyscene")]
RAY = str(BIN / "ray")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def sh(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    r = subprocess.run(list(args), capture_output=True, text=True, timeout=1800)
    if check and r.returncode != 0:
        raise SystemExit(f"failed ({r.returncode}): {' '.join(args)}\n{r.stderr[-2000:]}")
    return r


def start_nodes(tmp: Path, procs: list[subprocess.Popen], port: int) -> str:
    address = f"127.0.0.1:{port}"
    common = ["--node-ip-address=127.0.0.1", "--num-cpus=1", "--block",
              "--disable-usage-stats"]
    head = subprocess.Popen([RAY, "start", "--head", f"--port={port}", "--include-dashboard=false",
                             *common], stdout=subprocess.DEVNULL,
                            stderr=subprocess.STDOUT, start_new_session=True)
    procs.append(head)
    wait_nodes(address, 1)
    worker = subprocess.Popen([RAY, "start", f"--address={address}", *common],
                              stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                              start_new_session=True)
    procs.append(worker)
    wait_nodes(address, 2)
    return address


def wait_nodes(address: str, n: int, timeout: float = 240) -> None:
    code = ("import ray,sys; ray.init(address=sys.argv[1], logging_level='ERROR'); "
            "print(sum(1 for x in ray.nodes() if x['Alive']))")
    t0 = time.time()
    while time.time() - t0 < timeout:
        r = subprocess.run([sys.executable, "-c", code, address], capture_output=True, text=True)
        if r.returncode == 0 and r.stdout.strip().splitlines()[-1:] == [str(n)]:
            return
        time.sleep(2)
    raise SystemExit(f"the Ray cluster at {address} did not reach {n} node(s)")


CURRENT = Path(tempfile.gettempdir()) / "ray" / "ray_current_cluster"


def stop(procs: list[subprocess.Popen], port: int | None) -> None:
    """End the Ray processes started here; their head's address file goes with them (`ray
    stop` would remove it, but it ends every Ray process of the machine, not only ours)."""
    for p in reversed(procs):  # the worker node, then the head; each its own process group
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGTERM)
    for p in procs:
        try:
            p.wait(timeout=60)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
    if port is not None and CURRENT.exists() and CURRENT.read_text().strip().endswith(f":{port}"):
        CURRENT.unlink()


def sorted_items(d: Path) -> list[str]:
    recs = [json.loads(x) for x in (d / "items.jsonl").read_text().splitlines() if x.strip()]
    return sorted(json.dumps(r, sort_keys=True) for r in recs)


NODE_PROBE = """
import json, sys
from tidyscene.scale import run_items
import ray
def node(i):
    import time; time.sleep(0.5)
    return ray.get_runtime_context().get_node_id()
got = []
run_items(list(range(8)), node, lambda _, n: got.append(n), ray=sys.argv[1], progress=False)
print(json.dumps(sorted(set(got))))
"""


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plans", type=int, default=6, help="plans in the execute batch")
    args = ap.parse_args()
    results: list[tuple[str, bool]] = []

    def check(name: str, ok: bool) -> None:
        results.append((name, ok))
        print(f"{'PASS' if ok else 'FAIL'}  {name}", flush=True)

    from tidyscene.bench.episodes import bundled_episode_files

    train = [str(p) for p in bundled_episode_files(("train",))[:2]]
    bench = [*TIDY, "bench", "housekeep", "--episodes", *train, "--episodes-per-scene", "3",
             "--messy", "2", "--methods", "random,housekeep-glove-cm", "--seed", "2", "--quiet",
             "--json"]
    tmp = Path(tempfile.mkdtemp(prefix="tidyscene-two-nodes-"))
    procs: list[subprocess.Popen] = []
    port = free_port()
    try:
        # plans for the batch: the two example houses, tidied once, copied under N names
        sh(*TIDY, "tidy", str(ROOT / "examples/two_rooms.json"),
           str(ROOT / "examples/merom_1_ep0.json"), "--out", str(tmp / "plans0"), "--json")
        (tmp / "plans").mkdir()
        src = sorted((tmp / "plans0").glob("*.plan.json"))
        for i in range(args.plans):
            shutil.copy(src[i % len(src)], tmp / "plans" / f"p{i:02d}.plan.json")
        plans = sorted(str(p) for p in (tmp / "plans").glob("*.plan.json"))
        sh(*bench, "--out", str(tmp / "plain"))
        sh(*TIDY, "execute", *plans, "--out", str(tmp / "runs-plain"), "--json")

        address = start_nodes(tmp, procs, port)
        print(f"cluster: two nodes at {address}", flush=True)
        nodes = json.loads(sh(sys.executable, "-c", NODE_PROBE, address).stdout.splitlines()[-1])
        check(f"tasks ran on both nodes ({len(nodes)} node ids)", len(nodes) == 2)

        sh(*bench, "--out", str(tmp / "cluster"), "--ray", address)
        check("bench housekeep on the cluster: results.json byte-identical to the plain run",
              (tmp / "cluster/results.json").read_bytes() == (tmp / "plain/results.json")
              .read_bytes())
        for i in (1, 2):
            sh(*bench, "--out", str(tmp / f"shard{i}"), "--shard", f"{i}/2", "--ray", address)
        merged = json.loads(sh(*TIDY, "bench", "merge", str(tmp / "shard1"), str(tmp / "shard2"),
                               "-o", str(tmp / "merged"), "--json").stdout)
        plain = json.loads((tmp / "plain/results.json").read_text())
        check("two shards on the cluster + bench merge: per-method numbers equal the plain run",
              merged["methods"] == plain["methods"])
        check("the merge's records equal the plain run's (sorted)",
              sorted_items(tmp / "merged") == sorted_items(tmp / "plain"))

        sh(*TIDY, "execute", *plans, "--out", str(tmp / "runs-cluster"), "--ray", address,
           "--json")
        same = True
        for p in plans:
            name = Path(p).name.removesuffix(".plan.json")
            a, b = (json.loads((tmp / d / name / "result.json").read_text())
                    for d in ("runs-plain", "runs-cluster"))
            a.pop("wall_seconds"), b.pop("wall_seconds")
            same &= a == b and (tmp / "runs-plain" / name / "tidied.json").read_bytes() == (
                tmp / "runs-cluster" / name / "tidied.json").read_bytes()
        check(f"execute batch of {len(plans)} plans on the cluster: every result.json "
              "(but wall_seconds) and tidied.json equal the plain batch", same)
        check("the batches' records equal (but wall_seconds)",
              [json.dumps({k: v for k, v in json.loads(x).items() if k != "wall_seconds"})
               for x in sorted_items(tmp / "runs-plain")] ==
              [json.dumps({k: v for k, v in json.loads(x).items() if k != "wall_seconds"})
               for x in sorted_items(tmp / "runs-cluster")])
    finally:
        stop(procs, port)
        shutil.rmtree(tmp, ignore_errors=True)
    passed = sum(ok for _, ok in results)
    print(f"{passed} passed, {len(results) - passed} failed")
    return 0 if passed == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
