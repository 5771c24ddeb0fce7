"""``tidyscene execute PLAN``: a simulated robot carries out the plan (``tidyscene.sim``)."""

from __future__ import annotations

from pathlib import Path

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

#: Files written into RUN_DIR (a batch's run folders have the same).
RESULT, SCENE, VIDEO, WORLD, REPORT = RUN_RESULT, RUN_SCENE, RUN_VIDEO, RUN_WORLD, RUN_REPORT


def execute(
    plan: list[Path] = typer.Argument(
        ..., help="A plan JSON file (from `tidyscene tidy`); several with --out DIR."),
    output: Path = typer.Option(
        None, "-o", "--output", help="RUN_DIR: result.json, tidied.json (the scene as the "
        "simulator left it), world.xml (the MJCF), report.html and with --video run.mp4."),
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
    A move that cannot be done is reported with its reason, not raised. Many plans:
    ``execute PLAN... --out DIR [--ray]`` writes the run folder DIR/NAME/ for each.
    """
    if batch_out is not None or len(plan) > 1 or ray is not None:
        from tidyscene.cli.batch import execute_batch, single_options

        single_options("plan", len(plan), batch_out, ray, output=output, video=video)
        return execute_batch(plan, batch_out, optimise=not keep_order, fallback=fallback,
                             ray=ray, json_out=json_out)
    plan = plan[0]
    from tidyscene.aeg.results import load_plan
    from tidyscene.errors import InputError
    from tidyscene.outputs import check_outputs, write_text

    if video and output is None:
        raise InputError("--video needs -o RUN_DIR to write the video into", path="--video")
    check_outputs({"-o": (output, "dir")}, inputs=[plan])
    p = load_plan(plan)
    from tidyscene.scene.io import dump_json, save_scene
    from tidyscene.sim.execute import execute_plan

    run = execute_plan(p, video=(output / VIDEO) if video and output else None,
                       optimise=not keep_order, fallback=fallback, file=str(plan))
    if output is not None:
        dump_json(run.as_dict(), output / RESULT)
        save_scene(run.scene, output / SCENE)
        write_text(output / WORLD, run.world_xml)
        from tidyscene.viz.report import write_report

        write_report(p, output / REPORT, run=run.as_dict(),
                     video_href=VIDEO if run.video else None)
    if json_out:
        print_json(run.summary())
        return
    for o in run.outcomes:
        mark = ("[green]done[/]" if o.status == "done" else
                f"[yellow]placed on alternative[/]: {safe(o.fallback)}"
                if o.status == "alternative" else f"[red]failed[/]: {safe(o.reason)}")
        console.print(f"{safe(o.object)} -> {safe(o.target)}: {mark}")
    s = run.summary()
    alt = len(s["placed_on_alternative"])
    err_console.print(
        f"{s['succeeded']}/{s['moves']} moves done on the planned target"
        + (f" ({alt} more placed on an alternative)" if alt else "")
        + f"; route {s['travel_m']:.1f} m "
        f"(plan's order {s['baseline_travel_m']:.1f} m); {s['sim_seconds']:.0f} s simulated "
        f"in {s['wall_seconds']:.1f} s" + (f"; wrote {safe(output)}" if output else ""))


def register(app: typer.Typer) -> None:
    app.command("execute")(execute)
