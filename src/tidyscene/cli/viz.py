"""``tidyscene plot`` and ``tidyscene report``: pictures of a scene, an AEG or a plan."""

from __future__ import annotations

from pathlib import Path

import typer

from tidyscene.cli.common import JsonOpt, err_console, print_json, safe


def plot(
    source: Path = typer.Argument(..., help="A scene graph, AEG or plan JSON file."),
    output: Path = typer.Option(..., "-o", "--output", help="PNG file to write."),
    title: str = typer.Option(None, "--title", help="Title instead of the scene summary."),
    json_out: bool = JsonOpt,
) -> None:
    """Draw the house from above; for a plan, misplaced objects in red with arrows to targets."""
    from tidyscene.aeg.results import Plan
    from tidyscene.outputs import check_outputs
    from tidyscene.viz.floorplan import plot_plan
    from tidyscene.viz.inputs import load_drawable

    check_outputs({"-o": (output, "png")}, inputs=[source])
    thing = load_drawable(source)
    out = plot_plan(thing, output, title=title)
    kind = "plan" if isinstance(thing, Plan) else "scene"
    g = thing.aeg if isinstance(thing, Plan) else thing
    result = {"output": str(out), "input": kind, "rooms": len(g.rooms), "objects": len(g.objects)}
    if isinstance(thing, Plan):
        result["misplaced"] = len(thing.misplaced)
        result["moves"] = len(thing.moves)
    if json_out:
        print_json(result)
    else:
        err_console.print(
            f"wrote {safe(out)} ({kind}: {len(g.rooms)} rooms, {len(g.objects)} objects)"
        )


def report(
    plan: Path = typer.Argument(..., help="A plan JSON file (from `tidyscene tidy`)."),
    output: Path = typer.Option(..., "-o", "--output", help="HTML file to write."),
    truth: Path | None = typer.Option(
        None, "--truth", help="Truth file of the plan's scene: also show the plan against it."
    ),
    run: Path | None = typer.Option(
        None, "--run", help="A `tidyscene execute` RUN_DIR: also show the simulated run (route, "
        "outcomes, video). It must be a run of this plan's scene (exit 2 otherwise)."),
    json_out: bool = JsonOpt,
) -> None:
    """One self-contained HTML page: clickable floor plan, moves, scores, usage, settings."""
    from tidyscene.aeg.results import load_plan
    from tidyscene.outputs import check_outputs
    from tidyscene.viz.report import write_report

    check_outputs({"-o": (output, "file")}, inputs=[plan, truth])
    p = load_plan(plan)
    t = None
    if truth is not None:
        from tidyscene.scene.truth import check_against, load_truth

        t = load_truth(truth)
        check_against(t, {o.id for o in p.aeg.objects}, str(truth))
    run_data, video_href = None, None
    if run is not None:
        from tidyscene.viz.run import load_run

        run_data, video_href = load_run(run, output, p)
    out = write_report(p, output, t, run_data, video_href)
    size = out.stat().st_size
    if json_out:
        print_json({"output": str(out), "bytes": size, "objects": len(p.aeg.objects),
                    "moves": len(p.moves)})
    else:
        err_console.print(f"wrote {safe(out)} ({size / 1024:.0f} KiB, {len(p.moves)} moves)")


def register(app: typer.Typer) -> None:
    app.command("plot")(plot)
    app.command("report")(report)
