"""Text renderings of a scene graph for prompts: XML of a (sub)graph and one sentence per node.

The sentence carries what the paper (Li, Yu, She et al. 2024) gives the language model about a
node -- its name, category, room, and the objects near it, on it and under it -- and drops every
part that has no edge, so a lone object gets one short sentence instead of empty lists.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from functools import lru_cache
from xml.etree import ElementTree as ET

from tidyscene.scene.model import SceneGraph, SceneObject, a_kind

_KIND_TAG = {"near": "near", "on": "on", "support": "supports", "semantic": "related"}


#: room words whose snake_case spelling drops an apostrophe (texts shown to people restore it)
_POSSESSIVE = {"childs": "child's", "childrens": "children's", "kids": "kids'", "mens": "men's",
               "womens": "women's", "guests": "guests'"}


#: where CamelCase joins two words (``SideTable``, ``TVStand``, ``kitchenCupboard``,
#: ``chestOfDrawers``; not ``iPhone``)
_CAMEL = re.compile(r"(?<=[a-z0-9]{2})(?=[A-Z])|(?<=[A-Z][a-z])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])")
#: a capitalised word (``Kitchen``, ``Purse`` of ``Wallet/Purse``): lower-cased; an acronym
#: (``TV``, ``CD``) stays
_CAPITALISED = re.compile(r"\b[A-Z][a-z]*\b")
#: numbers that count assets, not words: YCB's leading ``002_``, an instance's trailing ``_01``
_ASSET_NUMBER = re.compile(r"^\d+[_\s]+(?=[A-Za-z])|(?<=[A-Za-z])[_\s]+\d+$")


@lru_cache(maxsize=65536)  # pure, and called per text: houses repeat names
def in_words(name: str) -> str:
    """A scene's name as the words a person reads, the one rule for every text shown (plan
    explanations, the terminal tables, the report): underscores are spaces, CamelCase is split
    and its capitalised words lower-cased (``SideTable`` -> ``side table``, ``TVStand`` ->
    ``TV stand``, ``kitchenCupboard_01`` -> ``kitchen cupboard``), free text keeps its own
    spelling but for a capitalised word (``Wallet/Purse`` -> ``wallet/purse``, ``mouse
    (computer equipment)`` stays), and asset numbers go (``002_master_chef_can`` -> ``master
    chef can``; the ids keep them). Housekeep's lower-case snake_case reads as before:
    ``bottom_cabinet`` -> ``bottom cabinet``. Prompts keep :attr:`SceneObject.name`."""
    text = _ASSET_NUMBER.sub("", name.strip()) or name.strip()
    text = _CAPITALISED.sub(lambda m: m.group().lower(), _CAMEL.sub(" ", text))
    return " ".join(text.replace("_", " ").split()) or name


def room_words(category: str) -> str:
    """A room category in words for people (:func:`in_words`): ``childs_room`` -> ``child's
    room``, ``LivingRoom`` -> ``living room``."""
    return " ".join(_POSSESSIVE.get(w, w) for w in in_words(category).split())


#: endings of last words that end in "s" and are one thing (a glass, a bus, tennis) ...
_SINGULAR_S = ("ss", "us", "is")
#: ... and such words with another ending ("peas", "keys", "pajamas", "avocados" are many)
_SINGULAR_WORDS = frozenset({"atlas", "alias", "bias", "canvas", "gas", "lens", "news",
                             "series", "species", "chaos", "cosmos", "kudos", "asbestos"})


#: a sense in brackets (LVIS: ``iron_(for_clothing)``, ``clippers (for plants)``)
_SENSE = re.compile(r"\([^()]*\)")


def reads_plural(name: str) -> bool:
    """Whether a category name reads as plural ("herring fillets", "scissors"; not "chest of
    drawers", whose head is the chest; a sense in brackets aside: "clippers (for plants)"), so a
    sentence about it takes "go", not "goes"."""
    ws = _SENSE.sub(" ", name).strip().lower().split()
    if "of" in ws[1:]:
        ws = ws[: ws.index("of", 1)]
    last = ws[-1] if ws else ""
    return (len(last) > 3 and last.endswith("s") and not last.endswith(_SINGULAR_S)
            and last not in _SINGULAR_WORDS)


def object_phrase(o: SceneObject, twin: bool = True) -> str:
    """``'the coffee table (coffee_table_27_0)'``: the name in words, and the id where another
    node of the scene has the same name (``twin``), so a reader can tell the two apart."""
    return f"the {in_words(o.category)}" + (f" ({o.id})" if twin else "")


class Sentences:
    """:func:`node_sentence` for many nodes of one graph, with its lookups built once.

    One sentence reads the node's room and its near / on / support edges; finding those by
    scanning the graph for every node made sentences for a whole house quadratic (a 10k-object
    house spent most of its enhancement there). Build one per graph state and reuse it.

    Names are in words (:func:`in_words`, rooms :func:`room_words`), as every text shown to
    people: the sentence is what a language model reads of a node, and without a model it is
    the node's affordance, shown by ``graph show`` and the report. An id follows a name only
    where two nodes share that name (or two rooms their category): it tells them apart.
    """

    def __init__(self, g: SceneGraph):
        self.g = g
        self.idx = g.index()
        self.rooms = g.room_index()
        self.twins: dict[str, int] = {}
        for r in g.rooms:
            self.twins[r.category] = self.twins.get(r.category, 0) + 1
        named: dict[str, int] = {}
        for o in g.objects:
            w = in_words(o.category)
            named[w] = named.get(w, 0) + 1
        self.shared = {w for w, n in named.items() if n > 1}
        self.edges: dict[tuple[str, str], list[str]] = {}
        for r in g.relations:
            self.edges.setdefault((r.kind, r.source), []).append(r.target)

    def room_phrase(self, room_id: str | None) -> str | None:
        if room_id is None:
            return None
        room = self.rooms.get(room_id)
        if room is None:
            return f"the {room_words(room_id)}"
        twins = self.twins.get(room.category, 0)
        return f"the {room_words(room.category)}" + (f" ({room.id})" if twins > 1 else "")

    def phrase(self, o: SceneObject) -> str:
        """``the side table``, or ``the chair (chair_2)`` where two nodes are chairs."""
        return object_phrase(o, in_words(o.category) in self.shared)

    def __call__(self, oid: str, max_items: int | None = None) -> str:
        idx = self.idx
        o = idx[oid]
        room = self.room_phrase(o.room)
        me = self.phrase(o)
        parts = [f"{me[0].upper()}{me[1:]} is {a_kind(o.type)}"
                 + (f" in {room}." if room else ", not assigned to a room.")]

        def listed(kind: str) -> list[str]:
            ts = [t for t in dict.fromkeys(self.edges.get((kind, oid), ())) if t in idx]
            more = 0
            if max_items is not None and len(ts) > max_items:
                more = len(ts) - max_items
                ts = ts[:max_items]
            words = [self.phrase(idx[t]) for t in ts]
            if more:
                words.append(f"{more} more")
            return words

        for kind, lead in (("near", "It is near"), ("support", "It supports"),
                           ("on", "It is supported by")):
            words = listed(kind)
            if words:
                parts.append(f"{lead} {_join(words)}.")
        return " ".join(parts)


def node_sentence(g: SceneGraph, oid: str, max_items: int | None = None) -> str:
    """One paragraph about ``oid``: what and where it is, what is near, on and under it.

    For many nodes of one graph use :class:`Sentences` (the same text, lookups built once).
    """
    return Sentences(g)(oid, max_items)


def _join(words: list[str]) -> str:
    if len(words) <= 2:
        return " and ".join(words)
    return ", ".join(words[:-1]) + ", and " + words[-1]


def to_xml(g: SceneGraph, ids: Iterable[str] | None = None, indent: bool = True,
           affordances: bool = True) -> str:
    """XML of the objects ``ids`` (all when None), grouped by room and area, with the edges
    among them. Edges leaving the subgraph are dropped: the prompt only names what it shows."""
    keep = set(ids) if ids is not None else {o.id for o in g.objects}
    root = ET.Element("scene", {"name": g.name} if g.name else {})
    by_room: dict[str | None, list[SceneObject]] = {}
    for o in g.objects:
        if o.id in keep:
            by_room.setdefault(o.room, []).append(o)
    area_of = {m: a for a in g.areas for m in a.members}
    rooms = g.room_index()
    order = [r.id for r in g.rooms if r.id in by_room] + ([None] if None in by_room else [])
    for rid in order:
        if rid is None:
            rel = ET.SubElement(root, "unassigned")
        else:
            attrs = {"id": rid, "category": rooms[rid].category}
            rel = ET.SubElement(root, "room", attrs)
            if rooms[rid].context:
                ET.SubElement(rel, "context").text = rooms[rid].context
        parents: dict[str, ET.Element] = {}
        for o in by_room[rid]:
            a = area_of.get(o.id)
            parent = rel
            if a is not None:
                if a.id not in parents:
                    at = {"id": a.id}
                    if a.name:
                        at["name"] = a.name
                    parents[a.id] = ET.SubElement(rel, "area", at)
                    if a.description:
                        ET.SubElement(parents[a.id], "description").text = a.description
                parent = parents[a.id]
            el = ET.SubElement(parent, "object",
                               {"id": o.id, "category": o.category, "type": o.type})
            if affordances and o.affordance is not None and o.affordance.text():
                ET.SubElement(el, "affordance").text = o.affordance.text()
            for r in g.relations:
                if r.source == o.id and r.target in keep:
                    e = ET.SubElement(el, _KIND_TAG[r.kind], {"id": r.target})
                    if r.text:
                        e.text = r.text
    if indent:
        ET.indent(root)
    return ET.tostring(root, encoding="unicode")
