"""Speed of ``--ray`` on this machine: 1 vs 2 local Ray workers, and Ray's cost per task.

Side by side in one run, medians over ``--repeats`` (the configurations' order rotates from
repeat to repeat), each measurement in a fresh process so each pays its own imports and model
loading, as a command does:

* ``execute``: a batch of ``--plans`` plans (the two example houses' plans, alternating) through
  ``execute PLAN... --out DIR`` (:func:`tidyscene.cli.batch.execute_batch`);
* ``housekeep``: ``bench housekeep`` of ``--episodes`` episodes (two train houses, its default
  methods -- ours with ``--llm prior``, what ``tidyscene tidy`` runs by default, and the
  baselines -- as the command runs them);
* ``noop``: ``--noop`` empty tasks through the same runner: the runner's and Ray's own cost.

Configurations: ``none`` (no Ray, in the process; ``--none-repeats`` of them), ``ray1`` and
``ray2`` (a local Ray instance with 1 or 2 CPUs, started before the clock starts; its start-up
is reported apart). Reported:
the speed-up of 2 workers over 1, and Ray's overhead per task -- (1 worker - no Ray) / tasks on
the real work, and the empty tasks' time per task. The load of the machine (1-minute load
average) is printed before and after every measurement: the machine is shared. So is each
run's CPU over the clock by process (``cpu_seconds``: the driver, the workers, the raylet,
the GCS, the log monitor, Ray's agents; from /proc): what the driver and Ray's own processes
take from the cores the workers run on.
``--trace DIR`` writes each run's timeline there (``TIDYSCENE_TRACE``: the driver's reading,
submits and results, each worker's start and every task) and prints where its seconds went.

    .venv/bin/python benchmarks/bench_ray.py [--repeats 3] [--plans 40] [--episodes 100] [--json]
        [--trace DIR]
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ("none", "ray1", "ray2")


def child(kind: str, config: str, work_dir: Path, n: int) -> dict:
    """One measurement (in its own process)."""
    ray_addr = None
    startup = None
    ray_session = contextlib.ExitStack()
    if config != "none":
        from tidyscene.scale import session

        t0 = time.perf_counter()
        # the instance the command starts (tidyscene.scale.session, its settings), running
        # until the end of this measurement: the run below joins it
        ray_session.enter_context(session("local", cpus=int(config[-1])))
        startup = time.perf_counter() - t0
        ray_addr = "local"
    out = work_dir / f"out-{kind}-{config}-{time.time_ns()}"
    load0 = os.getloadavg()[0]
    cpu0 = cpu_by_process()
    t0 = time.perf_counter()
    from tidyscene.scale import trace  # TIDYSCENE_TRACE=FILE: the run's timeline (else nothing)

    trace("clock start", kind=kind, config=config)
    if kind == "execute":
        import io

        from tidyscene.cli.batch import execute_batch

        plans = sorted((work_dir / "plans").glob("*.plan.json"))[:n]
        with contextlib.redirect_stdout(io.StringIO()) as got:
            execute_batch(plans, out, optimise=True, fallback=True, ray=ray_addr, json_out=True)
        done = json.loads(got.getvalue())["done_now"]
    elif kind == "housekeep":
        from tidyscene.bench import housekeep
        from tidyscene.bench.episodes import bundled_episode_files
        from tidyscene.bench.methods import parse_methods

        files = bundled_episode_files(("train",))[:2]
        methods = parse_methods([], housekeep.METHODS, housekeep.default_methods())
        result = housekeep.run_housekeep(
            files=files, llm="prior", out=out, methods=methods,
            per_scene=n // len(files), progress=False, ray=ray_addr)
        # the records the run reports (read back and checked after the clock)
        done = sum(m["counts"]["episodes"] for m in result["methods"].values())
    else:
        from tidyscene.scale import run_items

        got: list = []
        run_items(list(range(n)), _noop, lambda _, v: got.append(v), ray=ray_addr,
                  progress=False)
        done = len(got)
    seconds = time.perf_counter() - t0
    cpu = cpu_spent(cpu0, cpu_by_process())
    trace("clock end", seconds=round(seconds, 3))
    if kind == "housekeep":
        from tidyscene.bench.runs import read_items

        if len(list(read_items(out))) != done:
            raise SystemExit(f"{out}: the records written are not the {done} the run reported")
    ray_session.close()
    shutil.rmtree(out, ignore_errors=True)
    return {"kind": kind, "config": config, "tasks": done, "seconds": seconds,
            "ray_startup": startup, "load_before": load0, "load_after": os.getloadavg()[0],
            "cpu_seconds": cpu}


def cpu_by_process() -> dict[int, tuple[str, float]]:
    """CPU seconds (user + system) so far of this process and of every process under it (the
    Ray instance it started: GCS, raylet, log monitor, agents, the workers), from Linux's
    /proc; empty elsewhere. Read before and after the clock, so not in the time."""
    try:
        pids = [int(p) for p in os.listdir("/proc") if p.isdigit()]
    except OSError:
        return {}
    tick = os.sysconf("SC_CLK_TCK")
    info: dict[int, tuple[int, str, float]] = {}
    for pid in pids:
        try:
            with open(f"/proc/{pid}/stat", encoding="utf-8", errors="replace") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                cmd = f.read().replace(b"\0", b" ").decode("utf-8", "replace")
        except OSError:  # ended meanwhile
            continue
        info[pid] = (int(fields[1]), cmd, (int(fields[11]) + int(fields[12])) / tick)
    mine, grew = {os.getpid()}, True
    while grew:
        more = {pid for pid, (parent, _, _) in info.items() if parent in mine} - mine
        mine |= more
        grew = bool(more)
    return {pid: (_role(pid, info[pid][1]), info[pid][2]) for pid in mine if pid in info}


def _role(pid: int, cmd: str) -> str:
    if pid == os.getpid():
        return "driver"
    for needle, role in (("raylet/raylet", "raylet"), ("gcs_server", "gcs"),
                         ("log_monitor", "log monitor"), ("Agent", "agents"),
                         ("ray::", "workers"), ("default_worker", "workers")):
        if needle in cmd:
            return role
    return "other"


def cpu_spent(before: dict, after: dict) -> dict[str, float]:
    """CPU seconds over the clock by role (the driver, the workers, each of Ray's processes):
    what runs beside the workers on the same cores."""
    out: dict[str, float] = {}
    for pid, (role, now) in after.items():
        out[role] = out.get(role, 0.0) + now - before.get(pid, (role, 0.0))[1]
    return {k: round(v, 2) for k, v in sorted(out.items())}


def _noop(i: int) -> int:
    return i


def measure(kind: str, config: str, work_dir: Path, n: int, trace: Path | None = None) -> dict:
    # Ray starts its workers at niceness 15 by default; the no-Ray configuration runs at the
    # caller's. On a shared machine that alone would slow the Ray runs, so every configuration
    # runs at the same niceness.
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "RAY_worker_niceness": "0"}
    if trace is not None:  # the run's timeline (tidyscene.scale.trace), one file a run
        env["TIDYSCENE_TRACE"] = str(trace)
    r = subprocess.run(
        [sys.executable, __file__, "--child", kind, config, str(work_dir), str(n)],
        capture_output=True, text=True, env=env, timeout=3600)
    if r.returncode != 0:
        raise SystemExit(f"{kind} {config} failed:\n{r.stderr[-3000:]}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def timeline(path: Path) -> list[str]:
    """A run's timeline (``--trace``) in seconds from the clock's start: the driver's marks,
    and per worker process its start, its first task and what its tasks took."""
    events = [json.loads(x) for x in path.read_text(encoding="utf-8").splitlines()]
    t0 = next(e["t"] for e in events if e["event"] == "clock start")
    driver = events[0]["pid"]
    lines = []
    for e in events:
        if e["pid"] == driver and e["event"] not in ("result", "clock start"):
            lines.append(f"  driver {e['event']:16s} {e['t'] - t0:6.2f} s")
    results = [e["t"] - t0 for e in events if e["event"] == "result"]
    if results:
        lines.append(f"  driver first result    {results[0]:6.2f} s, last {results[-1]:.2f} s")
    for pid in dict.fromkeys(e["pid"] for e in events if e["pid"] != driver):
        mine = [e for e in events if e["pid"] == pid]
        start = {e["item"]: e["t"] for e in mine if e["event"] == "task start"}
        took = [(e["item"], e["t"] - start[e["item"]], start[e["item"]] - t0)
                for e in mine if e["event"] == "task end"]
        if not took:
            continue
        w = next((e for e in mine if e["event"] == "worker"), {})
        usual = sorted(d for _, d, _ in took)[len(took) // 2]
        dear = ", ".join(f"{i} {d:.2f} s at {t:.2f}" for i, d, t in took if d > 3 * usual)
        started = f"{w['started'] - t0:.2f}" if w.get("started") else "?"
        lines.append(
            f"  worker {pid}: process started {started} s, first task at {took[0][2]:.2f} s; "
            f"{len(took)} tasks, {sum(d for _, d, _ in took):.2f} s busy (median "
            f"{usual:.3f} s), last done {took[-1][2] + took[-1][1]:.2f} s; over 3x the "
            f"median: {dear or '-'}")
    return lines


def make_plans(work_dir: Path, n: int) -> None:
    tidy = str(Path(sys.executable).parent / "tidyscene")
    subprocess.run([tidy, "tidy", str(ROOT / "examples/two_rooms.json"),
                    str(ROOT / "examples/merom_1_ep0.json"), "--out", str(work_dir / "plans0"),
                    "--json"], check=True, capture_output=True)
    (work_dir / "plans").mkdir()
    src = sorted((work_dir / "plans0").glob("*.plan.json"))
    for i in range(n):
        shutil.copy(src[i % len(src)], work_dir / "plans" / f"p{i:03d}.plan.json")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--plans", type=int, default=40)
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--noop", type=int, default=200)
    ap.add_argument("--kinds", default="noop,execute,housekeep")
    ap.add_argument("--none-repeats", type=int, default=3,
                    help="repeats of the run without Ray (the overhead's baseline)")
    ap.add_argument("--none-kinds", default="execute,housekeep",
                    help="the workloads also run without Ray")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--trace", type=Path, metavar="DIR",
                    help="write each run's timeline to DIR (TIDYSCENE_TRACE) and print it")
    ap.add_argument("--child", nargs=4, metavar=("KIND", "CONFIG", "DIR", "N"),
                    help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        kind, config, d, n = args.child
        print(json.dumps(child(kind, config, Path(d), int(n))))
        return
    work_dir = Path(tempfile.mkdtemp(prefix="tidyscene-bench-ray-"))
    sizes = {"execute": args.plans, "housekeep": args.episodes, "noop": args.noop}
    kinds = args.kinds.split(",")
    rows: list[dict] = []
    try:
        if "execute" in kinds:
            make_plans(work_dir, args.plans)
        print(f"load average at start: {os.getloadavg()}", file=sys.stderr, flush=True)
        for kind in kinds:
            for r in range(args.repeats):
                order = CONFIGS[r % 3:] + CONFIGS[:r % 3]
                for config in order:
                    if config == "none" and (kind == "noop" or r >= args.none_repeats
                                             or kind not in args.none_kinds.split(",")):
                        continue
                    trace = None
                    if args.trace is not None:
                        args.trace.mkdir(parents=True, exist_ok=True)
                        trace = args.trace / f"{kind}-{config}-{r + 1}.jsonl"
                        trace.unlink(missing_ok=True)
                    m = measure(kind, config, work_dir, sizes[kind], trace)
                    rows.append({**m, "repeat": r})
                    print(f"{kind:9s} {config:5s} repeat {r + 1}: {m['tasks']} tasks "
                          f"{m['seconds']:.2f} s (load {m['load_before']:.1f} -> "
                          f"{m['load_after']:.1f}"
                          + (f"; ray start {m['ray_startup']:.1f} s" if m["ray_startup"]
                             else "") + "; CPU s: " + ", ".join(
                              f"{k} {v:.2f}" for k, v in m["cpu_seconds"].items()) + ")",
                          file=sys.stderr, flush=True)
                    if trace is not None and trace.exists():
                        print("\n".join(timeline(trace)), file=sys.stderr, flush=True)
    finally:
        shutil.rmtree(work_dir, ignore_errors=True)
    summary = {}
    for kind in kinds:
        med = {c: statistics.median([x["seconds"] for x in rows
                                     if x["kind"] == kind and x["config"] == c])
               for c in CONFIGS if any(x["kind"] == kind and x["config"] == c for x in rows)}
        n = sizes[kind]
        s = {"tasks": n, "median_seconds": {c: round(v, 3) for c, v in med.items()},
             "speedup_2_vs_1": round(med["ray1"] / med["ray2"], 3)}
        if "none" in med:
            s["overhead_ms_per_task_1_worker_vs_no_ray"] = round(
                1000 * (med["ray1"] - med["none"]) / n, 1)
        else:
            s["ms_per_task_1_worker"] = round(1000 * med["ray1"] / n, 2)
            s["ms_per_task_2_workers"] = round(1000 * med["ray2"] / n, 2)
        summary[kind] = s
    startups = [x["ray_startup"] for x in rows if x["ray_startup"]]
    result = {"summary": summary, "ray_startup_median_s": round(statistics.median(startups), 2)
              if startups else None, "load_average_end": os.getloadavg(), "runs": rows}
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(f"{'workload':10s} {'tasks':>5s} {'no Ray':>8s} {'1 worker':>9s} {'2 workers':>9s} "
          f"{'speed-up':>8s}  overhead/task")
    for kind, s in summary.items():
        m = s["median_seconds"]
        over = (f"{s['overhead_ms_per_task_1_worker_vs_no_ray']:.1f} ms (1 worker - no Ray)"
                if "none" in m else f"{s['ms_per_task_1_worker']:.2f} ms (empty task)")
        print(f"{kind:10s} {s['tasks']:5d} {m.get('none', float('nan')):8.2f} {m['ray1']:9.2f} "
              f"{m['ray2']:9.2f} {s['speedup_2_vs_1']:7.2f}x  {over}")
    print(f"Ray start-up (median, not in the times above): {result['ray_startup_median_s']} s; "
          f"load average at the end: {tuple(round(x, 1) for x in result['load_average_end'])}")


if __name__ == "__main__":
    main()
