"""``tidyscene graph build FRAMES_DIR -o SCENE.json``: a scene graph from RGB-D frames."""

from __future__ import annotations

from pathlib import Path

import typer

from tidyscene.cli.common import (
    JsonOpt,
    check_finite,
    check_positive,
    console,
    err_console,
    print_json,
    safe,
)


def build(
    frames_dir: Path = typer.Argument(..., help="Frame folder (layout: docs/frames.md)."),
    output: Path = typer.Option(..., "-o", "--output", help="Scene graph to write (.json)."),
    keyframes: Path | None = typer.Option(
        None, "--keyframes", help="Folder for key-frame pictures (box drawn); sets keyframe."),
    json_out: bool = JsonOpt,
    voxel: float = typer.Option(0.02, "--voxel", help="Fusion voxel size (m)."),
    min_points: int = typer.Option(10, "--min-points", help="Voxels an object needs."),
    min_frames: int = typer.Option(2, "--min-frames", help="Frames an object must be seen in."),
    max_depth: float = typer.Option(10.0, "--max-depth", help="Ignore depth beyond (m)."),
    edge_jump: float = typer.Option(
        0.1, "--edge-jump", help="Relative depth jump marking flying pixels (0: keep all)."),
    trim: float = typer.Option(1.0, "--trim", help="Percent of points ignored per box side."),
    near: float = typer.Option(1.0, "--near", help="'near' threshold between boxes (m)."),
    stride: int = typer.Option(1, "--stride", help="Use every n-th frame."),
    pixel_step: int = typer.Option(
        0, "--pixel-step", help="Fuse every n-th pixel per axis (0: auto, width // 320)."),
    contact_tol: float = typer.Option(
        0.02, "--contact-tol", help="Vertical box overlaps up to this are noise (m)."),
    segmenter: str | None = typer.Option(
        None, "--segmenter", help="MODULE:CLASS segmenting frames without instances.png."),
    min_score: float = typer.Option(0.3, "--min-score", help="Drop detections below."),
    keyframe_strategy: str = typer.Option(
        "context", "--keyframe-strategy",
        help="context (object + neighbours), max_self, random or centering."),
    types: Path | None = typer.Option(
        None, "--types", help="YAML category: carriable|receptacle|other overrides."),
) -> None:
    """Build a scene graph from RGB-D frames with poses, instance masks and room labels."""
    from tidyscene.errors import InputError
    from tidyscene.outputs import check_outputs
    from tidyscene.perception.pipeline import BuildOptions, build_scene
    from tidyscene.scene.io import save_scene

    for name, v in (("--voxel", voxel), ("--max-depth", max_depth), ("--near", near)):
        check_positive(name, v)
    for name, v in (("--edge-jump", edge_jump), ("--trim", trim), ("--contact-tol", contact_tol),
                    ("--min-score", min_score)):
        check_finite(name, v, low=0.0)
    check_outputs({"-o": (output, "file"), "--keyframes": (keyframes, "dir")},
                  inputs=[frames_dir])
    if stride < 1 or min_points < 1 or min_frames < 1:
        raise InputError("--stride, --min-points and --min-frames must be >= 1")
    from tidyscene.scene.keyframes import STRATEGIES

    if keyframe_strategy not in STRATEGIES:
        raise InputError(f"--keyframe-strategy must be one of {', '.join(STRATEGIES)} "
                         f"(got {keyframe_strategy!r})")
    seg = None
    if segmenter:
        from tidyscene.perception.segmenter import load_segmenter

        seg = load_segmenter(segmenter)
    overrides = None
    if types is not None:
        from tidyscene.scene.taxonomy import load_overrides

        overrides = load_overrides(types)
    opt = BuildOptions(voxel=voxel, min_points=min_points, min_frames=min_frames,
                       max_depth=max_depth, edge_jump=edge_jump, trim=trim, near=near,
                       stride=stride, pixel_step=pixel_step, contact_tol=contact_tol,
                       min_score=min_score,
                       keyframe_strategy=keyframe_strategy)
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeRemainingColumn

    with Progress("[progress.description]{task.description}", BarColumn(),
                  MofNCompleteColumn(), TimeRemainingColumn(), console=err_console,
                  transient=True) as bar:
        task = bar.add_task("fusing frames", total=None)

        def tick(done: int, total: int) -> None:
            bar.update(task, completed=done, total=total)

        g, report = build_scene(frames_dir, opt, segmenter=seg, keyframes_dir=keyframes,
                                type_overrides=overrides, on_frame=tick)
    save_scene(g, output)
    summary = {"scene": str(output), **report.to_dict(), "counts": g.counts()}
    if json_out:
        print_json(summary)
        return
    from rich.table import Table

    t = Table(title=f"{safe(output)}: {len(g.objects)} objects in {len(g.rooms)} rooms",
              title_justify="left")
    t.add_column("what")
    t.add_column("count", justify="right")
    for k, v in summary["frames"].items():
        t.add_row(f"frames {k.replace('_', ' ')}", str(v))
    for k, v in summary["instances"].items():
        t.add_row(f"instances {k.replace('_', ' ')}", str(v))
    c = g.counts()
    for k, v in c["objects"].items():
        t.add_row(f"objects {k}", str(v))
    for k, v in c["relations"].items():
        t.add_row(f"relations {k}", str(v))
    t.add_row("areas", str(c["areas"]))
    t.add_row("key frames written", str(report.keyframes))
    console.print(t)


def register(app: typer.Typer) -> None:
    from tidyscene.cli.graph import graph_app

    graph_app.command("build")(build)
