"""The largest source files and functions of the package (a maintainer's check: files stay
under 600 lines, functions under 100).

    .venv/bin/python scripts/code_sizes.py [SRC_DIR] [--top N]
"""

from __future__ import annotations

import argparse
import ast
from pathlib import Path

FILE_LIMIT, FUNCTION_LIMIT = 600, 100


def sizes(root: Path) -> tuple[list[tuple[int, str]], list[tuple[int, str]]]:
    """``(lines, file)`` of every ``.py`` under ``root`` and ``(lines, file:line name)`` of
    every function and method, largest first."""
    files, funcs = [], []
    for p in sorted(root.rglob("*.py")):
        text = p.read_text(encoding="utf-8")
        rel = p.relative_to(root)
        files.append((len(text.splitlines()), str(rel)))
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                funcs.append((node.end_lineno - node.lineno + 1,
                              f"{rel}:{node.lineno} {node.name}"))
    return sorted(files, reverse=True), sorted(funcs, reverse=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("src", nargs="?", type=Path,
                    default=Path(__file__).resolve().parents[1] / "src")
    ap.add_argument("--top", type=int, default=12)
    a = ap.parse_args()
    files, funcs = sizes(a.src)
    print("largest files:")
    for n, f in files[: a.top]:
        print(f"  {n:5d} {f}")
    print("largest functions:")
    for n, f in funcs[: a.top]:
        print(f"  {n:5d} {f}")
    print(f"files over {FILE_LIMIT}: {sum(n > FILE_LIMIT for n, _ in files)}; "
          f"functions over {FUNCTION_LIMIT}: {sum(n > FUNCTION_LIMIT for n, _ in funcs)}")


if __name__ == "__main__":
    main()
