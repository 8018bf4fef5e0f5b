"""The layout rules of DESIGN.md over the whole package: no module over 700 lines, no import circle.

Imports are read from the source (``ast``), at module level and inside functions: an import deferred into a
function to break a circle is still a circle.
"""

import ast
from pathlib import Path

import pytest

import symnum

PACKAGE = Path(symnum.__file__).parent
MAX_LINES = 700


def modules(package=PACKAGE, prefix="symnum"):
    """``{dotted name: path}`` of every module under `package`."""
    out = {}
    for path in sorted(package.rglob("*.py")):
        parts = (*prefix.split("."), *path.relative_to(package).with_suffix("").parts)
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return out


def imports(name, path, known):
    """The modules of `known` that module `name` imports, at module level or inside a function."""
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = package.split(".")[: len(package.split(".")) - node.level + 1] if node.level else []
            target = ".".join(base + ([node.module] if node.module else []))
            subs = {f"{target}.{a.name}" for a in node.names} & set(known)
            found |= subs
            if len(subs) < len(node.names) or not name.startswith(target + "."):
                found.add(target)  # ``from pkg import name`` runs pkg/__init__ (even from inside pkg)
    return {m for m in found if m in known and m != name}


def circles(graph):
    """Strongly connected groups of more than one module (Tarjan's algorithm), each sorted."""
    index, low, stack, on_stack, groups = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = set()
            while not group or v not in group:
                group.add(stack.pop())
            on_stack.difference_update(group)
            if len(group) > 1:
                groups.append(sorted(group))

    for v in graph:
        if v not in index:
            visit(v)
    return sorted(groups)


def line_count(path):
    return path.read_text(encoding="utf-8").count("\n")


@pytest.mark.parametrize("name", sorted(modules()))
def test_no_module_is_over_700_lines(name):
    lines = line_count(modules()[name])
    assert lines <= MAX_LINES, f"{name}: {lines} lines (limit {MAX_LINES}): split it along a seam"


def test_no_import_circle():
    known = modules()
    graph = {name: imports(name, path, known) for name, path in known.items()}
    assert graph["symnum.polys.solve"] >= {"symnum.polys.routes", "symnum.polys.errors"}
    assert circles(graph) == []


def test_the_circle_finder_sees_a_deferred_import_circle(tmp_path):
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("from . import b\n")
    (pkg / "b.py").write_text("def f():\n    from .a import g\n")
    (pkg / "c.py").write_text("from .a import b\n")
    known = modules(pkg, "pkg")
    graph = {name: imports(name, path, known) for name, path in known.items()}
    assert circles(graph) == [["pkg.a", "pkg.b"]]
