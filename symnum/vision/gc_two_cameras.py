"""Chapter 4 of Part II (Bondyfalat 2000): F_{P,Q} (4.2) from two projection matrices, the bilinear form
(4.1) and the structured factorisation of Prop. 49 for the three-camera system.
"""

import functools
import itertools

import sympy

from .gc_symbols import MP, MQ, B, P, Q, _form, _matrix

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
    >>> import numpy as np
    >>> from symnum.vision import camera
    >>> Ps = camera.synthetic_views(2)[0]
    >>> M = np.array([10.0, 20, 30, 1])
    >>> F = fundamental_pq(Ps[0], Ps[1])
    >>> bool(abs((Ps[1] @ M) @ F @ (Ps[0] @ M)) < 1e-9 * np.abs(F).max() * 1e6)
    True
    """
    return _fundamental_pq()(P, Q)


@_form
def _match_bilinear_form():
    rows = [
        MP[0] * P[1, :] - MP[1] * P[0, :],
        MP[1] * P[2, :] - MP[2] * P[1, :],
        MQ[0] * Q[1, :] - MQ[1] * Q[0, :],
        MQ[1] * Q[2, :] - MQ[2] * Q[1, :],
    ]
    return _det4_rows(*rows) / (MP[1] * MQ[1]), [("P", P), ("Q", Q), ("m_p", MP), ("m_q", MQ)]


def match_bilinear_form(P, Q, m_p, m_q):
    """The bilinear form of a match between two photographs (Bondyfalat 2000, eq. (4.1), Prop. 47).

    B(m_P, m_Q) = det(system (4.1)) / (y_P y_Q), which equals m_Qᵀ F_{P,Q} m_P.

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> P, Q = rng.normal(size=(2, 3, 4))
    >>> mp, mq = rng.normal(size=(2, 3))
    >>> bool(np.isclose(match_bilinear_form(P, Q, mp, mq), mq @ fundamental_pq(P, Q) @ mp))
    True
    """
    return _match_bilinear_form()(P, Q, m_p, m_q)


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
    >>> from symnum.vision.gc_constraints import four_parameter_matrix
    >>> import numpy as np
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
