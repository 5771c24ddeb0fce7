"""The affordance-enhanced graph (AEG): what a language model says each node is for.

The stages follow the method (Li, Yu, She et al. 2024): a local analysis of every node from
its templated neighbourhood sentence (and key frame where the backend sees images); an analysis
of every area from the objects it holds, whose results form each room's global context;
semantic edges from every receptacle / "other" object to the related objects of its room;
and a rewrite of those objects' affordances with the global context and the new edges.
Carriables get the local analysis only: they move, so their surroundings say nothing about them.

The ``context`` ablation switches parts off: ``vanilla`` (no model analysis; judges read the
templated sentences), ``visual`` (key frame only), ``textual`` (sentence only),
``visual+textual`` (both, local only) and ``full`` (both + global context + semantic edges +
update). A backend that cannot generate (``embedding``, ``random``, ``prior``) gets template
affordances, and ``meta["aeg"]`` says so, so nobody mistakes them for model analysis.

``lazy`` (the fast preset) analyses nothing up front: the planner asks :func:`analyse_lazily`
for the nodes its decision prompts read -- the carriables being moved and their top-k
candidates -- with short generation caps and no re-ask (a reply cut at the cap is kept as raw
words). Areas, semantic edges and the update are skipped: nothing downstream reads them then.
Both contexts write affordances through one helper, :func:`local_analysis`.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from tidyscene.aeg import replies
from tidyscene.llm.base import LanguageModel
from tidyscene.prompts import templates
from tidyscene.scene.model import (
    NO_ROOM,
    Affordance,
    Area,
    Provenance,
    Relation,
    Room,
    SceneGraph,
    SceneObject,
)
from tidyscene.scene.text import Sentences, in_words, room_words

CONTEXTS = ("vanilla", "visual", "textual", "visual+textual", "full", "lazy")
#: The fields each prompt asks for, as the templates number them.
LOCAL_FIELDS = ("Geometry and position", "Relationship", "Unique usage", "Fine-grained category")
CARRIABLE_FIELDS = ("Geometry and functionality", "Fine-grained category")
AREA_FIELDS = ("Name", "Description")
MAX_RELATED = 5
IMAGE_NOTE = "The attached image shows it."
#: generation caps of the local analysis: every node up front, and lazily (carriable, other)
LOCAL_TOKENS = 160
LAZY_TOKENS = (48, 64)


def _images(lm: LanguageModel, keyframe: str | None, use: bool) -> tuple[str, ...]:
    if use and keyframe and lm.supports_images and Path(keyframe).exists():
        return (keyframe,)
    return ()


_RAW = object()


def _raw_fields(text: str) -> tuple:
    """The fallback of a reply unreadable twice: a marker and the whole text."""
    return (_RAW, " ".join(text.split())[:600] or "(no answer)", None, None)


def _with_areas(g: SceneGraph) -> SceneGraph:
    """The graph with its object -> area -> room hierarchy, built if the file had none."""
    if g.areas:
        return g
    from tidyscene.scene.hierarchy import build_areas

    built = build_areas(g)
    if isinstance(built, SceneGraph):
        return built
    return g.model_copy(update={"areas": list(built)})


def local_analysis(
    g: SceneGraph,
    lm: LanguageModel,
    objects: Sequence[SceneObject],
    sentences: dict[str, str],
    *,
    images: bool = False,
    max_tokens: int | tuple[int, int] = LOCAL_TOKENS,
    reask: bool = True,
    desc: str = "enhance: local",
    progress: bool = True,
) -> int:
    """The method's local analysis of ``objects``, in place: an affordance and a provenance
    row each. Returns how many replies stayed unreadable (their raw words are kept whole).

    ``max_tokens`` is one cap for every node (one batch, in order) or (carriable, other) caps
    (carriables asked first). ``reask=False`` keeps a reply that does not parse -- e.g. one cut
    at a short cap -- as raw words without asking again.
    """
    if isinstance(max_tokens, int):
        groups = [(list(objects), max_tokens, desc)]
    else:
        kinds = (("carriable", max_tokens[0]), ("other", max_tokens[1]))
        groups = [
            (
                [o for o in objects if (o.type == "carriable") == (k == "carriable")],
                cap,
                f"{desc}: {k}",
            )
            for k, cap in kinds
        ]
    unreadable = 0
    for group, cap, what in groups:
        if not group:
            continue
        prompts = []
        for o in group:
            imgs = _images(lm, o.keyframe, images)
            name = "local_carriable" if o.type == "carriable" else "local_receptacle"
            pid, msgs = templates.render(
                name,
                images=imgs,
                sentence=sentences[o.id],
                name=in_words(o.category),
                image_note=IMAGE_NOTE if imgs else "",
            )
            prompts.append((o, pid, msgs))
        answers = replies.ask_many(
            lm,
            [m for _, _, m in prompts],
            None,
            [pid for _, pid, _ in prompts],
            max_tokens=cap,
            desc=what,
            progress=progress,
            parsers=[_local_parser(o, reask) for o, _, _ in prompts],
            fallback=_raw_fields,
        )
        for (o, pid, _), (vals, reply) in zip(prompts, answers, strict=True):
            if vals[0] is _RAW:
                unreadable += 1
                o.affordance = Affordance(geometry=vals[1], fine_category=in_words(o.category))
            elif o.type == "carriable":
                o.affordance = Affordance(geometry=vals[0], fine_category=vals[1])
            else:
                o.affordance = Affordance(
                    geometry=vals[0], relationship=vals[1], usage=vals[2], fine_category=vals[3]
                )
            g.provenance.append(
                Provenance(**replies.provenance_of("enhance.local", o.id, pid, reply))
            )
    return unreadable


def _local_parser(o: SceneObject, reask: bool):
    names = CARRIABLE_FIELDS if o.type == "carriable" else LOCAL_FIELDS
    if reask:
        return lambda t: replies.fields(t, names)

    def lenient(text: str):
        try:
            return replies.fields(text, names)
        except replies.ParseProblem:
            return _raw_fields(text)

    return lenient


def analyse_lazily(
    g: SceneGraph,
    lm: LanguageModel,
    ids: Sequence[str],
    *,
    max_tokens: tuple[int, int] = LAZY_TOKENS,
    progress: bool = True,
) -> list[str]:
    """The ``lazy`` context's local analysis of the nodes in ``ids`` that have no affordance
    yet, in place; returns the ids analysed now.

    ``meta["aeg"]["lazy"]`` lists every node analysed so far, so a reader of the AEG knows
    which affordances exist and why. A backend that cannot write gets the templated sentence.
    """
    index = g.index()
    todo = [
        index[i]
        for i in dict.fromkeys(ids)
        if index[i].affordance is None or not index[i].affordance.text()
    ]
    meta = dict(g.meta.get("aeg") or {})
    meta.setdefault("context", "lazy")
    meta.setdefault("backend", lm.backend)
    meta.setdefault("model", lm.model)
    done = list(meta.get("lazy", []))
    sentence = Sentences(g)  # lookups once: per-node scans were quadratic
    sentences = {o.id: sentence(o.id) for o in todo}
    if todo and lm.can_generate:
        local_analysis(
            g,
            lm,
            todo,
            sentences,
            max_tokens=max_tokens,
            reask=False,
            desc="enhance (lazy)",
            progress=progress,
        )
    elif todo:
        for o in todo:  # no text model: the templated sentence, marked as such in meta
            o.affordance = Affordance(geometry=sentences[o.id],
                                      fine_category=in_words(o.category))
        meta["affordances"] = f"templates only ({lm.backend} cannot generate text)"
    done += [o.id for o in todo]
    meta["lazy"] = done
    meta.setdefault(
        "affordances", "lazy local analysis of the nodes the decision prompts read (fast preset)"
    )
    g.meta["aeg"] = meta
    return [o.id for o in todo]


def enhance(
    g: SceneGraph,
    lm: LanguageModel,
    *,
    context: str = "full",
    progress: bool = True,
    max_related: int = MAX_RELATED,
) -> SceneGraph:
    """The AEG of ``g``: the same graph plus affordances, areas, semantic edges, provenance.

    ``context="lazy"`` returns the graph unanalysed, marked lazy: :func:`analyse_lazily`
    analyses nodes when they are needed.
    """
    if context not in CONTEXTS:
        raise ValueError(f"context must be one of {CONTEXTS}, got {context!r}")
    g = g.deep_copy()
    if context == "lazy":
        if not g.meta.get("aeg"):
            g.meta["aeg"] = {"context": "lazy", "backend": lm.backend, "model": lm.model}
        return g
    if context == "full":
        g = _with_areas(g)
    meta: dict[str, Any] = {"context": context, "backend": lm.backend, "model": lm.model}
    sentence = Sentences(g)  # lookups once: per-node scans were quadratic
    sentences = {o.id: sentence(o.id) for o in g.objects}

    if context == "vanilla":
        meta["affordances"] = "none (vanilla: judges read the templated sentences)"
        g.meta["aeg"] = meta
        return g
    if not lm.can_generate:
        for o in g.objects:
            o.affordance = Affordance(geometry=sentences[o.id],
                                      fine_category=in_words(o.category))
        meta["affordances"] = f"templates only ({lm.backend} cannot generate text)"
        g.meta["aeg"] = meta
        return g

    # -- local analysis ---------------------------------------------------------------------
    use_text = context != "visual"
    use_image = context in ("visual", "visual+textual", "full")
    if use_image and not lm.supports_images:
        meta["images"] = f"not used: the {lm.backend} backend takes no images"
    # visual-only: the picture (if any) and the category, not the scene-graph sentence
    # ("The milk.", not "A milk.": no article to get wrong for a mass noun or a plural)
    shown = sentences if use_text else {o.id: f"The {in_words(o.category)}." for o in g.objects}
    unreadable = local_analysis(g, lm, g.objects, shown, images=use_image, progress=progress)
    meta["unreadable_replies"] = {"local": unreadable}

    if context != "full":
        meta["affordances"] = "local analysis"
        g.meta["aeg"] = meta
        return g

    meta["unreadable_replies"]["areas"] = _name_areas(g, lm, use_image, progress)
    hosts = [o for o in g.objects if o.type != "carriable"]
    related, meta["semantic_edges"] = _semantic_edges(g, lm, hosts, sentences, max_related,
                                                      progress)
    _update_affordances(g, lm, hosts, sentences, related, progress)
    meta["affordances"] = "local analysis + global context + semantic edges"
    g.meta["aeg"] = meta
    return g


def _record(g: SceneGraph, stage: str, subject: str | None, pid: str, reply) -> None:
    g.provenance.append(Provenance(**replies.provenance_of(stage, subject, pid, reply)))


def _name_areas(g: SceneGraph, lm: LanguageModel, use_image: bool, progress: bool) -> int:
    """Each area named and described from its members (and keyframe); each room's context is
    its areas' descriptions. Returns how many replies could not be read (the area keeps a
    plain name and the raw reply as its description)."""
    index = g.index()
    area_prompts = []
    for a in g.areas:
        members = [index[m] for m in a.members if m in index]
        lines = [
            f"- {in_words(m.category)}"
            + (
                f" ({m.affordance.fine_category})"
                if m.affordance and m.affordance.fine_category
                else ""
            )
            for m in members
        ]
        room = g.room_index().get(a.room)
        imgs = _images(lm, a.keyframe, use_image)
        pid, msgs = templates.render(
            "area",
            images=imgs,
            room=room_words(room.category if room else a.room),
            members="\n".join(lines) or "- (nothing)",
            image_note=IMAGE_NOTE if imgs else "",
        )
        area_prompts.append((a, pid, msgs))
    answers = replies.ask_many(
        lm,
        [m for _, _, m in area_prompts],
        lambda t: replies.fields(t, AREA_FIELDS),
        [pid for _, pid, _ in area_prompts],
        max_tokens=80,
        desc="enhance: areas",
        progress=progress,
        fallback=_raw_fields,
    )
    areas: list[Area] = []
    unreadable = 0
    for (a, pid, _), (vals, reply) in zip(area_prompts, answers, strict=True):
        if vals[0] is _RAW:
            unreadable += 1
            name, desc = f"area {a.id}", vals[1]
        else:
            name, desc = vals
        areas.append(a.model_copy(update={"name": name[:80], "description": desc[:300]}))
        _record(g, "enhance.area", a.id, pid, reply)
    g.areas = areas
    rooms: list[Room] = []
    for r in g.rooms:
        mine = [a for a in areas if a.room == r.id]
        ctx = "\n".join(f"- {a.name}: {a.description}" for a in mine) or None
        rooms.append(r.model_copy(update={"context": ctx}))
    g.rooms = rooms
    return unreadable


def _semantic_edges(g: SceneGraph, lm: LanguageModel, hosts: list, sentences: dict[str, str],
                    max_related: int, progress: bool):
    """Each host (not a carriable) asked which objects of its room relate to it, and how: the
    semantic edges (ids the reply names that are not in the room are dropped and counted).
    Returns host id -> its (target, text) pairs, and the counts for the AEG's meta."""
    by_room: dict[str | None, list] = {}
    for o in g.objects:
        by_room.setdefault(o.room, []).append(o)
    edge_prompts = []
    for o in hosts:
        others = [x for x in by_room.get(o.room, []) if x.id != o.id]
        room = g.room_index().get(o.room) if o.room else None
        pid, msgs = templates.render(
            "semantic_edges",
            room=room_words(room.category if room else NO_ROOM),
            objects="\n".join(f"{x.id}: {in_words(x.category)}" for x in others)
            or "(no other objects)",
            subject_id=o.id,
            name=in_words(o.category),
            affordance=o.affordance.text() if o.affordance else sentences[o.id],
            max_related=max_related,
        )
        edge_prompts.append((o, others, pid, msgs))
    dropped_total = 0
    kept_total = 0

    def edge_parser(others):
        ids = [x.id for x in others]
        return lambda t: replies.parse_related(t, ids)

    answers = replies.ask_many(
        lm,
        [m for *_, m in edge_prompts],
        None,
        [pid for _, _, pid, _ in edge_prompts],
        max_tokens=160,
        desc="enhance: semantic edges",
        progress=progress,
        parsers=[edge_parser(others) for _, others, _, _ in edge_prompts],
        fallback=lambda t: ([], len([ln for ln in t.splitlines() if ln.strip()])),
    )
    related: dict[str, list[tuple[str, str]]] = {}
    relations = [r for r in g.relations if r.kind != "semantic"]
    for (o, _, pid, _), ((found, dropped), reply) in zip(edge_prompts, answers, strict=True):
        found = found[:max_related]
        related[o.id] = found
        dropped_total += dropped
        kept_total += len(found)
        relations.extend(
            Relation(kind="semantic", source=o.id, target=t, text=txt) for t, txt in found
        )
        _record(g, "enhance.semantic", o.id, pid, reply)
    g.relations = relations
    return related, {"kept": kept_total, "dropped_unknown_objects": dropped_total}


def _update_affordances(g: SceneGraph, lm: LanguageModel, hosts: list,
                        sentences: dict[str, str], related: dict[str, list[tuple[str, str]]],
                        progress: bool) -> None:
    """Each host's affordance updated with its room's context and its semantic edges
    (carriables keep their local analysis: they move, their room is no context of theirs)."""
    index = g.index()
    room_ctx = {r.id: r.context for r in g.rooms}
    upd_prompts = []
    for o in hosts:
        room = g.room_index().get(o.room) if o.room else None
        rel_lines = [f"- {in_words(index[t].category)} ({t}): {txt}"
                     for t, txt in related.get(o.id, [])]
        pid, msgs = templates.render(
            "affordance_update",
            room=room_words(room.category if room else NO_ROOM),
            context=room_ctx.get(o.room) or "- (no areas)",
            name=in_words(o.category),
            subject_id=o.id,
            affordance=o.affordance.text() if o.affordance else sentences[o.id],
            relations="\n".join(rel_lines) or "- (none)",
        )
        upd_prompts.append((o, pid, msgs))
    answers = replies.ask_many(
        lm,
        [m for *_, m in upd_prompts],
        replies.parse_paragraph,
        [pid for _, pid, _ in upd_prompts],
        max_tokens=120,
        desc="enhance: update",
        progress=progress,
    )
    for (o, pid, _), (text, reply) in zip(upd_prompts, answers, strict=True):
        o.affordance = (o.affordance or Affordance()).model_copy(update={"updated": text})
        _record(g, "enhance.update", o.id, pid, reply)
