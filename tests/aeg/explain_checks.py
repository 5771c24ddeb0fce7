"""Checks of a plan's move texts against the plan and its scene, shared by the audits of the
val episodes (``test_explain_val``) and of the naming check sets' houses
(``test_explain_naming``).

:func:`reason_problems`: the first sentence states the reason that chose the move ("the judge's
best place", or "the best place that passed the safe-move rules" naming the place above and its
rule), "agrees" only where the table's match is one of its places, "has none of them" only where
no receptacle of the house gets credit.

:func:`naming_problems`: what the text says of the scene is true and readable -- every place it
names as "the X in the Y" is a receptacle X of the scene in its room Y, what it says a receptacle
holds and is near is what it holds and is near (counts included), a table kind appears only as
what a name was read as, and no name is shown as an identifier (underscores, CamelCase, a key
like ``corridor/wardrobe``) or echoes a prompt.
"""

from __future__ import annotations

import re

from tidyscene.aeg.explain import _list, check_analysis
from tidyscene.aeg.safety import SAFE_MARGIN, TARGET_BAR
from tidyscene.scene.text import in_words, room_words

BEST = "the judge's best place for"


def said(o) -> str:
    """The display rule: a node is named by its category in words."""
    return in_words(o.category)
PASSED = "the best place that passed the safe-move rules"


def reason_problems(plan, m, judge) -> list[str]:
    g = plan.aeg
    idx, rooms = g.index(), g.room_index()
    # the first sentence is the move and its reason; the table's and the target's follow
    first, _, rest = m.analysis.partition(". The ")
    problems = []
    target = m.scores[m.to]
    above = {r for r, s in m.scores.items() if s > target and r != m.to}
    if BEST in first:
        if m.passed_over or above:
            problems.append(f"says best, but {sorted(above)} score higher")
    elif PASSED in first:
        if not m.passed_over:
            problems.append("says a rule passed over a place, but none was")
        if above - {p.receptacle for p in m.passed_over}:
            problems.append("a higher place is neither the target nor passed over")
        top = m.passed_over[0]
        if top.rule not in first or said(idx[top.receptacle]) not in first:
            problems.append("does not name the passed-over place and its rule")
    else:
        problems.append(f"no stated reason: {first!r}")
    if m.from_score is not None and (target < m.from_score + SAFE_MARGIN or target < TARGET_BAR):
        problems.append("the target does not pass the safe-move rules it claims")
    o, dst = idx[m.object], idx[m.to]
    house = tuple(sorted({r.category for r in g.rooms}))
    room = rooms[dst.room].category if dst.room in rooms else "house"
    if "table agrees" in rest:
        fit = judge.table_match(o.category, room, dst.category, house)
        if fit is None or fit[1] not in ("place", "any room"):
            problems.append(f"says the table agrees, but its match is {fit}")
    if "this house has none of them" in rest:
        credited = [r.id for r in g.receptacles if judge.table_credit(
            o.category, rooms[r.room].category if r.room in rooms else "house", r.category,
            house) > 0]
        if credited:
            problems.append(f"says no place of the table, but {credited[:3]} are credited")
    return problems


_THE = re.compile(r"\bthe ")


def places_named(text: str, rooms: set[str]) -> list[tuple[str, str | None]]:
    """Every "the X in the Y" of ``text`` as (X, Y): Y the longest room of ``rooms`` the text
    goes on with (None: no room of the scene), X back to the nearest "the"."""
    out = []
    for k in (m.start() for m in re.finditer(r" in the ", text)):
        starts = [m.end() for m in _THE.finditer(text, 0, k)]
        if not starts:
            continue
        thing = text[starts[-1]:k]
        after = text[k + len(" in the "):]
        fits = [r for r in rooms if after.startswith(r) and not after[len(r):][:1].isalnum()]
        out.append((thing, max(fits, key=len) if fits else None))
    return out


#: a word written as an identifier: snake_case, CamelCase, or a room/kind key
_IDENTIFIER = re.compile(r"\b\w*_\w*\b|\b[a-z]+[A-Z]\w*|\b[A-Z][a-z]+[A-Z]\w*|\b[a-z]+/[a-z_]+\b")
_HOLDS = re.compile(r"\bThe ([^.]+?) (?:holds|hold) (.+?)\.(?: |$)")
_NEAR = re.compile(r"\b(?:It is|They are) near (.+?)\.(?: |$)")


def scene_places(g) -> set[tuple[str, str]]:
    """(receptacle words, room words) of every receptacle of ``g``, as the texts name them."""
    rooms = g.room_index()
    return {(said(o), room_words(rooms[o.room].category) if o.room in rooms else "house")
            for o in g.objects}


def shown_names(g) -> set[str]:
    """The names of the scene as the texts show them (their own spelling may have a slash:
    ``wallet/purse``)."""
    return {said(o) for o in g.objects} | {room_words(r.category) for r in g.rooms}


def identifiers(text: str, shown: set[str]) -> list[str]:
    """Words of ``text`` written as identifiers that are no name of the scene in words."""
    return [w for w in _IDENTIFIER.findall(text) if not any(w in s for s in shown)]


def naming_problems(plan, m) -> list[str]:
    """What ``m``'s analysis says of the scene that is not true of it, or not readable."""
    g = plan.aeg
    idx = g.index()
    text = m.analysis
    problems = list(check_analysis(text, g, idx[m.object], idx[m.to]))
    places = scene_places(g)
    shown = shown_names(g)
    for thing, room in places_named(text, {r for _, r in places}):
        if (thing, room) not in places:
            problems.append(f"names a place not in the scene: the {thing} in the {room}")
    problems += [f"shows an identifier: {w!r}" for w in identifiers(text, shown)]
    for o in g.objects:
        if o.category != said(o) and re.search(rf"\b{re.escape(o.category)}\b", text):
            problems.append(f"shows the raw name {o.category!r}, not {said(o)!r}")
    dst = idx[m.to]
    held = [said(idx[r.source]) for r in g.relations
            if r.kind == "on" and r.target == m.to and r.source in idx and r.source != m.object]
    near = [said(idx[n]) for n in g.targets(m.to, "near")
            if n in idx and idx[n].type != "carriable" and n != m.object]
    for name, items in _HOLDS.findall(text):
        if name != said(dst):
            problems.append(f"says what the {name} holds, not the target")
        want = _list(held) if held else "nothing else yet"
        if items != want:
            problems.append(f"says the {name} holds {items!r}; it holds {want!r}")
    for items in _NEAR.findall(text):
        if items != _list(near):
            problems.append(f"says the target is near {items!r}; it is near {_list(near)!r}")
    return problems


def other_problems(plan) -> list[str]:
    """The plan's other texts -- the reasons for leaving flagged things in place, the detection
    analyses -- must be readable, and every place they name as "the X in the Y" a place of the
    scene."""
    places, shown = scene_places(plan.aeg), shown_names(plan.aeg)
    rooms = {r for _, r in places}
    texts = [(u.object, u.reason) for u in plan.unsure]
    texts += [(j.object, j.analysis or "") for j in plan.judgements]
    problems = []
    for oid, text in texts:
        for thing, room in places_named(text, rooms):
            if (thing, room) not in places:
                problems.append(f"{oid}: names the {thing} in the {room}, not in the scene")
        problems += [f"{oid}: shows an identifier {w!r}" for w in identifiers(text, shown)]
    return problems


__all__ = ["BEST", "PASSED", "naming_problems", "other_problems", "reason_problems"]
