"""The package's layering, read from the source: every ``import`` (also inside functions).

No import cycle between the subpackages of ``src/tidyscene`` (nor between modules), nothing
under ``bench/`` imports the CLI, and the shared types of the method (the judge protocol, the
plan file) sit below the stages that use them.
"""

import ast
from pathlib import Path

import networkx as nx

SRC = Path(__file__).resolve().parents[1] / "src" / "tidyscene"


def _module(path: Path) -> str:
    parts = path.relative_to(SRC.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module(p) for p in SRC.rglob("*.py")}


def _imports(names: bool = False) -> dict[str, set[str]]:
    """``module -> tidyscene modules it imports``: ``from a import b`` is module ``a.b`` when
    that is a module, else ``a`` (``names=True``: ``a.b`` always, to see imported names)."""
    out: dict[str, set[str]] = {}
    for path in sorted(SRC.rglob("*.py")):
        mod = _module(path)
        got: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                got |= {a.name for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                for a in node.names:
                    full = f"{node.module}.{a.name}"
                    got.add(full if names or full in MODULES else node.module)
        out[mod] = {m for m in got if m.startswith("tidyscene.") and m != mod}
    return out


def _subpackage(mod: str) -> str | None:
    parts = mod.split(".")
    return parts[1] if len(parts) > 1 and (SRC / parts[1]).is_dir() else None


def test_no_import_cycle_between_subpackages():
    g = nx.DiGraph()
    for mod, deps in _imports().items():
        a = _subpackage(mod)
        for d in deps:
            b = _subpackage(d)
            if a and b and a != b:
                g.add_edge(a, b, via=mod)
    cycles = [sorted(c) for c in nx.strongly_connected_components(g) if len(c) > 1]
    assert not cycles, f"subpackages importing each other: {cycles}"


def test_no_import_cycle_between_modules():
    g = nx.DiGraph()
    for mod, deps in _imports().items():
        for d in deps:
            # "from tidyscene.llm import X" names the package: its __init__ module
            g.add_edge(mod, d)
    cycles = [sorted(c) for c in nx.strongly_connected_components(g) if len(c) > 1]
    assert not cycles, f"modules importing each other: {cycles}"


def test_benchmarks_never_import_the_cli():
    bad = {m: sorted(d) for m, d in _imports().items() if m.startswith("tidyscene.bench")}
    bad = {m: [x for x in d if x.startswith("tidyscene.cli")] for m, d in bad.items()}
    assert not {m: d for m, d in bad.items() if d}


def test_shared_types_sit_below_the_stages():
    imports = _imports()
    for base in ("tidyscene.judging", "tidyscene.aeg.results"):
        above = [d for d in imports[base] if d.startswith("tidyscene.aeg")]
        assert not above, f"{base} imports {above}"
    # one composition: only the pipeline takes all three stage functions
    stages = {
        "tidyscene.aeg.enhance.enhance",
        "tidyscene.aeg.detect.detect",
        "tidyscene.aeg.plan.plan",
    }
    chaining = [m for m, d in _imports(names=True).items() if stages <= d]
    assert chaining == ["tidyscene.aeg.pipeline"], chaining
