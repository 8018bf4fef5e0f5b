"""The calibration equations (3.4)–(3.7) and (4.4)–(4.6) of Part II (Bondyfalat 2000) on structured cameras,
and their rows (coefficients in the unknowns each docstring names), as batched kernels.

Each equation is one SymPy expression in the unknowns of its camera family — (λ, μ_1, μ_3) for the camera
of Prop. 43, (l_1, l_3) for the generic camera (4.3) — compiled at given unknowns (stacked on the last axis of
one argument) and, when it is linear in them, as its rows: one ``_equation`` and one ``_equation_rows`` each.

Examples
--------
Camera 0 of the mire (§5.1) in the form of Prop. 43, and as camera A of (4.3) (x = (0, 1, 0, 0),
l_i = μ_i / λ): each equation vanishes on two lines in its relation, not on two others.

>>> from symnum.vision import gc_calibrate, gc_constraints as gc
>>> s = gc_calibrate.mire_scene()
>>> B, (lam, mu1, mu3, _) = gc.four_parameter_decomposition(s.cameras[0])
>>> face1, x, l1, l3 = [1.0, 0, 0, 0], [0.0, 1, 0, 0], mu1 / lam, mu3 / lam  # face 1 is the plane X = 0
>>> equations = {
...     "(3.4)": lambda u, v: vertical_plane_orthogonality(B, face1, u, v, lam, mu1, mu3),
...     "(3.5)": lambda u, v: horizontal_plane_orthogonality(B, u, v, lam, mu1, mu3),
...     "(3.7)": lambda u, v: horizontal_plane_parallelism(B, u, v, lam, mu1, mu3),
...     "(4.4)": lambda u, v: generic_vertical_plane_orthogonality(B, face1, u, x, l1, l3),
...     "(4.5)": lambda u, v: generic_horizontal_plane_orthogonality(B, u, v, x, l1, l3),
...     "(4.6)": lambda u, v: generic_horizontal_plane_parallelism(B, u, v, x, l1, l3),
... }
>>> # (segments in the relation, segments not in it), as pairs of point ids
>>> orthogonal_in_face1 = [((1, 2), (1, 9)), ((1, 10), (1, 9))]  # a row and a column; an oblique line
>>> orthogonal_horizontal = [((1, 2), (65, 66)), ((1, 2), (65, 74))]  # rows of the two faces at one height
>>> parallel_horizontal = [((1, 66), (9, 74)), ((1, 66), (1, 74))]  # across the faces
>>> cases = dict(zip(equations, [orthogonal_in_face1, orthogonal_horizontal, parallel_horizontal] * 2))
>>> def vanishes(name):
...     value, reference = (equations[name](s.image_line(0, *a), s.image_line(0, *b)) for a, b in cases[name])
...     return bool(abs(value) < 1e-12 * abs(reference))
>>> {name: vanishes(name) for name in equations}
{'(3.4)': True, '(3.5)': True, '(3.7)': True, '(4.4)': True, '(4.5)': True, '(4.6)': True}
"""

import functools
from typing import NamedTuple

import numpy as np
import sympy

from .gc_symbols import L_PAR, LAM, MU1, MU3, PI, X_CONST, B, U, V, _cols, _dot, _form, _linear_rows

L1, L3 = L_PAR[0], L_PAR[2]


class _Unknowns(NamedTuple):
    """The unknowns of a camera family: the argument that carries them, and the form of their rows."""

    name: str
    symbols: tuple
    affine: bool  # the rows start with the constant term (the Prop. 43 equations are homogeneous: none)

    def stack(self, *values):
        """The unknowns' values, broadcast and stacked on a last axis (the kernel's `name` argument)."""
        return np.stack(np.broadcast_arrays(*(np.asarray(t, dtype=float) for t in values)), -1)

    def rows(self, expr):
        rows = _linear_rows(expr, self.symbols)
        return rows if self.affine else rows[1:]


_PROP_43 = _Unknowns("lam", (LAM, MU1, MU3), affine=False)
_GENERIC = _Unknowns("l", (L1, L3), affine=True)
_LINES = [("B", B), ("u", U), ("v", V)]
_PLANE_LINE = [("B", B), ("plane", PI), ("u", U)]


def _equation(expr, inputs, unknowns):
    """The kernel of `expr()` on `inputs`, then the stacked `unknowns` (compiled on first use)."""
    return _form(lambda: (expr(), [*inputs, (unknowns.name, sympy.Matrix(unknowns.symbols))]))


def _equation_rows(expr, inputs, unknowns):
    """The kernel of the rows of `expr()` in `unknowns`, on `inputs` (compiled on first use)."""
    return _form(lambda: (unknowns.rows(expr()), inputs))


def _p0_dots(w):
    c = _cols(B)
    return _dot(w, c[0]), _dot(w, c[1]), _dot(w, c[2])


def _vertical_plane_orthogonality_expr():
    c = _cols(B)
    return LAM * _dot(U, PI[2] * c[0] - PI[0] * c[2]) + (PI[2] * MU1 - PI[0] * MU3) * _dot(U, c[1])


def _vertical_plane_orthogonality_factored():
    c = _cols(B)
    return _dot(V, PI[2] * c[0] - PI[0] * c[2]) * _vertical_plane_orthogonality_expr()


_vertical_plane_orthogonality = _equation(
    _vertical_plane_orthogonality_factored, [*_PLANE_LINE, ("v", V)], _PROP_43
)
_vertical_plane_orthogonality_rows = _equation_rows(_vertical_plane_orthogonality_expr, _PLANE_LINE, _PROP_43)


def vertical_plane_orthogonality(B, plane, u, v, lam, mu1, mu3):
    """Image lines orthogonal in a vertical plane, camera of Prop. 43 (Bondyfalat 2000, eq. (3.4), Prop. 44).

    ⟨v, π_3P_0¹ − π_1P_0³⟩ (λ⟨u, π_3P_0¹ − π_1P_0³⟩ + (π_3μ_1 − π_1μ_3)⟨u,P²⟩): zero when v (the image of a
    vertical line) and u are orthogonal lines of the vertical plane Π.

    Examples
    --------
    >>> B, face1, u, v = np.eye(3, 4), [1.0, 0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]
    >>> float(vertical_plane_orthogonality(B, face1, u, v, 1.0, 2.0, 3.0))  # ⟨v, −P_0³⟩ · (−μ_3⟨u, P²⟩)
    3.0

    On the mire, in the module's examples.
    """
    return _vertical_plane_orthogonality()(B, plane, u, v, _PROP_43.stack(lam, mu1, mu3))


def vertical_plane_orthogonality_rows(B, plane, u):
    """Rows in (λ, μ_1, μ_3) of :func:`vertical_plane_orthogonality` (Bondyfalat 2000, eq. (3.4), §3.4).

    The non-zero factor ⟨v, π_3P_0¹ − π_1P_0³⟩ is dropped.

    Examples
    --------
    >>> vertical_plane_orthogonality_rows(np.eye(3, 4), [1.0, 0, 0, 0], [0.0, 1, 0]).tolist()
    [0.0, 0.0, -1.0]
    """
    return _vertical_plane_orthogonality_rows()(B, plane, u)


def _horizontal_plane_orthogonality_expr():
    u1, u2, u3 = _p0_dots(U)
    v1, v2, v3 = _p0_dots(V)
    return (
        LAM**2 * (u1 * v1 + u3 * v3)
        + LAM * (MU1 * (u2 * v1 + u1 * v2) + MU3 * (u3 * v2 + u2 * v3))
        + (MU1**2 + MU3**2) * u2 * v2
    )


_horizontal_plane_orthogonality = _equation(_horizontal_plane_orthogonality_expr, _LINES, _PROP_43)


def horizontal_plane_orthogonality(B, u, v, lam, mu1, mu3):
    """Image lines orthogonal in a horizontal plane, camera of Prop. 43 (Bondyfalat 2000, eq. (3.5)).

    Prop. 45: quadratic in (λ, μ_1, μ_3); zero for orthogonal lines u, v of a horizontal plane.

    Examples
    --------
    >>> u = v = [0.0, 1, 0]
    >>> float(horizontal_plane_orthogonality(np.eye(3, 4), u, v, 1.0, 2.0, 3.0))  # (μ_1² + μ_3²)⟨u,P²⟩⟨v,P²⟩
    13.0
    """
    return _horizontal_plane_orthogonality()(B, u, v, _PROP_43.stack(lam, mu1, mu3))


def _horizontal_plane_parallelism_expr():
    c = _cols(B)
    vec = LAM * c[0].cross(c[2]) + (MU3 * c[0] - MU1 * c[2]).cross(c[1])
    return _dot(vec, U.cross(V))


_horizontal_plane_parallelism = _equation(_horizontal_plane_parallelism_expr, _LINES, _PROP_43)
_horizontal_plane_parallelism_rows = _equation_rows(_horizontal_plane_parallelism_expr, _LINES, _PROP_43)


def horizontal_plane_parallelism(B, u, v, lam, mu1, mu3):
    """Image lines parallel in a horizontal plane, camera of Prop. 43 (Bondyfalat 2000, eq. (3.7), Prop. 46).

    ⟨λ P_0¹×P_0³ + (μ_3P_0¹ − μ_1P_0³)×P², u × v⟩, linear homogeneous in (λ, μ_1, μ_3).

    Examples
    --------
    >>> u, v = [1.0, 0, 0], [0.0, 1, 0]  # u × v = (0, 0, 1)
    >>> float(horizontal_plane_parallelism(np.eye(3, 4), u, v, 1.0, 2.0, 3.0))  # ⟨μ_3 P_0¹ × P², u × v⟩
    3.0
    """
    return _horizontal_plane_parallelism()(B, u, v, _PROP_43.stack(lam, mu1, mu3))


def horizontal_plane_parallelism_rows(B, u, v):
    """Rows in (λ, μ_1, μ_3) of :func:`horizontal_plane_parallelism` (Bondyfalat 2000, eq. (3.7), §3.4).

    Examples
    --------
    >>> horizontal_plane_parallelism_rows(np.eye(3, 4), [1.0, 0, 0], [0.0, 1, 0]).shape
    (3,)
    """
    return _horizontal_plane_parallelism_rows()(B, u, v)


def _generic_vertical_plane_orthogonality_expr():
    c, x = _cols(B), X_CONST
    u2 = _dot(U, c[1])
    return (
        (PI[0] * L3 - PI[2] * L1) * u2
        + x[1] * _dot(U, PI[0] * c[2] - PI[2] * c[0])
        - (PI[0] * x[2] - PI[2] * x[0]) * u2
    )


_GENERIC_PLANE_LINE = [*_PLANE_LINE, ("x", X_CONST)]
_generic_vertical_plane_orthogonality = _equation(
    _generic_vertical_plane_orthogonality_expr, _GENERIC_PLANE_LINE, _GENERIC
)
_generic_vertical_plane_orthogonality_rows = _equation_rows(
    _generic_vertical_plane_orthogonality_expr, _GENERIC_PLANE_LINE, _GENERIC
)


def generic_vertical_plane_orthogonality(B, plane, u, x, l1, l3):
    """Image lines orthogonal in a vertical plane, generic camera (Bondyfalat 2000, eq. (4.4), Prop. 50).

    (π_1l_3 − π_3l_1)⟨u,P²⟩ + x_2⟨u, π_1P_0³ − π_3P_0¹⟩ − (π_1x_3 − π_3x_1)⟨u,P²⟩: zero when u is the image
    of a line of the vertical plane Π orthogonal to a vertical line of Π (the generic camera (4.3) with
    constants x); linear in (l_1, l_3).

    Examples
    --------
    >>> B, face1, u, x = np.eye(3, 4), [1.0, 0, 0, 0], [0.0, 1, 0], [0.0, 1, 0, 0]
    >>> float(generic_vertical_plane_orthogonality(B, face1, u, x, 2.0, 3.0))  # π_1 l_3 ⟨u, P²⟩
    3.0
    """
    return _generic_vertical_plane_orthogonality()(B, plane, u, x, _GENERIC.stack(l1, l3))


def generic_vertical_plane_orthogonality_rows(B, plane, u, x):
    """Rows [constant, coefficient of l_1, coefficient of l_3] of eq. (4.4) (Bondyfalat 2000, §4.2.2).

    The rows of :func:`generic_vertical_plane_orthogonality`.

    Examples
    --------
    >>> face1, x = [1.0, 0, 0, 0], [0.0, 1, 0, 0]
    >>> generic_vertical_plane_orthogonality_rows(np.eye(3, 4), face1, [0.0, 1, 0], x).tolist()[2]
    1.0
    """
    return _generic_vertical_plane_orthogonality_rows()(B, plane, u, x)


def _generic_horizontal_plane_orthogonality_expr():
    u1, u2, u3 = _p0_dots(U)
    v1, v2, v3 = _p0_dots(V)
    x = X_CONST
    d1, d3 = L1 - x[0], L3 - x[2]
    return (
        (d3**2 + d1**2) * u2 * v2
        + x[1] ** 2 * (u3 * v3 + u1 * v1)
        + x[1] * d3 * (u3 * v2 + u2 * v3)
        + x[1] * d1 * (u1 * v2 + u2 * v1)
    )


_GENERIC_LINES = [*_LINES, ("x", X_CONST)]
_generic_horizontal_plane_orthogonality = _equation(
    _generic_horizontal_plane_orthogonality_expr, _GENERIC_LINES, _GENERIC
)


def generic_horizontal_plane_orthogonality(B, u, v, x, l1, l3):
    """Image lines orthogonal in a horizontal plane, generic camera (Bondyfalat 2000, eq. (4.5), Prop. 51).

    Orthogonal lines u, v of a horizontal plane on the generic camera (4.3); quadratic in (l_1, l_3).

    Examples
    --------
    >>> u = v = [0.0, 1, 0]  # (l_1² + l_3²)⟨u,P²⟩⟨v,P²⟩ at x = (0, 1, 0, 0)
    >>> float(generic_horizontal_plane_orthogonality(np.eye(3, 4), u, v, [0.0, 1, 0, 0], 2.0, 3.0))
    13.0
    """
    return _generic_horizontal_plane_orthogonality()(B, u, v, x, _GENERIC.stack(l1, l3))


def _generic_horizontal_plane_parallelism_expr(printed=False):
    c, x = _cols(B), X_CONST
    # spec §12, (4.6): the last sign must be minus; printed=True keeps the thesis's "+" for the erratum test.
    sign = 1 if printed else -1
    vec = x[1] * c[0].cross(c[2]) + (L3 - x[2]) * c[0].cross(c[1]) + sign * (L1 - x[0]) * c[2].cross(c[1])
    return _dot(vec, U.cross(V))


_generic_horizontal_plane_parallelism = {
    printed: _equation(
        functools.partial(_generic_horizontal_plane_parallelism_expr, printed), _GENERIC_LINES, _GENERIC
    )
    for printed in (False, True)
}
_generic_horizontal_plane_parallelism_rows = _equation_rows(
    _generic_horizontal_plane_parallelism_expr, _GENERIC_LINES, _GENERIC
)


def generic_horizontal_plane_parallelism(B, u, v, x, l1, l3, printed=False):
    """Image lines parallel in a horizontal plane, generic camera (Bondyfalat 2000, eq. (4.6) corrected).

    Prop. 52: ⟨x_2P_0¹×P_0³ + (l_3−x_3)P_0¹×P² − (l_1−x_1)P_0³×P², u × v⟩ = 0 for parallel lines u, v of a
    horizontal plane; ``printed=True`` evaluates the thesis's "+" version, which does not vanish (spec §12).

    Examples
    --------
    >>> from symnum.vision import gc_calibrate, gc_constraints as gc
    >>> s = gc_calibrate.mire_scene()
    >>> B, (lam, mu1, mu3, mu4) = gc.four_parameter_decomposition(s.cameras[0])
    >>> x, u, v = [0.0, 1, 0, 0], s.image_line(0, 1, 66), s.image_line(0, 9, 74)
    >>> fixed = generic_horizontal_plane_parallelism(B, u, v, x, mu1 / lam, mu3 / lam)
    >>> printed = generic_horizontal_plane_parallelism(B, u, v, x, mu1 / lam, mu3 / lam, printed=True)
    >>> bool(abs(fixed) < 1e-12 * abs(printed))
    True
    """
    return _generic_horizontal_plane_parallelism[bool(printed)]()(B, u, v, x, _GENERIC.stack(l1, l3))


def generic_horizontal_plane_parallelism_rows(B, u, v, x):
    """Rows [constant, coefficient of l_1, coefficient of l_3] of eq. (4.6) (Bondyfalat 2000, §4.2.2).

    The rows of :func:`generic_horizontal_plane_parallelism`.

    Examples
    --------
    >>> x = [0.0, 1, 0, 0]
    >>> generic_horizontal_plane_parallelism_rows(np.eye(3, 4), [1.0, 0, 0], [0.0, 1, 0], x).shape
    (3,)
    """
    return _generic_horizontal_plane_parallelism_rows()(B, u, v, x)
