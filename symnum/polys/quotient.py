"""Multiplication operators on the quotient A = K[x]/I: Schur complement of the Macaulay matrix (Prop. 3) and
the over-determined version (Prop. 9).

Bondyfalat 2000, Part I ch. 1 §1.2.3 and §1.4; spec §2.3 steps 5–8 and §2.8.
"""

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import sympy as sp  # noqa: F401  (used by the doctests)
from sympy.polys.matrices.exceptions import DMError

from symnum.errors import SymnumError

from . import _core, _linalg
from .resultants import MacaulayMatrix, macaulay_matrix


class SingularBlockError(SymnumError, np.linalg.LinAlgError):
    """D (or Δ) is singular: roots at infinity, a non-generic system, or a positive-dimensional one."""


def multiplication_matrix(mac, *args, f0=None, format="auto"):
    """M_{f0} = A − B D⁻¹ C, the matrix of multiplication by f_0 in the basis x^{E_0} (Bondyfalat 2000,
    Prop. 3).

    Column j holds the coordinates of f_0 · x^{β_j} modulo I. D⁻¹ C comes from one (sparse) solve, D is
    never inverted (Alg. 2 step 2).

    Parameters
    ----------
    mac : MacaulayMatrix, or the polynomials f_1..f_n
        A matrix from :func:`macaulay_matrix`; or polynomials, then ``gens`` follows and ``f0`` is used.

    Returns
    -------
    matrix of the same number system as S (sympy Matrix when exact), δ × δ.

    Raises
    ------
    SingularBlockError
        When D is singular (Remark 4: typically roots at infinity).

    Examples
    --------
    Example 1 (§1.2.3), exactly in rationals:

    >>> x, y = sp.symbols("x y")
    >>> f = 13*x**2 + 8*x*y + 4*y**2 - 8*x - 8*y + 2
    >>> g = x**2 + x*y - x - sp.Rational(1, 6)
    >>> multiplication_matrix([f, g], [x, y], f0=x)
    Matrix([
    [0, 0, 1/6,  5/54],
    [0, 0,   0,  2/27],
    [1, 0,   1, 55/54],
    [0, 1,  -1,    -1]])
    """
    if not isinstance(mac, MacaulayMatrix):
        mac = macaulay_matrix(mac, args[0], f0=f0, format=format)
    a, b, c, d = mac.blocks()
    try:
        dc = _linalg.solve(d, c)
    except (ZeroDivisionError, RuntimeError, ValueError, np.linalg.LinAlgError, DMError) as exc:
        raise SingularBlockError(f"D is singular ({exc}); the system may have roots at infinity") from None
    if not _linalg.is_exact(d) and not _linalg.is_mpmath(d) and not np.all(np.isfinite(dc)):
        raise SingularBlockError("D is numerically singular; the system may have roots at infinity")
    return _linalg.sub(a, _linalg.matmul(b, dc))


@dataclass
class OverdeterminedQuotient:
    """Result of :func:`overdetermined_multiplication_matrix` (Bondyfalat 2000, Prop. 9).

    Attributes
    ----------
    matrix : numpy.ndarray
        M_{f0} = A − Δ_B Δ⁻¹ C in the normal-set basis.
    basis : list of tuple
        The normal set (exponents), in increasing degree; it contains the monomial 1.
    square : numpy.ndarray
        The square matrix [[A, Δ_B], [C, Δ]] (rows: basis first, then the other monomials), for Alg. 4.
    rows : list of tuple
        Row monomials of `square`.
    nu : int
    rank : int
        Rank of the multiples matrix (N − |basis|).
    """

    matrix: np.ndarray
    basis: list
    square: np.ndarray
    rows: list
    nu: int
    rank: int

    @property
    def delta(self):
        return len(self.basis)


def multiples_matrix(polys, gens, nu, *, fmt="dense"):
    """Columns x^α f_i for every α with deg(x^α f_i) ≤ ν; rows the monomials of degree ≤ ν (graded order).

    The (rectangular) Macaulay map (q_1..q_r) ↦ Σ q_i f_i of §1.4.4, Theorem 5 (iv).
    """
    t = _core.terms(polys, _core.as_gens(gens))
    n = len(gens)
    rows = _core.monomials(n, nu)
    cols = [(i, a) for i, p in enumerate(t) for a in _core.monomials(n, nu - _core.degree(p))]
    return _core.multiples(t, cols, rows, _core.kind_of(t), fmt), rows, cols


def gap_rank(s, tol=1e-9):
    """Numerical rank: the largest gap s_i / s_{i+1} among the singular values below `tol`·s_0.

    Examples
    --------
    >>> gap_rank(np.array([1.0, 1e-3, 1e-12, 1e-16])), gap_rank(np.array([1.0, 1e-3, 1e-5]))
    (2, 3)
    """
    if len(s) == 0 or s[0] == 0:
        return 0
    small = np.flatnonzero(s / s[0] < tol)
    if len(small) == 0:
        return len(s)
    first = small[0]
    # A value below tol counts as zero unless a much larger gap follows it.
    ratios = s[first - 1 : -1] / np.maximum(s[first:], 1e-300) if first > 0 else np.array([np.inf])
    return int(first + np.argmax(ratios)) if first > 0 else 0


def normal_set(mat, rows, tol=1e-9):
    """Monomials independent modulo the column space, scanned in increasing degree (spec §2.8 [R] step 2).

    Numerically: the left null space L of the multiples matrix (SVD); keep a monomial when its column of Lᵀ
    is independent of those kept (greedy Gram–Schmidt in degree order).
    """
    mat = mat / np.maximum(np.linalg.norm(mat, axis=0), 1e-300)  # column-normalised: a clearer rank gap
    u, s, _ = np.linalg.svd(mat, full_matrices=mat.shape[1] < mat.shape[0])  # U is N × N either way
    rank = gap_rank(s, tol)
    left = u[:, rank:].T  # (corank, N): functionals vanishing on the column space
    basis, q = [], np.zeros((left.shape[0], 0))
    for k in range(len(rows)):
        v = left[:, k] - q @ (q.T @ left[:, k])
        if np.linalg.norm(v) > 1e-6 * max(1.0, np.linalg.norm(left[:, k])) and q.shape[1] < left.shape[0]:
            q = np.column_stack([q, v / np.linalg.norm(v)])
            basis.append(k)
    return basis, rank


def overdetermined_multiplication_matrix(polys, gens, f0, nu=None, tol=1e-9):
    """M_{f0} = A − Δ_B Δ⁻¹ C for an over-determined system f_1..f_r, r > n (Bondyfalat 2000, Prop. 9).

    Rows of A are a normal set B (spec §2.8 step 2); Δ is an invertible maximal minor of D chosen by QR with
    column pivoting on the column-normalised rows outside B (step 3); the f_0-columns are f_0 x^β, β ∈ B.
    Rank decisions are numerical (SVD with a gap `tol`), in float64.

    Parameters
    ----------
    polys : r polynomials in n variables
    f0 : polynomial (usually linear)
    nu : int, optional
        Degree; default the square-Macaulay degree of the n largest degrees (spec §2.8 [R]).

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> q = overdetermined_multiplication_matrix([x**2 - 1, y - x, x*y - 1], [x, y], f0=x)
    >>> q.delta, np.sort(np.linalg.eigvals(q.matrix).real).round(8).tolist()
    (2, [-1.0, 1.0])
    """
    gens = _core.as_gens(gens)
    t = _core.terms(polys, gens)
    if nu is None:
        degs = sorted((_core.degree(p) for p in t), reverse=True)[: len(gens)]
        nu = sum(d - 1 for d in degs) + 1 + _core.degree(_core.terms([f0], gens)[0]) - 1
    mat, rows, _ = multiples_matrix(polys, gens, nu)
    mat = _core_float(mat)
    b_idx, rank = normal_set(mat, rows, tol)
    if not b_idx:
        from .solve import InconsistentSystemError

        raise InconsistentSystemError("1 lies in the ideal: the normal set is empty (no affine root)")
    others = [k for k in range(len(rows)) if k not in set(b_idx)]
    # Δ: `rank` columns of D = rows outside B that are independent (QR with column pivoting).
    d_rows = mat[others]
    norms = np.linalg.norm(d_rows, axis=0)
    norms[norms == 0] = 1
    _, _, piv = sla.qr(d_rows / norms, mode="economic", pivoting=True)
    chosen = piv[:rank]
    basis = [rows[k] for k in b_idx]
    f0cols, _, _ = _f0_columns(f0, gens, basis, rows)
    order = b_idx + others
    square = np.column_stack([f0cols, mat[:, chosen]])[order]
    m = _schur(square, len(basis))
    return OverdeterminedQuotient(m, basis, square, [rows[k] for k in order], nu, rank)


def _f0_columns(f0, gens, basis, rows):
    t0 = _core.terms([f0], gens)[0]
    index = {m: k for k, m in enumerate(rows)}
    out = np.zeros((len(rows), len(basis)), dtype=complex if _any_complex(t0) else float)
    for j, b in enumerate(basis):
        for m, c in t0.items():
            out[index[_core.add_exp(m, b)], j] += _core.to_number(c, "float")
    return out, rows, basis


def _any_complex(t):
    return any(isinstance(_core.to_number(c, "float"), complex) for c in t.values())


def _core_float(mat):
    return np.asarray(mat, dtype=complex if np.iscomplexobj(mat) else float)


def _schur(square, delta):
    a, b = square[:delta, :delta], square[:delta, delta:]
    c, d = square[delta:, :delta], square[delta:, delta:]
    return a - b @ sla.solve(d, c)
