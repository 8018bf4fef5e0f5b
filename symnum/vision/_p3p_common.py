"""What the P3P solvers share: the reasons a slot is empty, the result tuples, 3-vectors as component tuples.

Bondyfalat 2000, §2.1; used by :mod:`symnum.vision.p3p` and its solver modules.
"""

import numpy as np

METHODS = ("fast", "macaulay")
EPS = float(np.finfo(float).eps)
ROUNDING_FACTOR = 20  # ≥ 2√3 · 3 · √3 = 18: the rounding of R X_i + t as a violation (_p3p_poses)
CHUNK = 4096  # instances per pass: the working set stays in cache

#: Why a solution slot is masked out (index = the code in the results' ``reason``).
REASONS = (
    "",
    "no further real positive solution",
    "not finite",
    "ill-posed: parallel rays or a side of length <= 0",
    "collinear world points: the rotation about their line is free",
    "world points too far from their origin (|X| >> depth): float64 cannot check R X + t to tol;"
    " centre the world coordinates",
)
VALID, NO_MORE, NOT_FINITE, ILL_POSED, COLLINEAR, UNVERIFIABLE = range(len(REASONS))


class _Result(tuple):
    """A result tuple (unpacked as before) that also carries ``residual`` and ``reason`` per slot.

    ``code`` is per instance (``batch``): why its masked-out slots are empty (an index into REASONS)."""

    def __new__(cls, values, residual, code):
        out = super().__new__(cls, values)
        out.residual, out.code = residual, code
        return out

    def __getnewargs__(self):
        return tuple(self), self.residual, self.code

    @property
    def mask(self):
        """True where the slot holds a valid solution."""
        return self[-1]

    @property
    def reason(self):
        """Why each slot is masked out (:data:`REASONS`); the empty string where it is valid."""
        return np.where(self.mask, "", np.asarray(np.asarray(REASONS)[self.code])[..., None])


class Distances(_Result):
    """``(x, mask)`` of :func:`distances`, with ``residual`` and ``reason``."""

    @property
    def x(self):
        return self[0]


class Poses(_Result):
    """``(R, t, mask)`` of :func:`poses`, with ``residual`` and ``reason``."""

    @property
    def R(self):
        return self[0]

    @property
    def t(self):
        return self[1]


def _instance_code(world, y, independent, code):
    """Per instance: NOT_FINITE, COLLINEAR (``independent`` False) or ``code`` (from the (2.1) check).

    Only the instances that are not ``NO_MORE`` already are looked at (the finiteness test is the cost)."""
    out = np.where(independent, code, COLLINEAR).astype(np.int8)
    bad = np.flatnonzero(out != NO_MORE)
    if bad.size:
        finite = np.isfinite(world[bad]).all(axis=(-2, -1)) & np.isfinite(y[bad]).all(axis=(-2, -1))
        out[bad[~finite]] = NOT_FINITE
    return out


# ---------------------------------------------------------------------------------------------------
# 3-vectors as tuples of three component arrays, so every operation is one elementwise pass


def _dot(u, v):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def _cross(u, v):
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def _sub(u, v):
    return (u[0] - v[0], u[1] - v[1], u[2] - v[2])


def _cofactors(rows):
    """Rows of the cofactor matrix (= det · inverse transpose) of the matrix with these rows."""
    return _cross(rows[1], rows[2]), _cross(rows[2], rows[0]), _cross(rows[0], rows[1])


def _cross_into(u, v, out):
    np.multiply(u[1], v[2], out=out[0])
    out[0] -= u[2] * v[1]
    np.multiply(u[2], v[0], out=out[1])
    out[1] -= u[0] * v[2]
    np.multiply(u[0], v[1], out=out[2])
    out[2] -= u[1] * v[0]
