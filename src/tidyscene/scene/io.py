"""Reading and writing scene-graph files, with errors that point at the broken field.

Every problem in a file becomes one line of an :class:`~tidyscene.errors.InputError` naming the
file, a JSON path (``$.objects[3].box.extent[1]``) and what is wrong; all the schema problems of
a file are reported together (then, once the fields are right, all the broken references), so
the CLI prints one line per problem and exits 2. Files may be gzipped (``.json.gz``).
"""

from __future__ import annotations

import contextlib
import gzip
import json
import math
import re
import zlib
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError

from tidyscene.errors import InputError
from tidyscene.scene.model import FORMAT, VERSION, SceneGraph


def json_path(loc: tuple[Any, ...] | list[Any]) -> str:
    """``('objects', 3, 'box')`` -> ``$.objects[3].box``."""
    out = "$"
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else f".{part}"
    return out


def read_json(path: str | Path) -> Any:
    """Parse a JSON or gzipped-JSON file, turning every low-level failure into an InputError."""
    return parse_json_text(_json_text(path)[1], str(Path(path)))


def read_json_bytes(path: str | Path) -> bytes:
    """The bytes of a JSON or gzipped-JSON file, checked as :func:`read_json` checks them
    (readable, gzip, UTF-8, not empty): for a reader that parses only parts of a large file."""
    return _json_text(path)[0]


def _json_text(path: str | Path) -> tuple[bytes, str]:
    p = Path(path)
    if not p.exists():
        raise InputError("no such file", file=str(p))
    if p.is_dir():
        raise InputError("is a directory, expected a JSON file", file=str(p))
    try:
        raw = p.read_bytes()
    except OSError as e:
        raise InputError(f"cannot read: {e.strerror}", file=str(p)) from None
    if raw[:2] == b"\x1f\x8b" or p.suffix == ".gz":
        try:
            raw = gzip.decompress(raw)
        except (OSError, EOFError, zlib.error) as e:
            raise InputError(f"not a valid gzip file ({e})", file=str(p)) from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(f"not UTF-8 text (byte {e.start})", file=str(p)) from None
    if not text.strip():
        raise InputError("empty file", file=str(p))
    return raw, text


#: Deeper nesting than any scene, plan or result file needs; deeper input is refused before it
#: can exhaust Python's recursion limit in a parser, validator or writer.
MAX_DEPTH = 64


def parse_json_text(text: str, file: str | None = None) -> Any:
    """``json.loads`` that refuses NaN, infinities (also ``1e999``) and absurd nesting."""
    depth = _nesting(text)
    if depth > MAX_DEPTH:
        raise InputError(f"JSON nested {depth} levels deep (at most {MAX_DEPTH} allowed)",
                         file=file)
    try:
        return json.loads(text, parse_constant=_reject_constant, parse_float=_finite_float,
                          object_pairs_hook=_unique_keys)
    except _NonFinite as e:
        raise InputError(f"{e} is not allowed in JSON", file=file) from None
    except _DuplicateKey as e:
        raise InputError(f"duplicate key {e.args[0]!r} in one object (JSON keeps only the "
                         "last; say it once)", file=file) from None
    except RecursionError:
        raise InputError("JSON nested too deeply", file=file) from None
    except json.JSONDecodeError as e:
        # the decoder reports "Unterminated string" only when it reached the end of the text
        at_end = e.pos >= len(text.rstrip()) or e.msg.startswith("Unterminated string")
        what = "truncated JSON" if at_end else "invalid JSON"
        raise InputError(f"{what}: {e.msg} at line {e.lineno} column {e.colno}",
                         file=file) from None


def _nesting(text: str) -> int:
    """Deepest bracket nesting outside strings, without recursion and in C-speed passes.

    Counting brackets over the raw bytes is exact unless strings hold brackets, so only when
    that count says "too deep" are the strings cut out and the count repeated.
    """
    depth = _bracket_depth(text)
    if depth > MAX_DEPTH:
        depth = _bracket_depth(_STRING.sub('""', text))
    return depth


_STRING = re.compile(r'"(?:[^"\\]|\\.)*"', re.S)


#: Bytes counted at a time: the whole text at once made four int32/int64 arrays of its
#: length (a 9 MB scene's load peaked at 210 MB, most of ``graph relate``'s memory).
_DEPTH_CHUNK = 1 << 20


def _bracket_depth(text: str) -> int:
    import numpy as np

    raw = text.encode("utf-8", "replace")
    depth, deepest = 0, 0
    for start in range(0, len(raw), _DEPTH_CHUNK):
        b = np.frombuffer(raw, dtype=np.uint8, count=min(_DEPTH_CHUNK, len(raw) - start),
                          offset=start)
        step = ((b == 91) | (b == 123)).astype(np.int8) - ((b == 93) | (b == 125))
        run = np.cumsum(step, dtype=np.int64)
        deepest = max(deepest, depth + int(run.max()))
        depth += int(run[-1])
    return deepest


def _finite_float(raw: str) -> float:
    v = float(raw)
    if not math.isfinite(v):
        raise _NonFinite(f"the number {raw[:40]} (too large for a float)")
    return v


class _NonFinite(ValueError):
    pass


class _DuplicateKey(ValueError):
    pass


def _unique_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    """A JSON object as a dict, refusing a key given twice: the parser would silently keep the
    last one, so a hand-edited file's first value (a box, a receptacle) would just vanish."""
    d = dict(pairs)
    if len(d) != len(pairs):
        seen: set[str] = set()
        for k, _ in pairs:
            if k in seen:
                raise _DuplicateKey(k[:80])
            seen.add(k)
    return d


def _reject_constant(name: str) -> float:
    raise _NonFinite(name)


def yaml_loader() -> Any:
    """PyYAML's safe loader (the C one when built) that refuses a mapping key given twice.

    YAML, like JSON, keeps only the last of two equal keys, so the first value of a
    hand-written preferences or scenarios file would vanish without a word; this raises a
    ``yaml.YAMLError`` naming the key and its line instead (readers turn it into their usual
    "invalid YAML" InputError).
    """
    global _YAML_LOADER
    if _YAML_LOADER is None:
        import yaml

        base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

        class UniqueKeyLoader(base):  # type: ignore[misc, valid-type]
            def construct_mapping(self, node: Any, deep: bool = False) -> Any:
                if isinstance(node, yaml.MappingNode):
                    self.flatten_mapping(node)
                    seen: set[Any] = set()
                    for key_node, _ in node.value:
                        key = self.construct_object(key_node, deep=True)
                        try:
                            dup = key in seen
                            seen.add(key)
                        except TypeError:  # an unhashable key: the base reports it
                            continue
                        if dup:
                            raise yaml.constructor.ConstructorError(
                                None, None,
                                f"duplicate key {str(key)[:80]!r} at line "
                                f"{key_node.start_mark.line + 1} (YAML keeps only the last; "
                                "say it once)", key_node.start_mark)
                return super().construct_mapping(node, deep=deep)

        _YAML_LOADER = UniqueKeyLoader
    return _YAML_LOADER


_YAML_LOADER: Any = None


def _problem(err: dict[str, Any]) -> str:
    msg = err["msg"]
    if err["type"] == "missing":
        msg = "required field is missing"
    elif err["type"] == "extra_forbidden":
        msg = "unknown field"
    elif err["type"] == "literal_error":
        msg = f"{msg} (got {err.get('input')!r})"
    elif "input" in err and err["type"].endswith(("_type", "_parsing")):
        msg = f"{msg} (got {type(err['input']).__name__} {err['input']!r:.40})"
    return msg.removeprefix("Value error, ")


def validate_model(model: type[BaseModel], data: Any, file: str | None) -> Any:
    """Validate ``data`` as ``model``; every error becomes one line of an InputError, each with
    its JSON path, so a hand-written file is fixed in one round."""
    try:
        return model.model_validate(data)
    except ValidationError as e:
        found: list[InputError] = []
        seen: set[str] = set()
        for err in e.errors(include_url=False):
            path = json_path(err["loc"])
            if path in seen:  # a union reports each of its arms at the same place
                continue
            seen.add(path)
            found.append(InputError(_problem(err), file=file, path=path))
        raise InputError.combine(found) from None


@contextlib.contextmanager
def model_errors(file: str | None, path: str = "$") -> Iterator[None]:
    """Models built in code from a file's values (importers): a ValidationError -> InputError.

    The error's own location is relative to the model being built, so it is appended to
    ``path``, the place in the file the values came from.
    """
    try:
        yield
    except ValidationError as e:
        err = e.errors(include_url=False)[0]
        where = path + json_path(err["loc"])[1:]
        raise InputError(err["msg"].removeprefix("Value error, "), file=file, path=where) \
            from None


def scene_from_data(data: Any, file: str | None = None) -> SceneGraph:
    """Check the envelope, validate fields, check cross-references, complete relations."""
    if not isinstance(data, dict):
        raise InputError(f"expected a JSON object, got {type(data).__name__}", file=file, path="$")
    fmt = data.get("format")
    if fmt != FORMAT:
        raise InputError(f"'format' must be {FORMAT!r} (got {fmt!r})", file=file, path="$.format")
    from tidyscene.scene.migrate import migrate

    data = migrate(data, VERSION)
    ver = data.get("version")
    if type(ver) is not int or ver != VERSION:  # ``true == 1`` in Python: check the type
        raise InputError(
            f"unsupported schema version {ver!r}; this tidyscene reads version {VERSION}",
            file=file,
            path="$.version",
        )
    graph = validate_model(SceneGraph, data, file)
    check_references(graph, file)
    return complete_relations(graph)


def check_references(g: SceneGraph, file: str | None = None) -> None:
    """Ids are unique and every reference (room, relation end, area member) exists; all the
    broken ones are reported together."""
    found: list[InputError] = []

    def bad(problem: str, path: str) -> None:
        found.append(InputError(problem, file=file, path=path))

    rooms: dict[str, int] = {}
    for i, r in enumerate(g.rooms):
        if r.id in rooms:
            bad(f"duplicate room id {r.id!r} (first at $.rooms[{rooms[r.id]}])", f"$.rooms[{i}].id")
        else:
            rooms[r.id] = i
    ids: dict[str, int] = {}
    for i, o in enumerate(g.objects):
        if o.id in ids:
            bad(f"duplicate object id {o.id!r} (first at $.objects[{ids[o.id]}])",
                f"$.objects[{i}].id")
        else:
            ids[o.id] = i
        if o.room is not None and o.room not in rooms:
            bad(f"unknown room {o.room!r}", f"$.objects[{i}].room")
    for i, rel in enumerate(g.relations):
        for end in ("source", "target"):
            oid = getattr(rel, end)
            if oid not in ids:
                bad(f"relation to unknown object id {oid!r}", f"$.relations[{i}].{end}")
        if rel.source == rel.target:
            bad(f"relation from {rel.source!r} to itself", f"$.relations[{i}]")
    area_ids: set[str] = set()
    for i, a in enumerate(g.areas):
        if a.id in area_ids:
            bad(f"duplicate area id {a.id!r}", f"$.areas[{i}].id")
        area_ids.add(a.id)
        if a.room not in rooms:
            bad(f"unknown room {a.room!r}", f"$.areas[{i}].room")
        for j, m in enumerate(a.members):
            if m not in ids:
                bad(f"area member is not an object id: {m!r}", f"$.areas[{i}].members[{j}]")
    if not found:  # preferences name objects: check them once the ids are known to be sound
        found.extend(preference_problems(g, file))
    if found:
        raise InputError.combine(found)


def preference_problems(g: SceneGraph, file: str | None = None, base: str = "$.preferences"
                        ) -> list[InputError]:
    """Every example names a receptacle of the scene, and its object (if any) is a carriable.

    ``base`` is where the section sits in ``file`` (``$`` for a separate preferences file).
    """
    found: list[InputError] = []
    index = g.index()
    recs = sorted(o.id for o in g.objects if o.type == "receptacle")
    for i, ex in enumerate(g.preferences.examples):
        r = index.get(ex.receptacle)
        if r is None or r.type != "receptacle":
            known = ", ".join(recs[:8]) + (", ..." if len(recs) > 8 else "")
            what = "not a receptacle" if r is not None else "unknown receptacle"
            found.append(InputError(f"{what} {ex.receptacle!r} (receptacles: {known or 'none'})",
                                    file=file, path=f"{base}.examples[{i}].receptacle"))
        if ex.object_id is not None:
            o = index.get(ex.object_id)
            if o is None or o.type != "carriable":
                what = "not a carriable" if o is not None else "unknown object"
                found.append(InputError(f"{what} {ex.object_id!r}", file=file,
                                        path=f"{base}.examples[{i}].object_id"))
    found.extend(_contradictions(g, file, base))
    return found


def _contradictions(g: SceneGraph, file: str | None, base: str) -> list[InputError]:
    """Two examples of one section that put the same object (same id; or, without ids, the
    same words) on different receptacles: which one the judges followed would depend on the
    order of the lines, so neither is taken silently. (A preferences file given with
    ``--preferences`` may restate an object of the scene's own section: the later file wins,
    as documented.)"""
    found: list[InputError] = []
    first: dict[str, tuple[int, str]] = {}
    for i, ex in enumerate(g.preferences.examples):
        key = f"id:{ex.object_id}" if ex.object_id else f"words:{ex.object.lower()}"
        if key not in first:
            first[key] = (i, ex.receptacle)
            continue
        j, rec = first[key]
        if rec != ex.receptacle:
            what = repr(ex.object_id) if ex.object_id else repr(ex.object)
            found.append(InputError(
                f"contradicts {base}.examples[{j}]: {what} belongs on {rec!r} there and on "
                f"{ex.receptacle!r} here; keep one", file=file, path=f"{base}.examples[{i}]"))
    return found


def check_preferences(g: SceneGraph, file: str | None = None, base: str = "$.preferences"
                      ) -> None:
    """:func:`preference_problems`, raised together as one InputError."""
    found = preference_problems(g, file, base)
    if found:
        raise InputError.combine(found)


def complete_relations(g: SceneGraph) -> SceneGraph:
    """Add the missing half of every on/support pair and of every near pair.

    Files written by hand or by other tools often store one direction only; the pipeline's
    sentences ("supports these", "supported by these") need both.
    """
    from tidyscene.scene.model import Relation

    have = {(r.kind, r.source, r.target) for r in g.relations}
    twin = {"on": "support", "support": "on", "near": "near"}
    extra: list[Relation] = []
    for r in g.relations:
        if r.kind not in twin:
            continue
        key = (twin[r.kind], r.target, r.source)
        if key not in have:
            have.add(key)
            extra.append(Relation(kind=twin[r.kind], source=r.target, target=r.source))
    if not extra:
        return g
    return g.model_copy(update={"relations": [*g.relations, *extra]})


def load_scene(path: str | Path) -> SceneGraph:
    """Read a scene graph (or AEG) file; raises InputError naming file, field and problem."""
    return scene_from_data(read_json(path), file=str(path))


def dump_json(data: Any, path: str | Path, *, plain: bool = False) -> None:
    """Write JSON atomically (temp file + rename) so a crash never leaves half a file
    (``plain``: :func:`tidyscene.outputs.dump_json`'s)."""
    from tidyscene.outputs import dump_json as dump

    dump(data, path, plain=plain)


def save_scene(g: SceneGraph, path: str | Path) -> None:
    dump_json(g.model_dump(mode="json", exclude_none=True), path, plain=True)


def read_yaml(path: str | Path, expected: str) -> Any:
    """The parsed YAML file at ``path`` (None when it is empty), read with :func:`yaml_loader`
    so duplicate keys are refused as in every YAML the product reads; ``expected`` names the
    file kind in the error for a directory. Every failure is one :class:`InputError` line."""
    import yaml

    p = Path(path)
    if not p.exists():
        raise InputError("no such file", file=str(p))
    if p.is_dir():
        raise InputError(f"is a directory, expected {expected}", file=str(p))
    try:
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise InputError("not UTF-8 text", file=str(p)) from None
    except OSError as e:
        raise InputError(f"cannot read: {e.strerror}", file=str(p)) from None
    try:
        return yaml.load(text, Loader=yaml_loader())  # noqa: S506 (a safe loader)
    except yaml.YAMLError as e:
        raise InputError(f"invalid YAML: {str(e).splitlines()[0]}", file=str(p)) from None
