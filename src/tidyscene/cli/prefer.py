"""``tidyscene prefer SCENE OBJECT RECEPTACLE``: teach the scene where something belongs.

Thin: :func:`tidyscene.prefs.store.prefer_file` does the work (atomic rewrite of the file).
"""

from __future__ import annotations

from pathlib import Path

import typer

from tidyscene.cli.common import JsonOpt, console, print_json


def prefer_cmd(
    scene: Path = typer.Argument(..., help="Scene graph file to teach (rewritten in place)."),
    obj: str = typer.Argument(
        ..., metavar="OBJECT", help="An object id of the scene, or an object in words ('mug')."
    ),
    receptacle: str = typer.Argument(..., help="Receptacle id (or its unique name)."),
    json_out: bool = JsonOpt,
) -> None:
    """Record that OBJECT, and objects like it, belong on RECEPTACLE; the next tidy follows."""
    from tidyscene.prefs.store import prefer_file

    g = prefer_file(scene, obj, receptacle)
    new = g.preferences.examples[-1]
    if json_out:
        print_json({
            "scene": str(scene),
            "preference": new.model_dump(mode="json", exclude_none=True),
            "examples": len(g.preferences.examples),
        })
        return
    which = f" ({new.object_id})" if new.object_id else ""
    console.print(
        f"{scene}: {new.object}{which} and objects like it belong on {new.receptacle}; "
        f"{len(g.preferences.examples)} preference example(s) in the file"
    )


def register(app: typer.Typer) -> None:
    app.command("prefer")(prefer_cmd)
