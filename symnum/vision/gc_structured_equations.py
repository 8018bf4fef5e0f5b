"""The calibration equations (3.4)–(3.7) and (4.4)–(4.6) of Part II (Bondyfalat 2000) on structured cameras,
and their rows (coefficients in the unknowns each docstring names), as batched kernels.
"""

import functools

import numpy as np
import sympy

from .gc_symbols import L_PAR, LAM, MU1, MU3, PI, X_CONST, B, U, V, _cols, _dot, _form, _linear_rows


def _p0_dots(w):
    c = _cols(B)
    return _dot(w, c[0]), _dot(w, c[1]), _dot(w, c[2])


def _vertical_plane_orthogonality_expr(u):
    c = _cols(B)
    return LAM * _dot(u, PI[2] * c[0] - PI[0] * c[2]) + (PI[2] * MU1 - PI[0] * MU3) * _dot(u, c[1])


@_form
def _vertical_plane_orthogonality():
    c = _cols(B)
    factor = _dot(V, PI[2] * c[0] - PI[0] * c[2])
    inputs = [("B", B), ("plane", PI), ("u", U), ("v", V), ("lam", sympy.Matrix([LAM, MU1, MU3]))]
    return factor * _vertical_plane_orthogonality_expr(U), inputs


def vertical_plane_orthogonality(B, plane, u, v, lam, mu1, mu3):
    """Image lines orthogonal in a vertical plane, camera of Prop. 43 (Bondyfalat 2000, eq. (3.4), Prop. 44).

    ⟨v, π_3P_0¹ − π_1P_0³⟩ (λ⟨u, π_3P_0¹ − π_1P_0³⟩ + (π_3μ_1 − π_1μ_3)⟨u,P²⟩): zero when v (the image of a
    vertical line) and u are orthogonal lines of the vertical plane Π.

    Examples
    --------
    >>> from symnum.vision.gc_constraints import four_parameter_decomposition
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> s = mire_scene()
    >>> P = s.cameras[0]
    >>> B, (lam, mu1, mu3, mu4) = four_parameter_decomposition(P)
    >>> line = lambda i, j: np.cross(P @ [*s.points[i], 1], P @ [*s.points[j], 1])
    >>> face1 = [1.0, 0, 0, 0]                       # the vertical plane X = 0
    >>> u, v = line(1, 2), line(1, 9)                # a horizontal and a vertical segment of face 1
    >>> oblique = line(1, 10)                        # not orthogonal to v
    >>> value = vertical_plane_orthogonality(B, face1, u, v, lam, mu1, mu3)
    >>> reference = vertical_plane_orthogonality(B, face1, oblique, v, lam, mu1, mu3)
    >>> bool(abs(value) < 1e-12 * abs(reference))
    True
    """
    params = np.stack(np.broadcast_arrays(*(np.asarray(t, dtype=float) for t in (lam, mu1, mu3))), -1)
    return _vertical_plane_orthogonality()(B, plane, u, v, params)


@_form
def _vertical_plane_orthogonality_rows():
    return _linear_rows(_vertical_plane_orthogonality_expr(U), [LAM, MU1, MU3])[1:], [
        ("B", B),
        ("plane", PI),
        ("u", U),
    ]


def vertical_plane_orthogonality_rows(B, plane, u):
    """Rows in (λ, μ_1, μ_3) of :func:`vertical_plane_orthogonality` (Bondyfalat 2000, eq. (3.4), §3.4).

    The non-zero factor ⟨v, π_3P_0¹ − π_1P_0³⟩ is dropped.

    Examples
    --------
    >>> vertical_plane_orthogonality_rows(np.eye(3, 4), [1.0, 0, 0, 0], [0.0, 1, 0]).tolist()
    [0.0, 0.0, -1.0]
    """
    return _vertical_plane_orthogonality_rows()(B, plane, u)


@_form
def _horizontal_plane_orthogonality():
    u1, u2, u3 = _p0_dots(U)
    v1, v2, v3 = _p0_dots(V)
    expr = (
        LAM**2 * (u1 * v1 + u3 * v3)
        + LAM * (MU1 * (u2 * v1 + u1 * v2) + MU3 * (u3 * v2 + u2 * v3))
        + (MU1**2 + MU3**2) * u2 * v2
    )
    return expr, [("B", B), ("u", U), ("v", V), ("lam", sympy.Matrix([LAM, MU1, MU3]))]


def horizontal_plane_orthogonality(B, u, v, lam, mu1, mu3):
    """Image lines orthogonal in a horizontal plane, camera of Prop. 43 (Bondyfalat 2000, eq. (3.5)).

    Prop. 45: quadratic in (λ, μ_1, μ_3); zero for orthogonal lines u, v of a horizontal plane.

    Examples
    --------
    >>> from symnum.vision.gc_constraints import four_parameter_decomposition
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> s = mire_scene()
    >>> P = s.cameras[0]
    >>> B, (lam, mu1, mu3, mu4) = four_parameter_decomposition(P)
    >>> line = lambda i, j: np.cross(P @ [*s.points[i], 1], P @ [*s.points[j], 1])
    >>> u, v = line(1, 2), line(65, 66)              # rows of the two faces at one height: orthogonal
    >>> value = horizontal_plane_orthogonality(B, u, v, lam, mu1, mu3)
    >>> bool(abs(value) < 1e-12 * abs(horizontal_plane_orthogonality(B, u, line(65, 74), lam, mu1, mu3)))
    True
    """
    params = np.stack(np.broadcast_arrays(*(np.asarray(t, dtype=float) for t in (lam, mu1, mu3))), -1)
    return _horizontal_plane_orthogonality()(B, u, v, params)


def _horizontal_plane_parallelism_expr():
    c = _cols(B)
    vec = LAM * c[0].cross(c[2]) + (MU3 * c[0] - MU1 * c[2]).cross(c[1])
    return _dot(vec, U.cross(V))


@_form
def _horizontal_plane_parallelism():
    return _horizontal_plane_parallelism_expr(), [
        ("B", B),
        ("u", U),
        ("v", V),
        ("lam", sympy.Matrix([LAM, MU1, MU3])),
    ]


def horizontal_plane_parallelism(B, u, v, lam, mu1, mu3):
    """Image lines parallel in a horizontal plane, camera of Prop. 43 (Bondyfalat 2000, eq. (3.7), Prop. 46).

    ⟨λ P_0¹×P_0³ + (μ_3P_0¹ − μ_1P_0³)×P², u × v⟩, linear homogeneous in (λ, μ_1, μ_3).

    Examples
    --------
    >>> from symnum.vision.gc_constraints import four_parameter_decomposition
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> s = mire_scene()
    >>> P = s.cameras[0]
    >>> B, (lam, mu1, mu3, mu4) = four_parameter_decomposition(P)
    >>> line = lambda i, j: np.cross(P @ [*s.points[i], 1], P @ [*s.points[j], 1])
    >>> u, v = line(1, 66), line(9, 74)              # parallel horizontal lines across the two faces
    >>> value = horizontal_plane_parallelism(B, u, v, lam, mu1, mu3)
    >>> bool(abs(value) < 1e-12 * abs(horizontal_plane_parallelism(B, u, line(1, 74), lam, mu1, mu3)))
    True
    """
    params = np.stack(np.broadcast_arrays(*(np.asarray(t, dtype=float) for t in (lam, mu1, mu3))), -1)
    return _horizontal_plane_parallelism()(B, u, v, params)


@_form
def _horizontal_plane_parallelism_rows():
    return _linear_rows(_horizontal_plane_parallelism_expr(), [LAM, MU1, MU3])[1:], [
        ("B", B),
        ("u", U),
        ("v", V),
    ]


def horizontal_plane_parallelism_rows(B, u, v):
    """Rows in (λ, μ_1, μ_3) of :func:`horizontal_plane_parallelism` (Bondyfalat 2000, eq. (3.7), §3.4).

    Examples
    --------
    >>> horizontal_plane_parallelism_rows(np.eye(3, 4), [1.0, 0, 0], [0.0, 1, 0]).shape
    (3,)
    """
    return _horizontal_plane_parallelism_rows()(B, u, v)


L1, L3 = L_PAR[0], L_PAR[2]


def _generic_vertical_plane_orthogonality_expr():
    c, x = _cols(B), X_CONST
    u2 = _dot(U, c[1])
    return (
        (PI[0] * L3 - PI[2] * L1) * u2
        + x[1] * _dot(U, PI[0] * c[2] - PI[2] * c[0])
        - (PI[0] * x[2] - PI[2] * x[0]) * u2
    )


@_form
def _generic_vertical_plane_orthogonality():
    return _generic_vertical_plane_orthogonality_expr(), [
        ("B", B),
        ("plane", PI),
        ("u", U),
        ("x", X_CONST),
        ("l", sympy.Matrix([L1, L3])),
    ]


def generic_vertical_plane_orthogonality(B, plane, u, x, l1, l3):
    """Image lines orthogonal in a vertical plane, generic camera (Bondyfalat 2000, eq. (4.4), Prop. 50).

    (π_1l_3 − π_3l_1)⟨u,P²⟩ + x_2⟨u, π_1P_0³ − π_3P_0¹⟩ − (π_1x_3 − π_3x_1)⟨u,P²⟩: zero when u is the image
    of a line of the vertical plane Π orthogonal to a vertical line of Π (the generic camera (4.3) with
    constants x); linear in (l_1, l_3).

    Examples
    --------
    >>> from symnum.vision.gc_constraints import four_parameter_decomposition
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> s = mire_scene()
    >>> P = s.cameras[0]
    >>> B, (lam, mu1, mu3, mu4) = four_parameter_decomposition(P)
    >>> line = lambda i, j: np.cross(P @ [*s.points[i], 1], P @ [*s.points[j], 1])
    >>> x, u = [0.0, 1, 0, 0], line(1, 2)            # camera A's constants; a row of face 1 (X = 0)
    >>> face1, l1, l3 = [1.0, 0, 0, 0], mu1 / lam, mu3 / lam
    >>> r = generic_vertical_plane_orthogonality(B, face1, u, x, l1, l3)
    >>> bool(abs(r) < 1e-12 * abs(generic_vertical_plane_orthogonality(B, face1, line(1, 10), x, l1, l3)))
    True
    """
    return _generic_vertical_plane_orthogonality()(
        B, plane, u, x, np.stack(np.broadcast_arrays(np.asarray(l1, float), np.asarray(l3, float)), -1)
    )


@_form
def _generic_vertical_plane_orthogonality_rows():
    return _linear_rows(_generic_vertical_plane_orthogonality_expr(), [L1, L3]), [
        ("B", B),
        ("plane", PI),
        ("u", U),
        ("x", X_CONST),
    ]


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


@_form
def _generic_horizontal_plane_orthogonality():
    u1, u2, u3 = _p0_dots(U)
    v1, v2, v3 = _p0_dots(V)
    x = X_CONST
    d1, d3 = L1 - x[0], L3 - x[2]
    expr = (
        (d3**2 + d1**2) * u2 * v2
        + x[1] ** 2 * (u3 * v3 + u1 * v1)
        + x[1] * d3 * (u3 * v2 + u2 * v3)
        + x[1] * d1 * (u1 * v2 + u2 * v1)
    )
    return expr, [("B", B), ("u", U), ("v", V), ("x", X_CONST), ("l", sympy.Matrix([L1, L3]))]


def generic_horizontal_plane_orthogonality(B, u, v, x, l1, l3):
    """Image lines orthogonal in a horizontal plane, generic camera (Bondyfalat 2000, eq. (4.5), Prop. 51).

    Orthogonal lines u, v of a horizontal plane on the generic camera (4.3); quadratic in (l_1, l_3).

    Examples
    --------
    >>> from symnum.vision.gc_constraints import four_parameter_decomposition
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> s = mire_scene()
    >>> P = s.cameras[0]
    >>> B, (lam, mu1, mu3, mu4) = four_parameter_decomposition(P)
    >>> line = lambda i, j: np.cross(P @ [*s.points[i], 1], P @ [*s.points[j], 1])
    >>> x, u, v = [0.0, 1, 0, 0], line(1, 2), line(65, 66)
    >>> value = generic_horizontal_plane_orthogonality(B, u, v, x, mu1 / lam, mu3 / lam)
    >>> oblique = generic_horizontal_plane_orthogonality(B, u, line(65, 74), x, mu1, mu3)
    >>> bool(abs(value) < 1e-12 * abs(oblique))
    True
    """
    return _generic_horizontal_plane_orthogonality()(
        B, u, v, x, np.stack(np.broadcast_arrays(np.asarray(l1, float), np.asarray(l3, float)), -1)
    )


def _generic_horizontal_plane_parallelism_expr(printed):
    c, x = _cols(B), X_CONST
    # spec §12, (4.6): the last sign must be minus; printed=True keeps the thesis's "+" for the erratum test.
    sign = 1 if printed else -1
    vec = x[1] * c[0].cross(c[2]) + (L3 - x[2]) * c[0].cross(c[1]) + sign * (L1 - x[0]) * c[2].cross(c[1])
    return _dot(vec, U.cross(V))


def _generic_horizontal_plane_parallelism_form(printed):
    inputs = [("B", B), ("u", U), ("v", V), ("x", X_CONST), ("l", sympy.Matrix([L1, L3]))]
    return _generic_horizontal_plane_parallelism_expr(printed), inputs


_generic_horizontal_plane_parallelism = {
    printed: _form(functools.partial(_generic_horizontal_plane_parallelism_form, printed))
    for printed in (False, True)
}


def generic_horizontal_plane_parallelism(B, u, v, x, l1, l3, printed=False):
    """Image lines parallel in a horizontal plane, generic camera (Bondyfalat 2000, eq. (4.6) corrected).

    Prop. 52: ⟨x_2P_0¹×P_0³ + (l_3−x_3)P_0¹×P² − (l_1−x_1)P_0³×P², u × v⟩ = 0 for parallel lines u, v of a
    horizontal plane; ``printed=True`` evaluates the thesis's "+" version, which does not vanish (spec §12).

    Examples
    --------
    >>> from symnum.vision.gc_constraints import four_parameter_decomposition
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> s = mire_scene()
    >>> P = s.cameras[0]
    >>> B, (lam, mu1, mu3, mu4) = four_parameter_decomposition(P)
    >>> line = lambda i, j: np.cross(P @ [*s.points[i], 1], P @ [*s.points[j], 1])
    >>> x, u, v = [0.0, 1, 0, 0], line(1, 66), line(9, 74)
    >>> fixed = generic_horizontal_plane_parallelism(B, u, v, x, mu1 / lam, mu3 / lam)
    >>> printed = generic_horizontal_plane_parallelism(B, u, v, x, mu1 / lam, mu3 / lam, printed=True)
    >>> bool(abs(fixed) < 1e-12 * abs(printed))
    True
    """
    ls = np.stack(np.broadcast_arrays(np.asarray(l1, float), np.asarray(l3, float)), -1)
    return _generic_horizontal_plane_parallelism[bool(printed)]()(B, u, v, x, ls)


@_form
def _generic_horizontal_plane_parallelism_rows():
    return _linear_rows(_generic_horizontal_plane_parallelism_expr(False), [L1, L3]), [
        ("B", B),
        ("u", U),
        ("v", V),
        ("x", X_CONST),
    ]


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
