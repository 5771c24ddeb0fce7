"""Many inputs in one command: ``tidy SCENE... --out DIR`` and ``execute PLAN... --out DIR``.

A separate entry beside the one-input commands, calling the same library functions
(:func:`tidyscene.aeg.pipeline.tidy`, :func:`tidyscene.sim.execute.execute_plan`), so the
one-input forms are unchanged. ``DIR`` is a results folder like a benchmark's: ``run.json``
(the settings), ``items.jsonl`` (one record per finished input, appended and flushed as each
finishes) and each input's outputs under its own name -- ``NAME.plan.json`` for ``tidy``, the
run folder ``NAME/`` (result.json, tidied.json, world.xml, report.html) for ``execute``. A rerun
with the same ``--out`` skips every input with a record, so an interrupted batch resumes.

Inputs are read and checked here before any work starts (a bad file is one line, exit 2, with
nothing run), then each is one item of :func:`tidyscene.scale.run_items`: in this process, or
one Ray task per input with ``--ray``. The task gets the loaded scene or plan and returns the
plan or the simulator's run; this process writes the files, through :mod:`tidyscene.outputs`
(atomic), then the record, so a record always means its files are complete.
"""

from __future__ import annotations

import dataclasses
from functools import partial
from pathlib import Path
from typing import Any

from tidyscene.cli.common import (
    RUN_REPORT,
    RUN_RESULT,
    RUN_SCENE,
    RUN_WORLD,
    console,
    err_console,
    print_json,
    safe,
)
from tidyscene.errors import InputError
from tidyscene.scale import preflight

PLAN_SUFFIX = ".plan.json"


def item_name(path: Path) -> str:
    """``plans/kitchen.json.gz`` -> ``kitchen``: what the input's outputs are called."""
    name = Path(path).name
    for ext in (".plan.json", ".json.gz", ".json"):
        if name.endswith(ext):
            return name[: -len(ext)]
    return name


def single_options(what: str, inputs: int, batch_out: Path | None, ray: str | None,
                   **single: Any) -> None:
    """The batch form needs ``--out DIR`` and takes none of the one-input outputs."""
    if batch_out is None:
        why = f"{inputs} {what}s" if inputs > 1 else "--ray"
        raise InputError(f"{why}: give --out DIR for the outputs (one per {what})")
    given = [f"--{k}" for k, v in single.items() if v]
    if given:
        raise InputError(f"--out DIR writes one output per {what}: drop {', '.join(given)}")


def _names(paths: list[Path], what: str) -> dict[str, Path]:
    """Name -> input; two inputs of one name would write one output, so that is refused."""
    out: dict[str, Path] = {}
    for p in paths:
        n = item_name(p)
        if n in out:
            raise InputError(
                f"{what} {out[n]} has the same name ({n!r}): their outputs would be one file; "
                "rename one or run them into two folders",
                file=str(p),
            )
        out[n] = p
    return out


def _open(out: Path, command: str, settings: dict[str, Any], inputs: list[Path]):
    from tidyscene.bench.runs import Run, method_key
    from tidyscene.outputs import check_outputs

    check_outputs({"--out": (out, "dir")}, inputs=inputs)
    run = Run.open(out, command, {**settings, "inputs": [str(p) for p in inputs]})
    return run, method_key(command, settings)


# ---------------------------------------------------------------------------- tidy
@dataclasses.dataclass(frozen=True)
class TidyJob:
    """What every scene of one ``tidy`` batch shares (hashable: a worker keeps one profile
    per job, so it loads its models once for all its scenes)."""

    llm: str
    choice: Any
    settings: Any
    base_url: str | None
    concurrency: int
    cache: bool

    def as_settings(self) -> dict[str, Any]:
        return {
            "llm": self.llm,
            "judge": dataclasses.asdict(self.choice),
            "method": dataclasses.asdict(self.settings),
            "base_url": self.base_url,
            "cache": self.cache,
        }


_profiles: dict[TidyJob, tuple[Any, Any]] = {}


def _profile(job: TidyJob):
    if job not in _profiles:
        from tidyscene.aeg.profiles import resolve_profile
        from tidyscene.llm.base import Usage

        usage = Usage()
        prof = resolve_profile(job.llm, choice=job.choice, base_url=job.base_url,
                               concurrency=job.concurrency, cache=job.cache, usage=usage,
                               progress=False)
        _profiles[job] = (prof, usage)
    return _profiles[job]


def tidy_one(job: TidyJob, todo: tuple[str, Any]) -> tuple[Any, dict[str, Any]]:
    """One scene (``todo``: name, loaded graph) -> its plan and the model usage it cost."""
    from tidyscene.aeg.pipeline import tidy
    from tidyscene.bench.methods import usage_delta
    from tidyscene.llm.embeddings import disk_key, kept_on_disk

    _, g = todo
    prof, usage = _profile(job)
    before = usage.as_dict()
    cats = sorted({o.category for o in g.objects} | {r.category for r in g.rooms})
    with kept_on_disk(f"house-{disk_key(prof.judge.name, *cats)}"):
        p = tidy(g, prof, job.settings, usage=usage, progress=False)
    return p, usage_delta(before, usage.as_dict())


def tidy_batch(
    scenes: list[Path],
    out: Path,
    *,
    llm: str,
    choice: Any,
    settings: Any,
    base_url: str | None,
    concurrency: int,
    cache: bool,
    preferences: Path | None,
    ray: str | None,
    json_out: bool,
) -> None:
    """``tidy SCENE... --out DIR``: each scene's plan as ``DIR/NAME.plan.json``."""
    from tidyscene.aeg.results import save_plan
    from tidyscene.scale import run_items
    from tidyscene.scene.io import load_scene
    from tidyscene.scene.plausible import check_plausible

    preflight(ray)
    names = _names(scenes, "scene")
    job = TidyJob(llm, choice, settings, base_url, concurrency, cache)
    run, key = _open(out, "tidy", {**job.as_settings(), "preferences": str(preferences)
                                   if preferences else None}, [*scenes, preferences])
    prefs = None
    if preferences is not None:
        from tidyscene.prefs.store import load_preferences

        prefs = load_preferences(preferences)
    todo = []
    for name, path in names.items():
        if run.get(key, name):
            continue
        # every input is checked (fields, and plausible as a house) before any work
        g = check_plausible(load_scene(path), str(path))
        if prefs is not None:
            from tidyscene.prefs.store import add_preferences

            g = add_preferences(g, prefs, str(preferences))
        todo.append((name, g))

    def land(item: tuple[str, Any], value: tuple[Any, dict[str, Any]]) -> None:
        name, (p, usage) = item[0], value
        save_plan(p, out / f"{name}{PLAN_SUFFIX}")
        run.put({
            "item": name, "method_key": key, "input": str(names[name]),
            "output": f"{name}{PLAN_SUFFIX}", "carriables": len(p.judgements),
            "misplaced": len(p.misplaced), "moves": len(p.moves), "unsure": len(p.unsure),
            "usage": usage,
        })

    tally = run_items(todo, partial(tidy_one, job), land, ray=ray, desc="tidy",
                      progress=not json_out, label=lambda t: t[0])
    _report(run, key, names, tally, out, ("misplaced", "moves", "unsure"), json_out)


# ---------------------------------------------------------------------------- execute
@dataclasses.dataclass(frozen=True)
class ExecuteJob:
    optimise: bool
    fallback: bool


def execute_one(job: ExecuteJob, todo: tuple[str, Any, str]):
    """One plan (``todo``: name, loaded plan, its file) carried out in the simulator."""
    from tidyscene.sim.execute import execute_plan

    _, plan, file = todo
    return execute_plan(plan, optimise=job.optimise, fallback=job.fallback, file=file)


def execute_batch(
    plans: list[Path],
    out: Path,
    *,
    optimise: bool,
    fallback: bool,
    ray: str | None,
    json_out: bool,
) -> None:
    """``execute PLAN... --out DIR``: each plan's run folder as ``DIR/NAME/``."""
    from tidyscene.aeg.results import load_plan
    from tidyscene.outputs import write_text
    from tidyscene.scale import run_items
    from tidyscene.scene.io import dump_json, save_scene
    from tidyscene.sim.checks import check_gl, check_simulable
    from tidyscene.viz.report import write_report

    preflight(ray)
    check_gl(video=False)  # a MUJOCO_GL MuJoCo cannot start with: one line, before DIR exists
    names = _names(plans, "plan")
    job = ExecuteJob(optimise, fallback)
    run, key = _open(out, "execute", dataclasses.asdict(job), plans)
    todo, loaded = [], {}
    for name, path in names.items():
        if run.get(key, name):
            continue
        p = load_plan(path)
        check_simulable(p, str(path))  # a plan the simulator cannot carry out: before any work
        loaded[name] = p
        todo.append((name, p, str(path)))

    def land(item: tuple[str, Any, str], res: Any) -> None:
        name = item[0]
        d = out / name
        dump_json(res.as_dict(), d / RUN_RESULT)
        save_scene(res.scene, d / RUN_SCENE)
        write_text(d / RUN_WORLD, res.world_xml)
        write_report(loaded.pop(name), d / RUN_REPORT, run=res.as_dict())
        s = res.summary()
        run.put({"item": name, "method_key": key, "input": str(names[name]),
                 "output": f"{name}/", **{k: v for k, v in s.items() if k != "video"}})

    tally = run_items(todo, partial(execute_one, job), land, ray=ray, desc="execute",
                      progress=not json_out, label=lambda t: t[0])
    _report(run, key, names, tally, out, ("moves", "succeeded"), json_out)


# ---------------------------------------------------------------------------- report
def _report(run, key: str, names: dict[str, Path], tally, out: Path, counts: tuple[str, ...],
            json_out: bool) -> None:
    """Totals over every input of the batch (those done now and those found done)."""
    recs = [run.get(key, n) for n in names]
    recs = [r for r in recs if r is not None]

    def total(k: str) -> int:
        return sum(len(r[k]) if isinstance(r[k], list) else int(r[k]) for r in recs)

    info = {
        "inputs": len(names),
        "done_now": tally.done,
        "skipped": len(names) - tally.total,
        "failed": tally.as_dict()["failed"],
        **{k: total(k) for k in counts},
        "seconds": round(tally.seconds, 3),
        "where": tally.where,
        "out": str(out),
    }
    if json_out:
        print_json(info)
        return
    for r in recs:
        console.print(f"{safe(r['item'])}: " + ", ".join(
            f"{k} {len(r[k]) if isinstance(r[k], list) else r[k]}" for k in counts
        ) + f" -> {safe(out / r['output'])}")
    err_console.print(
        f"{len(recs)} of {len(names)} done ({info['skipped']} found done); "
        + ", ".join(f"{k} {info[k]}" for k in counts) + f"; wrote {safe(out)}"
    )
