"""The report's section on a simulated run (``tidyscene execute``): route, outcomes, video.

Reads the run's ``result.json`` as written (a dict), so a report can be made from any run
directory without the simulator installed. The route is drawn over the same floor plan
geometry as the report's main map (:mod:`tidyscene.viz.layout`); the video is linked by a path
relative to the report, because an MP4 is too big to inline.
"""

from __future__ import annotations

import html
import os
from pathlib import Path
from typing import Any

from tidyscene.viz import layout as L

PX_PER_M = 60
_LEG = {"to_pick": L.OKABE_ITO["blue"], "to_place": L.OKABE_ITO["orange"]}


def _esc(s: object) -> str:
    return html.escape(str(s), quote=True)


def load_run(run_dir: str | Path, report: str | Path, plan: Any = None
             ) -> tuple[dict[str, Any], str | None]:
    """``result.json`` of a run directory, and its video's path relative to ``report``. With
    ``plan``, the run must have been made in the plan's scene (:func:`check_same_scene`)."""
    from tidyscene.errors import InputError
    from tidyscene.scene.io import read_json

    d = Path(run_dir)
    data = read_json(d / "result.json")
    if not isinstance(data, dict) or data.get("format") != "tidyscene.run":
        raise InputError('not a run result (expected "format": "tidyscene.run")',
                         file=str(d / "result.json"), path="$.format")
    if plan is not None:
        check_same_scene(data, plan, d)
    video = d / "run.mp4"
    href = None
    if video.exists():
        href = os.path.relpath(video.resolve(), Path(report).resolve().parent)
    return data, href


def check_same_scene(run: dict[str, Any], plan: Any, run_dir: Path) -> None:
    """InputError (exit 2) unless the run in ``run_dir`` was made in ``plan``'s scene: the
    digest ``execute`` records (:func:`tidyscene.sim.results.scene_digest`), or for a run
    without one, the objects its moves and its ``tidied.json`` name."""
    from tidyscene.errors import InputError
    from tidyscene.sim.results import scene_digest

    file = str(run_dir / "result.json")
    want = scene_digest(plan.aeg)
    got = run.get("scene")
    if isinstance(got, dict) and got.get("digest"):
        if got.get("digest") != want["digest"]:
            raise InputError(
                f"a run in another scene ({got.get('name')!r}, digest {got.get('digest')}), not "
                f"this plan's ({want['name']!r}, digest {want['digest']}); make the run with "
                "`tidyscene execute` on this plan", file=file, path="$.scene")
        return
    ids = {o.id for o in plan.aeg.objects}
    stray = [o.get("object") for o in run.get("outcomes", []) if o.get("object") not in ids]
    tidied = run_dir / "tidied.json"
    if not stray and tidied.is_file():
        from tidyscene.scene.io import read_json

        scene = read_json(tidied)
        objs = scene.get("objects", []) if isinstance(scene, dict) else []
        theirs = {o.get("id") for o in objs if isinstance(o, dict)}
        stray = sorted(str(x) for x in theirs ^ ids)
    if stray:
        raise InputError(f"a run in another scene: {len(stray)} of its objects are not this "
                         f"plan's (e.g. {stray[0]!r})", file=file, path="$.outcomes")


def route_svg(view: L.View, run: dict[str, Any]) -> str:
    """Furniture footprints, every driven leg (blue: to a pick, orange: carrying) and where
    each moved object ended (green: done, red: failed)."""
    x0, y0, x1, y1 = view.bounds(margin=0.5)

    def p(x: float, y: float) -> str:
        return f"{(x - x0) * PX_PER_M:.1f},{(y1 - y) * PX_PER_M:.1f}"

    w, h = (x1 - x0) * PX_PER_M, (y1 - y0) * PX_PER_M
    out = [f'<svg id="route" xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {w:.0f} {h:.0f}" '
           'style="max-width:640px;width:100%" role="img" aria-label="the robot\'s route">']
    for pl in view.placed.values():
        if pl.obj.type != "carriable" and pl.corners is not None:
            pts = " ".join(p(x, y) for x, y in pl.corners)
            out.append(f'<polygon points="{pts}" fill="{L.RECEPTACLE_FILL}" '
                       f'stroke="{L.RECEPTACLE_EDGE}" stroke-width="0.8"/>')
    for leg in run.get("routes", []):
        pts = leg.get("points") or []
        if len(pts) < 2:
            continue
        colour = _LEG.get(leg.get("kind"), "#555")
        out.append(f'<polyline class="leg" data-id="{_esc(leg.get("object"))}" fill="none" '
                   f'stroke="{colour}" stroke-width="2.5" stroke-opacity="0.8" '
                   f'points="{" ".join(p(x, y) for x, y in pts)}"/>')
    start = run.get("start")
    if start:
        sx, sy = p(*start).split(",")
        out.append(f'<circle cx="{sx}" cy="{sy}" r="7" fill="none" stroke="#000" '
                   'stroke-width="2"><title>start</title></circle>')
    for o in run.get("outcomes", []):
        pos = o.get("position")
        if not pos:
            continue
        cx, cy = p(pos[0], pos[1]).split(",")
        ok = o.get("status") in ("done", "no-op")  # a no-op's object is where it should be
        colour = L.OKABE_ITO["bluish_green"] if ok else L.MISPLACED
        tip = f"{o['object']}: {o.get('status')}" + (f" ({o['reason']})" if o.get("reason")
                                                      else "")
        out.append(f'<circle class="end" cx="{cx}" cy="{cy}" r="5" fill="{colour}">'
                   f'<title>{_esc(tip)}</title></circle>')
    out.append("</svg>")
    return "\n".join(out)


def run_section(view: L.View, run: dict[str, Any], video_href: str | None = None) -> str:
    """``<section>`` with the run's summary, route map, per-move outcomes and video."""
    names = {pl.obj.id: L.pretty(pl.obj.category) for pl in view.placed.values()}
    done = run.get("succeeded", 0)
    alt = len(run.get("placed_on_alternative") or [])
    noop = len(run.get("no_op") or [])
    summary = (f"{done} of {run.get('moves', 0)} moves done in the simulator"
               + (f" ({alt} more placed on an alternative)" if alt else "")
               + (f"; {noop} no-op (already on the target)" if noop else "") + " \u00b7 route "
               f"{run.get('travel_m', 0):.1f} m (the plan's order: "
               f"{run.get('baseline_travel_m', 0):.1f} m) \u00b7 {run.get('sim_seconds', 0):.0f} s "
               f"simulated in {run.get('wall_seconds', 0):.1f} s")
    rows = []
    order = {oid: k + 1 for k, oid in enumerate(run.get("order", []))}
    for o in run.get("outcomes", []):
        status = o.get("status", "")
        why = o.get("fallback") if status == "alternative" else o.get("reason") or ""
        rows.append(
            f'<tr data-id="{_esc(o["object"])}"><td>{order.get(o["object"], "")}</td>'
            f'<td>{_esc(names.get(o["object"], o["object"]))}</td>'
            f'<td>{_esc(names.get(o.get("target"), o.get("target")))}</td>'
            f'<td>{_esc(names.get(o.get("on"), o.get("on") or ""))}</td>'
            f'<td class="{"ok" if status in ("done", "no-op") else "bad"}">'
            f'{_esc("placed on alternative" if status == "alternative" else status)}</td>'
            f'<td>{_esc(why)}</td><td>{o.get("path_m", 0):.1f}</td>'
            f'<td>{o.get("sim_seconds", 0):.0f}</td></tr>')
    heads = ["#", "object", "target", "rests on", "outcome", "why", "path m", "sim s"]
    table = ('<table id="run-moves"><thead><tr>' + "".join(f"<th>{h}</th>" for h in heads)
             + "</tr></thead><tbody>" + "".join(rows) + "</tbody></table>")
    video = (f'<video id="run-video" controls preload="metadata" src="{_esc(video_href)}" '
             'style="max-width:100%"></video>' if video_href else "")
    legend = ('<p class="muted">blue: driving to a pick \u00b7 orange: carrying \u00b7 dots: '
              "where each moved object came to rest (green: on the planned target, red: not)"
              " \u00b7 ring: start"
              '</p>')
    return (f'<section id="run"><h2>Simulated robot run</h2><p class="summary" '
            f'id="run-summary">{_esc(summary)}</p>{route_svg(view, run)}{legend}{video}'
            f'{table}</section>')
