"""P3P on one instance in plain Python floats: :func:`symnum.vision.p3p.poses` for world points and bearings
of shape (3, 3), with no batch machinery (Bondyfalat 2000, §2.1, system (2.1); Lambda Twist).

The batched fast path (:mod:`._p3p_poses`, :mod:`._p3p_lambda_twist`) written for scalars, operation for
operation in the same order, so that the results are the batched ones to the last bit (a rounding-level
change is amplified up to 1e-7 on ill-conditioned instances). A per-call cost of a few hundred float
operations instead of hundreds of numpy calls on arrays of length 1. The rare instances that need more
than the quick check (a candidate above the tolerance, a pose float64 cannot verify, a division by an
exact zero) return ``None``: the caller takes the batched path for them, so those are identical by
construction.
"""

import math

import numpy as np

from ._p3p_common import COLLINEAR, EPS, ILL_POSED, NO_MORE, NOT_FINITE, ROUNDING_FACTOR, UNVERIFIABLE, Poses
from ._p3p_distances import _newton_increments
from ._p3p_lambda_twist import (
    DOUBLE_ROOT,
    _cubic_coefficients,
    _horner_noise,
    _line_quadratic,
    _pencil_member,
    _shifted_adjugate,
)

SQRT3_2 = 2 * math.sqrt(3.0)
NAN = math.nan


def poses_single(world, y, tol):
    """Poses of one instance (``world``, ``y`` float arrays (3, 3)), or None where the batched path must
    decide (see the module's docstring)."""
    X, Y = world.tolist(), y.tolist()
    if not all(map(math.isfinite, X[0] + X[1] + X[2] + Y[0] + Y[1] + Y[2])):
        return _empty(NOT_FINITE)
    try:
        return _solve(X, Y, tol)
    except (ZeroDivisionError, OverflowError, ValueError):  # numpy's inf/NaN: let the batched path decide
        return None


def _solve(X, Y, tol):
    """Lambda Twist, one Newton step, the pose and its bound, as _p3p_poses._poses_fast for one instance;
    None where a candidate needs the full polish (or anything is not finite)."""
    (x00, x01, x02), (x10, x11, x12), (x20, x21, x22) = X
    (u0, u1, u2), (v0, v1, v2), (w0, w1, w2) = Y  # the bearings, normalised as in the batch
    inv = 1 / math.sqrt(u0 * u0 + u1 * u1 + u2 * u2)
    u0, u1, u2 = u0 * inv, u1 * inv, u2 * inv
    inv = 1 / math.sqrt(v0 * v0 + v1 * v1 + v2 * v2)
    v0, v1, v2 = v0 * inv, v1 * inv, v2 * inv
    inv = 1 / math.sqrt(w0 * w0 + w1 * w1 + w2 * w2)
    w0, w1, w2 = w0 * inv, w1 * inv, w2 * inv
    f0, f1, f2 = x00 - x10, x01 - x11, x02 - x12  # d12 = X_1 − X_2
    g0, g1, g2 = x00 - x20, x01 - x21, x02 - x22  # d13 = X_1 − X_3
    h0, h1, h2 = x10 - x20, x11 - x21, x12 - x22  # d23
    a2, b2, c2 = h0 * h0 + h1 * h1 + h2 * h2, g0 * g0 + g1 * g1 + g2 * g2, f0 * f0 + f1 * f1 + f2 * f2
    p, q, r = u0 * v0 + u1 * v1 + u2 * v2, u0 * w0 + u1 * w1 + u2 * w2, v0 * w0 + v1 * w1 + v2 * w2
    n0, n1, n2 = f1 * g2 - f2 * g1, f2 * g0 - f0 * g2, f0 * g1 - f1 * g0  # d12 × d13
    area = n0 * n0 + n1 * n1 + n2 * n2
    side = max(a2, b2, c2)  # finite input: no NaN here
    if not area > 1e-20 * (side * side):  # numpy's ** 2 is a square
        return _empty(COLLINEAR)
    if not (abs(p) < 1 and abs(q) < 1 and abs(r) < 1):
        return _empty(ILL_POSED)
    # X⁻¹ for X = [d12, d13, normal] (columns): rows d13 × normal, normal × d12, normal, over |normal|²
    k00, k01, k02 = (g1 * n2 - g2 * n1) / area, (g2 * n0 - g0 * n2) / area, (g0 * n1 - g1 * n0) / area
    k10, k11, k12 = (n1 * f2 - n2 * f1) / area, (n2 * f0 - n0 * f2) / area, (n0 * f1 - n1 * f0) / area
    k20, k21, k22 = n0 / area, n1 / area, n2 / area
    size_x = max(abs(x00), abs(x01), abs(x02)) + max(abs(f0), abs(f1), abs(f2), abs(g0), abs(g1), abs(g2))
    limit = min(tol, 0.5)
    rows, code = [], NO_MORE
    for l1, l2, l3 in _lambda_twist(a2, b2, c2, p, q, r):
        if not (l1 > 0 and l2 > 0 and l3 > 0):
            continue
        # one Newton step on (2.1), f from the Jacobian's products (as _p3p_distances._newton_step)
        dx1, dx2, dx3 = _newton_increments(l1, l2, l3, a2, b2, c2, p, q, r)
        l1, l2, l3 = l1 - dx1, l2 - dx2, l3 - dx3
        if not (l1 > 0 and l2 > 0 and l3 > 0):
            # a λ at rounding level above 0 (the optical centre on a world point) stepped to ≤ 0: not a
            # camera position (Remark 9), and its rounding bound would be ≤ 0; the batch's retry decides,
            # as _p3p_poses._poses_fast does
            return None
        # the pose R = Y X⁻¹ and the bound of its violation: _p3p_poses._pose_and_bound
        c00, c01, c02 = l1 * u0, l1 * u1, l1 * u2
        c10, c11, c12 = l2 * v0, l2 * v1, l2 * v2
        c20, c21, c22 = l3 * w0, l3 * w1, l3 * w2
        a0, a1, a2_ = c00 - c10, c01 - c11, c02 - c12  # e1 = λ1y1 − λ2y2
        b0, b1, b2_ = c00 - c20, c01 - c21, c02 - c22  # e2 = λ1y1 − λ3y3
        z0, z1, z2 = a1 * b2_ - a2_ * b1, a2_ * b0 - a0 * b2_, a0 * b1 - a1 * b0
        r00, r01, r02 = (
            a0 * k00 + b0 * k10 + z0 * k20,
            a0 * k01 + b0 * k11 + z0 * k21,
            a0 * k02 + b0 * k12 + z0 * k22,
        )
        r10, r11, r12 = (
            a1 * k00 + b1 * k10 + z1 * k20,
            a1 * k01 + b1 * k11 + z1 * k21,
            a1 * k02 + b1 * k12 + z1 * k22,
        )
        r20, r21, r22 = (
            a2_ * k00 + b2_ * k10 + z2 * k20,
            a2_ * k01 + b2_ * k11 + z2 * k21,
            a2_ * k02 + b2_ * k12 + z2 * k22,
        )
        t0 = c00 - (r00 * x00 + r01 * x01 + r02 * x02)
        t1 = c01 - (r10 * x00 + r11 * x01 + r12 * x02)
        t2 = c02 - (r20 * x00 + r21 * x01 + r22 * x02)
        check = r00 + r01 + r02 + r10 + r11 + r12 + r20 + r21 + r22 + t0 + t1 + t2 + l1 + l2 + l3
        if not math.isfinite(check):
            return None  # the batched path (retry or drop) decides
        worst = max(
            0.0,
            max(
                abs(r00 * f0 + r01 * f1 + r02 * f2 - a0),
                abs(r10 * f0 + r11 * f1 + r12 * f2 - a1),
                abs(r20 * f0 + r21 * f1 + r22 * f2 - a2_),
            )
            / l2,
        )
        worst = max(
            worst,
            max(
                abs(r00 * g0 + r01 * g1 + r02 * g2 - b0),
                abs(r10 * g0 + r11 * g1 + r12 * g2 - b1),
                abs(r20 * g0 + r21 * g1 + r22 * g2 - b2_),
            )
            / l3,
        )
        worst *= SQRT3_2
        orth = max(
            abs(r00 * r00 + r10 * r10 + r20 * r20 - 1),
            abs(r01 * r01 + r11 * r11 + r21 * r21 - 1),
            abs(r02 * r02 + r12 * r12 + r22 * r22 - 1),
            abs(r00 * r01 + r10 * r11 + r20 * r21),
            abs(r00 * r02 + r10 * r12 + r20 * r22),
            abs(r01 * r02 + r11 * r12 + r21 * r22),
        )
        bound = max(worst, 5 * orth)
        # the rounding of R X_i + t: _p3p_poses._rounding_bound
        rounding = (size_x + max(abs(t0), abs(t1), abs(t2))) * (ROUNDING_FACTOR * EPS / min(l1, l2, l3))
        bound += rounding
        if rounding > tol:
            code = UNVERIFIABLE
        if not bound <= limit:
            return None  # the full polish of the batched path (_retry) decides this candidate
        rows.append((r00, r01, r02, r10, r11, r12, r20, r21, r22, t0, t1, t2, bound))
    return _result(rows, code)


_EMPTY = np.full((4, 13), np.nan)  # per slot: R row-major, t, bound
_MASKS = [np.array([True] * n + [False] * (4 - n)) for n in range(5)]
_CODES = [np.array(c, dtype=np.int8) for c in range(8)]


def _empty(code):
    return _result([], code)


def _result(rows, code):
    """The Poses tuple of the batched path for one instance from its rows (R row-major, t, bound): valid
    slots first, NaN elsewhere; one numpy array made (R, t and the residual are views of it)."""
    flat = _EMPTY.copy()
    for i, row in enumerate(rows):
        flat[i] = row
    R = flat[:, :9].reshape(4, 3, 3)
    return Poses((R, flat[:, 9:12], _MASKS[len(rows)].copy()), flat[:, 12], _CODES[code].copy())


# ---------------------------------------------------------------------------------------------------
# Lambda Twist (Persson & Nordberg 2018) for one instance, as _p3p_lambda_twist does it elementwise


def _lambda_twist(a2, b2, c2, p, q, r):
    """The four candidates (PA, PB, PC) in the batched slot order (root-major, then line); NaN where a
    root is complex."""
    a12, a13, a23 = c2, b2, a2
    b12, b13, b23 = -2 * p, -2 * q, -2 * r
    p3, p2, p1, p0 = _cubic_coefficients(a12, a13, a23, p, q, r)
    inv = 1 / p3
    g = _cubic_root(p2 * inv, p1 * inv, p0 * inv)
    m = _pencil_member(g, a12, a13, a23, p, q, r)
    # _eig_known_zero: the two non-zero eigenvalues, then an adjugate column for each (blended, as numpy)
    m00, m01, m02, m11, m12, m22 = m
    b = -(m00 + m11 + m22)
    c = m00 * m11 - m01 * m01 + m00 * m22 - m02 * m02 + m11 * m22 - m12 * m12
    e1 = -0.5 * (b + math.copysign(_sqrt(_max(b * b - 4 * c, 0.0)), b))
    e2 = c / e1
    u, v = _adjugate_column(e1, m), _adjugate_column(e2, m)
    slope = _sqrt(
        _max(0.0, -e2 / e1)
        * ((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) / (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]))
    )
    lines = []
    for s in (slope, -slope):
        w0, w1, bb, cc = _line_quadratic(s, u, v, a12, a13, b12, b13)
        lines.append((w0, w1, *_quadratic_roots(bb, cc)))
    out = []
    for root in (2, 3):
        for line in lines:
            w0, w1, t = line[0], line[1], line[root]
            l2 = _sqrt(a23 / (t * (b23 + t) + 1))
            l3 = t * l2
            out.append((w0 * l2 + w1 * l3, l2, l3))
    return out


def _quadratic_roots(b, c):
    """_p3p_lambda_twist._quadratic_roots for one quadratic τ² + b τ + c: (larger, smaller modulus), NaN
    where complex (a double root at rounding level, DOUBLE_ROOT, is real)."""
    disc = b * b - 4 * c
    if disc < 0 and -disc <= DOUBLE_ROOT * (b * b + 4 * abs(c)):
        disc = 0.0
    if not disc >= 0:
        return NAN, NAN
    big = math.copysign(math.sqrt(disc), b)
    big += b
    big *= -0.5
    return big, (c / big if big else NAN)  # numpy's c / 0 is ±inf or NaN: either drops the candidate


def _adjugate_column(e, m):
    """The eigenvector of e: the adjugate column of A − eI of largest diagonal entry, blended as numpy."""
    c00, c11, c22, c01, c02, c12 = _shifted_adjugate(e, *m)
    d0, d1, d2 = abs(c00), abs(c11), abs(c22)
    one = 1.0 if d1 > d0 else 0.0
    col0, col1, col2 = c00 + one * (c01 - c00), c01 + one * (c11 - c01), c02 + one * (c12 - c02)
    two = 1.0 if d2 > _max(d0, d1) else 0.0
    return col0 + two * (c02 - col0), col1 + two * (c12 - col1), col2 + two * (c22 - col2)


def _cubic_root(b, c, d, iterations=2):
    """_p3p_lambda_twist._cubic_root for one cubic (only the branch numpy's np.where keeps is computed)."""
    P = c - b * b / 3
    Q = (2 * b * b - 9 * c) * b / 27 + d
    disc = Q * Q / 4 + P * P * P / 27
    if disc > 0:
        # numpy's cbrt, arccos and cos on one float run the same loop as on the batched path's arrays;
        # math's differ from them in the last bits where numpy vectorises them (AVX-512: SVML)
        u = float(np.cbrt(-Q / 2 - math.copysign(_sqrt(_max(disc, 0.0)), Q)))
        g = u - P / (3 * u)
    else:
        m = _sqrt(_max(-P / 3, 0.0))
        arg = _clip(-Q / (2 * _max(m * m * m, 1e-300)), -1, 1)
        g = 2 * m * float(np.cos(float(np.arccos(arg)) / 3 - 4 * math.pi / 3))
    g = g - b / 3
    f = ((g + b) * g + c) * g + d
    for _ in range(iterations):
        df = (3 * g + 2 * b) * g + c
        limit = 1e-2 * (1 + abs(g))
        new = g - _clip(f * df / (df * df + 1e-300), -limit, limit)
        f_new = ((new + b) * new + c) * new + d
        a_new = abs(f_new)
        # rejected where it raises |f| above its rounding level (or f is NaN: np.where's False there)
        if a_new <= abs(f) or a_new <= _horner_noise(new, b, c, d):
            g, f = new, f_new
    return g


# ---------------------------------------------------------------------------------------------------
# Scalars: numpy's semantics where they differ from Python's (NaN propagates; sqrt of < 0 is NaN)


def _max(a, b):
    """np.maximum: NaN if either is NaN."""
    return a if a >= b or a != a else b


def _clip(x, lo, hi):
    """np.clip: NaN stays NaN."""
    return lo if x < lo else hi if x > hi else x


def _sqrt(x):
    return math.sqrt(x) if x >= 0 else NAN
