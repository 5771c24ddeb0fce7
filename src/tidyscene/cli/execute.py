"""``tidyscene execute PLAN``: a simulated robot carries out the plan (``tidyscene.sim``)."""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from tidyscene.cli.common import (
    RUN_REPORT,
    RUN_RESULT,
    RUN_SCENE,
    RUN_VIDEO,
    RUN_WORLD,
    BatchOutOpt,
    JsonOpt,
    RayOpt,
    console,
    err_console,
    print_json,
    safe,
)

if TYPE_CHECKING:
    from tidyscene.aeg.results import Plan
    from tidyscene.sim.results import RunResult

#: Files written into RUN_DIR (a batch's run folders have the same).
RESULT, SCENE, VIDEO, WORLD, REPORT = RUN_RESULT, RUN_SCENE, RUN_VIDEO, RUN_WORLD, RUN_REPORT
#: The video's captions (WebVTT), beside it.
CAPTIONS = "run.vtt"
#: Exit code of a run in which some move was not verified on its planned target.
SOME_MOVES_FAILED = 1
#: Exit code after SIGTERM (128 + 15, as a shell reports it).
TERMINATED = 143


class _Terminated(BaseException):
    """SIGTERM during a run: unwinds like Ctrl-C, so the video's ffmpeg is killed and its
    temporary file deleted, and nothing half-made is left in RUN_DIR."""


@contextlib.contextmanager
def _sigterm_unwinds() -> Iterator[None]:
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def raise_terminated(signum: int, frame: object) -> None:
        raise _Terminated

    old = signal.signal(signal.SIGTERM, raise_terminated)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


def execute(
    plan: list[Path] = typer.Argument(
        ..., help="A plan JSON file (from `tidyscene tidy`); several with --out DIR."),
    output: Path = typer.Option(
        None, "-o", "--output", help="RUN_DIR: result.json, tidied.json (the scene as the "
        "simulator left it), world.xml (the MJCF), report.html and with --video run.mp4 and its "
        "captions run.vtt."),
    video: bool = typer.Option(False, "--video", help="Record run.mp4: top-down and follow views."),
    keep_order: bool = typer.Option(
        False, "--keep-order", help="Do the moves in the plan's order (no route optimisation)."),
    fallback: bool = typer.Option(
        True, "--fallback/--no-fallback", help="When a target has no reachable free space, put "
        "the object on the plan's next choice (the move's ranking) and say so; such a move is "
        "not counted as succeeded (it is in failed and placed_on_alternative)."),
    batch_out: Path | None = BatchOutOpt,
    ray: str | None = RayOpt,
    json_out: bool = JsonOpt,
) -> None:
    """Carry out every move in MuJoCo with our mobile manipulator and verify where things end.

    Moves are reordered to minimise driving (OR-Tools), compared with the plan's own order.
    A move that cannot be done is reported with its reason, not raised; a move whose object is
    on its target already is a no-op. Exit codes: 0 every move verified on its planned target
    (or a no-op), 1 some move failed or went to an alternative, 2 bad input (the plan, the
    scene, RUN_DIR, MUJOCO_GL), 143 terminated (SIGTERM), 130 interrupted (Ctrl-C). Many
    plans: ``execute PLAN... --out DIR [--ray]`` writes the run folder DIR/NAME/ for each.
    """
    from tidyscene.errors import require

    require("sim", "tidyscene execute")
    if batch_out is not None or len(plan) > 1 or ray is not None:
        from tidyscene.cli.batch import execute_batch, single_options

        single_options("plan", len(plan), batch_out, ray, output=output, video=video)
        return execute_batch(plan, batch_out, optimise=not keep_order, fallback=fallback,
                             ray=ray, json_out=json_out)
    plan = plan[0]
    from tidyscene.aeg.results import load_plan
    from tidyscene.errors import InputError
    from tidyscene.outputs import check_outputs

    if video and output is None:
        raise InputError("--video needs -o RUN_DIR to write the video into", path="--video")
    # RUN_DIR's files, each checked: a plan named like one of them inside RUN_DIR is refused
    names = [RESULT, SCENE, WORLD, REPORT] + ([VIDEO, CAPTIONS] if video else [])
    check_outputs({"-o": (output, "dir")} | (
        {f"-o RUN_DIR/{n}:": (output / n, "file") for n in names} if output is not None else {}),
        inputs=[plan])
    p = load_plan(plan)
    from tidyscene.sim.checks import check_gl, check_simulable

    check_simulable(p, str(plan))
    check_gl(video)
    created = output is not None and not output.exists()
    try:
        with _sigterm_unwinds():
            run = _run_and_write(p, plan, output, video, not keep_order, fallback)
    except _Terminated:
        _remove_if_empty(output, created)
        err_console.print("tidyscene: terminated; the unfinished run wrote nothing")
        raise typer.Exit(TERMINATED) from None
    except BaseException:
        _remove_if_empty(output, created)
        raise
    _say(run, output, json_out)
    if not run.all_done:
        raise typer.Exit(SOME_MOVES_FAILED)


def _run_and_write(p: Plan, plan: Path, output: Path | None, video: bool, optimise: bool,
                   fallback: bool) -> RunResult:
    """The run, and RUN_DIR's files once it is over (each written atomically)."""
    from tidyscene.outputs import write_text
    from tidyscene.scene.io import dump_json, save_scene
    from tidyscene.sim.execute import execute_plan

    run = execute_plan(p, video=(output / VIDEO) if video and output else None,
                       optimise=optimise, fallback=fallback, file=str(plan))
    if output is not None:
        dump_json(run.as_dict(), output / RESULT)
        save_scene(run.scene, output / SCENE)
        write_text(output / WORLD, run.world_xml)
        from tidyscene.viz.report import write_report

        write_report(p, output / REPORT, run=run.as_dict(),
                     video_href=VIDEO if run.video else None)
    return run


def _remove_if_empty(output: Path | None, created: bool) -> None:
    """A RUN_DIR this run made and left empty goes again: a failed run leaves no trace."""
    if output is not None and created:
        with contextlib.suppress(OSError):
            output.rmdir()  # only when empty


def _say(run: RunResult, output: Path | None, json_out: bool) -> None:
    if json_out:
        print_json(run.summary())
        return
    for o in run.outcomes:
        mark = ("[green]done[/]" if o.status == "done" else
                f"[yellow]placed on alternative[/]: {safe(o.fallback)}"
                if o.status == "alternative" else
                f"no-op: {safe(o.reason)}" if o.status == "no-op" else
                f"[red]failed[/]: {safe(o.reason)}")
        console.print(f"{safe(o.object)} -> {safe(o.target)}: {mark}")
    s = run.summary()
    alt, noop = len(s["placed_on_alternative"]), len(s["no_op"])
    err_console.print(
        f"{s['succeeded']}/{s['moves']} moves done on the planned target"
        + (f" ({alt} more placed on an alternative)" if alt else "")
        + (f"; {noop} no-op (already on the target)" if noop else "")
        + f"; route {s['travel_m']:.1f} m "
        f"(plan's order {s['baseline_travel_m']:.1f} m); {s['sim_seconds']:.0f} s simulated "
        f"in {s['wall_seconds']:.1f} s" + (f"; wrote {safe(output)}" if output else ""))


def register(app: typer.Typer) -> None:
    app.command("execute")(execute)
