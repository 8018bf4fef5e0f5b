"""A polynomial system evaluated at many points: values, Jacobians, backward errors, Newton's method and
condition numbers, batched in float64 (complex128) or root by root in mpmath at ``dps`` digits."""

import mpmath
import numpy as np
import scipy.sparse as sps

from symnum.numbers import FLOAT, MPMATH

from .newton import newton


class PolyEval:
    """Batched evaluation of f_1..f_m and their Jacobian at points (k, n), complex or mpmath (object).

    Built once from the term dicts: exponent matrix and coefficients; no code generation needed here.
    """

    def __init__(self, polys_terms, n):
        self.n = n
        self.exps = [np.array(list(t), dtype=np.int64).reshape(-1, n) for t in polys_terms]
        self.coeffs = [list(t.values()) for t in polys_terms]
        self.cfloat = [np.array([FLOAT.convert(c) for c in cs], dtype=complex) for cs in self.coeffs]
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
            return [np.array([MPMATH.convert(c) for c in cs], dtype=object) for cs in self.coeffs]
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
    """Newton's method on the (square or over-determined, least-squares) system, batched over the roots
    (:func:`symnum.polys.newton.newton`).

    A step is kept only if it lowers the residual, so a root cannot jump to a neighbour's basin.
    With `dps`, the iterations run in mpmath at that many digits (roots returned as an object array).

    Returns
    -------
    roots, last step sizes (k,)
    """
    if dps is not None:
        return _newton_mpmath(evaluator, roots, iterations, dps)

    def evaluate(x):
        val = evaluator.values(x)
        return np.linalg.norm(val, axis=1), val

    def step(x, val):
        jac = evaluator.jacobian(x)
        if len(x) == 1:
            return np.linalg.lstsq(jac[0], val[0], rcond=None)[0][None]
        return _batched_lstsq(jac, val)

    # a rejected step still measures convergence: at a root already accurate to rounding every step of
    # size ~ε raises the residual a little, and the root is converged, not "step = inf" (found by
    # tests/property/test_solve_system.py: exact roots of linear-then-quadratic systems were not certified)
    x, _, size, _ = newton(np.array(roots, dtype=complex), step, evaluate, iterations, xtol=1e-15)
    return x, size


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
