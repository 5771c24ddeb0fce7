"""Conversion to and from networkx, for graph algorithms and for users who work in networkx.

Nodes are object ids carrying the object's fields; edges are keyed by relation kind in a
MultiDiGraph (an object can be both ``near`` and ``semantic`` to another); everything that is
not an object or relation (rooms, areas, provenance, meta) rides in ``G.graph`` so the round
trip ``from_networkx(to_networkx(g)) == g`` is exact.
"""

from __future__ import annotations

from typing import Any

import networkx as nx

from tidyscene.scene.io import check_references, validate_model
from tidyscene.scene.model import SceneGraph

_GRAPH_FIELDS = ("format", "version", "name", "source", "rooms", "areas", "provenance", "meta")


def to_networkx(g: SceneGraph) -> nx.MultiDiGraph:
    data = g.model_dump(mode="json")
    G = nx.MultiDiGraph(**{k: data[k] for k in _GRAPH_FIELDS})
    for o in data["objects"]:
        G.add_node(o["id"], **{k: v for k, v in o.items() if k != "id"})
    for i, r in enumerate(data["relations"]):
        G.add_edge(r["source"], r["target"], key=(r["kind"], r.get("text"), i),
                   kind=r["kind"], text=r.get("text"), order=i)
    return G


def from_networkx(G: nx.MultiDiGraph | nx.DiGraph | nx.Graph) -> SceneGraph:
    """Back to a validated SceneGraph. Undirected input is read as both directions."""
    objects: list[dict[str, Any]] = [{"id": n, **attrs} for n, attrs in G.nodes(data=True)]
    rels: list[tuple[int, dict[str, Any]]] = []
    it = G.edges(keys=False, data=True) if G.is_multigraph() else G.edges(data=True)
    for u, v, attrs in it:
        kind = attrs.get("kind", "near")
        r: dict[str, Any] = {"kind": kind, "source": u, "target": v}
        if attrs.get("text") is not None:
            r["text"] = attrs["text"]
        rels.append((attrs.get("order", len(rels) + 10**9), r))
        if not G.is_directed():
            rels.append((len(rels) + 10**9, {**r, "source": v, "target": u}))
    rels.sort(key=lambda t: t[0])
    data = {k: G.graph[k] for k in _GRAPH_FIELDS if k in G.graph}
    data.update(objects=objects, relations=[r for _, r in rels])
    g = validate_model(SceneGraph, data, file="<networkx graph>")
    check_references(g, file="<networkx graph>")
    return g
