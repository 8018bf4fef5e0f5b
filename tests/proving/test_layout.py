"""The layout of symnum.proving after the split of issue 18: the public names of the split modules are
importable from where they were, no module is over 700 lines, and no module imports itself in a circle."""

import ast
import importlib
from pathlib import Path

import pytest

import symnum.proving

PACKAGE = Path(symnum.proving.__file__).parent
MAX_LINES = 700

#: the public module-level names of the four modules before they were split (git show f7158e4:<path>)
BEFORE = {
    "symnum.proving.model": "AlgebraicRoot Builder ChainElement Circle CoordinateBackend CoordinateModel"
    " DegenerateConstruction FloatBackend HALF Line NotSupported QUANTITIES QuadraticRoot RELATIONS"
    " coordinate_model figure_values model_ring predicate quantity",
    "symnum.proving.gclc": "ANGLE_NOTE BISECTOR_NOTE DEFAULT_T GclcError GclcTheorem IGNORED IGNORED_PREFIXES"
    " SUPPORTED Unsupported conjecture_statement evaluate gclc_paths model_instance numeric_residual"
    " parse_conjecture ratio_number read_collection read_gclc read_gclc_text statements swapped_conjecture"
    " tree_points",
    "symnum.proving.alphageometry.translate": "EMITTERS FIT_TOL RESERVED Translation Untranslatable"
    " goal_calls point_names translate",
    "symnum.proving.alphageometry.sketch": "Figure MARGIN Ray Round SAME SketchError Unsupported bisect"
    " bline circle_circle circumcentre draw foot holds line_circle line_line reduce residual",
}


def _modules():
    """``{dotted name: path}`` of every module of symnum.proving."""
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = ("symnum", "proving", *path.relative_to(PACKAGE).with_suffix("").parts)
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return out


def _imports(name, path, modules):
    """The modules of symnum.proving that `name` imports, at module level or inside a function."""
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = package.split(".")[: len(package.split(".")) - node.level + 1] if node.level else []
            target = ".".join(base + ([node.module] if node.module else []))
            subs = {f"{target}.{a.name}" for a in node.names} & set(modules)
            found |= subs
            if len(subs) < len(node.names) or not name.startswith(target + "."):
                found.add(target)  # names of the module itself (``from .pkg import name`` runs pkg/__init__)
    return {m for m in found if m in modules and m != name}


def _circles(graph):
    """Strongly connected groups of more than one module (Tarjan)."""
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
    return groups


@pytest.mark.parametrize("module", sorted(BEFORE))
def test_the_names_of_a_split_module_are_importable_where_they_were(module):
    mod = importlib.import_module(module)
    missing = [n for n in BEFORE[module].split() if not hasattr(mod, n)]
    assert missing == [], f"{module} lost {missing}"


def test_the_split_modules_reexport_the_objects_of_their_new_homes():
    from symnum.proving import backends, construction, gclc, model, predicates
    from symnum.proving.alphageometry import constructions, plane, sketch
    from symnum.proving.gclc import reader

    # the module, not the function that symnum.proving.alphageometry.translate names
    translate = importlib.import_module("symnum.proving.alphageometry.translate")

    assert (model.Builder, model.FloatBackend, model.quantity) == (
        construction.Builder,
        backends.FloatBackend,
        predicates.quantity,
    )
    assert translate.EMITTERS is constructions.EMITTERS  # a patched handler is the one translate uses
    assert (sketch.line_line, gclc.read_gclc_text) == (plane.line_line, reader.read_gclc_text)


def test_gclc_error_keeps_its_documented_home():
    from symnum.proving.gclc import GclcError

    assert f"{GclcError.__module__}.{GclcError.__qualname__}" == "symnum.proving.gclc.GclcError"


@pytest.mark.parametrize("name", sorted(_modules()))
def test_no_module_is_over_700_lines(name):
    lines = _modules()[name].read_text(encoding="utf-8").count("\n")
    assert lines <= MAX_LINES, f"{name}: {lines} lines"


def test_no_import_circle_in_proving():
    modules = _modules()
    graph = {name: _imports(name, path, modules) for name, path in modules.items()}
    assert graph["symnum.proving.model"] >= {"symnum.proving.construction", "symnum.proving.backends"}
    assert _circles(graph) == []


def test_the_circle_finder_sees_a_circle():
    assert _circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
