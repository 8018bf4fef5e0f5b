"""Solving zero-dimensional systems from multiplication operators (Bondyfalat 2000, Algs. 1 and 2).

Two routes build the operators M_{x_i} on a quotient basis:

* ``"macaulay"``: the thesis's route, Schur complements M = A − B D⁻¹ C of the square Macaulay matrix
  (Prop. 3). D does not depend on f_0, so one factorisation of D gives M_{x_i} for every variable and
  M_{f0} = u_0 I + Σ u_i M_{x_i} for any linear form. It needs no roots at infinity.
* ``"nullspace"``: the null space of a Macaulay matrix of multiples at a degree high enough, a normal set
  by QR with column pivoting and shift-invariance; it works with roots at infinity (eco, cyclic, noon) and
  is the route of §1.4 (over-determined systems). For rational coefficients the degree and every rank are
  decided exactly, modulo a prime (:mod:`.modular`), on the multiples that the Koszul criterion keeps; the
  float null space is then computed once, at the chosen degree.

Then the eigenvectors of M_{f0}ᵀ for a random linear form f_0 are the evaluation vectors (Theorem 1); the
coordinates come from Rayleigh quotients with the M_{x_i}; Newton's method polishes them (float64, or mpmath
at `dps` digits). The count is checked against dim A and the Bézout bound; nothing is dropped silently.
"""

import warnings
from dataclasses import dataclass, field
from math import prod

import mpmath
import numpy as np
import scipy.linalg as sla
import scipy.sparse as sps
import scipy.sparse.linalg  # noqa: F401  (sps.linalg)
import sympy as sp

from symnum import errors
from symnum.errors import SymnumError

from . import _core, _linalg
from .resultants import macaulay_matrix


class SolverError(SymnumError, ValueError):
    """The system cannot be solved as posed; the message says why."""


class PositiveDimensionalError(SolverError):
    """The solution set has positive dimension (infinitely many roots)."""


class InconsistentSystemError(SolverError):
    """The system has no (affine) root: 1 lies in the ideal."""


class IllPosedError(SolverError):
    """The numerical method could not decide (no clear rank gap, roots not recovered to tolerance)."""


class SolverBudgetError(SolverError):
    """A route reached its cap (degree, matrix size or time) before deciding: nothing is claimed about the
    system; another route (``method="groebner"``, a larger budget) may decide it."""


class InputError(errors.InputError, SolverError):
    """An equation is not a polynomial with finite numeric coefficients in the unknowns; the message names
    it (index and expression). A :class:`symnum.errors.InputError` and a :class:`SolverError`."""


# ---------------------------------------------------------------------------------------------------------
# Evaluation of a system (values, Jacobian, backward error) for float and mpmath roots.


class PolyEval:
    """Batched evaluation of f_1..f_m and their Jacobian at points (k, n), complex or mpmath (object).

    Built once from the term dicts: exponent matrix and coefficients; no code generation needed here.
    """

    def __init__(self, polys_terms, n):
        self.n = n
        self.exps = [np.array(list(t), dtype=np.int64).reshape(-1, n) for t in polys_terms]
        self.coeffs = [list(t.values()) for t in polys_terms]
        self.cfloat = [
            np.array([_core.to_number(c, "float") for c in cs], dtype=complex) for cs in self.coeffs
        ]
        self._stacked = None

    def _float_layout(self):
        """Every term of F and of J stacked (exponents, coefficients, output slot), for complex points:
        a handful of numpy calls per evaluation instead of one per equation and unknown."""
        if self._stacked is None:
            m, n = len(self.exps), self.n
            rows_f = [(e, c, i) for i, (es, cs) in enumerate(zip(self.exps, self.cfloat, strict=True))
                      for e, c in zip(es, cs, strict=True)]  # fmt: skip
            rows_j = []
            for e, c, i in rows_f:
                for j in np.flatnonzero(e):
                    d = e.copy()
                    d[j] -= 1
                    rows_j.append((d, c * e[j], i * n + j))
            self._stacked = tuple(_stack(rows, size) for rows, size in ((rows_f, m), (rows_j, m * n)))
        return self._stacked

    def _powers(self, x, e):
        # x: (k, n) → (k, T) values of the monomials x^e
        return np.prod(x[:, None, :] ** e[None, :, :], axis=2)

    def values(self, x):
        if x.dtype != object:
            return _stacked_eval(x, *self._float_layout()[0])
        return np.stack([self._powers(x, e) @ c for e, c in zip(self.exps, self._c(x), strict=True)], axis=1)

    def scale(self, x):
        """Σ_α |c_α| ρ^{|α|} with ρ = max(1, ‖x‖_∞) per equation: the denominator of the backward error.

        (Σ |c_α||x^α| would vanish at a root where every term of an equation is zero.)
        """
        rho = np.maximum(1.0, np.max(np.abs(x), axis=1).astype(float))
        return np.stack(
            [
                (rho[:, None] ** e.sum(axis=1)[None]) @ np.abs(np.array(c, dtype=complex))
                for e, c in zip(self.exps, self._c(x), strict=True)
            ],
            axis=1,
        )

    def jacobian(self, x):
        k = x.shape[0]
        if x.dtype != object:
            return _stacked_eval(x, *self._float_layout()[1]).reshape(k, len(self.exps), self.n)
        out = np.zeros((k, len(self.exps), self.n), dtype=x.dtype if x.dtype == object else complex)
        for i, (e, c) in enumerate(zip(self.exps, self._c(x), strict=True)):
            for j in range(self.n):
                de = e.copy()
                factor = de[:, j].copy()
                de[:, j] = np.maximum(de[:, j] - 1, 0)
                out[:, i, j] = self._powers(x, de) @ (np.asarray(c) * factor)
        return out

    def _c(self, x):
        if x.dtype == object:
            return [np.array([_core.to_number(c, "mpmath") for c in cs], dtype=object) for cs in self.coeffs]
        return self.cfloat

    def backward_error(self, x):
        """max_i |f_i(x)| / Σ_α |c_{i,α}| ρ^{|α|}, ρ = max(1, ‖x‖_∞): the relative backward error."""
        v = np.abs(self.values(x)).astype(float)
        s = np.abs(self.scale(x)).astype(float)
        return np.max(v / np.maximum(s, np.finfo(float).tiny), axis=1)


def _stack(rows, size):
    """(exponents (R, n), (R, size) coefficient matrix: dense when small, else sparse) of the terms
    (exponent, coefficient, slot)."""
    exps = np.array([r[0] for r in rows], dtype=np.int64).reshape(len(rows), -1)
    slots = np.array([r[2] for r in rows], dtype=np.int64)
    values = np.array([r[1] for r in rows], dtype=complex)
    if len(rows) * size <= 4_000_000:
        coef = np.zeros((len(rows), size), dtype=complex)
        coef[np.arange(len(rows)), slots] = values
    else:
        coef = sps.csr_matrix((values, (np.arange(len(rows)), slots)), shape=(len(rows), size))
    return exps, coef


def _stacked_eval(x, exps, coef):
    """Σ_terms c x^e into each slot, at complex points x (k, n): the monomials from a table of powers."""
    x = np.asarray(x, dtype=complex)
    if exps.shape[0] == 0:
        return np.zeros((x.shape[0], coef.shape[1]), dtype=complex)
    mono = np.ones((x.shape[0], exps.shape[0]), dtype=complex)
    for j, top in enumerate(exps.max(axis=0)):
        if top:
            mono *= (x[:, j : j + 1] ** np.arange(top + 1))[:, exps[:, j]]
    return mono @ coef if isinstance(coef, np.ndarray) else np.asarray((coef.T @ mono.T).T)


def newton_polish(evaluator, roots, iterations=8, dps=None):
    """Newton's method on the (square or over-determined, least-squares) system, batched over the roots.

    A step is kept only if it lowers the residual, so a root cannot jump to a neighbour's basin.
    With `dps`, the iterations run in mpmath at that many digits (roots returned as an object array).

    Returns
    -------
    roots, last step sizes (k,)
    """
    if dps is not None:
        return _newton_mpmath(evaluator, roots, iterations, dps)
    x = np.array(roots, dtype=complex)
    step = np.full(len(x), np.inf)
    res = np.linalg.norm(evaluator.values(x), axis=1)
    for _ in range(iterations):
        jac, val = evaluator.jacobian(x), evaluator.values(x)
        try:
            dx = (
                np.linalg.lstsq(jac[0], val[0], rcond=None)[0][None]
                if len(x) == 1
                else _batched_lstsq(jac, val)
            )
        except np.linalg.LinAlgError:
            break
        trial = x - dx
        new_res = np.linalg.norm(evaluator.values(trial), axis=1)
        ok = np.isfinite(new_res) & (new_res <= res)
        x[ok], res[ok] = trial[ok], new_res[ok]
        size = np.linalg.norm(dx, axis=1)
        # a rejected step still measures convergence: at a root already accurate to rounding every step
        # of size ~ε raises the residual a little, and the root is converged, not "step = inf" (found by
        # tests/property/test_solve_system.py: exact roots of linear-then-quadratic systems were not
        # certified)
        step = np.where(ok, size, np.fmin(step, size))
        if np.all(~ok | (step <= 1e-15 * (1 + np.linalg.norm(x, axis=1)))):
            break
    return x, step


def _batched_lstsq(jac, val):
    m, n = jac.shape[1:]
    if m == n:
        try:
            return np.linalg.solve(jac, val[..., None])[..., 0]
        except np.linalg.LinAlgError:
            pass
    return np.stack([np.linalg.lstsq(j, v, rcond=None)[0] for j, v in zip(jac, val, strict=True)])


def _newton_mpmath(evaluator, roots, iterations, dps):
    with mpmath.workdps(dps):
        x = np.array(
            [[mpmath.mpc(complex(v)) if not isinstance(v, mpmath.mpc) else v for v in r] for r in roots],
            dtype=object,
        )
        step = np.zeros(len(x))
        for k in range(len(x)):
            point = x[k : k + 1]
            for _ in range(iterations + int(np.log2(max(dps / 15, 1))) + 2):
                jac = mpmath.matrix(evaluator.jacobian(point)[0].tolist())
                val = mpmath.matrix(evaluator.values(point)[0].tolist())
                if jac.rows == jac.cols:
                    dx = mpmath.lu_solve(jac, val)
                else:
                    dx = mpmath.qr_solve(jac, val)[0]
                point = point - np.array([[dx[i] for i in range(dx.rows)]], dtype=object)
                step[k] = float(mpmath.norm(dx))
                if step[k] < mpmath.mpf(10) ** (-dps + 5):
                    break
            x[k] = point[0]
    return x, step


# ---------------------------------------------------------------------------------------------------------
# Quotients: multiplication operators M_{x_1}..M_{x_n} on a basis.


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
            term = {tuple([0] * n): _core.to_number(c, "float")}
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
    from .quotient import SingularBlockError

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

    floats = [{m: _core.to_number(c, "float") for m, c in p.items()} for p in t]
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
    from .quotient import SingularBlockError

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
        exact = _core.kind_of(t) == "exact"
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
    from .quotient import multiples_matrix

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
        mat = _core.multiples(t, cols, rows, "float", "sparse").tocsc()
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


# ---------------------------------------------------------------------------------------------------------
# The solver.

CONVERGED = 1e-8  # last Newton step, relative to 1 + |ζ|, for a root to be certified
MAX_CONDITION = 1e12  # Jacobian condition number beyond which a simple root is not certified


@dataclass
class Solutions:
    """All roots found, with their quality figures (DESIGN.md "honest numerics").

    Attributes
    ----------
    roots : numpy.ndarray, complex (k, n)
        Distinct roots, coordinates in the order of ``gens``.
    residuals : numpy.ndarray (k,)
        Relative backward error max_i |f_i(ζ)| / Σ_α |c_{i,α}| ρ^{|α|}, ρ = max(1, ‖ζ‖_∞).
    condition : numpy.ndarray (k,)
        Condition number of the root for the backward error of :attr:`residuals`: a root of a system
        perturbed by a relative backward error η moves by at most ≈ ``condition · η · ρ``
        (ρ = max(1, ‖ζ‖_∞)); ``√n ‖(D⁻¹ J)⁻¹‖₂ / ρ`` with J the Jacobian and D the equations' scales
        Σ_α |c_α| ρ^{|α|}, so that multiplying an equation by a constant does not change it. inf at a
        multiple root.
    multiplicity : numpy.ndarray of int (k,)
        Multiplicity of each root in the quotient; they add up to :attr:`dimension`.
    certified : numpy.ndarray of bool (k,)
        Simple root, residual ≤ tol, Newton converged and isolated from the other roots. Also
        :attr:`mask` (the name every batched symnum result uses); :attr:`reason` says why a root is not.
    dimension : int
        dim A = number of roots counted with multiplicity (the quotient dimension).
    bezout : int
        Π d_i (square systems).
    method : str
    roots_mp : numpy.ndarray of mpmath numbers or None
        The roots at `dps` digits when mpmath polishing was asked for.
    steps : numpy.ndarray (k,) or None
        Size of the last Newton step of each root (inf when not polished or a basin jump).
    tol : float or None
        The backward-error threshold of :attr:`certified`.
    radius : numpy.ndarray (k,) or None
        Half-width r of the box ζ ± r (real and imaginary part of every coordinate) that the Krawczyk
        test (:mod:`.certify`) proved to hold exactly one root, disjoint from the other boxes; inf where
        it did not. After :meth:`real_roots` the boxes are real intervals (:attr:`boxes`).
    info : dict
        How the result was obtained (``fallback``: why ``auto`` left the matrix routes; ``msolve``: the
        external run; ``real``: the real-root isolation).
    """

    roots: np.ndarray
    residuals: np.ndarray
    condition: np.ndarray
    multiplicity: np.ndarray
    certified: np.ndarray
    gens: tuple
    dimension: int
    bezout: int
    method: str
    roots_mp: object = None
    quotient: object = field(default=None, repr=False)
    steps: np.ndarray = field(default=None, repr=False)
    tol: float = None
    radius: np.ndarray = field(default=None, repr=False)
    info: dict = field(default_factory=dict, repr=False)

    def __len__(self):
        return len(self.roots)

    @property
    def mask(self):
        """True for a certified root (:attr:`certified`): the validity convention of symnum's results."""
        return self.certified

    @property
    def reason(self):
        """Why each root is not certified ("" where it is): multiplicity, residual, Newton, condition."""
        out = []
        for i in range(len(self)):
            why = []
            if self.multiplicity[i] > 1:
                why.append(f"multiple root (multiplicity {int(self.multiplicity[i])})")
            if self.tol is not None and not self.residuals[i] <= self.tol:
                why.append(f"residual {self.residuals[i]:.2g} > tol {self.tol:.2g}")
            if self.steps is not None and self.multiplicity[i] == 1:
                scale = 1 + np.linalg.norm(self.roots[i])
                if not self.steps[i] <= CONVERGED * scale:
                    why.append(f"Newton did not converge (last step {self.steps[i]:.2g})")
            if self.multiplicity[i] == 1 and not self.condition[i] < MAX_CONDITION:
                why.append(f"ill-conditioned (Jacobian condition {self.condition[i]:.2g})")
            near = self._cluster_size(i)
            if near > 1:
                why.append(
                    f"{near} uncertified roots within 1e-2 of each other: a multiple root or a cluster?"
                )
            if self.radius is not None and self.multiplicity[i] == 1 and not np.isfinite(self.radius[i]):
                why.append("the Krawczyk test proved no box holding exactly this root")
            if not self.certified[i] and not why:
                why.append("not certified")
            out.append("; ".join(why))
        return np.array(out if out else [], dtype=str)

    def _cluster_size(self, i):
        """Number of uncertified roots within 1e-2 (1 + |ζ_i|) of root ``i`` (itself included; 0 if it is
        certified): the eigenvalues of an m-fold root spread by ≈ ε^{1/m}, often beyond the 1e-5 at which
        they are merged into one root of multiplicity m."""
        if self.certified[i]:
            return 0
        dist = np.abs(self.roots - self.roots[i]).max(axis=1)
        return int(np.sum(~self.certified & (dist <= 1e-2 * (1 + np.abs(self.roots[i]).max()))))

    @property
    def boxes(self):
        """(k, n, 2) lower and upper ends of the real parts' intervals ζ ± r (nan where not proven)."""
        r = np.where(np.isfinite(self.radius), self.radius, np.nan)[:, None]
        return np.stack([self.roots.real - r, self.roots.real + r], axis=-1)

    def real_roots(self):
        """The real roots only, each in a box proven to hold exactly one root, which is real.

        A root whose imaginary parts are within 1e-6 (1 + |ζ|) of 0 is tested by the Krawczyk test
        centred on its real part (:func:`.certify.krawczyk` with ``real=True``: the unique root of a box
        symmetric under conjugation is real). A root is left out only when its certified complex box
        misses the real axis (proven non-real); undecided roots stay, uncertified, with the reason.
        ``info["real"]["complete"]`` is True when every root kept is proven real (with the count of all
        roots equal to :attr:`dimension`, the list is then every real root).
        """
        from . import certify

        t = self.info["terms"]
        rad = self.radius if self.radius is not None else np.full(len(self), np.inf)
        scale = 1 + np.abs(self.roots).max(axis=1) if len(self) else np.zeros(0)
        near = np.all(np.abs(self.roots.imag) <= 1e-6 * scale[:, None], axis=1)
        nonreal = np.isfinite(rad) & np.any(np.abs(self.roots.imag) > rad[:, None], axis=1)
        keep = np.flatnonzero(~nonreal)
        roots = self.roots[keep].copy()
        proven, radius = certify.krawczyk(t, roots.real, real=True)
        proven &= near[keep] & (self.multiplicity[keep] == 1)
        radius[~proven] = np.inf
        proven &= certify.disjoint(roots.real.astype(complex), np.where(proven, radius, 0.0))
        radius[~proven] = np.inf
        roots[proven] = roots[proven].real
        certified = proven & (self.residuals[keep] <= self.tol)
        info = dict(self.info)
        info["real"] = {"complete": bool(proven.all()), "left_out": int(len(self) - len(keep))}
        return Solutions(
            roots,
            self.residuals[keep],
            self.condition[keep],
            self.multiplicity[keep],
            certified,
            self.gens,
            self.dimension,
            self.bezout,
            self.method,
            None if self.roots_mp is None else self.roots_mp[keep],
            self.quotient,
            None if self.steps is None else self.steps[keep],
            self.tol,
            radius,
            info,
        )

    def real(self, tol=1e-8):
        """Mask of the real roots (all imaginary parts ≤ tol·(1 + |ζ|))."""
        scale = 1 + np.abs(self.roots).max(axis=1)
        return np.all(np.abs(self.roots.imag) <= tol * scale[:, None], axis=1)

    def __repr__(self):
        return (
            f"Solutions({len(self)} roots, dimension {self.dimension}, "
            f"{int(self.certified.sum())} certified, "
            f"max residual {np.max(self.residuals, initial=0):.1e}, method={self.method!r})"
        )


def _eliminate_linear(polys, gens):
    """Use the degree-1 equations to eliminate variables (largest pivot), keeping the back-substitutions."""
    polys = [sp.expand(p.as_expr() if isinstance(p, sp.Poly) else p) for p in polys]
    gens = list(gens)
    subs = []
    while True:
        lin = [p for p in polys if sp.Poly(p, *gens).total_degree() == 1] if gens else []
        if not lin:
            return polys, gens, subs
        p = lin[0]
        poly = sp.Poly(p, *gens)
        coeffs = [poly.coeff_monomial(g) for g in gens]
        k = max(range(len(gens)), key=lambda i: abs(complex(coeffs[i])))
        var = gens[k]
        expr = sp.expand(-(p - coeffs[k] * var) / coeffs[k])
        polys = [sp.expand(q.subs(var, expr)) for q in polys if q is not p]
        gens.pop(k)
        subs.append((var, expr))
        for q in polys:
            if q != 0 and q.is_number:
                raise InconsistentSystemError(f"the linear equations imply {q} = 0")
        polys = [q for q in polys if q != 0]


def _back_substitute(roots, reduced, subs, gens):
    values = {g: roots[:, i] for i, g in enumerate(reduced)}
    for var, expr in reversed(subs):
        if not values:  # a linear system: the last variable eliminated is a constant
            values[var] = np.full(len(roots), complex(_core.to_number(expr, "float")))
            continue
        t = _core.terms([expr], list(values))[0]
        keys = list(values)
        out = np.zeros(len(roots), dtype=complex)
        for m, c in t.items():
            term = np.full(len(roots), complex(_core.to_number(c, "float")))
            for g, e in zip(keys, m, strict=True):
                term = term * values[g] ** e
            out = out + term
        values[var] = out
    return np.stack([values[g] for g in gens], axis=1) if len(roots) else np.zeros((0, len(gens)), complex)


_NOT_FINITE = (sp.nan, sp.oo, -sp.oo, sp.zoo)


def _finite_number(c):
    try:
        v = complex(c)
    except (TypeError, ValueError):
        return False
    return bool(np.isfinite(v.real) and np.isfinite(v.imag))


def _check_equation(i, f, gens):
    """InputError naming equation `i` unless it is a polynomial in `gens` with finite numeric coefficients."""
    if isinstance(f, str):
        raise InputError(f"equation {i} is text ({f!r}): text is not parsed; give a sympy expression")
    if isinstance(f, dict):
        for m, c in f.items():
            if len(tuple(m)) != len(gens) or min(tuple(m), default=0) < 0:
                raise InputError(f"equation {i}: exponent {m} does not fit the {len(gens)} unknowns")
            if not _finite_number(c):
                raise InputError(
                    f"equation {i}: coefficient {c!r} of the monomial {m} is not a finite number"
                )
        return
    expr = f.as_expr() if isinstance(f, sp.Poly) else f
    if isinstance(expr, (int, float, complex, np.number, mpmath.mpf, mpmath.mpc)):
        if not _finite_number(expr):
            raise InputError(f"equation {i} is the non-finite number {expr!r}")
        return
    if not isinstance(expr, sp.Basic):
        raise InputError(f"equation {i} ({expr!r}) is not a sympy expression, Poly, number or term dict")
    bad = [a for a in expr.atoms(sp.Number) if a in _NOT_FINITE or (a.is_Float and not _finite_number(a))]
    if bad or any(expr.has(v) for v in _NOT_FINITE):
        raise InputError(
            f"equation {i} ({expr}) has a non-finite coefficient ({bad[0] if bad else 'nan/oo'})"
        )
    unknown = expr.free_symbols - set(gens)
    if unknown:
        names = ", ".join(sorted(map(str, unknown)))
        raise InputError(
            f"equation {i} ({expr}) contains {names}, which are not unknowns ({', '.join(map(str, gens))}); "
            "substitute numbers for parameters first"
        )
    if not expr.is_polynomial(*gens):
        raise InputError(f"equation {i} ({expr}) is not a polynomial in {', '.join(map(str, gens))}")


def _check_input(polys, gens):
    """Validated term dicts of the nonzero equations (InputError names a bad one); a nonzero constant
    equation is an exact InconsistentSystemError. No claim about the dimension is made here."""
    try:
        gens = _core.as_gens(gens)
    except TypeError as exc:
        raise InputError(f"gens: {exc}") from None
    if isinstance(polys, (str, sp.Basic, dict)):
        raise InputError("polys must be a sequence of equations (a list of sympy expressions)")
    polys = list(polys)
    for i, f in enumerate(polys):
        _check_equation(i, f, gens)
    try:
        t = _core.terms(polys, gens)
    except (TypeError, ValueError) as exc:
        raise InputError(f"the equations could not be read as polynomials in {gens}: {exc}") from None
    for i, p in enumerate(t):
        if p and _core.degree(p) == 0:
            raise InconsistentSystemError(f"equation {i} is the nonzero constant {polys[i]}: no root")
    t = [p for p in t if p]
    if not t:
        raise PositiveDimensionalError(
            f"every equation is zero: the solution set is all of C^{len(gens)} (dimension {len(gens)})"
        )
    return gens, t


def quotient(polys, gens, method="auto"):
    """The quotient (operators M_{x_i}) of a zero-dimensional system, by ``"macaulay"`` or ``"nullspace"``.

    The expensive, seed-independent part of :func:`solve_system`. Linear equations must already be
    eliminated for ``"macaulay"`` on non-square input.
    """
    from .quotient import SingularBlockError

    gens, t = _check_input(polys, gens)
    square = len(t) == len(gens)
    if method == "macaulay" or (method == "auto" and square):
        if not square:
            raise SolverError("method='macaulay' needs a square system (n equations in n unknowns)")
        try:
            return schur_quotient(t, gens)
        except SingularBlockError:
            if method == "macaulay":
                raise
    if method not in ("auto", "nullspace", "macaulay"):
        raise ValueError(f"method must be 'auto', 'macaulay' or 'nullspace', got {method!r}")
    return nullspace_quotient(t, gens)


METHODS = ("auto", "macaulay", "nullspace", "groebner", "msolve")
#: `auto` takes the thesis's Macaulay route when the square Macaulay matrix has at most this many rows
#: (measured with benchmarks/polys.py --families, CPU s: at katsura-5's 462 rows the two routes are even,
#: 0.16 and 0.14; beyond, the Gröbner route wins: katsura-6, 1716 rows, Macaulay 2.7 s against 0.8 s)
AUTO_MACAULAY_SIZE = 500


def solve_system(
    polys,
    gens,
    method="auto",
    *,
    rng=None,
    polish=True,
    dps=None,
    tol=1e-10,
    linear_form=None,
    real=False,
    budget=None,
):
    """All roots of a zero-dimensional polynomial system (Bondyfalat 2000, Algs. 1 and 2).

    Parameters
    ----------
    polys : sequence of sympy expressions (rational, float or mpmath coefficients), Polys or term dicts
    gens : sequence of sympy Symbols
    method : {"auto", "macaulay", "nullspace", "groebner", "msolve"}
        ``macaulay`` is the thesis's route (Schur complement of the Macaulay matrix, Prop. 3);
        ``nullspace`` the null space of a matrix of multiples (§1.4); ``groebner`` the multiplication
        matrices from a reduced Gröbner basis over ℚ (:mod:`.gbsolve`), which also decides the dimension
        exactly; ``msolve`` the external msolve program (:mod:`.msolve`, optional). ``auto`` takes the
        Macaulay route for small square systems (:data:`AUTO_MACAULAY_SIZE`) and verifies it, falling back
        to the null-space and then the Gröbner route; larger systems go to msolve when it is installed
        (``info["delegated"] == "msolve"``; ``SYMNUM_MSOLVE=off`` switches that off), else to the Gröbner
        route.
    rng : seed or numpy Generator
        For the random linear form f_0 (the eigenproblem of M_{f0}ᵀ).
    polish : bool
        Newton polishing of every root (float64; mpmath at `dps` digits when `dps` is given).
    tol : float
        Backward-error threshold for a root to be certified.
    linear_form : sequence of n + 1 numbers, optional
        Coefficients (u_0, u_1..u_n) of f_0 instead of a random one; when its values collide at two
        different roots, a random form is used instead.
    real : bool
        Only the real roots, each in a box proven (Krawczyk test centred on the real axis) to hold exactly
        one root, which is real (:attr:`Solutions.boxes`); roots that are neither proven real nor proven
        non-real are kept, uncertified, with the reason.
    budget : float, optional
        CPU seconds for the Gröbner basis; SolverBudgetError when it runs out.

    Returns
    -------
    Solutions

    Raises
    ------
    InputError
        An equation is not a polynomial with finite coefficients in `gens` (the message names it).
    PositiveDimensionalError, InconsistentSystemError
        Only when proven: a reduced Gröbner basis over ℚ of Hilbert dimension > 0 (named in the message),
        or {1}.
    SolverBudgetError
        A route reached its cap without deciding (nothing is claimed about the system).
    IllPosedError

    Examples
    --------
    Example 1 (§1.2.3): two double roots, found with their multiplicities.

    >>> x, y = sp.symbols("x y")
    >>> f = 13*x**2 + 8*x*y + 4*y**2 - 8*x - 8*y + 2
    >>> g = x**2 + x*y - x - sp.Rational(1, 6)
    >>> sol = solve_system([f, g], [x, y], rng=0)
    >>> order = np.argsort(sol.roots[:, 0].real)
    >>> sol.roots[order].real.round(6).tolist(), sol.multiplicity[order].tolist(), sol.dimension
    ([[-0.333333, 0.833333], [0.333333, 1.166667]], [2, 2], 4)

    Roots six orders of magnitude apart, by the Gröbner route, each proven by the Krawczyk test:

    >>> sol = solve_system([x**2 - 10**12, y**2 - sp.Rational(1, 10**6) * x], [x, y], method="groebner")
    >>> len(sol), bool(sol.certified.all()), sorted(np.round(sol.roots[:, 1] ** 2, 6).real.tolist())
    (4, True, [-1.0, -1.0, 1.0, 1.0])
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(map(repr, METHODS))}, got {method!r}")
    gens, t = _check_input(polys, gens)
    if method == "msolve":
        from . import msolve

        out = msolve.solve(t, gens, polish=polish, tol=tol)
    elif method == "auto" and dps is None and _wants_msolve(t, gens):

        def fallback(why):
            return _solve_matrices(t, gens, "groebner", rng, polish, dps, tol, linear_form, budget, why)

        out = _delegate(t, gens, polish, tol, fallback)
    else:
        out = _solve_matrices(t, gens, method, rng, polish, dps, tol, linear_form, budget)
    return out.real_roots() if real else out


def _wants_msolve(t, gens):
    """`auto` beyond the Macaulay size with msolve installed and real rational coefficients (decided on
    the input as given, before the SymPy elimination and balancing that msolve does not need)."""
    from . import msolve

    big = len(t) >= len(gens) and _macaulay_size(t, gens) > AUTO_MACAULAY_SIZE
    return big and msolve.available() and _is_exact(t, gens)


def _solve_matrices(t, gens, method, rng, polish, dps, tol, linear_form, budget, why=None):
    from . import gbsolve
    from .quotient import SingularBlockError

    exprs = [sum(_core_expr(p, gens)) for p in t]
    reduced, rgens, subs = _eliminate_linear(exprs, gens)
    if not rgens:
        roots = _back_substitute(np.zeros((1, 0), complex), [], subs, gens)
        return _finish(roots, np.ones(1, int), t, gens, 1, polish, dps, tol, "linear", None, 1)
    if any(sp.Poly(q, *rgens).total_degree() == 0 for q in reduced):
        raise InconsistentSystemError("the system reduces to a nonzero constant")
    balanced, sigma = balance(reduced, rgens)
    if linear_form is not None and not subs:
        linear_form = np.asarray(linear_form, dtype=complex) * np.concatenate([[1.0], sigma])
    args = (t, gens, rgens, subs, rng, polish, dps, tol, linear_form, sigma)
    exact = _is_exact(balanced, rgens)

    def by_groebner(why=None):
        if not exact:
            raise SolverError(
                "the Gröbner route needs real rational (or float) coefficients; this system has complex "
                "ones" + (f" ({why})" if why else "")
            )
        try:
            q = gbsolve.groebner_quotient(balanced, rgens, gbsolve.Budget(budget))
        except SolverBudgetError as exc:
            raise gbsolve.modular_verdict(balanced, rgens, exc) from None
        out = _solve_from_quotient(q, *args)
        out.info["basis"] = q.info["basis"]
        if why:
            out.info["fallback"] = why
        return out

    if method == "groebner":
        return by_groebner(why)
    if len(reduced) < len(rgens):  # under-determined: empty or of dimension ≥ n − m; the basis decides
        if exact:
            return by_groebner()
        raise SolverError(
            f"{len(reduced)} equations in {len(rgens)} unknowns with complex coefficients: the solution set "
            "is empty or of positive dimension, and only the Gröbner route (rational coefficients) decides"
        )
    if method == "auto" and exact and _macaulay_size(balanced, rgens) > AUTO_MACAULAY_SIZE:
        return by_groebner()
    try:
        q = quotient(balanced, rgens, method=method)
        out = _solve_from_quotient(q, *args)
        if method == "auto" and q.method == "macaulay" and not _verified(out, tol):
            q = nullspace_quotient(balanced, rgens)
            out = _solve_from_quotient(q, *args)
    except (SolverBudgetError, IllPosedError, InconsistentSystemError, SingularBlockError) as exc:
        # the matrix routes decide ranks numerically (or mod one prime): only an exact basis may claim
        if method == "auto" and exact:
            return by_groebner(f"{type(exc).__name__}: {exc}")
        raise
    if method == "auto" and exact and not out.certified.all():
        # unverified or multiple roots: the Gröbner route has exact multiplicities (x² − 10¹², y² − 10⁻⁶x
        # came back from the Macaulay route as two "double" roots with y = 0)
        return by_groebner("the matrix route left roots uncertified")
    return out


def _delegate(t, gens, polish, tol, by_groebner):
    """`auto` beyond the Macaulay size when msolve is installed (and not switched off by
    ``SYMNUM_MSOLVE=off``). msolve's dimension claims are modular: they are confirmed by the exact basis;
    its failures, multiple and uncertified roots go to the Gröbner route (``by_groebner(why)``)."""
    from . import msolve

    try:
        out = msolve.solve(t, gens, polish=polish, tol=tol)
    except (PositiveDimensionalError, InconsistentSystemError, msolve.MsolveError, SolverBudgetError) as exc:
        return by_groebner(f"msolve: {type(exc).__name__}: {exc}")
    if out.info["msolve"]["degree"] != len(out) or not out.certified.all():
        return by_groebner(
            "msolve's roots: multiple or uncertified ones (the Gröbner route has exact multiplicities)"
        )
    out.info["delegated"] = "msolve"
    return out


def _is_exact(polys, gens):
    from . import gbsolve

    try:
        for p in _core.terms(polys, gens):
            for c in p.values():
                gbsolve.exact_coefficient(c)
    except gbsolve.NotExact:
        return False
    return True


def _macaulay_size(polys, gens):
    """Rows of the square Macaulay matrix: monomials of degree ≤ ν = Σ (d_i − 1) + 1 in n unknowns."""
    from math import comb

    n = len(gens)
    nu = sum(_core.degree(p) - 1 for p in _core.terms(polys, gens)) + 1
    return comb(nu + n, n)


def balance(polys, gens):
    """Scale the unknowns and the equations by powers of two to even out the coefficients' magnitudes.

    With ``x_j = σ_j x'_j`` and equation ``i`` times ``τ_i``, a term ``c x^α`` becomes
    ``τ_i c σ^α x'^α``; the exponents ``log₂ σ_j``, ``log₂ τ_i`` minimise
    ``Σ (log₂|c| + α·log₂ σ + log₂ τ_i)²`` (least squares, rounded to integers, so that rational
    coefficients stay exact and float ones lose nothing). The roots of the original system are ``σ ζ'``.
    When every exponent rounds to 0 the input is returned unchanged.
    The Macaulay and null-space routes decide ranks on these coefficients: a system with coefficients
    from 1e-24 to 1e36 (roots of size 1e4) had its roots lost without it (found by
    tests/property/test_solve_system.py). Returns the scaled expressions and ``σ``.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> scaled, sigma = balance([x**2 - 10**8, x*y - 10**8], [x, y])
    >>> sigma.tolist(), scaled
    ([8192.0, 8192.0], [x**2/2 - 390625/524288, x*y/2 - 390625/524288])
    """
    gens = list(gens)
    t = _core.terms(polys, gens)
    rows = [m for p in t for m in p]
    if not rows:
        return polys, np.ones(len(gens))
    logs = [_log2_abs(c) for p in t for c in p.values()]
    eq = np.repeat(np.arange(len(t)), [len(p) for p in t])
    a = np.zeros((len(rows), len(gens) + len(t)))
    a[:, : len(gens)] = np.array(rows, dtype=float)
    a[np.arange(len(rows)), len(gens) + eq] = 1.0
    sol = np.linalg.lstsq(a, -np.array(logs), rcond=None)[0]
    ks, kt = np.rint(sol[: len(gens)]).astype(int), np.rint(sol[len(gens) :]).astype(int)
    if not ks.any() and not kt.any():
        return polys, np.ones(len(gens))
    change = {g: sp.Integer(2) ** int(k) * g for g, k in zip(gens, ks, strict=True) if k}
    out = [
        sp.expand((p.as_expr() if isinstance(p, sp.Poly) else p).xreplace(change) * sp.Integer(2) ** int(k))
        for p, k in zip(polys, kt, strict=True)
    ]
    return out, 2.0 ** ks.astype(float)


def _log2_abs(c):
    """log₂ |c| of a sympy coefficient, exactly enough for balancing (rationals of any size)."""
    import math

    if isinstance(c, sp.Rational):
        return math.log2(abs(int(c.p))) - math.log2(int(c.q))
    return math.log2(max(abs(complex(c)), 1e-300))


def _verified(sol, tol):
    simple = sol.multiplicity == 1
    return bool(np.all(sol.residuals[simple] <= tol))


def _core_expr(t, gens):
    return [_core.to_sympy(c) * _core.monomial_expr(m, gens) for m, c in t.items()]


def _solve_from_quotient(q, t, gens, rgens, subs, rng, polish, dps, tol, linear_form, sigma):
    rng = np.random.default_rng(rng)
    bezout = prod(_core.degree(p) for p in t) if len(t) == len(gens) else 0
    if q.method == "groebner":
        raw, mult = groebner_roots(q, rng)
        roots = _back_substitute(raw * sigma, rgens, subs, gens)
        return _finish(roots, mult, t, gens, q.dimension, polish, dps, tol, q.method, q, bezout, exact=True)
    coeffs = None if linear_form is None else np.asarray(linear_form, dtype=complex)
    if coeffs is not None and len(subs):
        coeffs = None  # the given form is in the original variables; after elimination use a random one
    raw, vals, _ = q.roots(rng, coeffs)
    if coeffs is not None and _collide(vals, raw):
        raw, vals, _ = q.roots(rng)  # random linear form when eigenvalues collide (spec §2.1 [R])
    roots = _back_substitute(raw * sigma, rgens, subs, gens)  # the quotient's unknowns are x / σ
    mult = np.ones(len(roots), dtype=int)
    return _finish(roots, mult, t, gens, q.dimension, polish, dps, tol, q.method, q, bezout)


def groebner_roots(q, rng=None):
    """Distinct roots and their exact multiplicities from a Gröbner quotient (``q.method == "groebner"``).

    t = Σ c_i x_i comes from :func:`~symnum.polys.gbsolve.multiplicity_structure`. When χ_t is squarefree
    every root is simple: the eigenvectors of M_tᵀ give them (Rayleigh quotients, as
    :meth:`Quotient.roots`). Otherwise the eigenvalues are grouped around the certified roots τ of each
    squarefree factor p_m (m eigenvalues each), and an orthonormal basis Q of the invariant subspace of
    M_tᵀ for each group (a reordered Schur form) gives ζ_i = tr(Qᴴ M_{x_i}ᵀ Q) / m: the trace of a
    cluster is well-conditioned where its eigenvalues (spread by ≈ ε^{1/m}) and eigenvectors are not.
    """
    from . import gbsolve

    c, factors = gbsolve.multiplicity_structure(q.info["exact"], rng)
    coeffs = np.concatenate([[0.0], np.array(c, dtype=float)])
    if factors is None:
        raw, _, _ = q.roots(rng, coeffs)
        return raw, np.ones(len(raw), dtype=int)
    mt = q.operator(coeffs).T
    vals = np.linalg.eigvals(mt)
    free = np.ones(len(vals), dtype=bool)
    roots, mult = [], []
    centres = [(complex(r.mid()), m) for f, m in factors for r, _ in f.complex_roots()]
    for tau, m in sorted(centres, key=lambda cm: -cm[1]):
        dist = np.abs(vals - tau)
        order = np.argsort(np.where(free, dist, np.inf))
        pick = order[:m]
        free[pick] = False
        others = np.delete(dist, pick)
        # between the group and the next eigenvalue (the Schur reordering recomputes the eigenvalues)
        near, far = dist[pick].max(), others.min() if len(others) else np.inf
        # LAPACK's Schur form has its own rounding of the eigenvalues: a radius of a few ulps around an
        # isolated simple root selects nothing (sdim = 0), so never below a relative floor that stays
        # inside half the gap to the next eigenvalue.
        floor = 1e-8 * (1 + abs(tau))
        if np.isfinite(far) and far > near:
            radius = max(np.sqrt(near * far), min(floor, far / 2))
        else:
            radius = max(2 * near, floor)
        tf, z, sdim = sla.schur(mt, output="complex", sort=lambda v, tau=tau, r=radius: abs(v - tau) <= r)
        basis = z[:, : max(sdim, 1)]
        roots.append([np.trace(basis.conj().T @ mm.T @ basis) / basis.shape[1] for mm in q.mult])
        mult.append(m)
    return np.array(roots, dtype=complex), np.array(mult, dtype=int)


def _collide(vals, roots):
    # Equal values of the given f_0 at two roots (or at a multiple root): a random form decides which.
    close = np.abs(vals[:, None] - vals[None, :]) < 1e-8 * (1 + np.abs(vals).max())
    return bool(np.any(close & ~np.eye(len(vals), dtype=bool)))


def _finish(roots, mult, t, gens, dimension, polish, dps, tol, method, q, bezout, exact=False):
    """Polish, cluster (unless the multiplicities are `exact`), measure and certify the roots.

    A root is certified when it is simple, its residual is ≤ `tol`, Newton converged, its condition is
    below :data:`MAX_CONDITION` and the Krawczyk test (:mod:`.certify`) proves a box around it holding
    exactly one root, disjoint from the other roots' boxes.
    """
    from . import certify

    ev = PolyEval(t, len(gens))
    raw = roots.copy()
    roots_mp = None
    if polish:
        roots, step = newton_polish(ev, roots)
    else:
        step = np.full(len(roots), np.inf)
    if exact:
        roots, step = _undo_jumps(roots, raw, step)
    else:
        roots, mult, raw, step = _cluster(roots, mult, raw, step, ev)
    if polish and dps is not None:
        roots_mp, step_mp = newton_polish(ev, roots, dps=dps)
        roots = np.array([[complex(v) for v in r] for r in roots_mp], dtype=complex)
        step = np.where(mult == 1, step_mp, step)
    with mpmath.workdps(dps or 15):
        residuals = ev.backward_error(roots_mp if roots_mp is not None else roots)
    cond = np.where(mult > 1, np.inf, _root_condition(ev, roots))
    scale = 1 + np.linalg.norm(roots, axis=1)
    certified = (mult == 1) & (residuals <= tol) & (step <= CONVERGED * scale) & (cond < MAX_CONDITION)
    if int(mult.sum()) != dimension:
        raise IllPosedError(
            f"{int(mult.sum())} roots with multiplicity, but the quotient has dimension {dimension}"
        )
    radius = np.full(len(roots), np.inf)
    if certified.any() and _core.kind_of(t) != "symbolic":
        proven, radius[certified] = certify.krawczyk(t, roots[certified])
        radius[np.flatnonzero(certified)[~proven]] = np.inf
    proven = np.isfinite(radius) & certify.disjoint(roots, np.where(np.isfinite(radius), radius, 0.0))
    radius[~proven] = np.inf
    out = Solutions(
        roots,
        residuals,
        cond,
        mult,
        certified & proven,
        tuple(gens),
        dimension,
        bezout,
        method,
        roots_mp,
        q,
        step,
        tol,
    )
    out.radius = radius
    out.info["terms"] = t
    return out


def _undo_jumps(roots, raw, step):
    """Roots that Newton sent to the same point as another one (a basin jump): back to their raw values."""
    k = len(roots)
    if k < 2:
        return roots, step
    scale = 1 + np.abs(roots).max(axis=1)
    dist = np.abs(roots[:, None] - roots[None, :]).max(axis=2) + np.diag(np.full(k, np.inf))
    jumped = np.any(dist <= 1e-8 * np.maximum(scale[:, None], scale[None, :]), axis=1)
    roots, step = roots.copy(), step.copy()
    roots[jumped], step[jumped] = raw[jumped], np.inf
    return roots, step


def _cluster(roots, mult, raw, step, ev):
    """Merge roots that polished to the same point where the Jacobian is singular (a multiple root)."""
    k = len(roots)
    if k < 2:
        return roots, mult, raw, step
    scale = 1 + np.linalg.norm(roots, axis=1)
    dist = np.linalg.norm(roots[:, None] - roots[None, :], axis=2)
    close = dist <= 1e-5 * np.maximum(scale[:, None], scale[None, :])
    label = -np.ones(k, dtype=int)
    for i in range(k):
        if label[i] < 0:
            label[close[i] & (label < 0)] = i
    groups = [np.flatnonzero(label == g) for g in np.unique(label)]
    keep_roots, keep_mult, keep_raw, keep_step = [], [], [], []
    for g in groups:
        centre = roots[g].mean(axis=0)
        singular = len(g) > 1 and _condition(ev, centre[None])[0] > 1e6
        if len(g) == 1 or singular:
            keep_roots.append(centre)
            keep_mult.append(int(mult[g].sum()))
            keep_raw.append(raw[g].mean(axis=0))
            keep_step.append(step[g].max())
        else:  # a basin jump of Newton onto a simple root: keep the members apart, unpolished
            keep_roots += list(raw[g])
            keep_mult += list(mult[g])
            keep_raw += list(raw[g])
            keep_step += [np.inf] * len(g)
    return np.array(keep_roots), np.array(keep_mult), np.array(keep_raw), np.array(keep_step)


def _scaled_jacobian(ev, x):
    """D⁻¹ J at the points ``x``: each equation divided by the scale of its backward error.

    Found by tests/property/test_solve_system.py: with the raw Jacobian, an equation multiplied by 1e8
    made well-separated simple roots look ill-conditioned (cond 6e13) and left them uncertified.
    """
    scale = np.abs(ev.scale(x)).astype(float)
    return ev.jacobian(x) / np.maximum(scale, np.finfo(float).tiny)[:, :, None]


def _condition(ev, x):
    """2-norm condition numbers of D⁻¹ J at the points ``x`` (invariant to scaling an equation)."""
    if len(x) == 0:
        return np.zeros(0)
    js = _scaled_jacobian(ev, x)
    out = np.full(len(x), np.inf)
    finite = np.all(np.isfinite(js), axis=(1, 2))
    if finite.any():
        out[finite] = np.linalg.cond(js[finite])
    return out


def _root_condition(ev, x):
    """``√n ‖(D⁻¹ J)⁻¹‖₂ / ρ``: relative forward error per unit of relative backward error (see Solutions)."""
    if len(x) == 0:
        return np.zeros(0)
    rho = np.maximum(1.0, np.max(np.abs(x), axis=1).astype(float))
    out = np.full(len(x), np.inf)
    js = _scaled_jacobian(ev, x)
    m, n = js.shape[1:]
    finite = np.all(np.isfinite(js), axis=(1, 2))
    if m >= n and finite.any():
        smallest = np.linalg.svd(js[finite], compute_uv=False)[:, n - 1]
        with np.errstate(divide="ignore"):
            out[finite] = np.where(smallest > 0, np.sqrt(n) / smallest / rho[finite], np.inf)
    return out


def eigen_roots(matrix, basis, gens):
    """Algorithm 1 (Bondyfalat 2000): roots from the eigenvectors of M_{f0}ᵀ in a monomial basis.

    Eigenvectors are normalised on the monomial 1; ζ_i is read at the monomial x_i. Exact (sympy) matrices
    give exact eigenvectors, float ones numpy's. Every x_i must be in the basis (Remark 1).

    Returns
    -------
    list of (eigenvalue, multiplicity, eigenvector, root) for sympy input; arrays (values, vectors, roots)
    for numeric input.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> M = sp.Matrix([[0, 0, sp.Rational(1, 6), sp.Rational(5, 54)], [0, 0, 0, sp.Rational(2, 27)],
    ...                [1, 0, 1, sp.Rational(55, 54)], [0, 1, -1, -1]])
    >>> [(val, mult, root) for val, mult, _, root in eigen_roots(M, [(0, 0), (0, 1), (1, 0), (1, 1)], [x, y])]
    [(-1/3, 2, (-1/3, 5/6)), (1/3, 2, (1/3, 7/6))]
    """
    n = len(gens)
    one = basis.index(tuple([0] * n))
    pos = [basis.index(tuple(1 if k_ == i else 0 for k_ in range(n))) for i in range(n)]
    if isinstance(matrix, sp.MatrixBase):
        out = []
        for val, alg, vecs in sorted(matrix.T.eigenvects(), key=lambda e: sp.re(e[0])):
            for v in vecs:
                v = v / v[one]
                out.append((val, alg, tuple(v), tuple(v[p] for p in pos)))
        return [(val, alg, vec, root) for val, alg, vec, root in out]
    vals, vecs = np.linalg.eig(np.asarray(matrix).T)
    vecs = vecs / vecs[one]
    return vals, vecs, vecs[pos].T
