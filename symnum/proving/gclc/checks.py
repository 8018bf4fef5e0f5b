"""The file's numeric instance: residuals of the conjectures there, and false variants (points swapped).

Each theorem's construction is rebuilt on floats at the file's own coordinates (the model's
:class:`~symnum.proving.model.Builder` on a :class:`~symnum.proving.model.FloatBackend`): a true
conjecture has a residual at rounding level there (:func:`numeric_residual`), and
:func:`swapped_conjecture` finds a variant that is false there, for the provers to disprove.

Examples
--------
>>> at = {"A": (0, 0), "B": (3, 4), "C": (5, 0)}.get
>>> evaluate(("equal", ("segment", "A", "B"), ("segment", "A", "C")), at), evaluate(("segment", "B", "C"), at)
(0.0, 20.0)
"""

import math

from ..backends import FloatBackend
from ..construction import Builder
from ..errors import DegenerateConstruction
from ..methods import chain_values
from ..predicates import quantity
from ..statement import CIRCLE_MAKERS, LINE_MAKERS
from .conjectures import conjecture_statement
from .reader import GclcTheorem, _Floats
from .syntax import GclcError, tree_points


def evaluate(tree, point):
    """Float value of a quantity tree (``lhs − rhs`` for ``equal``) with coordinates ``point(name)``.

    Examples
    --------
    >>> evaluate(("sratio", "A", "M", "M", "B"), {"A": (0, 0), "M": (1, 1), "B": (2, 2)}.get)
    1.0
    """
    return float(quantity(_Floats, tree, point))


# ---------------------------------------------------------------------------------------------------
# numeric instance


def numeric_residual(theorem, k=0):
    """Residual of conjecture `k` at the file's own coordinates, through our construction semantics.

    The construction is rebuilt by the model's :class:`~symnum.proving.model.Builder` on floats
    (:class:`~symnum.proving.model.FloatBackend`): free points and parameters from the file (divided
    by the largest coordinate, so that the picture has size 1), each ``intersec2`` point the root GCLC
    draws. The residual is relative: ``|lhs − rhs| / max(1, |lhs|, |rhs|)`` for ``equal``, the value of
    the relation's polynomial (at picture size 1) otherwise.
    """
    st, tree = theorem.statements[k], theorem.trees[k]
    try:
        objects = Builder(st, FloatBackend(_file_values(theorem), theorem.roots)).build().objects
    except DegenerateConstruction as exc:
        raise GclcError(f"no numeric instance at the file's coordinates: {exc}", theorem.path) from exc
    if tree[0] == "equal":
        lhs, rhs = evaluate(tree[1], objects.__getitem__), evaluate(tree[2], objects.__getitem__)
        return abs(lhs - rhs) / max(1.0, abs(lhs), abs(rhs))
    return abs(evaluate(tree, objects.__getitem__))


def _file_values(theorem):
    """The file's free coordinates (divided by the largest one: a picture of size 1) and parameters."""
    scale = max([1.0] + [abs(v) for n, v in theorem.values.items() if n[:2] in ("x_", "y_")])
    return {n: v / scale if n[:2] in ("x_", "y_") else v for n, v in theorem.values.items()}


def model_instance(theorem, statement, model):
    """The file's numeric instance in the variables of a coordinate model of `statement` (a conjecture
    over the construction of `theorem`): ``{name: value}`` of every parameter and variable.

    The construction is run on floats at the file's coordinates (as :func:`numeric_residual`); the
    model's frame (the first free point at the origin, the second on the x-axis) is reached by the
    similarity that maps the file's first two free points there — every predicate is invariant under
    it, and so are the positions ``t`` on lines and circles. The chain is then solved at 50 digits
    (:func:`~symnum.proving.methods.chain_values`), each quadratic taking the root GCLC draws.
    """
    values = _file_values(theorem)
    floats = FloatBackend(values, theorem.roots)
    objects = Builder(statement, floats).build().objects
    free = [s.name for s in statement.steps if s.call.name == "free"]
    (ax, ay), (c, s) = (0.0, 0.0), (1.0, 0.0)
    if statement.normalize and free:
        ax, ay = objects[free[0]]
        if len(free) > 1:
            dx, dy = objects[free[1]][0] - ax, objects[free[1]][1] - ay
            c, s = dx / math.hypot(dx, dy), dy / math.hypot(dx, dy)
    params = {}
    for sym in model.params:
        name = str(sym)
        if name[:2] in ("x_", "y_") and name[2:] in objects:
            px, py = objects[name[2:]][0] - ax, objects[name[2:]][1] - ay
            params[name] = c * px + s * py if name[0] == "x" else -s * px + c * py
        else:
            params[name] = values[name]
    return chain_values(model, params, near=floats.t)


def _leaves(tree, path=()):
    """Positions ``(path, name)`` of the point names of a conjecture tree."""
    if isinstance(tree, str):
        return [(path, tree)]
    if isinstance(tree, tuple):
        return [leaf for i, a in enumerate(tree[1:], 1) for leaf in _leaves(a, path + (i,))]
    return []


def _replace(tree, path, name):
    if not path:
        return name
    i = path[0]
    return tree[:i] + (_replace(tree[i], path[1:], name),) + tree[i + 1 :]


def swapped_conjecture(theorem, k=0, tol=1e-6):
    """A false variant of conjecture `k`: two of its points swapped, false at the file's coordinates.

    The first pair of positions (in reading order) holding different points whose swap makes the
    residual at the file's coordinates exceed `tol` (and keeps every quantity defined). Returns
    ``(tree, statement, residual)``, or None when no swap is false there.

    Examples
    --------
    >>> from symnum.proving.gclc import read_gclc_text
    >>> lines = ["point A 0 0", "point B 4 0", "point C 1 3", "midpoint M A B", "midpoint N A C"]
    >>> th = read_gclc_text("\\n".join(lines + ["% prove { parallel M N B C }"]), path="midline.gcl")
    >>> tree, st, r = swapped_conjecture(th)  # M, N swapped is still true; M, B is not
    >>> tree, st.expect, r > 0.1
    (('parallel', 'B', 'N', 'M', 'C'), False, True)
    """
    tree = theorem.trees[k]
    leaves = _leaves(tree)
    pairs = [(leaves[i], leaves[j]) for i in range(len(leaves)) for j in range(i + 1, len(leaves))]
    # a symmetric relation (collinear A B C) stays true under every swap of its points: then one point
    # is swapped with a point of the construction outside the conclusion
    others = [s.name for s in theorem.steps if s.name not in tree_points(tree) and _is_point(s)]
    pairs += [(leaf, ((), name)) for leaf in leaves for name in others]
    for (pi, a), (pj, b) in pairs:
        if a != b:
            new = _replace(_replace(tree, pi, b), pj, a) if pj else _replace(tree, pi, b)
            st = conjecture_statement(theorem, new, f"{theorem.statements[k].name} (swapped {a}, {b})")
            st.expect = False
            probe = GclcTheorem(theorem.path, st.name, statements=[st], trees=[new], values=theorem.values,
                                roots=theorem.roots)  # fmt: skip
            try:
                r = numeric_residual(probe)
            except (ZeroDivisionError, GclcError):
                continue
            if r > tol and math.isfinite(r):
                return new, st, r
    return None


def _is_point(step):
    return step.call.name not in LINE_MAKERS | CIRCLE_MAKERS and not step.name.startswith("_")
