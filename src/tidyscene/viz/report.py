"""One self-contained HTML page that explains a plan: why the model moved the umbrella.

Everything is inline (CSS, JS, SVG, data) so the file opens offline, can be mailed, and
cannot leak anything to a CDN. Model replies are untrusted text: the SVG and tables are
escaped with :func:`html.escape`, the embedded JSON has ``<``, ``>`` and ``&`` as ``\\u``
escapes (so no ``</script>`` can end the data block), and the page's script only ever
writes text through ``textContent``.
"""

from __future__ import annotations

import html
import json
from functools import lru_cache
from pathlib import Path
from typing import Any

from tidyscene.aeg.results import Plan
from tidyscene.viz import layout as L

_ASSETS = Path(__file__).resolve().parent / "assets"
PX_PER_M = 60  # SVG user units per metre; coordinates are rounded to 0.1 unit


def _esc(s: object) -> str:
    return _escaped(str(s))


@lru_cache(maxsize=1 << 16)
def _escaped(s: str) -> str:
    """(memoised: a big house's page escapes the same ids and names tens of thousands of
    times)"""
    return html.escape(s, quote=True)


def _json_for_script(data: Any) -> str:
    text = json.dumps(data, ensure_ascii=False, separators=(",", ":"), allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


# ---- the data the page's script reads ---------------------------------------------------------


def _obj_name(g_index: dict, oid: str | None) -> str | None:
    if oid is None:
        return None
    o = g_index.get(oid)
    return L.pretty(o.category) if o is not None else oid


def page_data(plan: Plan, view: L.View) -> dict[str, Any]:
    """Per object: what the detail panel shows. Only what is shown goes in (file size)."""
    g = plan.aeg
    idx = g.index()
    rooms = {r.id: L.room_label(view, r.id) for r in g.rooms}
    area_of: dict = {}  # g.area_of per object would scan every area each time
    for a in g.areas:
        for m in a.members:
            area_of.setdefault(m, a)
    sem: dict[str, list[dict]] = {}
    supports: dict[str, list[str]] = {}
    on: dict[str, str] = {}
    for r in g.relations:
        if r.kind == "semantic":
            sem.setdefault(r.source, []).append({"dir": "to", "other": r.target, "text": r.text})
            sem.setdefault(r.target, []).append({"dir": "from", "other": r.source,
                                                  "text": r.text})
        elif r.kind == "on":
            on.setdefault(r.source, r.target)
            supports.setdefault(r.target, []).append(r.source)
    offered: dict[str, list[dict]] = {}  # receptacle -> placement scores it received
    for m in plan.moves:
        for rid, s in m.scores.items():
            offered.setdefault(rid, []).append({"object": m.object, "score": s,
                                                "chosen": rid == m.to})
    objects: dict[str, dict] = {}
    for o in g.objects:
        d: dict[str, Any] = {"category": o.category, "type": o.type,
                             "room": rooms.get(o.room, o.room) if o.room else None}
        a = o.affordance
        if a is not None:
            d["fine"] = a.fine_category
            d["aff"] = {k: v for k, v in (("Geometry", a.geometry),
                                          ("Relationships", a.relationship),
                                          ("Usage", a.usage),
                                          ("With room context", a.updated)) if v}
        area = area_of.get(o.id)
        if area is not None and (area.name or area.description):
            d["area"] = " \u2014 ".join(x for x in (area.name, area.description) if x)
        if o.id in on:
            d["on"] = on[o.id]
        if o.id in supports:
            d["supports"] = supports[o.id]
        if o.id in sem:
            d["semantic"] = sem[o.id]
        if o.box is not None and o.box.source != "measured":
            d["box"] = o.box.source
        if o.id not in view.placed:
            d["hidden"] = True
        j = view.judgements.get(o.id)
        if j is not None:
            d["judgement"] = {"score": j.score, "misplaced": j.misplaced,
                              "receptacle": j.receptacle, "analysis": j.analysis}
        m = view.moves.get(o.id)
        if m is not None:
            d["move"] = {
                "from": m.from_, "to": m.to, "analysis": m.analysis,
                "ranking": [{"id": r, "score": m.scores.get(r)} for r in m.ranking],
                "candidates": [c.receptacle for c in m.candidates],
            }
        if o.id in offered:
            d["offered"] = sorted(offered[o.id], key=lambda x: -x["score"])
        objects[o.id] = {k: v for k, v in d.items() if v is not None}
    return {"objects": objects, "names": {oid: _obj_name(idx, oid) for oid in idx}}


# ---- the SVG --------------------------------------------------------------------------------


class _Proj:
    """Metres (z up) -> SVG units (y down)."""

    def __init__(self, bounds: tuple[float, float, float, float]):
        self.x0, self.y0, self.x1, self.y1 = bounds

    def __call__(self, x: float, y: float) -> tuple[float, float]:
        return round((x - self.x0) * PX_PER_M, 1), round((self.y1 - y) * PX_PER_M, 1)

    def pts(self, poly) -> str:
        return " ".join("{:g},{:g}".format(*self(x, y)) for x, y in poly)

    @property
    def size(self) -> tuple[float, float]:
        return round((self.x1 - self.x0) * PX_PER_M, 1), round((self.y1 - self.y0) * PX_PER_M, 1)


def _text_size(text: str, font: float) -> tuple[float, float]:
    return 0.56 * font * len(text) + 2, font * 1.25


def floorplan_svg(view: L.View) -> str:
    proj = _Proj(view.bounds(margin=0.5))
    w, h = proj.size
    out = [f'<svg id="plan" xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {w:g} {h:g}" '
           f'role="img" aria-label="floor plan">',
           '<defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" '
           'markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" '
           f'fill="{L.MISPLACED}"/></marker></defs>', '<g id="viewport">', '<g id="rooms">']
    for k, (rid, poly) in enumerate(view.regions.items()):
        tint = L.ROOM_TINTS[k % len(L.ROOM_TINTS)]
        out.append(f'<polygon class="room" data-room="{_esc(rid)}" points="{proj.pts(poly)}" '
                   f'fill="{tint}"/>')
    out.append('</g><g id="furniture">')
    targets = view.targets()
    furniture = [p for p in view.placed.values()
                 if p.obj.type != "carriable" and p.corners is not None]
    furniture.sort(key=lambda p: -(p.obj.box.extent[0] * p.obj.box.extent[1]))
    for p in furniture:
        o = p.obj
        cls = "obj " + ("rec" if o.type == "receptacle" else "other")
        if o.id in targets:
            cls += " target"
        out.append(f'<polygon class="{cls}" data-id="{_esc(o.id)}" '
                   f'points="{proj.pts(p.corners)}"><title>{_esc(L.pretty(o.category))} '
                   f'({_esc(o.id)})</title></polygon>')
    out.append('</g><g id="moves">')
    for oid, m in view.moves.items():
        a, b = view.placed.get(oid), view.placed.get(m.to)
        if a is None or b is None:
            continue
        (x0, y0), (x1, y1) = proj(*a.xy), proj(*b.xy)
        mx, my = (x0 + x1) / 2, (y0 + y1) / 2
        cx, cy = mx - 0.18 * (y1 - y0), my + 0.18 * (x1 - x0)  # bend like the PNG's arc
        out.append(f'<path class="move" data-id="{_esc(oid)}" d="M{x0:g},{y0:g} '
                   f'Q{cx:.1f},{cy:.1f} {x1:g},{y1:g}" marker-end="url(#arrow)"/>')
    out.append('</g><g id="carriables">')
    for p in view.placed.values():
        o = p.obj
        if o.type != "carriable":
            continue
        x, y = proj(*p.xy)
        title = f"<title>{_esc(L.pretty(o.category))} ({_esc(o.id)})</title>"
        if view.is_misplaced(o.id):
            r = 7
            out.append(f'<path class="obj carr misplaced" data-id="{_esc(o.id)}" '
                       f'd="M{x:g},{y - r:g} L{x + r:g},{y:g} L{x:g},{y + r:g} L{x - r:g},{y:g} z">'
                       f'{title}</path>')
        else:
            out.append(f'<circle class="obj carr" data-id="{_esc(o.id)}" cx="{x:g}" cy="{y:g}" '
                       f'r="4.5">{title}</circle>')
    out.append('</g><g id="labels">')
    out += _svg_labels(view, proj, targets)
    out.append('</g><g id="badges"></g></g></svg>')
    return "\n".join(out)


def _svg_labels(view: L.View, proj: _Proj, targets: set[str]) -> list[str]:
    reqs: list[L.LabelRequest] = []
    meta: dict[str, tuple[str, str, float]] = {}
    for rid, poly in view.regions.items():
        text = L.room_label(view, rid).upper()
        cx, _ = L.polygon_centroid(poly)
        x, y = proj(cx, float(poly[:, 1].max()))
        tw, th = _text_size(text, 13)
        reqs.append(L.LabelRequest(f"room:{rid}", (x, y + th), tw, th, 1000))
        meta[f"room:{rid}"] = (text, "roomlbl", 13)
    for p in view.placed.values():
        o = p.obj
        if o.type == "carriable":
            if not view.is_misplaced(o.id):
                continue
            text, cls, font, prio = L.pretty(o.category), "lbl bad", 11.0, 500.0
            x, y = proj(*p.xy)
            y -= 14
        else:
            if p.corners is None:
                continue
            area = o.box.extent[0] * o.box.extent[1]
            if o.type == "other" and area < 0.15 and o.id not in targets:
                continue
            text = L.pretty(o.category)
            cls = "lbl" + (" tgt" if o.id in targets else "")
            cls += " oth" if o.type == "other" else ""
            font = 9.0
            prio = (50 if o.id in targets else 0) + (10 if o.type == "receptacle" else 0) + area
            x, y = proj(*p.xy)
        tw, th = _text_size(text, font)
        reqs.append(L.LabelRequest(o.id, (x, y), tw, th, prio))
        meta[o.id] = (text, cls, font)
    out = []
    # SVG y grows downward, so "above" is a negative dy: flip the default offsets.
    offsets = ((0, 0), (0, -1.1), (0, 1.1), (1.1, 0), (-1.1, 0))
    for key, (x, y) in L.place_labels(reqs, offsets=offsets).items():
        text, cls, font = meta[key]
        out.append(f'<text class="{cls}" x="{x:.1f}" y="{y + font * 0.35:.1f}">{_esc(text)}</text>')
    return out


# ---- the tables -------------------------------------------------------------------------------


def _flat(d: dict[str, Any], prefix: str = "") -> list[tuple[str, Any]]:
    rows: list[tuple[str, Any]] = []
    for k, v in d.items():
        if isinstance(v, dict) and v:
            rows += _flat(v, f"{prefix}{k}.")
        else:
            rows.append((f"{prefix}{k}", v))
    return rows


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:,.2f}" if abs(v) < 1000 else f"{v:,.0f}"
    if isinstance(v, int) and not isinstance(v, bool):
        return f"{v:,}"
    if isinstance(v, list | dict):
        return json.dumps(v, ensure_ascii=False)
    return str(v)


def _kv_table(d: dict[str, Any], table_id: str) -> str:
    if not d:
        return f'<p class="muted" id="{table_id}">none recorded</p>'
    rows = "".join(f"<tr><th>{_esc(k)}</th><td>{_esc(_fmt(v))}</td></tr>" for k, v in _flat(d))
    return f'<table class="kv" id="{table_id}">{rows}</table>'


def _grid(table_id: str, heads: list[str], rows: list[str]) -> str:
    head = "".join(f"<th>{h}</th>" for h in heads)
    return (f'<table id="{table_id}" class="grid"><thead><tr>{head}</tr></thead>'
            f'<tbody>{"".join(rows)}</tbody></table>')


def _moves_table(plan: Plan, names: dict[str, str | None]) -> str:
    if not plan.moves:
        return '<p class="muted">No moves: nothing was judged misplaced.</p>'
    score = {j.object: j.score for j in plan.judgements}
    rows = []
    for i, m in enumerate(plan.moves, 1):
        n = lambda oid: f"{names.get(oid) or oid}" if oid else "\u2014"  # noqa: E731
        to_score = m.scores.get(m.to)
        rows.append(
            f'<tr class="moverow" data-id="{_esc(m.object)}" tabindex="0">'
            f"<td>{i}</td><td><b>{_esc(n(m.object))}</b><br><span class=id>{_esc(m.object)}"
            f"</span></td><td>{_esc(n(m.from_))}</td><td>{_esc(n(m.to))}<br><span class=id>"
            f"{_esc(m.to)}</span></td>"
            f"<td class=num>{_esc(_fmt(score[m.object])) if m.object in score else ''}</td>"
            f"<td class=num>{_esc(_fmt(to_score)) if to_score is not None else ''}</td>"
            f'<td class="analysis">{_esc(m.analysis or "")}</td></tr>'
        )
    return _grid("moves", ["#", "object", "from", "to", "detection score", "target score",
                           "analysis"], rows)


def _judgement_table(plan: Plan, names: dict[str, str | None]) -> str:
    rows = []
    for j in sorted(plan.judgements, key=lambda j: j.score):
        rows.append(
            f'<tr class="moverow{" bad" if j.misplaced else ""}" data-id="{_esc(j.object)}" '
            f'tabindex="0"><td>{_esc(names.get(j.object) or j.object)}</td>'
            f"<td>{_esc(names.get(j.receptacle) or j.receptacle or '')}</td>"
            f'<td class=num><span class="bar" style="width:{max(0, min(100, j.score)):.0f}px">'
            f"</span> {_esc(_fmt(j.score))}</td>"
            f"<td>{'misplaced' if j.misplaced else 'ok'}</td></tr>"
        )
    return _grid("judgements", ["object", "on", "score", "verdict"], rows)


def _unsure_table(plan: Plan, names: dict[str, str | None]) -> str:
    if not plan.unsure:
        return ""
    rows = []
    for u in plan.unsure:
        best = f"{names.get(u.best) or u.best} ({_fmt(u.best_score)})" if u.best else "\u2014"
        rows.append(
            f'<tr class="moverow" data-id="{_esc(u.object)}" tabindex="0">'
            f"<td><b>{_esc(names.get(u.object) or u.object)}</b></td>"
            f"<td>{_esc(names.get(u.receptacle) or u.receptacle or 'floor')} "
            f"({_esc(_fmt(u.score))})</td><td>{_esc(best)}</td><td>{_esc(u.reason)}</td></tr>"
        )
    heads = ["object", "stays on (score)", "best other place (score)", "why it stays"]
    return f'<section><h2>Unsure, left in place</h2>{_grid("unsure", heads, rows)}</section>'


def _truth_section(score: Any, names: dict[str, str | None]) -> str:
    """The plan against the scene's truth (``tidyscene.bench.plan_score``)."""
    rates = score.as_dict()["rates"]

    def pct(x: float | None) -> str:
        return "n/a" if x is None else f"{100 * x:.0f}%"

    def n(oid: str | None) -> str:
        return (names.get(oid) or oid) if oid else "floor"

    dash = "\u2014"
    rows = []
    for r in score.objects:
        good = r.verdict in ("fixed", "correct, left in place", "moved, still correct")
        rows.append(
            f'<tr class="moverow{"" if good else " bad"}" data-id="{_esc(r.object)}" '
            f'tabindex="0"><td>{_esc(n(r.object))}</td><td>{_esc(n(r.start))}</td>'
            f"<td>{_esc(n(r.to)) if r.to else dash}</td>"
            f"<td>{_esc(', '.join(dict.fromkeys(n(c) for c in r.correct)) or '(none)')}</td>"
            f"<td>{_esc(r.verdict)}</td></tr>"
        )
    heads = ["object", "was on", "moved to", "correct places (truth)", "verdict"]
    summary = (
        f"moved {score.moved}: {score.moved_misplaced} "
        f"{'was' if score.moved_misplaced == 1 else 'were'} misplaced "
        f"({pct(rates['moved_misplaced'])}), {score.moved_correct} "
        f"{'goes' if score.moved_correct == 1 else 'go'} to a correct place "
        f"({pct(rates['moved_correct'])}); misplaced {score.misplaced} before, "
        f"{score.misplaced_after} after; moves to a place scored lower: {score.worse_moves}"
    )
    return (f'<section><h2>Against the truth</h2><p class="summary" id="truth-summary">'
            f'{_esc(summary)}</p>{_grid("truth", heads, rows)}</section>')


def render_report(plan: Plan, truth: Any = None, run: dict[str, Any] | None = None,
                  video_href: str | None = None, view: L.View | None = None) -> str:
    """The page; ``truth`` (a :class:`~tidyscene.scene.truth.Truth`) adds how the plan scores
    against it, ``run`` (a ``tidyscene execute`` result.json) the simulated robot's run, with
    its video linked at ``video_href``. ``view``: the plan's
    (:func:`~tidyscene.viz.layout.build_view`), when the caller has it."""
    view = view if view is not None else L.build_view(plan)
    data = page_data(plan, view)
    g = plan.aeg
    title = g.name or "scene"
    summary = (f"{len(g.rooms)} rooms \u00b7 {len(g.receptacles)} receptacles \u00b7 "
               f"{len(g.carriables)} carriables \u00b7 {len(plan.misplaced)} misplaced \u00b7 "
               f"{len(plan.moves)} moves")
    if view.missing:
        summary += f" \u00b7 {len(view.missing)} not drawn (no box)"
    truth_html = ""
    if truth is not None:
        from tidyscene.bench.plan_score import score_plan

        truth_html = _truth_section(score_plan(plan, truth), data["names"])
    run_html = ""
    if run is not None:
        from tidyscene.viz.run import run_section

        run_html = run_section(view, run, video_href)
    css = (_ASSETS / "report.css").read_text(encoding="utf-8")
    js = (_ASSETS / "report.js").read_text(encoding="utf-8")
    legend = (
        '<div class="legend"><span><i class="sw rec"></i>receptacle</span>'
        '<span><i class="sw oth"></i>other</span><span><i class="dot"></i>carriable</span>'
        '<span><i class="dia"></i>misplaced</span><span><i class="sw tgt"></i>move target</span>'
        '<span class="muted">rooms: hull of their objects \u00b7 scroll to zoom, drag to pan, '
        'Esc to clear</span></div>'
    )
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>tidyscene plan: {_esc(title)}</title>
<style>{css}</style></head>
<body><div class="page"><div class="content">
<header><h1>Plan for {_esc(title)}</h1><p class="summary">{_esc(summary)}</p></header>
<section id="map">{floorplan_svg(view)}{legend}</section>
<section><h2>Moves</h2>{_moves_table(plan, data["names"])}</section>
{_unsure_table(plan, data["names"])}{truth_html}{run_html}
<section class="cols"><div><h2>Detection scores</h2>{_judgement_table(plan, data["names"])}</div>
<div><h2>Usage</h2>{_kv_table(plan.usage, "usage")}<h2>Settings</h2>{_kv_table(plan.settings,
"settings")}</div></section>
<footer>Written by tidyscene. Box extents marked "estimated" are guesses; room outlines are
derived from the objects of each room.</footer>
</div>
<aside id="detail" aria-live="polite"><p class="muted">Click an object or receptacle on the
plan, or a row in the tables, to see what the model said about it.</p></aside>
</div>
<script type="application/json" id="data">{_json_for_script(data)}</script>
<script>{js}</script>
</body></html>
"""


def write_report(plan: Plan, path: str | Path, truth: Any = None,
                 run: dict[str, Any] | None = None, video_href: str | None = None,
                 view: L.View | None = None) -> Path:
    """Write the report (with the plan's score against ``truth`` and a simulated ``run`` when
    given); returns the path. The file needs nothing but a browser (and the run's video file
    beside it, if any). ``view``: as :func:`render_report`'s."""
    from tidyscene.outputs import write_text

    return write_text(path, render_report(plan, truth, run, video_href, view))
