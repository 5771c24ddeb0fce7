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
#: the naming sets whose houses the text checks read: every seen set. The sets written blind
#: (``plain7``, ``mixed7``) are left out until their one run is done and reported.
SEEN_SETS = ("camelcase", "freetext", "scannet", "snake_case", "replicacad", "mixed", "mixed2",
             "mixed3", "mixed4", "mixed5", "mixed6", "plain2", "plain3", "plain4", "plain5",
             "plain6")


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


def raw_names(text: str, g) -> list[str]:
    """Names of ``g`` that ``text`` shows as the scene spells them (``SideTable``,
    ``kitchenCupboard 01``), not in words."""
    out = []
    for o in g.objects:
        for raw in dict.fromkeys((o.category, o.name)):
            if raw != said(o) and re.search(rf"(?<![\w/]){re.escape(raw)}(?![\w/])", text):
                out.append(raw)
    return list(dict.fromkeys(out))


def without_ids(text: str, ids: set[str]) -> str:
    """``text`` without the scene ids it shows beside names on purpose (the tables, the
    questions): "(side_table_0)", or a bare id word."""
    text = re.sub(r"\(([^()\s]+)\)", lambda m: "" if m.group(1) in ids else m.group(), text)
    return " ".join(w for w in text.split(" ") if w.strip("(),.;:") not in ids)


def text_problems(text: str, g, *, ids_ok: bool = False) -> list[str]:
    """What one text of ``g`` shows that is not in words or not in the scene: identifiers,
    raw names, and "the X in the Y" that is no receptacle X of a room Y (``ids_ok``: ids
    beside the names are meant)."""
    ids = {o.id for o in g.objects} | {r.id for r in g.rooms}
    plain = without_ids(text, ids) if ids_ok else text
    places = scene_places(g)
    out = [f"identifier {w!r}" for w in identifiers(plain, shown_names(g))]
    out += [f"raw name {n!r}" for n in raw_names(plain, g)]
    for thing, room in places_named(plain, {r for _, r in places}):
        if (thing, room) not in places:
            out.append(f"names the {thing} in the {room}, not in the scene")
    return out


AFFORDANCE_FIELDS = ("geometry", "relationship", "usage", "fine_category", "updated")


def affordance_problems(g) -> dict[str, list[str]]:
    """``node.field -> problems`` of every affordance of ``g`` (what ``graph show``, the report
    and a language-model judge read): in words, true places, and an id only beside a name
    another node shares."""
    from collections import Counter

    count = Counter(said(o) for o in g.objects)
    out = {}
    for o in g.objects:
        for f in AFFORDANCE_FIELDS:
            v = getattr(o.affordance, f, None) if o.affordance is not None else None
            if not v:
                continue
            problems = text_problems(v, g, ids_ok=True)
            problems += [f"the id of the one {said(x)} ({x.id})" for x in g.objects
                         if f"({x.id})" in v and count[said(x)] == 1]
            if problems:
                out[f"{o.id}.{f}"] = problems
    return out


_DOES = re.compile(r"^Where (does|do) the ")


def question_problems(q, g) -> list[str]:
    """What a question of ``tidy --ask`` (``ask.questions.Question``) says that is not in
    words or not in the scene, and its verb against its object's name."""
    from tidyscene.scene.text import reads_plural

    problems = [p for line in q.lines() for p in text_problems(line, g, ids_ok=True)]
    m = _DOES.match(q.text())
    if m is None or not q.text().startswith(f"Where {m.group(1)} the {q.name} ("):
        problems.append(f"not a question of the {q.name}: {q.text()[:60]!r}")
    elif (m.group(1) == "do") != reads_plural(q.name):
        problems.append(f"'where {m.group(1)}' the {q.name}")
    if ".." in q.text():
        problems.append("two full stops")
    return list(dict.fromkeys(problems))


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


__all__ = ["BEST", "PASSED", "SEEN_SETS", "affordance_problems", "naming_problems",
           "other_problems", "question_problems", "reason_problems", "text_problems"]
