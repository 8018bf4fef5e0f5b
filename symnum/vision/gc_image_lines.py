"""Chapter 2 of Part II (Bondyfalat 2000): back-projection on a plane (Prop. 35), orthogonality (2.5) and
parallelism (2.8) of scene lines seen as image lines, as batched kernels and as bracket polynomials.
"""

import sympy

from symnum.algebra import bracket_gc
from symnum.algebra.brackets import bracket, constant

from .gc_symbols import A_PT, PI, P, U, V, _cols, _dot, _form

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
    >>> import numpy as np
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
    >>> import numpy as np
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
    >>> import numpy as np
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
