"""A GCLC conjecture as a constructive statement: our predicate where there is one, else ``vanishes``.

Examples
--------
>>> from symnum.proving.statement import Call, Step
>>> class Theorem:
...     path = "mid.gcl"
...     steps = [Step(p, Call("free", ())) for p in "ABC"] + [Step("M", Call("midpoint", ("A", "B")))]
>>> st = conjecture_statement(Theorem, ("equal", ("segment", "M", "A"), ("segment", "M", "B")), "mid")
>>> [s.name for s in st.steps], [str(c) for c in st.conclusions]
(['A', 'B', 'M'], ['equal_length(M, A, M, B)'])
"""

from pathlib import Path

from ..statement import Call, Statement, _check
from .syntax import tree_points


def _needed(steps, names):
    """The steps the objects `names` depend on (drawing-only objects are left out)."""
    by_name = {s.name: s for s in steps}
    need = set()

    def visit(obj):
        if isinstance(obj, Call):
            for a in obj.args:
                visit(a)
        elif isinstance(obj, str) and obj in by_name and obj not in need:
            need.add(obj)
            visit(by_name[obj].call)

    for n in names:
        visit(n)
    # free points stay, in order, so that the normalisation (first two free points) is stable
    return [s for s in steps if s.name in need]


_DIRECT = {"collinear", "parallel", "perpendicular"}


def _statement(reader, tree, label, path, text):
    """A constructive statement: our predicate where there is one, else ``vanishes(tree)``."""
    op = tree[0]
    steps = _needed(reader.steps, tree_points(tree))
    st = Statement(
        name=label, expect=True, source=f"GCLC {Path(path).name}: prove {text}", path=path, steps=steps
    )
    if op in _DIRECT:
        st.conclusions = [Call(op, tuple(tree[1:]))]
    elif op == "same_length":
        st.conclusions = [Call("equal_length", tuple(tree[1:]))]
    elif op == "equal" and all(isinstance(a, tuple) and a[0] == "segment" for a in tree[1:]):
        st.conclusions = [Call("equal_length", (*tree[1][1:], *tree[2][1:]))]
    elif op == "equal" and all(isinstance(a, tuple) and a[0] == "angle" for a in tree[1:]):
        (a, b, c), (d, e, f) = tree[1][1:], tree[2][1:]
        st.conclusions = [Call("equal_angle", (b, a, b, c, e, d, e, f))]
    else:
        st.conclusions = [Call("vanishes", (tree,))]
    st.gclc_tree = tree
    _check(st)
    return st


def conjecture_statement(theorem, tree, label):
    """The statement of conjecture `tree` (point names already ours) over the construction of `theorem`."""

    class _Steps:
        steps = theorem.steps

    return _statement(_Steps, tree, label, theorem.path, "(built)")
