"""Plausibility: a scene that is valid field by field but cannot be a real house.

:func:`load_scene` checks each field; these checks look at the whole: what rests on what, and
how big the house is. ``graph check`` reports them (exit 2), and the commands that act on a
scene -- ``tidy``, ``execute`` -- check them first, because every later stage trusts them: a
plan computed over an ``on`` cycle, or a house laid out in millimetres, fails far from its
cause (a simulated world of 8.94 GiB, two commands disagreeing about where a book is).

What is impossible, and why:

* **An ``on`` cycle** (A on B on A, or longer): nothing rests on itself through others.
* **Two supports for one object** (A on B and A on C): the method reads an object's ``on``
  edge as *the* place it is (its current receptacle); with two, ``apply`` replaces one and
  the simulator follows the other.
* **A carriable holding anything** (B on a carriable A): carriables are what a plan moves,
  one at a time, and nothing travels with them -- a plan moving A would leave B resting on
  an object that is gone from under it, and the tidied graph would say B is on A while B's
  box stays behind. A stack of books is described with each book on the shelf (or the lower
  one as a receptacle), not as a book on a book. This covers a receptacle or other object
  resting on a carriable (a table on a mug) too.
* **A house wider than** :data:`MAX_HOUSE_METRES` (200 m) across, or one object larger than
  that: no house is; such a file is in another unit (millimetres: a box centred at
  ``[3000, 1000, 1]``). The object farthest from the rest is named.

A ``support`` edge is the other half of an ``on`` edge (the loader completes the pairs), so
only ``on`` edges are read.
"""

from __future__ import annotations

from tidyscene.errors import InputError
from tidyscene.scene.model import SceneGraph

#: No house is wider (the largest mansions are about 100 m across); beyond this the scene is
#: in another unit or mislabelled, and the simulator would build a world of gigabytes.
MAX_HOUSE_METRES = 200.0


def support_problems(g: SceneGraph, file: str | None = None) -> list[InputError]:
    """Every impossible ``on`` edge of ``g``, one InputError each, in file order."""
    index = g.index()
    found: list[InputError] = []
    on: dict[str, list[tuple[int, str]]] = {}
    for i, r in enumerate(g.relations):
        if r.kind == "on" and r.source in index and r.target in index:
            on.setdefault(r.source, []).append((i, r.target))
    for src, edges in on.items():
        targets = list(dict.fromkeys(t for _, t in edges))
        if len(targets) > 1:
            i = next(i for i, t in edges if t == targets[1])
            found.append(InputError(
                f"{src!r} rests on both {targets[0]!r} and {targets[1]!r}; an object rests on "
                "one thing", file=file, path=f"$.relations[{i}]"))
        for i, t in edges:
            if index[t].type == "carriable":
                found.append(InputError(
                    f"{src!r} ({index[src].type}) rests on {t!r}, a carriable; carriables hold "
                    "nothing (a plan moving it would leave what rests on it behind): put it on "
                    "the receptacle below", file=file, path=f"$.relations[{i}]"))
    found.extend(_cycles(on, file))
    return found


def _cycles(on: dict[str, list[tuple[int, str]]], file: str | None) -> list[InputError]:
    """One InputError per ``on`` cycle, found by walking each chain of first supports."""
    found: list[InputError] = []
    state: dict[str, int] = {}  # 1: on the current walk, 2: done
    for start in on:
        walk: list[str] = []
        node: str | None = start
        while node is not None and state.get(node, 0) == 0:
            state[node] = 1
            walk.append(node)
            nxt = on.get(node)
            node = nxt[0][1] if nxt else None
        if node is not None and state.get(node) == 1:
            loop = walk[walk.index(node):]
            i = on[loop[-1]][0][0]
            chain = " on ".join(repr(x) for x in [*loop, node])
            found.append(InputError(f"the objects rest on each other in a circle: {chain}",
                                    file=file, path=f"$.relations[{i}]"))
        for n in walk:
            state[n] = 2
    return found


def size_problems(g: SceneGraph, file: str | None = None) -> list[InputError]:
    """A house (or one object) wider than :data:`MAX_HOUSE_METRES`: the object that makes it
    so is named, with the likely cause (another unit)."""
    boxed = [(i, o) for i, o in enumerate(g.objects) if o.box is not None]
    if not boxed:
        return []
    found: list[InputError] = []
    for i, o in boxed:
        big = max(o.box.extent[0], o.box.extent[1])
        if big > MAX_HOUSE_METRES:
            found.append(InputError(
                f"{o.id!r} is {big:g} m across, more than a house ({MAX_HOUSE_METRES:g} m): "
                "are its sizes in another unit (millimetres, centimetres)? Scenes are in metres",
                file=file, path=f"$.objects[{i}].box.extent"))
    if found:
        return found
    for axis in (0, 1):
        lo = min(o.box.center[axis] - o.box.extent[axis] / 2 for _, o in boxed)
        hi = max(o.box.center[axis] + o.box.extent[axis] / 2 for _, o in boxed)
        if hi - lo <= MAX_HOUSE_METRES:
            continue
        centres = sorted(o.box.center[axis] for _, o in boxed)
        mid = centres[len(centres) // 2]
        i, far = max(boxed, key=lambda io: abs(io[1].box.center[axis] - mid))
        name = "xy"[axis]
        found.append(InputError(
            f"the house would be {hi - lo:g} m wide along {name} (at most "
            f"{MAX_HOUSE_METRES:g} m): {far.id!r} at {name}={far.box.center[axis]:g} lies "
            f"{abs(far.box.center[axis] - mid):g} m from the middle of the others; are its "
            "coordinates in another unit (millimetres)? Scenes are in metres",
            file=file, path=f"$.objects[{i}].box.center"))
        break
    return found


def plausibility_problems(g: SceneGraph, file: str | None = None,
                          prefix: str = "$") -> list[InputError]:
    """Everything :mod:`tidyscene.scene.plausible` finds impossible about ``g``; ``prefix``:
    the JSON path of the scene within ``file`` (``$.aeg`` in a plan)."""
    found = [*support_problems(g, file), *size_problems(g, file)]
    if prefix != "$":
        found = [InputError(e.problem, e.file, prefix + e.path[1:] if e.path else e.path)
                 for e in found]
    return found


def check_plausible(g: SceneGraph, file: str | None = None, prefix: str = "$") -> SceneGraph:
    """``g`` if it is plausible, else one InputError with a line per problem (exit 2)."""
    found = plausibility_problems(g, file, prefix)
    if found:
        raise InputError.combine(found)
    return g
