"""Grassmann–Cayley calibration equations as batched kernels (Bondyfalat 2000, Part II ch. 2–4).

Every equation is written once in SymPy — as brackets of the columns P¹…P⁴ of the projection matrix, of
image points and lines, of the plane Π = (π_1, π_2, π_3, π_4) — and compiled by :func:`symnum.kernels.compile`
into a straight-line numpy kernel that evaluates it on whole batches (symbolic once, numeric many times).
The public functions take arrays with leading batch axes and broadcast them.

Conventions (spec part2-3 §2): P is 3×4 with columns P¹…P⁴; **y is the vertical axis** of the scene; an image
line through image points a, b is u = a × b, so ⟨u, X⟩ = |a, b, X| (a bracket); the intersection of two image
lines is u × v. The map is the camera at infinity :data:`MAP_CAMERA` (it drops Y).

The structured matrices of ch. 3–4 are written with a *base matrix* ``B = (P_0¹, P², P_0³, P_0⁴)`` (3×4; the
second column is the vertical vanishing point P², the others the P_0^i of Prop. 43). Constraint "rows" are
the coefficients of an equation that is linear in the unknowns named in each docstring.

Errata implemented (spec §12): (4.6) with the minus sign; F_{P,Q} (4.2) with m_Qᵀ F m_P = 0; Prop. 35 in the
Cramer form of its proof; the recalled (2.8) of §4.2.1 read as (2.8) of §2.4.

Examples
--------
>>> import numpy as np
>>> from symnum.vision import camera, gc_constraints as gc
>>> P = camera.synthetic_views(1)[0][0]
>>> F = gc.photo_map_fundamental(P)            # (3.1)
>>> M = np.array([10.0, 20.0, 30.0, 1.0])
>>> bool(abs((P @ M) @ F @ (gc.MAP_CAMERA @ M)) < 1e-12 * np.linalg.norm(P @ M) * np.linalg.norm(F) * 40)
True
"""

import functools
import itertools
from fractions import Fraction

import numpy as np
import sympy

from symnum import kernels
from symnum._sympy import as_sympy
from symnum.algebra import bracket_gc
from symnum.algebra.brackets import bracket, constant

__all__ = [
    "MAP_CAMERA",
    "back_projection",
    "orthogonality",
    "parallelism",
    "orthogonality_brackets",
    "parallelism_brackets",
    "photo_map_fundamental",
    "fundamental_from_f",
    "map_match_rows",
    "corollary3",
    "corollary3_rows",
    "base_matrix",
    "four_parameter_decomposition",
    "four_parameter_matrix",
    "two_parameter_matrix",
    "generic_matrix",
    "eq34",
    "eq34_rows",
    "eq35",
    "eq37",
    "eq37_rows",
    "eq44",
    "eq44_rows",
    "eq45",
    "eq46",
    "eq46_rows",
    "fundamental_pq",
    "bilinear_41",
    "structured_fundamental_basis",
    "structured_fundamental_symbolic",
    "symbolic_form",
    "FORMS",
]

#: The map as a camera at infinity with vertical rays: (X, Y, Z, T) ↦ (X, Z, T) (spec §2.4, chapter 3).
MAP_CAMERA = np.array([[1.0, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


# ---- symbols and the one generic batched evaluator -------------------------------------------------------


def _vector(name, n):
    return sympy.Matrix([sympy.Symbol(f"{name}{i}") for i in range(1, n + 1)])


def _matrix(name, rows=3, cols=4):
    return sympy.Matrix(rows, cols, lambda r, c: sympy.Symbol(f"{name}{r + 1}{c + 1}"))


def _dot(x, y):
    return (x.T * y)[0]


def _det3(x, y, z):
    """The bracket |x, y, z| of three 3-vectors (determinant of the columns)."""
    return sympy.Matrix.hstack(x, y, z).det(method="berkowitz")


def _form(build):
    """Decorator: `build()` returns (exprs, [(input name, sympy.Matrix of symbols)]); the decorated
    function returns the shaped kernel, compiled once on first use; ``.symbolic()`` the built pair."""
    build = functools.cache(build)

    @functools.cache
    def kernel():
        exprs, inputs = build()
        return kernels.compile(exprs, inputs=dict(inputs))

    kernel.symbolic = build
    return kernel


def _linear_rows(expr, unknowns):
    """Coefficients of `expr` (affine in `unknowns`): [constant term, d/d u_1, …]."""
    zero = dict.fromkeys(unknowns, 0)
    return [sympy.expand(expr.subs(zero))] + [sympy.expand(sympy.diff(expr, u)) for u in unknowns]


P, Q, B = _matrix("P"), _matrix("Q"), _matrix("B")
PI, A_PT = _vector("pi", 4), _vector("a", 3)
U, V = _vector("u", 3), _vector("v", 3)
MP, MQ, MC = _vector("mp", 3), _vector("mq", 3), _vector("mc", 3)
X_CONST, L_PAR = _vector("x", 4), _vector("l", 4)
LAM, MU1, MU3, MU4 = sympy.symbols("lam mu1 mu3 mu4")
F_SYM = _matrix("f", 3, 3)


def _cols(m):
    return [m[:, i] for i in range(m.cols)]


def _skew(v):
    return sympy.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


# ---- chapter 2: back-projection, orthogonality (2.5), parallelism (2.8) --------------------------------


@_form
def _back_projection():
    G = P.col_join(PI.T)
    rhs = A_PT.col_join(sympy.Matrix([0]))
    # Prop. 35 in the Cramer form of its proof (the first display is garbled, spec §2.1): A_j = det(G_j).
    entries = []
    for j in range(4):
        Gj = G.copy()
        Gj[:, j] = rhs
        entries.append(Gj.det(method="berkowitz"))
    return entries, [("P", P), ("plane", PI), ("a", A_PT)]


def back_projection(P, plane, a):
    """Intersection of the optical ray of image point a with the plane Π, by Cramer (Prop. 35).

    A_j = det of G = (P; Π) with column j replaced by (a; 0), so that A = det(G) G⁻¹ (a; 0) (Prop.-Def. 5).

    Parameters
    ----------
    P : array_like (..., 3, 4)
    plane : array_like (..., 4)
        Π = (π_1, π_2, π_3, π_4), not through the optical centre.
    a : array_like (..., 3)
        Homogeneous image point.

    Returns
    -------
    ndarray (..., 4)

    Examples
    --------
    >>> P = np.hstack([np.eye(3), [[0.0], [0], [1]]])
    >>> A = back_projection(P, [0.0, 0, 1, -2], [1.0, 2, 1])
    >>> (A / A[3]).tolist()
    [3.0, 6.0, 2.0, 1.0]
    """
    return _back_projection()(P, plane, a)


def _inner_terms(u, Pc, pi):
    """The three directions (π_3⟨u,P²⟩ − π_2⟨u,P³⟩, π_1⟨u,P³⟩ − π_3⟨u,P¹⟩, π_2⟨u,P¹⟩ − π_1⟨u,P²⟩) of (2.5)."""
    d = [_dot(u, c) for c in Pc[:3]]
    return [pi[2] * d[1] - pi[1] * d[2], pi[0] * d[2] - pi[2] * d[0], pi[1] * d[0] - pi[0] * d[1]]


@_form
def _orthogonality():
    tu, tv = _inner_terms(U, _cols(P), PI), _inner_terms(V, _cols(P), PI)
    return sum(x * y for x, y in zip(tu, tv, strict=True)), [("P", P), ("plane", PI), ("u", U), ("v", V)]


def orthogonality(P, plane, u, v):
    """(2.5), Prop. 37: zero iff the scene lines of Π seen as image lines u, v are orthogonal.

    ``Σ (π_3⟨u,P²⟩ − π_2⟨u,P³⟩)(π_3⟨v,P²⟩ − π_2⟨v,P³⟩) + …`` (three circular terms); u = a × b, v = c × d.
    P⁴ and π_4 do not appear.

    Examples
    --------
    >>> P = np.hstack([np.eye(3), [[0.0], [0], [5]]])
    >>> ground = [0.0, 1, 0, -1]                      # the plane y = 1
    >>> a, b, c = [0.0, 1, 5], [1.0, 1, 5], [0.0, 1, 6]  # x- and z-directions through (0, 1, 0)
    >>> float(orthogonality(P, ground, np.cross(a, b), np.cross(a, c)))
    0.0
    """
    return _orthogonality()(P, plane, u, v)


def _vanishing_line(Pc, pi):
    """K = π_1 P³×P² + π_2 P¹×P³ − π_3 P¹×P² of (2.8): the vanishing line of Π (up to sign)."""
    cross = lambda x, y: x.cross(y)  # noqa: E731
    return pi[0] * cross(Pc[2], Pc[1]) + pi[1] * cross(Pc[0], Pc[2]) - pi[2] * cross(Pc[0], Pc[1])


@_form
def _parallelism():
    w = U.cross(V)
    return _dot(_vanishing_line(_cols(P), PI), w), [("P", P), ("plane", PI), ("u", U), ("v", V)]


def parallelism(P, plane, u, v):
    """(2.8), Prop. 39: ⟨π_1 P³×P² + π_2 P¹×P³ − π_3 P¹×P², u × v⟩ = 0 iff the lines of Π are parallel.

    The vanishing point u × v of the two image lines lies on the vanishing line of Π.

    Examples
    --------
    >>> P = np.hstack([np.eye(3), [[0.0], [0], [5]]])
    >>> ground = [0.0, 1, 0, -1]
    >>> u = np.cross([0.0, 1, 5], [1.0, 1, 5]); v = np.cross([0.0, 1, 7], [1.0, 1, 7])
    >>> float(parallelism(P, ground, u, v))
    0.0
    """
    return _parallelism()(P, plane, u, v)


def _plane_coefficients():
    return [sympy.Symbol(f"pi{i}") for i in range(1, 5)]


def orthogonality_brackets():
    """(2.5) as a bracket polynomial in image points a, b, c, d and the columns ``P1, P2, P3`` (Prop. 37).

    ⟨a × b, X⟩ = |a, b, X|, so (2.5) is ``Σ (π_3[ab P2] − π_2[ab P3])(π_3[cd P2] − π_2[cd P3]) + …`` with the
    π_i as SymPy coefficients; :func:`symnum.algebra.to_sympy` turns it into coordinates.

    Examples
    --------
    >>> p = orthogonality_brackets()
    >>> p.degree(), sorted(p.points())
    (2, ['P1', 'P2', 'P3', 'a', 'b', 'c', 'd'])
    """
    pi = _plane_coefficients()

    def terms(x, y):
        br = [bracket(x, y, f"P{i}") for i in (1, 2, 3)]
        return [pi[2] * br[1] - pi[1] * br[2], pi[0] * br[2] - pi[2] * br[0], pi[1] * br[0] - pi[0] * br[1]]

    total = constant(0)
    for s, t in zip(terms("a", "b"), terms("c", "d"), strict=True):
        total = total + s * t
    return total


def parallelism_brackets():
    """(2.8) as a bracket polynomial in image points a, b, c, d and ``P1, P2, P3`` (Prop. 39).

    The vanishing point is the meet (a∨b)∧(c∨d) = [acd] b − [bcd] a (= (a×b)×(c×d)), expanded by
    :mod:`symnum.algebra.bracket_gc`; each ⟨X × Y, w⟩ is the bracket |X, Y, w|.

    Examples
    --------
    >>> p = parallelism_brackets()
    >>> p.degree(), sorted(p.points())
    (2, ['P1', 'P2', 'P3', 'a', 'b', 'c', 'd'])
    """
    a, b, c, d, p1, p2, p3 = bracket_gc.points(["a", "b", "c", "d", "P1", "P2", "P3"])
    w = (a ^ b) & (c ^ d)
    pi = _plane_coefficients()
    pieces = [(pi[0], p3, p2), (pi[1], p1, p3), (-pi[2], p1, p2)]
    total = constant(0)
    for coeff, x, y in pieces:
        total = total + coeff * (x ^ y ^ w).to_brackets()
    return total


# ---- chapter 3: photo↔map fundamental matrix, structured projection matrices ----------------------------


@_form
def _photo_map_fundamental():
    c = _cols(P)
    F = sympy.Matrix.hstack(c[0].cross(c[1]), c[2].cross(c[1]), c[3].cross(c[1]))
    return F, [("P", P)]


def photo_map_fundamental(P):
    """F = (P¹×P² | P³×P² | P⁴×P²) (3.1), Prop. 41: m_pᵀ F m_c = 0 for photo m_p = PM, map m_c = P_c M.

    P² is a left kernel of F (Remark 23).

    Examples
    --------
    >>> P = np.arange(12.0).reshape(3, 4) ** 1.5
    >>> float(np.abs(P[:, 1] @ photo_map_fundamental(P)).max()) < 1e-9
    True
    """
    return _photo_map_fundamental()(P)


def fundamental_from_f(p2, f):
    """F = [P²]_× f, the thesis's parametrisation of the photo↔map F (§3.2): rank ≤ 2, P²ᵀF = 0.

    Examples
    --------
    >>> F = fundamental_from_f([0.0, 1, 0], np.eye(3))
    >>> F[1].tolist()
    [0.0, 0.0, 0.0]
    """
    from symnum.vision.epipolar import skew

    return skew(p2) @ np.asarray(f, dtype=float)


@_form
def _map_match_rows():
    p2 = _vector("p2_", 3)
    expr = _dot(MP, _skew(p2) * F_SYM * MC)
    return [sympy.diff(expr, s) for s in F_SYM], [("p2", p2), ("m_p", MP), ("m_c", MC)]


def map_match_rows(p2, m_p, m_c):
    """Rows in the 9 entries of f (row-major) of m_pᵀ [P²]_× f m_c = 0 (3.2) for photo/map matches.

    Examples
    --------
    >>> r = map_match_rows([0.0, 1, 0], [1.0, 2, 1], [3.0, 4, 1])
    >>> r.shape
    (9,)
    """
    return _map_match_rows()(p2, m_p, m_c)


def _corollary3_expr(F, pi):
    """⟨π_1 F² − π_3 F¹, (u×v)⟩ (Cor. 3) for a vertical plane (π_2 = 0)."""
    return _dot(pi[0] * F[:, 1] - pi[2] * F[:, 0], U.cross(V))


@_form
def _corollary3():
    F = _matrix("F", 3, 3)
    return _corollary3_expr(F, PI), [("F", F), ("plane", PI), ("u", U), ("v", V)]


def corollary3(F, plane, u, v):
    """Cor. 3: ⟨π_1 F² − π_3 F¹, u × v⟩ = 0 for parallel lines u, v of a vertical plane (linear in F).

    Examples
    --------
    >>> P = np.hstack([np.eye(3), [[0.0], [0], [5]]])
    >>> wall = [0.0, 0, 1, -2]                        # the vertical plane z = 2
    >>> u = np.cross([0.0, 0, 7], [1.0, 0, 7]); v = np.cross([0.0, 1, 7], [1.0, 1, 7])
    >>> float(corollary3(photo_map_fundamental(P), wall, u, v))
    0.0
    """
    return _corollary3()(F, plane, u, v)


@_form
def _corollary3_rows():
    p2 = _vector("p2_", 3)
    expr = _corollary3_expr(_skew(p2) * F_SYM, PI)
    return [sympy.diff(expr, s) for s in F_SYM], [("p2", p2), ("plane", PI), ("u", U), ("v", V)]


def corollary3_rows(p2, plane, u, v):
    """Rows in the 9 entries of f of Cor. 3 with F = [P²]_× f (§3.2 estimation).

    Examples
    --------
    >>> corollary3_rows([0.0, 1, 0], [1.0, 0, 0, 0], [1.0, 0, 0], [0.0, 1, 0]).shape
    (9,)
    """
    return _corollary3_rows()(p2, plane, u, v)


def base_matrix(p2, F):
    """B = (P_0¹, P², P_0³, P_0⁴) with P_0^i = P² × F^{l(i)}, l(1, 3, 4) = (1, 2, 3) (§3.3, Prop. 43).

    The practical recipe of the spec (equivalent to the thesis's construction when ‖P²‖ = 1 and
    F = [P²]_× f): then P^i = λ P_0^i + ⟨P^i, P²⟩ P².

    Examples
    --------
    >>> P = np.arange(12.0).reshape(3, 4) ** 1.5
    >>> P = P / np.linalg.norm(P[:, 1])
    >>> Bm = base_matrix(P[:, 1], photo_map_fundamental(P))
    >>> i = 2; bool(np.allclose(Bm[:, i] + (P[:, i] @ P[:, 1]) * P[:, 1], P[:, i]))
    True
    """
    p2, F = np.asarray(p2, dtype=float), np.asarray(F, dtype=float)
    p0 = np.cross(p2[..., None, :], np.swapaxes(F, -1, -2))  # row k: P² × F^k
    return np.stack([p0[..., 0, :], p2, p0[..., 1, :], p0[..., 2, :]], axis=-1)


def four_parameter_decomposition(P):
    """B and (λ, μ_1, μ_3, μ_4) of a known camera: P / ‖P²‖ = (λP_0¹ + μ_1P², P², …) (Prop. 43).

    With F = (3.1) of P scaled to ‖P²‖ = 1, :func:`base_matrix` gives λ = 1 and μ_i = ⟨P^i, P²⟩; used to
    test the structured equations on exact data.

    Examples
    --------
    >>> P = np.arange(12.0).reshape(3, 4) ** 1.5
    >>> B, params = four_parameter_decomposition(P)
    >>> Pn = P / np.linalg.norm(P[:, 1])
    >>> bool(np.allclose(four_parameter_matrix(B, *params), Pn * np.sign(Pn[:, 1] @ B[:, 1])))
    True
    """
    P = np.asarray(P, dtype=float)
    P = P / np.linalg.norm(P[..., :, 1], axis=-1)[..., None, None]
    p2 = P[..., :, 1]
    B = base_matrix(p2, photo_map_fundamental(P))
    mu = [np.einsum("...i,...i->...", P[..., :, i], p2) for i in (0, 2, 3)]
    return B, (np.ones_like(mu[0]), mu[0], mu[1], mu[2])


def four_parameter_matrix(B, lam, mu1, mu3, mu4):
    """P = (λP_0¹ + μ_1P², P², λP_0³ + μ_3P², λP_0⁴ + μ_4P²) (Prop. 43), batched over the parameters.

    Examples
    --------
    >>> four_parameter_matrix(np.eye(3, 4), 2.0, 0.0, 0.0, 0.0)[:, 1].tolist()
    [0.0, 1.0, 0.0]
    """
    B = np.asarray(B, dtype=float)
    lam, mu1, mu3, mu4 = (np.asarray(v, dtype=float)[..., None] for v in (lam, mu1, mu3, mu4))
    p2 = B[..., :, 1]
    cols = [
        lam * B[..., :, 0] + mu1 * p2,
        p2 + 0 * lam,
        lam * B[..., :, 2] + mu3 * p2,
        lam * B[..., :, 3] + mu4 * p2,
    ]
    return np.stack(np.broadcast_arrays(*cols), axis=-1)


def two_parameter_matrix(B, mu1, mu3, lam, mu4):
    """(3.8): P = (λP_0¹ + λμ_1P², P², λP_0³ + λμ_3P², λP_0⁴ + μ_4P²), μ_1, μ_3 the ratios of §3.4.

    Examples
    --------
    >>> two_parameter_matrix(np.eye(3, 4), 1.0, 0.0, 2.0, 0.0)[:, 0].tolist()
    [2.0, 2.0, 0.0]
    """
    lam = np.asarray(lam, dtype=float)
    return four_parameter_matrix(B, lam, lam * mu1, lam * mu3, mu4)


def _generic_sym(Bm=B, x=X_CONST, l_=L_PAR, l2=None):
    """The generic camera (4.3) in SymPy (see :func:`generic_matrix`)."""
    c = _cols(Bm)
    l2 = l_[1] if l2 is None else l2
    return sympy.Matrix.hstack(
        x[1] * l2 * c[0] + l2 * (l_[0] - x[0]) * c[1],
        c[1],
        x[1] * l2 * c[2] + l2 * (l_[2] - x[2]) * c[1],
        x[1] * l2 * c[3] + l2 * (l_[3] - x[3]) * c[1],
    )


@_form
def _generic_matrix():
    return _generic_sym(), [("B", B), ("x", X_CONST), ("l", L_PAR)]


def generic_matrix(B, x, l):  # noqa: E741 (the thesis's l)
    """The generic camera with constants (4.3), §4.2.1; x = (0, 1, 0, 0) gives camera A (= (3.8)).

    l = (l_1, l_2, l_3, l_4) are the four global parameters.

    Examples
    --------
    >>> generic_matrix(np.eye(3, 4), [0.0, 1, 0, 0], [0.0, 2, 0, 0])[:, 0].tolist()
    [2.0, 0.0, 0.0]
    """
    return _generic_matrix()(B, x, l)


def _p0_dots(w):
    c = _cols(B)
    return _dot(w, c[0]), _dot(w, c[1]), _dot(w, c[2])


def _eq34_expr(u):
    c = _cols(B)
    return LAM * _dot(u, PI[2] * c[0] - PI[0] * c[2]) + (PI[2] * MU1 - PI[0] * MU3) * _dot(u, c[1])


@_form
def _eq34():
    c = _cols(B)
    factor = _dot(V, PI[2] * c[0] - PI[0] * c[2])
    inputs = [("B", B), ("plane", PI), ("u", U), ("v", V), ("lam", sympy.Matrix([LAM, MU1, MU3]))]
    return factor * _eq34_expr(U), inputs


def eq34(B, plane, u, v, lam, mu1, mu3):
    """(3.4), Prop. 44: ⟨v, π_3P_0¹ − π_1P_0³⟩ (λ⟨u, π_3P_0¹ − π_1P_0³⟩ + (π_3μ_1 − π_1μ_3)⟨u,P²⟩).

    Zero when v (the image of a vertical line) and u are orthogonal lines of the vertical plane Π.

    Examples
    --------
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> s = mire_scene()
    >>> P = s.cameras[0]
    >>> B, (lam, mu1, mu3, mu4) = four_parameter_decomposition(P)
    >>> line = lambda i, j: np.cross(P @ [*s.points[i], 1], P @ [*s.points[j], 1])
    >>> face1 = [1.0, 0, 0, 0]                       # the vertical plane X = 0
    >>> u, v = line(1, 2), line(1, 9)                # a horizontal and a vertical segment of face 1
    >>> oblique = line(1, 10)                        # not orthogonal to v
    >>> value, reference = eq34(B, face1, u, v, lam, mu1, mu3), eq34(B, face1, oblique, v, lam, mu1, mu3)
    >>> bool(abs(value) < 1e-12 * abs(reference))
    True
    """
    params = np.stack(np.broadcast_arrays(*(np.asarray(t, dtype=float) for t in (lam, mu1, mu3))), -1)
    return _eq34()(B, plane, u, v, params)


@_form
def _eq34_rows():
    return _linear_rows(_eq34_expr(U), [LAM, MU1, MU3])[1:], [("B", B), ("plane", PI), ("u", U)]


def eq34_rows(B, plane, u):
    """Rows of (3.4) in (λ, μ_1, μ_3) (the non-zero factor ⟨v, π_3P_0¹ − π_1P_0³⟩ dropped), §3.4.

    Examples
    --------
    >>> eq34_rows(np.eye(3, 4), [1.0, 0, 0, 0], [0.0, 1, 0]).tolist()
    [0.0, 0.0, -1.0]
    """
    return _eq34_rows()(B, plane, u)


@_form
def _eq35():
    u1, u2, u3 = _p0_dots(U)
    v1, v2, v3 = _p0_dots(V)
    expr = (
        LAM**2 * (u1 * v1 + u3 * v3)
        + LAM * (MU1 * (u2 * v1 + u1 * v2) + MU3 * (u3 * v2 + u2 * v3))
        + (MU1**2 + MU3**2) * u2 * v2
    )
    return expr, [("B", B), ("u", U), ("v", V), ("lam", sympy.Matrix([LAM, MU1, MU3]))]


def eq35(B, u, v, lam, mu1, mu3):
    """(3.5), Prop. 45: quadratic in (λ, μ_1, μ_3); zero for orthogonal lines u, v of a horizontal plane.

    Examples
    --------
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> s = mire_scene()
    >>> P = s.cameras[0]
    >>> B, (lam, mu1, mu3, mu4) = four_parameter_decomposition(P)
    >>> line = lambda i, j: np.cross(P @ [*s.points[i], 1], P @ [*s.points[j], 1])
    >>> u, v = line(1, 2), line(65, 66)              # rows of the two faces at one height: orthogonal
    >>> bool(abs(eq35(B, u, v, lam, mu1, mu3)) < 1e-12 * abs(eq35(B, u, line(65, 74), lam, mu1, mu3)))
    True
    """
    params = np.stack(np.broadcast_arrays(*(np.asarray(t, dtype=float) for t in (lam, mu1, mu3))), -1)
    return _eq35()(B, u, v, params)


def _eq37_expr():
    c = _cols(B)
    vec = LAM * c[0].cross(c[2]) + (MU3 * c[0] - MU1 * c[2]).cross(c[1])
    return _dot(vec, U.cross(V))


@_form
def _eq37():
    return _eq37_expr(), [("B", B), ("u", U), ("v", V), ("lam", sympy.Matrix([LAM, MU1, MU3]))]


def eq37(B, u, v, lam, mu1, mu3):
    """(3.7), Prop. 46: ⟨λ P_0¹×P_0³ + (μ_3P_0¹ − μ_1P_0³)×P², u × v⟩ (parallel lines, horizontal plane).

    Examples
    --------
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> s = mire_scene()
    >>> P = s.cameras[0]
    >>> B, (lam, mu1, mu3, mu4) = four_parameter_decomposition(P)
    >>> line = lambda i, j: np.cross(P @ [*s.points[i], 1], P @ [*s.points[j], 1])
    >>> u, v = line(1, 66), line(9, 74)              # parallel horizontal lines across the two faces
    >>> bool(abs(eq37(B, u, v, lam, mu1, mu3)) < 1e-12 * abs(eq37(B, u, line(1, 74), lam, mu1, mu3)))
    True
    """
    params = np.stack(np.broadcast_arrays(*(np.asarray(t, dtype=float) for t in (lam, mu1, mu3))), -1)
    return _eq37()(B, u, v, params)


@_form
def _eq37_rows():
    return _linear_rows(_eq37_expr(), [LAM, MU1, MU3])[1:], [("B", B), ("u", U), ("v", V)]


def eq37_rows(B, u, v):
    """Rows of (3.7) in (λ, μ_1, μ_3) (linear homogeneous), §3.4.

    Examples
    --------
    >>> eq37_rows(np.eye(3, 4), [1.0, 0, 0], [0.0, 1, 0]).shape
    (3,)
    """
    return _eq37_rows()(B, u, v)


L1, L3 = L_PAR[0], L_PAR[2]


def _eq44_expr():
    c, x = _cols(B), X_CONST
    u2 = _dot(U, c[1])
    return (
        (PI[0] * L3 - PI[2] * L1) * u2
        + x[1] * _dot(U, PI[0] * c[2] - PI[2] * c[0])
        - (PI[0] * x[2] - PI[2] * x[0]) * u2
    )


@_form
def _eq44():
    return _eq44_expr(), [("B", B), ("plane", PI), ("u", U), ("x", X_CONST), ("l", sympy.Matrix([L1, L3]))]


def eq44(B, plane, u, x, l1, l3):
    """(4.4), Prop. 50: (π_1l_3 − π_3l_1)⟨u,P²⟩ + x_2⟨u, π_1P_0³ − π_3P_0¹⟩ − (π_1x_3 − π_3x_1)⟨u,P²⟩.

    Zero when u is the image of a line of the vertical plane Π orthogonal to a vertical line of Π (the
    generic camera (4.3) with constants x); linear in (l_1, l_3).

    Examples
    --------
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> s = mire_scene()
    >>> P = s.cameras[0]
    >>> B, (lam, mu1, mu3, mu4) = four_parameter_decomposition(P)
    >>> line = lambda i, j: np.cross(P @ [*s.points[i], 1], P @ [*s.points[j], 1])
    >>> x, u = [0.0, 1, 0, 0], line(1, 2)            # camera A's constants; a row of face 1 (X = 0)
    >>> r = eq44(B, [1.0, 0, 0, 0], u, x, mu1 / lam, mu3 / lam)
    >>> bool(abs(r) < 1e-12 * abs(eq44(B, [1.0, 0, 0, 0], line(1, 10), x, mu1 / lam, mu3 / lam)))
    True
    """
    return _eq44()(
        B, plane, u, x, np.stack(np.broadcast_arrays(np.asarray(l1, float), np.asarray(l3, float)), -1)
    )


@_form
def _eq44_rows():
    return _linear_rows(_eq44_expr(), [L1, L3]), [("B", B), ("plane", PI), ("u", U), ("x", X_CONST)]


def eq44_rows(B, plane, u, x):
    """(4.4) as rows [constant, coefficient of l_1, coefficient of l_3] (§4.2.2).

    Examples
    --------
    >>> eq44_rows(np.eye(3, 4), [1.0, 0, 0, 0], [0.0, 1, 0], [0.0, 1, 0, 0]).tolist()[2]
    1.0
    """
    return _eq44_rows()(B, plane, u, x)


@_form
def _eq45():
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


def eq45(B, u, v, x, l1, l3):
    """(4.5), Prop. 51: orthogonal lines u, v of a horizontal plane, generic camera (4.3); quadratic.

    Examples
    --------
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> s = mire_scene()
    >>> P = s.cameras[0]
    >>> B, (lam, mu1, mu3, mu4) = four_parameter_decomposition(P)
    >>> line = lambda i, j: np.cross(P @ [*s.points[i], 1], P @ [*s.points[j], 1])
    >>> x, u, v = [0.0, 1, 0, 0], line(1, 2), line(65, 66)
    >>> bool(abs(eq45(B, u, v, x, mu1 / lam, mu3 / lam)) < 1e-12 * abs(eq45(B, u, line(65, 74), x, mu1, mu3)))
    True
    """
    return _eq45()(
        B, u, v, x, np.stack(np.broadcast_arrays(np.asarray(l1, float), np.asarray(l3, float)), -1)
    )


def _eq46_expr(printed):
    c, x = _cols(B), X_CONST
    # spec §12, (4.6): the last sign must be minus; printed=True keeps the thesis's "+" for the erratum test.
    sign = 1 if printed else -1
    vec = x[1] * c[0].cross(c[2]) + (L3 - x[2]) * c[0].cross(c[1]) + sign * (L1 - x[0]) * c[2].cross(c[1])
    return _dot(vec, U.cross(V))


def _eq46_form(printed):
    inputs = [("B", B), ("u", U), ("v", V), ("x", X_CONST), ("l", sympy.Matrix([L1, L3]))]
    return _eq46_expr(printed), inputs


_eq46 = {printed: _form(functools.partial(_eq46_form, printed)) for printed in (False, True)}


def eq46(B, u, v, x, l1, l3, printed=False):
    """(4.6 corrected), Prop. 52: ⟨x_2P_0¹×P_0³ + (l_3−x_3)P_0¹×P² − (l_1−x_1)P_0³×P², u × v⟩ = 0.

    Parallel lines u, v of a horizontal plane; ``printed=True`` evaluates the thesis's "+" version, which
    does not vanish (spec §12).

    Examples
    --------
    >>> from symnum.vision.gc_calibrate import mire_scene
    >>> s = mire_scene()
    >>> P = s.cameras[0]
    >>> B, (lam, mu1, mu3, mu4) = four_parameter_decomposition(P)
    >>> line = lambda i, j: np.cross(P @ [*s.points[i], 1], P @ [*s.points[j], 1])
    >>> x, u, v = [0.0, 1, 0, 0], line(1, 66), line(9, 74)
    >>> fixed = eq46(B, u, v, x, mu1 / lam, mu3 / lam)
    >>> printed = eq46(B, u, v, x, mu1 / lam, mu3 / lam, printed=True)
    >>> bool(abs(fixed) < 1e-12 * abs(printed))
    True
    """
    ls = np.stack(np.broadcast_arrays(np.asarray(l1, float), np.asarray(l3, float)), -1)
    return _eq46[bool(printed)]()(B, u, v, x, ls)


@_form
def _eq46_rows():
    return _linear_rows(_eq46_expr(False), [L1, L3]), [("B", B), ("u", U), ("v", V), ("x", X_CONST)]


def eq46_rows(B, u, v, x):
    """(4.6 corrected) as rows [constant, coefficient of l_1, coefficient of l_3] (§4.2.2).

    Examples
    --------
    >>> eq46_rows(np.eye(3, 4), [1.0, 0, 0], [0.0, 1, 0], [0.0, 1, 0, 0]).shape
    (3,)
    """
    return _eq46_rows()(B, u, v, x)


# ---- chapter 4: F_{P,Q} from two projection matrices, the structured three-camera system ---------------


def _det4_rows(*rows):
    return sympy.Matrix.vstack(*rows).det(method="berkowitz")


def _fundamental_pq_sym(Pm, Qm):
    p, q = [Pm[i, :] for i in range(3)], [Qm[i, :] for i in range(3)]
    pairs_p = [(1, 2), (0, 2), (0, 1)]  # column j of F: the two rows of P other than row j
    pairs_q = [(1, 2), (0, 2), (0, 1)]  # row i of F: the two rows of Q other than row i
    return sympy.Matrix(
        3,
        3,
        lambda i, j: (
            (-1) ** (i + j)
            * _det4_rows(p[pairs_p[j][0]], p[pairs_p[j][1]], q[pairs_q[i][0]], q[pairs_q[i][1]])
        ),
    )


@_form
def _fundamental_pq():
    return _fundamental_pq_sym(P, Q), [("P", P), ("Q", Q)]


def fundamental_pq(P, Q):
    """F_{P,Q} of (4.2), Prop. 48, entries ±|P_a, P_b, Q_c, Q_d| (4×4 dets of rows), as printed.

    Orientation (spec §2.5 [VER], §12): rows are indexed by Q's coordinates, m_Qᵀ F_{P,Q} m_P = 0.

    Examples
    --------
    >>> from symnum.vision import camera
    >>> Ps = camera.synthetic_views(2)[0]
    >>> M = np.array([10.0, 20, 30, 1])
    >>> F = fundamental_pq(Ps[0], Ps[1])
    >>> bool(abs((Ps[1] @ M) @ F @ (Ps[0] @ M)) < 1e-9 * np.abs(F).max() * 1e6)
    True
    """
    return _fundamental_pq()(P, Q)


@_form
def _bilinear_41():
    rows = [
        MP[0] * P[1, :] - MP[1] * P[0, :],
        MP[1] * P[2, :] - MP[2] * P[1, :],
        MQ[0] * Q[1, :] - MQ[1] * Q[0, :],
        MQ[1] * Q[2, :] - MQ[2] * Q[1, :],
    ]
    return _det4_rows(*rows) / (MP[1] * MQ[1]), [("P", P), ("Q", Q), ("m_p", MP), ("m_q", MQ)]


def bilinear_41(P, Q, m_p, m_q):
    """B(m_P, m_Q) = det(system (4.1)) / (y_P y_Q) (Prop. 47), which equals m_Qᵀ F_{P,Q} m_P.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> P, Q = rng.normal(size=(2, 3, 4))
    >>> mp, mq = rng.normal(size=(2, 3))
    >>> bool(np.isclose(bilinear_41(P, Q, mp, mq), mq @ fundamental_pq(P, Q) @ mp))
    True
    """
    return _bilinear_41()(P, Q, m_p, m_q)


@functools.cache
def structured_fundamental_symbolic():
    """Prop. 49 symbolically: F_{P,Q} = l_2 k_2 Σ_j q_j F'_j for the structured cameras of §4.1.2.

    P = (l_2B¹ + l_1B², B², l_2B³ + l_3B², l_2B⁴ + l_4B²), Q likewise with C and k; q = (l_2, k_2, k_1 − l_1,
    k_3 − l_3, k_4 − l_4). Each 4×4 determinant is computed after subtracting l_1, l_3, l_4 times column 2
    from columns 1, 3, 4 (the thesis says "adding"; spec §2.5), which leaves it a cubic form in q.

    Returns
    -------
    basis : list of 5 sympy.Matrix (3×3)
        F'_j, polynomials in the entries of B and C only.
    q : tuple of sympy.Symbol
        (l2, k2, d1, d3, d4) with d_i = k_i − l_i.
    quotient : sympy.Matrix
        F_{P,Q} / (l_2 k_2) with the k_i written l_i + d_i (to check it is free of l_1, l_3, l_4).

    Examples
    --------
    >>> basis, q, quotient = structured_fundamental_symbolic()
    >>> len(basis), [str(s) for s in q]
    (5, ['l2', 'k2', 'd1', 'd3', 'd4'])
    """
    C = _matrix("C")
    l2, k2, d1, d3, d4 = sympy.symbols("l2 k2 d1 d3 d4")
    d = {0: d1, 2: d3, 3: d4}

    def m(M, rows, i, j):
        return M[rows[0], i] * M[rows[1], j] - M[rows[0], j] * M[rows[1], i]

    # 2×2 minors of P = (l_2B¹ + l_1B², B², …) and Q after the column operations, divided by l_2 resp. k_2:
    # every P minor carries l_2 and every Q minor k_2, which is Prop. 49's factor l_2 k_2.
    def p_minor(rows, i, j):
        return m(B, rows, i, j) if 1 in (i, j) else l2 * m(B, rows, i, j)

    def q_minor(rows, i, j):
        if 1 in (i, j):
            return m(C, rows, i, j)
        return k2 * m(C, rows, i, j) + d[j] * m(C, rows, i, 1) + d[i] * m(C, rows, 1, j)

    def minor4(prow, qrow):
        # Laplace expansion of |P_a, P_b, Q_c, Q_d| along the two P rows.
        total = 0
        for i, j in itertools.combinations(range(4), 2):
            rest = [c for c in range(4) if c not in (i, j)]
            total += (-1) ** (i + j + 1) * p_minor(prow, i, j) * q_minor(qrow, *rest)
        return total

    pairs = [(1, 2), (0, 2), (0, 1)]
    quotient = sympy.Matrix(3, 3, lambda i, j: sympy.expand((-1) ** (i + j) * minor4(pairs[j], pairs[i])))
    q = (l2, k2, d1, d3, d4)
    basis = [quotient.applyfunc(lambda e, s=s: sympy.diff(e, s)) for s in q]
    return basis, q, quotient


@_form
def _structured_basis():
    C = _matrix("C")
    basis, _, _ = structured_fundamental_symbolic()
    return sympy.Matrix.vstack(*basis), [("B", B), ("C", C)]


def structured_fundamental_basis(B, C):
    """The five 3×3 matrices F'_j of Prop. 49 for base matrices B (camera P) and C (camera Q): (..., 5, 3, 3).

    m_Qᵀ F'_j m_P are the coefficients of the match (m_P, m_Q) in q = (l_2, k_2, k_1 − l_1, k_3 − l_3,
    k_4 − l_4): the photo↔photo matches give *linear* equations (§4.1.2).

    Examples
    --------
    >>> rng = np.random.default_rng(1)
    >>> Bm, Cm = rng.normal(size=(3, 4)), rng.normal(size=(3, 4))
    >>> l, k = np.array([0.3, 1.2, -0.4, 0.7]), np.array([-0.2, 0.8, 0.5, 1.1])
    >>> P = four_parameter_matrix(Bm, l[1], l[0], l[2], l[3])
    >>> Q = four_parameter_matrix(Cm, k[1], k[0], k[2], k[3])
    >>> q = [l[1], k[1], k[0] - l[0], k[2] - l[2], k[3] - l[3]]
    >>> F1 = l[1] * k[1] * np.einsum("j,jab->ab", q, structured_fundamental_basis(Bm, Cm))
    >>> bool(np.allclose(F1, fundamental_pq(P, Q)))
    True
    """
    out = _structured_basis()(B, C)
    return out.reshape(out.shape[:-2] + (5, 3, 3))


#: The compiled equations by name, for :func:`symbolic_form`.
FORMS = {
    "back_projection": _back_projection,
    "orthogonality": _orthogonality,
    "parallelism": _parallelism,
    "photo_map_fundamental": _photo_map_fundamental,
    "map_match_rows": _map_match_rows,
    "corollary3": _corollary3,
    "corollary3_rows": _corollary3_rows,
    "generic_matrix": _generic_matrix,
    "eq34": _eq34,
    "eq34_rows": _eq34_rows,
    "eq35": _eq35,
    "eq37": _eq37,
    "eq37_rows": _eq37_rows,
    "eq44": _eq44,
    "eq44_rows": _eq44_rows,
    "eq45": _eq45,
    "eq46": _eq46[False],
    "eq46_printed": _eq46[True],
    "eq46_rows": _eq46_rows,
    "fundamental_pq": _fundamental_pq,
    "bilinear_41": _bilinear_41,
    "structured_fundamental_basis": _structured_basis,
}


def symbolic_form(name, *values):
    """The SymPy form of a compiled equation: ``(exprs, inputs)``, or its exact value at `values`.

    ``inputs`` lists ``(argument name, sympy.Matrix of symbols)`` in call order. With `values` (one
    array-like of numbers per input: ints, Fractions, sympy Rationals), the expression is evaluated exactly
    by substitution — for exact tests of the thesis's identities.

    Examples
    --------
    >>> exprs, inputs = symbolic_form("parallelism")
    >>> [name for name, _ in inputs]
    ['P', 'plane', 'u', 'v']
    >>> from fractions import Fraction
    >>> symbolic_form("back_projection", [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1]], [0, 0, 1, -2], [1, 2, 1])
    [-3, -6, -2, -1]
    """
    exprs, inputs = FORMS[name].symbolic()
    if not values:
        return exprs, inputs
    subs = {}
    for (arg, m), v in zip(inputs, values, strict=True):
        flat = np.asarray(v, dtype=object).reshape(-1)
        if flat.size != len(m):
            raise ValueError(f"argument {arg!r}: expected {len(m)} numbers, got {flat.size}")
        subs.update(
            {
                s: sympy.Rational(x.numerator, x.denominator) if isinstance(x, Fraction) else as_sympy(x)
                for s, x in zip(m, flat, strict=True)
            }
        )
    if isinstance(exprs, sympy.MatrixBase):
        return [exprs.xreplace(subs).applyfunc(sympy.expand)]
    if isinstance(exprs, (list, tuple)):
        return [sympy.expand(e.xreplace(subs)) for e in exprs]
    return sympy.expand(exprs.xreplace(subs))
