"""Multiplication operators on the quotient A = K[x]/I: Schur complement of the Macaulay matrix (Prop. 3) and
the over-determined version (Prop. 9).

Bondyfalat 2000, Part I ch. 1 §1.2.3 and §1.4; spec §2.3 steps 5–8 and §2.8.
"""

import warnings
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sps
import scipy.sparse.linalg  # noqa: F401  (sps.linalg)
import sympy as sp  # noqa: F401  (used by the doctests)
from sympy.polys.matrices.exceptions import DMError

from symnum.numbers import EXACT, FLOAT, matrix_context

from . import _core, _linalg
from .errors import IllPosedError, InconsistentSystemError, SingularBlockError, SolverBudgetError
from .resultants import MacaulayMatrix, macaulay_matrix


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
    ctx = matrix_context(d)
    try:
        dc = ctx.solve(d, c)
    except (ZeroDivisionError, RuntimeError, ValueError, np.linalg.LinAlgError, DMError) as exc:
        raise SingularBlockError(f"D is singular ({exc}); the system may have roots at infinity") from None
    if ctx is FLOAT and not np.all(np.isfinite(dc)):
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
    return _core.multiples(t, cols, rows, fmt), rows, cols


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
            out[index[_core.add_exp(m, b)], j] += FLOAT.convert(c)
    return out, rows, basis


def _any_complex(t):
    return any(isinstance(FLOAT.convert(c), complex) for c in t.values())


def _core_float(mat):
    return np.asarray(mat, dtype=complex if np.iscomplexobj(mat) else float)


def _schur(square, delta):
    a, b = square[:delta, :delta], square[:delta, delta:]
    c, d = square[delta:, :delta], square[delta:, delta:]
    return a - b @ sla.solve(d, c)


@dataclass
class Quotient:
    """Multiplication operators on A = K[x]/I in a basis b (Bondyfalat 2000, §1.1).

    Convention of §2.1 (spec): M^T v_ζ = x_i(ζ) v_ζ with v_ζ = (ζ^β)_{β∈b}; ``unit @ v_ζ`` = 1 (the value of
    the monomial 1), so eigenvectors are normalised on the monomial 1.

    Attributes
    ----------
    basis : list of tuple
        Exponents of the basis monomials.
    mult : list of numpy.ndarray
        M_{x_1}, …, M_{x_n}, each δ × δ.
    unit : numpy.ndarray
        The functional v ↦ v(1) on evaluation vectors.
    method : str
    degree : int
        ν (macaulay) or the degree of the multiples matrix (nullspace).
    """

    basis: list
    mult: list
    unit: np.ndarray
    method: str
    degree: int
    info: dict = field(default_factory=dict)

    @property
    def dimension(self):
        return len(self.basis)

    def operator(self, coeffs):
        """M_g for g = c_0 + Σ c_i x_i."""
        out = coeffs[0] * np.eye(self.dimension, dtype=complex)
        for c, m in zip(coeffs[1:], self.mult, strict=True):
            out = out + c * m
        return out

    def roots(self, rng=None, coeffs=None):
        """Roots from the eigenvectors of M_gᵀ for a random (or given) linear form g (Algs. 1 and 2).

        Returns
        -------
        roots (δ, n), eigenvalues g(ζ) (δ,), eigenvector condition numbers (δ,)
        """
        rng = np.random.default_rng(rng)
        if coeffs is None:
            coeffs = rng.standard_normal(len(self.mult) + 1) + 1j * rng.standard_normal(len(self.mult) + 1)
        mt = self.operator(coeffs).T
        vals, vecs = np.linalg.eig(mt)
        vecs = vecs / np.linalg.norm(vecs, axis=0)
        # Rayleigh quotients x_i = vᴴ M_{x_i}ᵀ v / vᴴ v: exact for an eigenvector, robust to where the
        # variable sits in the basis (also when x_i is not a basis monomial, Alg. 1 step 3).
        # (one matrix product each: the three-operand einsum ran in O(δ³) Python-free loops without BLAS)
        roots = np.stack([np.sum(vecs.conj() * (m.T @ vecs), axis=0) for m in self.mult], axis=1)
        left = np.linalg.inv(vecs)
        cond = np.linalg.norm(left, axis=1) * np.linalg.norm(vecs, axis=0)
        return roots, vals, cond


def _linear_change(t, n, q):
    """Term dicts of f(Q y): x_i = Σ_j Q_ij y_j (term-wise expansion with dict polynomials)."""
    lin = [
        {tuple(1 if k_ == j else 0 for k_ in range(n)): float(q[i, j]) for j in range(n)} for i in range(n)
    ]
    out = []
    for p in t:
        acc = {}
        for m, c in p.items():
            term = {tuple([0] * n): FLOAT.convert(c)}
            for i, k in enumerate(m):
                for _ in range(k):
                    term = _dict_mul(term, lin[i])
            for e, v in term.items():
                acc[e] = acc.get(e, 0) + v
        out.append({e: v for e, v in acc.items() if abs(v) > 1e-300})
    return out


def _dict_mul(a, b):
    out = {}
    for ea, ca in a.items():
        for eb, cb in b.items():
            e = _core.add_exp(ea, eb)
            out[e] = out.get(e, 0) + ca * cb
    return out


def schur_quotient(polys, gens, *, sparse=None, rng=None, retries=2):
    """Quotient by Schur complements of the square Macaulay matrix (Bondyfalat 2000, Prop. 3 and Alg. 2).

    One LU factorisation of D (dense, or ``splu`` when large) serves all n operators M_{x_i} = A_i − B D⁻¹
    C_i:
    only the f_0-columns (A, C) depend on the linear form f_0. When D is singular although the system may be
    generic in other coordinates, a random orthogonal change of variables x = Q y is tried (spec §2.3 step 9
    [R]) and M_{x_i} = Σ_j Q_ij M_{y_j}.

    Raises
    ------
    SingularBlockError
        When D stays singular (roots at infinity, Remark 4).
    """

    gens = _core.as_gens(gens)
    t = _core.terms(polys, gens)
    try:
        return _schur_quotient(t, gens, sparse)
    except SingularBlockError:
        if retries == 0 or _infinite_roots(t, gens):
            raise
    rng = np.random.default_rng(rng)
    n = len(gens)
    for _ in range(retries):
        q, _ = np.linalg.qr(rng.standard_normal((n, n)))
        try:
            quo = _schur_quotient(_linear_change(t, n, q), gens, sparse)
        except SingularBlockError:
            continue
        quo.mult = [sum(q[i, j] * quo.mult[j] for j in range(n)) for i in range(n)]
        quo.info["change_of_variables"] = q
        return quo
    raise SingularBlockError("D is singular in random coordinates too: the system has roots at infinity")


def _infinite_roots(t, gens):
    from .resultants import has_roots_at_infinity

    floats = [{m: FLOAT.convert(c) for m, c in p.items()} for p in t]
    return has_roots_at_infinity(floats, gens, tol=1e-12)


def _schur_quotient(polys, gens, sparse):
    """Quotient by Schur complements of the square Macaulay matrix (Bondyfalat 2000, Prop. 3 and Alg. 2).

    One LU factorisation of D (dense, or ``splu`` when large) serves all n operators M_{x_i} = A_i − B D⁻¹
    C_i:
    only the f_0-columns (A, C) depend on the linear form f_0.

    Raises
    ------
    SingularBlockError
        When D is singular (roots at infinity, Remark 4).
    """

    n = len(gens)
    e1 = tuple(1 if i == 0 else 0 for i in range(n))
    mac = macaulay_matrix(polys, gens, f0={e1: 1.0}, format="sparse")
    delta, size = mac.delta, mac.size
    s = mac.matrix.tocsc()
    b, d = s[:delta, delta:], s[delta:, delta:]
    index = {m: k for k, m in enumerate(mac.rows)}
    cblocks = []
    for i in range(n):
        ei = tuple(1 if k_ == i else 0 for k_ in range(n))
        rows = [index[_core.add_exp(a, ei)] for a in mac.basis]
        cblocks.append(sps.csc_matrix((np.ones(delta), (rows, range(delta))), shape=(size, delta)))
    rhs = sps.hstack([c[delta:] for c in cblocks]).toarray()
    use_sparse = size > 300 if sparse is None else sparse
    try:
        if use_sparse:
            sol = _linalg.SparseLU(d, mac.d_order()).solve(rhs)  # almost no fill in the degree order
        else:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", sla.LinAlgWarning)
                lu = sla.lu_factor(d.toarray(), check_finite=True)
            if np.min(np.abs(np.diag(lu[0]))) == 0:
                raise np.linalg.LinAlgError("singular")
            sol = sla.lu_solve(lu, rhs)
    except (RuntimeError, np.linalg.LinAlgError, ValueError) as exc:
        raise SingularBlockError(f"D is singular ({exc}): the system has roots at infinity?") from None
    if not np.all(np.isfinite(sol)):
        raise SingularBlockError("D is numerically singular: the system has roots at infinity?")
    # ‖D‖₁ ‖D⁻¹ e_j‖₁ ≤ cond₁(D) for the unit columns e_j of the right-hand side: a lower bound of the
    # condition number at no cost. An exactly singular D (roots at infinity) rounds to a pivot of ~ε
    # instead of 0, and its "M" then has spurious roots (found by tests/property/test_solve_system.py:
    # dimension 6 returned for 3 affine roots)
    cond = abs(d).sum(axis=0).max() * np.abs(sol).sum(axis=0).max() if sol.size else 0.0
    if cond * np.finfo(float).eps * size > 1:
        raise SingularBlockError(f"D is numerically singular (condition ≥ {cond:.1e}): roots at infinity?")
    mult = []
    for i in range(n):
        a = cblocks[i][:delta].toarray()
        mult.append(a - b @ sol[:, i * delta : (i + 1) * delta])
    unit = np.zeros(delta)
    unit[mac.basis.index(tuple([0] * n))] = 1.0
    info = {"N": size, "nnz": mac.nnz(), "macaulay": mac}
    return Quotient(mac.basis, mult, unit, "macaulay", mac.nu, info)


def _rank(s, tol):
    return int(np.sum(s > tol * s[0])) if len(s) and s[0] > 0 else 0


def nullspace_quotient(polys, gens, *, max_degree=None, max_size=4000, tol=1e-9, exact=None):
    """Quotient from the null space of a Macaulay matrix of multiples (spec §2.8 [R] step 4, generalised).

    At degree d, N = left null space of [x^α f_i]; r_k = rank of N on the monomials of degree ≤ k. When
    r_k = r_{k+1} (the "gap": roots at infinity live in higher degrees only) the evaluation vectors of the
    δ = r_k affine roots, restricted to degree ≤ k+1, span the column space Z; a normal set B ⊂ degree ≤ k
    comes from QR with column pivoting and M_{x_i}ᵀ = Z[x_i B] Z[B]⁻¹ (shift invariance).

    The rank decisions are exact for rational coefficients (``exact=None`` or True): one elimination mod a
    prime of the transposed matrix (multiples kept by the Koszul criterion, :func:`koszul_columns`;
    monomials in decreasing degree) gives every r_k at once (r_k = number of non-pivot monomials of degree
    ≤ k) and an invertible square block; the float null space is computed only at the degree where the gap
    appears, by one sparse LU on that block (or, when it is inaccurate, a QR). Float coefficients (or
    ``exact=False``) decide ranks by SVD with threshold `tol`.

    Raises
    ------
    SolverBudgetError
        When no gap appears up to `max_degree` (or the matrix would exceed `max_size` columns): the route
        says so and claims nothing about the dimension.
    InconsistentSystemError
        When the monomial 1 is in the column space (1 ∈ I) at some degree.
    """
    gens = _core.as_gens(gens)
    t = _core.terms(polys, gens)
    n = len(gens)
    if exact is None:
        exact = _core.number_context(t) is EXACT
    degs = sorted((_core.degree(p) for p in t), reverse=True)
    d = max(degs[0] + 1, sum(x - 1 for x in degs[:n]) + 1 if len(degs) >= n else degs[0] + 1)
    last_profile = None
    max_degree = max_degree if max_degree is not None else d + 4
    while d <= max_degree:
        if len(_core.monomials(n, d)) > max_size:
            break
        step = _exact_profile(t, n, d) if exact else _svd_profile(t, gens, d, tol)
        rows, profile = step[0], step[1]
        if profile[-1] == 0:
            raise InconsistentSystemError(
                f"the multiples of degree {d} span every monomial: 1 lies in the ideal"
            )
        if profile[0] == 0:
            raise InconsistentSystemError(f"at degree {d} the monomial 1 is in the ideal: no affine root")
        for k in range(d - 1):
            if profile[k] == profile[k + 1]:
                null = step[2]() if exact else step[2]
                return _shift_quotient(null, rows, np.array([sum(m) for m in rows]), k, profile[k], n, d)
        last_profile = profile
        d += 1
    # no claim about the system: a zero-dimensional one may need a higher degree (katsura-7, noon-5 at
    # degree 7), a positive-dimensional one never shows a gap; the Gröbner route decides
    raise SolverBudgetError(
        "the null space of the Macaulay matrix kept growing with the degree and no rank gap appeared "
        f"up to degree {d - 1} (rank profile {last_profile}, cap max_degree={max_degree}, "
        f"max_size={max_size}): undecided; method='groebner' decides the dimension exactly"
    )


def _svd_profile(t, gens, d, tol):
    """Rows, rank profile r_0..r_d and the (orthonormal) left null space, by SVD."""

    mat, rows, _ = multiples_matrix(t, gens, d)
    mat = np.asarray(mat, dtype=complex if np.iscomplexobj(mat) else float)
    mat = mat / np.maximum(np.linalg.norm(mat, axis=0), 1e-300)
    u, s, _ = np.linalg.svd(mat, full_matrices=mat.shape[1] < mat.shape[0])  # U is N × N either way
    s_full = np.concatenate([s, np.zeros(mat.shape[0] - len(s))])
    null = u[:, _rank(s_full, tol) :]
    degrees = np.array([sum(m) for m in rows])
    profile = [_rank(np.linalg.svd(null[degrees <= k], compute_uv=False), tol) for k in range(d + 1)]
    if null.shape[1] and np.linalg.norm(null[degrees == 0]) < 1e-12:
        profile[0] = 0  # the monomial 1 sees no functional of the null basis: 1 ∈ I
    return rows, profile, null


def _exact_profile(t, n, d):
    """Rows, exact rank profile r_0..r_d (mod a prime) and a function computing the float null space.

    Mᵀ (multiples × monomials, monomials in decreasing degree) is eliminated mod p: its pivot monomials
    are the lexicographically first independent ones, so rank M[deg > k] = #pivots of degree > k and
    r_k = N_k − rank M + rank M[deg > k] = #free monomials of degree ≤ k. The float null space comes from
    one sparse LU on the exact pivots (:func:`_null_by_lu`) or, when that is inaccurate, a QR
    (:func:`_null_by_qr`).
    """
    from . import modular

    rows = _core.monomials(n, d)
    cols = koszul_columns(t, n, d)
    degrees = np.array([sum(m) for m in rows])
    order = np.argsort(-degrees, kind="stable")
    try:
        residues = modular.multiples_mod_p(t, cols, rows, transpose=True, row_order=order)
    except modular.NotModular:  # a denominator divisible by the prime: decide numerically instead
        rows, profile, null = _svd_profile(t, _core_gens(n), d, 1e-9)
        return rows, profile, lambda: null
    piv_cols, piv_rows = modular.column_rank_profile(residues)
    pivots = order[piv_cols]
    free = np.setdiff1d(np.arange(len(rows)), pivots)
    profile = np.cumsum(np.bincount(degrees[free], minlength=d + 1)).tolist()

    def null_space():
        mat = _core.multiples(t, cols, rows, "sparse").tocsc()
        mat = mat @ sps.diags(1.0 / np.maximum(sps.linalg.norm(mat, axis=0), 1e-300))
        null = _null_by_lu(mat, piv_rows, pivots, free)
        if null is None:
            null = _null_by_qr(mat, len(piv_rows))
        return null

    return rows, profile, null_space


def _null_by_lu(mat, piv_rows, pivots, free, tol=1e-12):
    """Left null space Λ[free] = I, Λ[pivots] = −Mᵀ[R, P]⁻¹ Mᵀ[R, free] by one sparse LU (Mᵀ[R, P] is
    invertible mod p, hence over Q); None when its relative residual ‖Mᵀ Λ‖ / ‖Λ‖ exceeds `tol` (the
    exact pivots can be badly conditioned in floats)."""
    mt = mat.T.tocsr()[piv_rows]
    try:
        sol = sps.linalg.splu(mt[:, pivots].tocsc()).solve(mt[:, free].toarray())
    except RuntimeError:
        return None
    null = np.zeros((mat.shape[0], len(free)), dtype=sol.dtype)
    null[free] = np.eye(len(free))
    null[pivots] = -sol
    scale = np.abs(null).max()
    if not np.isfinite(scale) or np.abs(mat.T @ null).max() > tol * scale:
        return None
    return null


def _null_by_qr(mat, rank):
    """Orthonormal left null space: col(M) = col(M G) for a random G with `rank` columns (with probability
    1), M G has full column rank with about M's conditioning, so a Householder QR of it (no SVD of all of
    M) spans col(M) by its first `rank` columns of Q, and the last N − rank ones span the null space."""
    mixed = mat @ np.random.default_rng(0).standard_normal((mat.shape[1], rank))
    qr, tau = sla.qr(mixed, mode="raw")[0]
    tail = np.zeros((mat.shape[0], mat.shape[0] - rank), dtype=qr.dtype)
    tail[rank:] = np.eye(tail.shape[1])
    return _apply_q(qr, tau, tail)


def _grevlex_key(e):
    return (sum(e), tuple(-k for k in reversed(e)))


def koszul_columns(t, n, d):
    """Multiples x^α f_i of degree ≤ d without those that the trivial syzygies f_j f_i = f_i f_j make
    redundant: x^α f_i is dropped when the grevlex leading monomial of some f_j, j < i, divides x^α (the
    Koszul criterion of Faugère's F5). The span of the columns, hence every rank profile and the null
    space, is unchanged: a dropped column is a combination of columns of smaller signature (f_j-multiples,
    or f_i-multiples by smaller monomials), which are kept or dropped in turn.

    Examples
    --------
    >>> t = [{(2, 0): 1, (0, 0): -1}, {(0, 2): 1, (0, 0): -4}]   # x² − 1, y² − 4
    >>> [a for i, a in koszul_columns(t, 2, 4) if i == 1]  # (y² − 4)·x² is gone
    [(0, 0), (0, 1), (1, 0), (0, 2), (1, 1)]
    """
    leads = np.array([max(p, key=_grevlex_key) for p in t], dtype=np.int64).reshape(len(t), n)
    cols = []
    for i, p in enumerate(t):
        alphas = _core.monomials(n, d - _core.degree(p))
        if not alphas:
            continue
        exps = np.array(alphas, dtype=np.int64).reshape(-1, n)
        divisible = np.zeros(len(alphas), dtype=bool)
        for j in range(i):
            divisible |= np.all(exps >= leads[j], axis=1)
        cols += [(i, a) for a, drop in zip(alphas, divisible, strict=True) if not drop]
    return cols


def _apply_q(qr, tau, c):
    """Q @ c for Q given by Householder reflectors (LAPACK ``ormqr``/``unmqr``)."""
    name = "unmqr" if np.iscomplexobj(qr) else "ormqr"
    (func,) = sla.get_lapack_funcs((name,), (qr, c))
    out, _, info = func("L", "N", qr, tau, c, lwork=max(1, c.shape[1]) * 64)
    if info != 0:
        raise IllPosedError(f"LAPACK {name} failed (info = {info})")
    return out


def _core_gens(n):
    return tuple(sp.symbols(f"_z0:{n}"))


def _shift_quotient(null, rows, degrees, k, delta, n, d):
    low = degrees <= k + 1
    u, _, _ = np.linalg.svd(null[low], full_matrices=False)
    z = u[:, :delta]
    sub_rows = [m for m, keep in zip(rows, low, strict=True) if keep]
    index = {m: i for i, m in enumerate(sub_rows)}
    cand = [i for i, m in enumerate(sub_rows) if sum(m) <= k]
    _, _, piv = sla.qr(z[cand].T, mode="economic", pivoting=True)
    b_idx = [cand[p] for p in piv[:delta]]
    basis = [sub_rows[i] for i in b_idx]
    zb_inv = np.linalg.inv(z[b_idx])
    mult = []
    for i in range(n):
        ei = tuple(1 if k_ == i else 0 for k_ in range(n))
        shifted = [index[_core.add_exp(m, ei)] for m in basis]
        mult.append((z[shifted] @ zb_inv).T)  # Mᵀ = Z[x_i B] Z[B]⁻¹
    unit = z[index[tuple([0] * n)]] @ zb_inv
    info = {"gap": k, "N": len(rows), "corank": null.shape[1]}
    return Quotient(basis, mult, unit, "nullspace", d, info)
