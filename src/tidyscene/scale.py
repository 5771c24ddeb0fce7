"""Spreading a run's items over Ray workers: one task per item, on this machine or a cluster.

Why Ray: the only way to spread a benchmark before was ``--shard i/n`` by hand on several
machines and ``bench merge`` afterwards, with no retries and no view of progress. Ray is the
scheduler robotics and ML labs already run; a local instance starts inside this process, and
``ray start`` joins machines into a cluster.

How a run is spread (:func:`run_items`):

* one Ray task per item (an episode, a scenario, a scene, a plan). The task computes exactly
  what the loop without Ray computes for that item, with the same function, and *returns* it;
  this process (the driver) writes each result as it arrives through the writers a run without
  Ray uses (``Run.put`` for benchmark records, :mod:`tidyscene.outputs` for files). So
  ``--out`` holds the same folder a sequential or sharded run leaves, a killed run resumes from
  it, and ``bench merge`` and the reports are the existing ones. The driver writing, not the
  task, is why the workers need no filesystem shared with the driver;
* a task whose worker process dies (killed, out of memory, its node lost) is retried by Ray, at
  most :data:`MAX_RETRIES` times; an error of the work itself (a bad input file) is not retried
  -- it would fail the same way -- and ends the run as it does without Ray, with what finished
  kept;
* Ray is imported only here, and only when ``--ray`` is given: without it nothing changes.

The reply cache across workers: one shared SQLite file under WAL, where the workers run on the
driver's host. :class:`tidyscene.llm.cache.ReplyCache` already opens its file in WAL mode with a
busy timeout and commits each reply at once, so the worker processes of one host read each
other's replies as soon as they are written (a house's receptacle analysis is paid once, not
once per worker) and nothing is merged afterwards. WAL keeps its index in shared memory, which
processes of one host share and a network filesystem does not (SQLite's documentation: WAL
does not work over a network filesystem), so a worker on *another* host writes its own
host's cache file and sends the replies it added back with its result; the driver adds them to
its file (:func:`tidyscene.llm.cache.ReplyCache.add_rows`), so after the run the driver's cache
answers every call of the run, as after a run without Ray.
"""

from __future__ import annotations

import contextlib
import itertools
import json
import os
import re
import socket
import sys
import time
from collections.abc import Callable, Hashable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any, TypeVar

from tidyscene.errors import InputError, TidysceneError

T = TypeVar("T")
R = TypeVar("R")

#: ``--ray`` without an address: start a Ray instance in this process with the machine's cores
LOCAL = "local"
#: how often Ray re-runs a task whose worker process died (its node lost, killed, OOM)
MAX_RETRIES = 3
#: seconds between progress lines where no bar is drawn (not a terminal)
LOG_EVERY = 30.0
#: seconds to wait for a cluster's address to answer before saying it does not
CONNECT_TIMEOUT = 5.0
#: the version range of Ray this is tested with (pyproject's ``tidyscene[ray]``)
RAY_REQUIREMENT = "ray>=2.40,<3"

#: ``TIDYSCENE_TRACE=FILE``: the driver and every worker of this machine append one JSON line
#: per event of a run to FILE (wall-clock time, process id, the event): where a run's seconds
#: go -- the driver's reading and report, each worker's start-up and each task -- seen side by
#: side. Unset (the default), :func:`trace` does nothing.
TRACE = "TIDYSCENE_TRACE"

_ADDRESS = re.compile(r"^(ray://)?(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.\-]+):\d{1,5}$")


class RayMissing(TidysceneError):
    """``--ray`` was given and Ray is not installed."""

    exit_code = 2


class ClusterUnreachable(TidysceneError):
    """The Ray cluster named by ``--ray ADDRESS`` cannot be joined."""

    exit_code = 3


class TasksFailed(TidysceneError):
    """Tasks whose workers kept dying; the finished items are kept and a rerun retries these."""

    exit_code = 1


def is_address(text: str) -> bool:
    """What ``--ray`` takes as its value: ``local``, ``auto``, ``ray://host:port``,
    ``host:port``. Anything else after a bare ``--ray`` is the command's next argument."""
    return text in (LOCAL, "auto") or bool(_ADDRESS.match(text))


def expand_ray_flag(argv: list[str]) -> list[str]:
    """``--ray`` alone (no address after it) becomes ``--ray=local``.

    click has no option with an optional value, so a bare ``--ray`` before a scene file or
    another option is spelled out here: the next word is its address only when it looks like
    one (:func:`is_address`).
    """
    out: list[str] = []
    for i, a in enumerate(argv):
        if a == "--":
            return out + argv[i:]
        if a == "--ray" and not (i + 1 < len(argv) and is_address(argv[i + 1])):
            out.append(f"--ray={LOCAL}")
        else:
            out.append(a)
    return out


#: Ray on Linux puts a node on the machine's outward address even when it is told 127.0.0.1
#: (its ``resolve_ip_for_localhost``: a node must be reachable by the others), so the instance
#: ``--ray`` starts here would register that address and listen on every interface. Where Ray
#: runs one machine only (its Windows and macOS default, this variable at 0) it keeps the node
#: on loopback; an instance started here is one machine, so the variable is set for it (unless
#: the caller set it) before Ray is first imported, which is when Ray reads it.
SINGLE_MACHINE = "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"


def import_ray(address: str | None = None) -> Any:
    """Ray, imported; for a local instance (``address`` :data:`LOCAL`) the first import keeps
    it on 127.0.0.1 (:data:`SINGLE_MACHINE`)."""
    if address == LOCAL and "ray" not in sys.modules:
        os.environ.setdefault(SINGLE_MACHINE, "0")
    try:
        import ray
    except ImportError:
        raise RayMissing(
            f"--ray needs Ray, which is not installed here: pip install 'tidyscene[ray]' "
            f"({RAY_REQUIREMENT})"
        ) from None
    return ray


def preflight(address: str | None) -> None:
    """Before any work: Ray is installed (else exit 2) and a ``host:port`` answers (else exit
    3), so a wrong ``--ray`` is one line at once, not after the inputs are read."""
    if address is None:
        return
    import_ray(address)
    if address not in (LOCAL, "auto"):
        _check_reachable(address)


def _check_reachable(address: str) -> None:
    """A ``host:port`` that does not answer is one line at once, not Ray's minute of retries."""
    m = _ADDRESS.match(address)
    if not m:
        raise ClusterUnreachable(
            f"--ray {address!r}: not a Ray address (use auto, ray://HOST:PORT or HOST:PORT)"
        )
    host = m.group(2).strip("[]")
    port = int(address.rsplit(":", 1)[1])
    try:
        with socket.create_connection((host, port), timeout=CONNECT_TIMEOUT):
            pass
    except OSError as e:
        raise ClusterUnreachable(
            f"--ray {address}: no Ray cluster answers there ({e.strerror or e})"
        ) from None


@dataclass
class Cluster:
    """What the driver knows of the Ray instance it uses."""

    address: str
    started_here: bool
    cpus: int
    nodes: int
    host: str = field(default_factory=socket.gethostname)

    def describe(self) -> str:
        if self.started_here:
            where = "a local Ray instance"
        elif self.address == LOCAL:
            where = "the Ray instance this process already runs"
        else:
            where = f"the Ray cluster {self.address}"
        return f"{where}: {self.nodes} node(s), {self.cpus} CPU(s)"


@contextlib.contextmanager
def session(address: str | None = LOCAL, *, cpus: int | None = None) -> Iterator[Cluster]:
    """Ray, started here (``local``: ``cpus`` or the machine's cores) or joined at ``address``.

    When this process already runs Ray (a program or a test that called ``ray.init``), that
    instance is used and left running.
    """
    address = address or LOCAL
    ray = import_ray(address)
    own = not ray.is_initialized()
    if own:
        kw: dict[str, Any] = {"include_dashboard": False, "logging_level": "ERROR"}
        # a local instance's workers inherit this environment; a cluster's get our settings
        env = {k: v for k, v in os.environ.items() if k.startswith("TIDYSCENE_")}
        if env and address != LOCAL:
            kw["runtime_env"] = {"env_vars": env}
        try:
            if address == LOCAL:
                # address="local": a new instance even where a cluster's address file is
                # left in Ray's temporary folder (ray.init() alone would join that one)
                ray.init(address="local", num_cpus=cpus or os.cpu_count() or 1, **kw)
            else:
                if address != "auto":
                    _check_reachable(address)
                ray.init(address=address, **kw)
        except ClusterUnreachable:
            raise
        except Exception as e:  # ConnectionError, RuntimeError, ValueError: Ray's own words
            raise ClusterUnreachable(
                f"--ray {address}: cannot join the Ray cluster: {_first_line(e)}"
            ) from None
    try:
        res = ray.cluster_resources()
        nodes = sum(1 for n in ray.nodes() if n.get("Alive"))
        yield Cluster(address, own and address == LOCAL, int(res.get("CPU", 0)), nodes)
    finally:
        if own:
            ray.shutdown()


def _first_line(e: BaseException) -> str:
    text = str(e).strip() or type(e).__name__
    return text.splitlines()[0][:300]


def trace(event: str, **fields: Any) -> None:
    """One line of the run's timeline into the file ``TIDYSCENE_TRACE`` names (see
    :data:`TRACE`); nothing when it is unset."""
    path = os.environ.get(TRACE)
    if not path:
        return
    line = json.dumps({"t": round(time.time(), 4), "pid": os.getpid(), "event": event, **fields})
    try:
        with open(path, "a", encoding="utf-8") as f:  # one write per line: lines do not mix
            f.write(line + "\n")
    except OSError as e:
        raise InputError(f"cannot write the timeline ({TRACE}): {e.strerror or e}",
                         file=path) from None


def _process_started() -> float | None:
    """This process's start, wall clock (Linux: /proc), for the timeline's worker lines."""
    try:
        with open("/proc/self/stat", encoding="ascii") as f:
            ticks = int(f.read().rsplit(")", 1)[1].split()[19])
        with open("/proc/stat", encoding="ascii") as f:
            boot = next(int(x.split()[1]) for x in f if x.startswith("btime"))
    except (OSError, ValueError, IndexError, StopIteration):
        return None
    return round(boot + ticks / os.sysconf("SC_CLK_TCK"), 2)


_IMPORTED = time.time()
_traced_worker: list[bool] = []


# ---------------------------------------------------------------------------- running items
@dataclass
class Tally:
    """What a run of items did: shown at the end and in ``--json``."""

    total: int
    done: int = 0
    failed: list[tuple[str, str]] = field(default_factory=list)
    seconds: float = 0.0
    where: str = "this process"

    def as_dict(self) -> dict[str, Any]:
        return {
            "tasks": self.total,
            "done": self.done,
            "failed": [{"item": i, "reason": r} for i, r in self.failed],
            "seconds": round(self.seconds, 3),
            "where": self.where,
        }


def run_items(
    items: Sequence[T],
    work: Callable[[T], R],
    on_result: Callable[[T, R], None],
    *,
    ray: str | None = None,
    desc: str = "",
    progress: bool = True,
    label: Callable[[T], str] = str,
    max_retries: int = MAX_RETRIES,
    cpus: int | None = None,
    turns: Callable[[T], Hashable] | None = None,
) -> Tally:
    """``on_result(item, work(item))`` for every item: here, or one Ray task per item.

    ``ray=None``: in this process, in order (what every command did before). Otherwise
    ``work`` (a module-level function or a ``functools.partial`` of one, so workers can import
    it) runs in Ray tasks at ``ray`` (:data:`LOCAL` or a cluster address) and ``on_result``
    runs here as each task finishes, in completion order. A task whose worker died more than
    ``max_retries`` times is counted in ``failed`` and the others go on; then
    :class:`TasksFailed` says which. An error raised by ``work`` stops the run (as without Ray).
    ``turns``: items of one key share a set-up that one worker can leave to the others (a
    house); on more than one CPU the keys take turns in the order sent (:func:`take_turns`),
    so the first tasks, one to each worker, are of different keys.
    """
    t0 = time.perf_counter()
    tally = Tally(len(items))
    if ray is None:
        from tidyscene.aeg.progress import track

        for item in track(items, total=len(items), desc=desc, enabled=progress):
            on_result(item, work(item))
            trace("result", item=label(item))
            tally.done += 1
        tally.seconds = time.perf_counter() - t0
        return tally
    with session(ray, cpus=cpus) as cluster:
        tally.where = cluster.describe()
        if progress:
            _say(f"{desc}: {len(items)} task(s) on {tally.where}")
        if turns is not None and cluster.cpus > 1:
            items = take_turns(items, turns)
        _run_on_ray(items, work, on_result, tally, cluster, desc, progress, label, max_retries)
    tally.seconds = time.perf_counter() - t0
    if progress:
        _say(
            f"{desc}: {tally.done} of {tally.total} task(s) done, {len(tally.failed)} failed, "
            f"in {tally.seconds:.1f} s on {tally.where}"
        )
    if tally.failed:
        item, reason = tally.failed[0]
        raise TasksFailed(
            f"{len(tally.failed)} of {tally.total} task(s) failed after {max_retries} "
            f"retries (first: {item}: {reason}); the finished ones are kept, a rerun with the "
            "same output folder does the rest"
        )
    return tally


def take_turns(items: Sequence[T], key: Callable[[T], Hashable]) -> list[T]:
    """``items`` with their keys taking turns, each key's items in their order (keys in the
    order they first appear): ``a1 a2 a3 b1 c1 c2`` -> ``a1 b1 c1 a2 c2 a3``."""
    groups: dict[Hashable, list[T]] = {}
    for item in items:
        groups.setdefault(key(item), []).append(item)
    gap = object()
    return [x for x in itertools.chain.from_iterable(
        itertools.zip_longest(*groups.values(), fillvalue=gap)) if x is not gap]


def _say(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def _run_on_ray(items, work, on_result, tally, cluster, desc, progress, label, max_retries):
    ray = import_ray()
    from ray import exceptions as rex

    task = ray.remote(num_cpus=1, max_retries=max_retries, retry_exceptions=False)(_call)
    work_ref = ray.put(work)
    host = cluster.host
    trace("submit", tasks=len(items))
    pending = {task.remote(work_ref, item, host, label(item)): item for item in items}
    trace("submitted")
    bar = _bar(len(items), desc, progress)
    log = _Log(len(items), desc) if progress and (bar is None or bar.disable) else None
    try:
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1, timeout=1.0)
            if log is not None:
                log.maybe(tally)
            for ref in ready:
                item = pending.pop(ref)
                try:
                    value, rows = ray.get(ref)
                except rex.RayTaskError as e:
                    cause = getattr(e, "cause", None)
                    if isinstance(cause, TidysceneError):
                        raise cause from None
                    if isinstance(cause, BaseException) and not isinstance(cause, Exception):
                        raise cause from None
                    raise TidysceneError(
                        f"{label(item)}: the task raised {type(cause).__name__}: "
                        f"{_first_line(cause or e)}"
                    ) from None
                except (rex.WorkerCrashedError, rex.NodeDiedError, rex.RayError) as e:
                    tally.failed.append((label(item), _first_line(e)))
                else:
                    trace("result", item=label(item))
                    if rows:
                        _merge_rows(rows)
                    on_result(item, value)
                    tally.done += 1
                if bar is not None:
                    bar.set_postfix_str(f"failed {len(tally.failed)}", refresh=False)
                    bar.update(1)
    except BaseException:
        for ref in pending:
            with contextlib.suppress(Exception):
                ray.cancel(ref, force=True)
        raise
    finally:
        if bar is not None:
            bar.close()


class _Log:
    """Progress as a line every :data:`LOG_EVERY` seconds where no bar is drawn (a log file,
    a pipe): done of total, failures and the estimate to the end."""

    def __init__(self, total: int, desc: str):
        self.total, self.desc = total, desc
        self.t0 = self.last = time.perf_counter()

    def maybe(self, tally: Tally) -> None:
        now = time.perf_counter()
        if now - self.last < LOG_EVERY:
            return
        self.last = now
        n = tally.done + len(tally.failed)
        left = f", about {(now - self.t0) / n * (self.total - n):.0f} s left" if n else ""
        _say(f"{self.desc}: {tally.done} of {self.total} done, {len(tally.failed)} failed{left}")


def _bar(total: int, desc: str, progress: bool):
    if not progress:
        return None
    from tqdm import tqdm

    from tidyscene.bars import bar_options

    # done of total, rate and the estimate to the end from tqdm; failures in the postfix
    return tqdm(total=total, desc=f"{desc} (ray)", unit="task", **bar_options(leave=True))


def _call(
    work: Callable[[Any], Any], item: Any, driver_host: str, name: str = ""
) -> tuple[Any, list]:
    """The body of every task: the item's work, and the reply-cache rows it added when this
    worker's host is not the driver's (their caches are two files; see the module's text)."""
    if os.environ.get(TRACE):
        if not _traced_worker:
            _traced_worker.append(True)
            trace("worker", started=_process_started(), scale_imported=round(_IMPORTED, 4))
        trace("task start", item=name)
    t0 = time.time()
    value = work(item)
    trace("task end", item=name)
    if socket.gethostname() == driver_host:
        return value, []
    return value, _new_rows(t0)


def _new_rows(since: float) -> list:
    from tidyscene.llm.cache import ReplyCache, default_cache_path

    path = default_cache_path()
    if not path.exists():
        return []
    return ReplyCache(path).rows_since(since)


def _merge_rows(rows: list) -> None:
    from tidyscene.llm.cache import ReplyCache

    ReplyCache().add_rows(rows)


def check_distinct(names: dict[str, str], what: str) -> None:
    """Batch outputs are named after their inputs: two inputs of one name would overwrite."""
    seen: dict[str, str] = {}
    for path, name in names.items():
        if name in seen:
            raise InputError(
                f"two {what} would write the same output {name!r} (also {seen[name]}); "
                "rename one or run them into two folders",
                file=path,
            )
        seen[name] = path
