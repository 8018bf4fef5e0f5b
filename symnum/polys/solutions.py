"""What :func:`~symnum.polys.solve_system` returns and how every route ends: the roots polished by Newton,
clustered into multiple roots, measured (residual, condition) and certified (:mod:`.certify`); the count
checked against dim A and the Bézout bound (DESIGN.md "honest numerics")."""

from dataclasses import dataclass, field

import mpmath
import numpy as np

from symnum._compat import deprecated_attribute, renamed_keywords
from symnum.numbers import SYMBOLIC

from . import _core
from .errors import IllPosedError
from .evaluate import PolyEval, _condition, _root_condition, newton_polish

CONVERGED = 1e-8  # last Newton step, relative to 1 + |ζ|, for a root to be certified


MAX_CONDITION = 1e12  # Jacobian condition number beyond which a simple root is not certified


@renamed_keywords(certified="mask")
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
    mask : numpy.ndarray of bool (k,)
        True for a certified root: simple, residual ≤ tol, Newton converged and isolated from the other
        roots (the validity word of every batched symnum result); :attr:`reason` says why a root is not.
        ``certified`` is its deprecated alias (attribute and keyword).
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
        The backward-error threshold of :attr:`mask`.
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
    mask: np.ndarray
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

    certified = deprecated_attribute("mask")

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
            if not self.mask[i] and not why:
                why.append("not certified")
            out.append("; ".join(why))
        return np.array(out if out else [], dtype=str)

    def _cluster_size(self, i):
        """Number of uncertified roots within 1e-2 (1 + |ζ_i|) of root ``i`` (itself included; 0 if it is
        certified): the eigenvalues of an m-fold root spread by ≈ ε^{1/m}, often beyond the 1e-5 at which
        they are merged into one root of multiplicity m."""
        if self.mask[i]:
            return 0
        dist = np.abs(self.roots - self.roots[i]).max(axis=1)
        return int(np.sum(~self.mask & (dist <= 1e-2 * (1 + np.abs(self.roots[i]).max()))))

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
            f"{int(self.mask.sum())} certified, "
            f"max residual {np.max(self.residuals, initial=0):.1e}, method={self.method!r})"
        )


def _verified(sol, tol):
    simple = sol.multiplicity == 1
    return bool(np.all(sol.residuals[simple] <= tol))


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
    if certified.any() and _core.number_context(t) is not SYMBOLIC:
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
