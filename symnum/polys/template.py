"""A solver compiled once for a parametric family of square systems, run on whole batches.

Symbolic once: the Macaulay matrix of (f_0, f_1..f_n) is built with coefficients that are expressions in the
parameters (:func:`symnum.polys.macaulay_matrix` with ``params``); its sparsity, the E-sets, the blocks and
the constant f_0-columns are fixed. When it is cheap (D small, the result small), the Schur complements
M_{x_i} = A_i − B D⁻¹ C_i themselves are computed once over the field Q(params) and compiled by
:func:`symnum.kernels.compile`; otherwise the distinct coefficient expressions are compiled and each batch
fills its matrices and solves with its D (``np.linalg.solve`` on stacks). Numeric many times: then a batched
``np.linalg.eig`` of M_{f0}ᵀ and batched Newton steps (Bondyfalat 2000, Prop. 3 and Alg. 2)."""

from dataclasses import dataclass

import numpy as np
import sympy as sp

from symnum import kernels
from symnum._sympy import as_sympy
from symnum.errors import InputError

from . import _core
from .newton import newton
from .resultants import macaulay_matrix


@dataclass
class BatchSolutions:
    """Roots of a batch of instances.

    Attributes
    ----------
    roots : complex array (batch, δ, n)
    residuals : float array (batch, δ)
        Relative backward errors (as :class:`symnum.polys.Solutions`).
    mask : bool array (batch, δ)
        Residual ≤ tol (the instance's D was invertible and the root polished).
    tol : float or None
        The residual threshold of `mask`.
    """

    roots: np.ndarray
    residuals: np.ndarray
    mask: np.ndarray
    tol: float = None

    @property
    def reason(self):
        """Why each root is not valid (a singular D, or its residual above `tol`); "" where it is."""
        res = self.residuals
        why = np.where(
            np.isfinite(res), "residual above tol", "D singular for this instance (roots at infinity?)"
        )
        return np.where(self.mask, "", why)


class SolverTemplate:
    """Built by :func:`compile_solver`; call it with parameter values (batch, p) or one array per
    parameter.

    Attributes
    ----------
    gens, params : tuple of sympy Symbols
    macaulay : MacaulayMatrix
        The symbolic Macaulay matrix of (f_0 = x_1, f_1..f_n) in the parameters, with its row labels
        (``macaulay.rows``, x^{E_0} first), column labels (``macaulay.cols``, (i, α) for x^α f_i) and sets.
    basis : list of tuple
        x^{E_0}, the quotient basis (the first δ rows).
    size, delta : int
        N and δ.
    coefficients : list of sympy expressions
        The distinct coefficients of the f_i-columns; :attr:`fill` evaluates them, :attr:`positions` says
        where each goes in S (row, column, coefficient number).
    multiplication : list of sympy Matrix or None
        M_{x_1}..M_{x_n} = A_i − B D⁻¹ C_i over Q(params) when the symbolic Schur complement was cheap
        (``symbolic``); then :attr:`mult_kernel` evaluates all of them per instance and no linear system is
        solved at run time.
    form : numpy.ndarray
        (u_0, u_1..u_n) of the linear form f_0 whose eigenvectors give the roots.
    """

    def __init__(self, polys, gens, params, rng=None, newton=2, tol=1e-10, symbolic="auto"):
        self.gens, self.params = tuple(gens), tuple(params)
        self.newton, self.tol = newton, tol
        n = len(gens)
        polys = [sp.Poly(sp.expand(as_sympy(f)), *gens) for f in polys]
        self.degrees = tuple(p.total_degree() for p in polys)
        self.macaulay = macaulay_matrix(polys, gens, f0=gens[0], params=params, format="sympy")
        mac = self.macaulay
        self.basis, self.size, self.delta = mac.basis, mac.size, mac.delta
        delta = self.delta
        key, self.coefficients, positions = {}, [], []  # f_i-columns: entry (row, col) = coefficient k
        for (r, c), v in mac.matrix[:, delta:].todok().items():
            k = key.setdefault(v, len(self.coefficients))
            if k == len(self.coefficients):
                self.coefficients.append(v)
            positions.append((r, delta + c, k))
        self.positions = np.array(sorted(positions), dtype=np.int64).reshape(-1, 3)
        by_params = {"values": list(params)}  # kernels of one (batch, p) array of parameter values
        self.fill = kernels.compile(self.coefficients, inputs=by_params)  # the compiled fill-in
        index = {m: k for k, m in enumerate(mac.rows)}
        self.cblocks = np.zeros((n, self.size, delta))  # the f_0-columns of f_0 = x_i
        for i in range(n):
            ei = tuple(int(k_ == i) for k_ in range(n))
            for j, a in enumerate(self.basis):
                self.cblocks[i, index[_core.add_exp(a, ei)], j] = 1.0
        self.multiplication = self._symbolic_schur() if symbolic else None
        if symbolic is True and self.multiplication is None:
            raise ValueError("the symbolic Schur complement failed (D singular over Q(params)?)")
        if self.multiplication is not None:
            self.mult_kernel = kernels.compile(sp.Matrix.vstack(*self.multiplication), inputs=by_params)
        rng = np.random.default_rng(rng)
        # A real f_0 suffices for the eigenvectors (conjugate roots have conjugate, distinct f_0 values) and
        # keeps the batched eig real, several times cheaper than a complex one.
        self.form = rng.standard_normal(n + 1)
        exprs = [p.as_expr() for p in polys]
        at_roots = {"roots": list(gens), "values": list(params)}
        self.values = kernels.compile(exprs, inputs=at_roots)
        self.jacobian = kernels.compile(sp.Matrix(exprs).jacobian(list(gens)), inputs=at_roots)
        self._term_coeffs = [[as_sympy(c) for c in p.coeffs()] for p in polys]
        self._term_degrees = [np.array([sum(m) for m in p.monoms()]) for p in polys]
        self.abs_coeffs = kernels.compile([c for cs in self._term_coeffs for c in cs], inputs=by_params)

    def _symbolic_schur(self, max_unknowns=60, max_ops=200_000):
        """M_{x_i} = A_i − B D⁻¹ C_i over the field Q(params) (Prop. 3), or None when it is not cheap:
        D larger than `max_unknowns`, D singular over Q(params), or results beyond `max_ops` operations."""
        from sympy.polys.matrices import DomainMatrix

        d, size = self.delta, self.size
        if size - d > max_unknowns:
            return None
        s = DomainMatrix.from_Matrix(self.macaulay.matrix)
        field = s.domain.get_field()
        s = s.convert_to(field)
        rhs = DomainMatrix.from_Matrix(
            sp.Matrix(np.concatenate(list(self.cblocks[:, d:]), axis=1).astype(int))
        )
        try:
            sol = s[d:, d:].lu_solve(rhs.convert_to(field))  # D⁻¹ [C_1 … C_n], never D⁻¹ itself
        except (ZeroDivisionError, ValueError, sp.polys.matrices.exceptions.DMError):
            return None
        b = s[:d, d:]
        out = []
        for i in range(len(self.gens)):
            a = sp.Matrix(self.cblocks[i, :d].astype(int))
            m = a - (b * sol[:, i * d : (i + 1) * d]).to_Matrix()
            out.append(m)
        if sum(sp.count_ops(m) for m in out) > max_ops:
            return None
        return out

    def __repr__(self):
        route = "symbolic Schur complement" if self.multiplication is not None else "batched D solves"
        return (
            f"SolverTemplate({len(self.gens)} unknowns, {len(self.params)} parameters, Macaulay "
            f"{self.size}×{self.size} → {self.delta}×{self.delta}, {route})"
        )

    def matrices(self, values):
        """The batch of Macaulay matrices S of (f_0 = x_1, f_1..f_n), shape (batch, N, N), for parameter
        values (batch, p); rows and columns as :attr:`macaulay`."""
        values = self._values(values)
        coeffs = np.asarray(self.fill(values)).reshape(len(values), -1)
        s = np.zeros((len(values), self.size, self.size), dtype=coeffs.dtype)
        s[:, :, : self.delta] = self.cblocks[0]
        r, c, k = self.positions.T
        s[:, r, c] = coeffs[:, k]
        return s

    def __call__(self, values, chunk=8192):
        """Roots for parameter values (batch, p); the batch is processed `chunk` instances at a time so
        that memory stays bounded (the Macaulay matrices alone take batch × N² numbers)."""
        values = self._values(values)
        parts = [self._solve(values[k : k + chunk]) for k in range(0, len(values), chunk)]
        names = ("roots", "residuals", "mask")
        return BatchSolutions(*(np.concatenate([getattr(p, f) for p in parts]) for f in names), self.tol)

    def multiplication_matrices(self, values):
        """M_{x_1}..M_{x_n} for a batch: array (batch, n, δ, δ). From the compiled symbolic Schur
        complement when there is one, else by batched solves with D (non-finite where D is singular)."""
        values = self._values(values)
        n, d = len(self.gens), self.delta
        if self.multiplication is not None:
            with np.errstate(all="ignore"):
                return self.mult_kernel(values).reshape(len(values), n, d, d)
        s = self.matrices(values)
        b, dd = s[:, :d, d:], s[:, d:, d:]
        rhs = np.concatenate(list(self.cblocks[:, d:, :]), axis=1)  # (N−δ, nδ), the same for every instance
        try:
            sol = np.linalg.solve(dd, np.broadcast_to(rhs, dd.shape[:1] + rhs.shape))
        except np.linalg.LinAlgError:
            sol = np.linalg.pinv(dd) @ rhs  # some instance has roots at infinity: its mask will say so
        return np.stack([self.cblocks[i, :d] - b @ sol[:, :, i * d : (i + 1) * d] for i in range(n)], axis=1)

    def _solve(self, values):
        d = self.delta
        stack = self.multiplication_matrices(values)
        finite = np.all(np.isfinite(stack), axis=(1, 2, 3))  # False where D is singular (roots at infinity)
        stack[~finite] = 0.0
        mult = list(np.moveaxis(stack, 1, 0))
        mg = self.form[0] * np.eye(d) + sum(u * m for u, m in zip(self.form[1:], mult, strict=True))
        _, vecs = np.linalg.eig(np.swapaxes(mg, 1, 2))
        roots = np.stack(
            [
                np.einsum("bik,bji,bjk->bk", vecs.conj(), m, vecs)
                / np.einsum("bik,bik->bk", vecs.conj(), vecs)
                for m in mult
            ],
            axis=2,
        )
        roots, res = self._polish(roots, values)
        res = np.where(finite[:, None], res, np.inf)
        return BatchSolutions(roots, res, np.isfinite(res) & (res <= self.tol), self.tol)

    def _values(self, values):
        """Real parameter values (k, p) or (p,); complex ones are refused (casting them to float dropped the
        imaginary part: the roots of another system, reported as certified)."""
        arr = np.asarray(values)
        if arr.dtype.kind == "c":
            if np.any(arr.imag != 0):
                raise InputError(
                    f"values: the template's parameters {', '.join(map(str, self.params))} are real; "
                    "got complex values"
                )
            arr = arr.real
        try:
            arr = arr.astype(float)
        except (TypeError, ValueError):
            raise InputError(
                f"values: expected real numbers, one column per parameter ({len(self.params)}), "
                f"got {arr.dtype}"
            ) from None
        return arr.reshape(1, -1) if arr.ndim == 1 else arr

    def _polish(self, roots, values):
        """`newton` steps x ← x − J⁻¹F from the eigenvector roots (Alg. 2's refinement) through
        :func:`~symnum.polys.newton.newton`, and the residuals (:meth:`_scaled`) of the roots returned.

        ``keep="last"``: the steps are taken without looking and a root keeps its end point where the
        residual there beats the start's (a step never makes a returned root worse). A non-finite component
        of a step is not taken (that coordinate stays where it was).
        """
        p = values[:, None, :]  # the same parameters for each root of an instance
        coeffs = np.abs(self.abs_coeffs(values))  # the residuals' scale: per instance, computed once

        def evaluate(x):
            f = self.values(x, p)
            return self._scaled(np.abs(f), x, coeffs), f

        def step(x, f):
            j = self.jacobian(x, p)
            try:
                dx = np.linalg.solve(j, f[..., None])[..., 0]
            except np.linalg.LinAlgError:
                dx = (np.linalg.pinv(j) @ f[..., None])[..., 0]
            return np.where(np.isfinite(dx), dx, 0.0)

        out = newton(roots, step, evaluate, self.newton, keep="last")
        return out.x, out.residual

    def _scaled(self, f, roots, coeffs):
        """The residuals max_i |f_i(x)| / Σ_t |c_t| ρ^{deg t}, ρ = max(1, |x|∞), of roots with |F| = `f` and
        |coefficients| `coeffs`: each equation relative to its terms' size."""
        rho = np.maximum(1.0, np.abs(roots).max(axis=-1))
        start, scale = 0, []
        for degs in self._term_degrees:
            # Σ_t |c_t| ρ^{deg t} as a polynomial in ρ: the |c_t| summed by degree, then Horner (a few
            # (batch, roots) products instead of a (batch, roots, terms) power per evaluation)
            c = coeffs[:, start : start + len(degs)]
            by_degree = np.stack([c[:, degs == d].sum(axis=1) for d in range(degs.max() + 1)], axis=1)
            s = np.broadcast_to(by_degree[:, -1:], rho.shape)
            for d in range(by_degree.shape[1] - 2, -1, -1):
                s = s * rho + by_degree[:, d : d + 1]
            scale.append(s)
            start += len(degs)
        with np.errstate(all="ignore"):
            return np.max(f / np.stack(scale, axis=-1), axis=-1)


def compile_solver(system, gens, params, *, rng=0, newton=2, tol=1e-10, symbolic="auto"):
    """Compile a batched solver for a square system whose coefficients depend on parameters.

    Parameters
    ----------
    system : n sympy expressions in `gens` and `params`
    gens, params : sequences of sympy Symbols
    rng : seed of the random linear form f_0 (fixed at compile time)
    newton : int
        Batched Newton steps after the eigen-solve.
    symbolic : {"auto", True, False}
        Compute the Schur complements M_{x_i} = A_i − B D⁻¹ C_i once over Q(params) and compile them
        (``"auto"``: when D has at most 60 rows and the result stays small; True: always, or fail). Then an
        instance costs one kernel evaluation and one δ×δ eig; otherwise each instance solves with its D.

    Returns
    -------
    SolverTemplate
        ``template(values)`` with values of shape (batch, len(params)) returns a :class:`BatchSolutions`.

    Examples
    --------
    P3P (Bondyfalat 2000, (2.1)): a 35×35 Macaulay matrix, an 8×8 multiplication matrix.

    >>> from symnum.polys import systems
    >>> polys, gens = systems.p3p()
    >>> template = compile_solver(polys, gens, systems.P3P_PARAMS)
    >>> template
    SolverTemplate(3 unknowns, 6 parameters, Macaulay 35×35 → 8×8, symbolic Schur complement)
    >>> template.macaulay.cols[8], template.basis[:4]  # column x^α f_i as (i, α); x^{E_0}
    ((1, (0, 0, 0)), [(0, 0, 0), (0, 0, 1), (0, 1, 0), (1, 0, 0)])
    >>> out = template(np.array([[0.5, 0.4, 0.3, 1.0, 1.1, 1.2]] * 3))
    >>> out.roots.shape, bool(out.mask.all())
    ((3, 8, 3), True)
    """
    return SolverTemplate(system, gens, params, rng=rng, newton=newton, tol=tol, symbolic=symbolic)
