"""P3P in closed form: Lambda Twist (Persson & Nordberg, ECCV 2018), elementwise over a batch.

One real root of a cubic makes a pencil of the quadrics of (2.1) (Bondyfalat 2000, §2.1) degenerate; its
two lines give up to four solutions.
"""

import numpy as np

from ._p3p_common import EPS, _dot


def _lambda_twist(a2, b2, c2, p, q, r):
    """Lambda Twist (Persson & Nordberg 2018), elementwise: up to four real solutions of (2.1).

    Returns
    -------
    lam : ndarray (3, 4, N)
        (PA, PB, PC) of the four candidates (two lines of the degenerate conic × two roots each); NaN
        where a root is complex.
    """
    a12, a13, a23 = c2, b2, a2  # |AB|², |AC|², |BC|²
    b12, b13, b23 = -2 * p, -2 * q, -2 * r
    with np.errstate(all="ignore"):
        p3, p2, p1, p0 = _cubic_coefficients(a12, a13, a23, p, q, r)
        inv = 1 / p3
        g = _cubic_root(p2 * inv, p1 * inv, p0 * inv)
        # The degenerate member A of the pencil of conics (rank 2: one eigenvalue is 0).
        e1, e2, u, v = _eig_known_zero(*_pencil_member(g, a12, a13, a23, p, q, r))
        # the two lines of A: directions u ± s v for unit eigenvectors; u, v are not normalised here,
        # so s carries |u| / |v|
        slope = np.sqrt(np.maximum(0.0, -e2 / e1) * (_dot(u, u) / _dot(v, v)))
        s = np.stack([slope, -slope])  # (2, N): both lines at once
        w0, w1, bb, cc = _line_quadratic(s, u, v, a12, a13, b12, b13)
        tau = _quadratic_roots(bb, cc)  # (2 roots, 2 lines, N); NaN where complex
        lam = np.empty((3, 2, 2, len(a2)))
        np.sqrt(a23 / (tau * (b23 + tau) + 1), out=lam[1])
        np.multiply(tau, lam[1], out=lam[2])
        np.multiply(w0, lam[1], out=lam[0])
        lam[0] += w1 * lam[2]
    return lam.reshape(3, 4, -1)


# The formulas below serve arrays (here) and Python floats (the single-instance path, _p3p_single): one
# text, one order of operations, the same bits.


def _cubic_coefficients(a12, a13, a23, p, q, r):
    """p3, p2, p1, p0 of the cubic whose root makes the pencil of the quadrics of (2.1) degenerate."""
    s31, s23, s12 = 1 - q * q, 1 - r * r, 1 - p * p
    blob = p * q * r - 1
    p3 = a13 * (a23 * s31 - a13 * s23)
    p2 = 2 * blob * a23 * a13 + a13 * (2 * a12 + a13) * s23 + a23 * (a23 - a12) * s31
    p1 = a23 * (a13 - a23) * s12 - a12 * a12 * s23 - 2 * a12 * (blob * a23 + a13 * s23)
    p0 = a12 * (a12 * s23 - a23 * s12)
    return p3, p2, p1, p0


def _pencil_member(g, a12, a13, a23, p, q, r):
    """The entries m00, m01, m02, m11, m12, m22 of the member of the pencil at the cubic's root g."""
    return (
        a23 * (1 - g),
        -a23 * p,
        a23 * q * g,
        a23 - a12 + a13 * g,
        r * (a12 - a13 * g),
        g * (a13 - a23) - a12,
    )


def _line_quadratic(s, u, v, a12, a13, b12, b13):
    """On the line of direction u − s v: x1 = w0 x2 + w1 x3, and the quadratic τ² + bb τ + cc in
    τ = x3 / x2 (returns w0, w1, bb, cc)."""
    w2 = 1 / (s * v[0] - u[0])
    w0, w1 = (u[1] - s * v[1]) * w2, (u[2] - s * v[2]) * w2
    d13 = a13 - a12
    k = 1 / ((d13 * w1 - a12 * b13) * w1 - a12)
    bb = (a13 * b12 * w1 - a12 * b13 * w0 + 2 * d13 * w0 * w1) * k
    cc = ((d13 * w0 + a13 * b12) * w0 + a13) * k
    return w0, w1, bb, cc


def _shifted_adjugate(e, m00, m01, m02, m11, m12, m22):
    """The adjugate of A − eI (symmetric): c00, c11, c22, c01, c02, c12."""
    b00, b11, b22 = m00 - e, m11 - e, m22 - e
    c00, c11, c22 = b11 * b22 - m12 * m12, b00 * b22 - m02 * m02, b00 * b11 - m01 * m01
    c01, c02, c12 = m02 * m12 - m01 * b22, m01 * m12 - m02 * b11, m01 * m02 - b00 * m12
    return c00, c11, c22, c01, c02, c12


def _cubic_root(b, c, d, iterations=2):
    """A real root of g³ + b g² + c g + d: the only one, or the leftmost of three (Lambda Twist's
    choice), by Cardano's or the trigonometric formula, then Newton steps."""
    P = c - b * b / 3
    Q = (2 * b * b - 9 * c) * b / 27 + d
    disc = Q * Q / 4 + P * P * P / 27
    with np.errstate(all="ignore"):
        u = np.cbrt(-Q / 2 - np.copysign(np.sqrt(np.maximum(disc, 0.0)), Q))  # no cancellation
        one = u - P / (3 * u)  # u = 0 only for a triple root (disc = 0: the other branch)
        m = np.sqrt(np.maximum(-P / 3, 0.0))
        # m * m * m, not m**3: numpy's power and the C library's pow differ in the last bit on some CPUs
        arg = np.clip(-Q / (2 * np.maximum(m * m * m, 1e-300)), -1, 1)
        three = 2 * m * np.cos(np.arccos(arg) / 3 - 4 * np.pi / 3)  # leftmost of the three
        g = np.where(disc > 0, one, three) - b / 3
        f = ((g + b) * g + c) * g + d
        for _ in range(iterations):
            df = (3 * g + 2 * b) * g + c
            # damped where f' vanishes (a double root), and bounded: the start is already close
            limit = 1e-2 * (1 + np.abs(g))
            new = g - np.clip(f * df / (df * df + 1e-300), -limit, limit)
            # rejected where it raises |f| above its rounding level: at a double root f and f' are rounding
            # noise and the step is arbitrary (it moved a start exact to 7e-15 by 0.21 on
            # (g + 40)² (g + 25)); at rounding level |f| does not tell better from worse: kept, as before
            f_new = ((new + b) * new + c) * new + d
            a_new = np.abs(f_new)
            keep = (a_new <= np.abs(f)) | (a_new <= _horner_noise(new, b, c, d))  # False for NaN
            g, f = np.where(keep, new, g), np.where(keep, f_new, f)
    return g


def _horner_noise(g, b, c, d):
    """The rounding level of f(g) = ((g + b) g + c) g + d in float64: 4ε (((|g| + |b|) |g| + |c|) |g| + |d|),
    above Horner's error bound γ_5 Σ |coefficient| |g|^k, γ_5 ≈ 5u = 2.5ε (Higham 2002, §5.1)."""
    ag = abs(g)  # abs, not np.abs: the scalar twin (_p3p_single._cubic_root) calls it with floats
    return 4 * EPS * (((ag + abs(b)) * ag + abs(c)) * ag + abs(d))


def _eig_known_zero(m00, m01, m02, m11, m12, m22):
    """The two non-zero eigenpairs of a symmetric 3×3 matrix of rank 2, |e1| ≥ |e2|, closed form.

    Eigenvectors (not normalised) are columns of the adjugate of A − eI (rank 1 for a simple e): the
    column of largest diagonal entry, i.e. the largest one."""
    tr = m00 + m11 + m22
    minors = m00 * m11 - m01 * m01 + m00 * m22 - m02 * m02 + m11 * m22 - m12 * m12
    e1, e2 = _quadratic_pair(-tr, minors)  # the first has the larger modulus
    vecs = []
    for e in (e1, e2):
        c00, c11, c22, c01, c02, c12 = _shifted_adjugate(e, m00, m01, m02, m11, m12, m22)
        d0, d1, d2 = np.abs(c00), np.abs(c11), np.abs(c22)
        # blend instead of np.where (3× dearer): c + w (c' − c) is c' to rounding of the larger |c'|
        one = (d1 > d0).astype(float)
        col = [y + one * (x - y) for x, y in ((c01, c00), (c11, c01), (c12, c02))]
        two = (d2 > np.maximum(d0, d1)).astype(float)
        vecs.append([y + two * (x - y) for x, y in zip((c02, c12, c22), col, strict=True)])
    return e1, e2, vecs[0], vecs[1]


def _quadratic_pair(b, c):
    """Both roots of x² + b x + c, stably (real parts when the discriminant is negative); the first
    has the larger modulus."""
    big = -0.5 * (b + np.copysign(np.sqrt(np.maximum(b * b - 4 * c, 0.0)), b))
    with np.errstate(all="ignore"):
        return big, c / big


# A discriminant of τ² + b τ + c below 0 by at most this much of b² + 4|c| is a double root that rounding
# pushed off the real axis (the camera on the danger cylinder of A, B, C: a double root of (2.1)); it is
# taken as 0, and the polish and the residual of (2.1) decide, as for any candidate. On 300 random scenes
# with the camera on the cylinder the computed discriminant came within 1.5e-12 of 0 (relative): 1e-12
# found 298 of their poses, 1e-11 all (tests/vision/test_p3p_danger_cylinder.py).
DOUBLE_ROOT = 1e-11


def _quadratic_roots(b, c):
    """Real roots of τ² + b τ + c stacked on a new first axis (NaN where complex; a double root at
    rounding level, :data:`DOUBLE_ROOT`, is real)."""
    out = np.empty((2,) + np.shape(b))
    big = out[0]
    with np.errstate(all="ignore"):
        disc = b * b - 4 * c
        disc[(disc < 0) & (-disc <= DOUBLE_ROOT * (b * b + 4 * np.abs(c)))] = 0.0
        np.sqrt(disc, out=big)  # NaN when b² < 4c
        np.copysign(big, b, out=big)
        big += b
        big *= -0.5  # the root of larger modulus: no cancellation
        np.divide(c, big, out=out[1])
    return out
