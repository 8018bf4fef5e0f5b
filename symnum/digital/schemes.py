"""Integer-only arithmetized schemes: Euler and Heun circles, ellipses, general C¹ ODEs (Richard 2011).

One algorithm per scheme, written once with ``//`` and ``%``: it runs on Python ints (exact, the default)
and on NumPy integer arrays (a batch of radii or levels at once; int64 when a bound proves no overflow,
object arrays of Python ints otherwise).

The α- and β-scale schemes are the thesis's literal recurrences on the pair (X̃, X̂) with decomposition
divisor ``d = β`` (α-scale) or ``d = α`` (β-scale); the tests check that they equal the ω-scale scheme
followed by ``split(·, d)`` (spec §2, key identity).
"""

import math

import numpy as np

from symnum.digital._exact import exact, positive_int, psi
from symnum.digital._omega import as_omega

SCALES = ("omega", "alpha", "beta")
_INT64_BITS = 62  # headroom below 2**63 for the sums of one step


def circle_start(R, alpha, beta):
    """Validated parameters of a circle run: ``(ω, ⌊ωR⌋)`` with ω = αβ (Richard 2011, (4.5)).

    Examples
    --------
    >>> circle_start("0.8", 20, 20)
    (400, 320)
    >>> circle_start(1, 0, 10)
    Traceback (most recent call last):
    ...
    ValueError: alpha must be a positive integer (alpha >= 1), got 0
    """
    alpha, beta = _scale_param(alpha, "alpha"), _scale_param(beta, "beta")
    radius = exact(R, "R")
    if radius <= 0:
        raise ValueError(f"R must be positive (Richard 2011, §4.1.3), got {R!r}")
    omega = alpha * beta
    return omega, math.floor(omega * radius)


def _scale_param(value, name):
    try:
        return positive_int(value, name)
    except ValueError:
        raise ValueError(f"{name} must be a positive integer ({name} >= 1), got {value!r}") from None


def one_turn(beta):
    """⌊2πβ⌋, the number of points of one turn at step 1/β (Fig. 4.6–4.8), computed exactly.

    Examples
    --------
    >>> one_turn(35), one_turn(24)
    (219, 150)
    """
    import mpmath

    return psi(positive_int(beta, "beta"), lambda: 2 * mpmath.pi)


def _divisor(scale, alpha, beta):
    if scale not in SCALES:
        raise ValueError(f"scale must be one of {SCALES}, got {scale!r}")
    return {"omega": None, "alpha": beta, "beta": alpha}[scale]


# ----------------------------------------------------------------------------------------------------
# One step of each scheme, on the ω-scale values (shared by the literal split forms below).


def euler_step(X, Y, beta, A=1, B=1):
    """One ω-scale Euler step of the circle (Scheme 1, (4.5)) or ellipse ((5.19) with A, B).

    Examples
    --------
    >>> euler_step(0, 20, 10)
    (-2, 20)
    """
    return X + (-A * Y) // (B * beta), Y + (B * X) // (A * beta)


def euler_increments(X, Y, beta, A=1, B=1):
    """The ω-scale increments (F¹, F²) of Scheme 1 / (5.19): ``((−AY) ÷ Bβ, (BX) ÷ Aβ)``."""
    return (-A * Y) // (B * beta), (B * X) // (A * beta)


def heun_increments(X, Y, beta):
    """The ω-scale increments of Scheme 4, (5.4): ``((A¹+C¹) ÷ 2β, (A²+C²) ÷ 2β)``."""
    a1, a2 = -Y, X
    b1, b2 = X + a1 // beta, Y + a2 // beta
    c1, c2 = -b2, b1
    return (a1 + c1) // (2 * beta), (a2 + c2) // (2 * beta)


def heun_step(X, Y, beta):
    """One ω-scale Heun step of the circle (Scheme 4, (5.4)).

    Examples
    --------
    >>> heun_step(0, 20, 10)
    (-2, 19)
    """
    f1, f2 = heun_increments(X, Y, beta)
    return X + f1, Y + f2


def _split_step(state, increments, d):
    """Literal α/β-scale update of Schemes 2, 3, 5, 6 and (5.20) with decomposition divisor `d`."""
    xt, yt, xh, yh = state
    f1, f2 = increments(xt * d + xh, yt * d + yh)
    return xt + (xh + f1) // d, yt + (yh + f2) // d, (xh + f1) % d, (yh + f2) % d


def _run(step, state, steps):
    rows = [state]
    for _ in range(steps):
        state = step(state)
        rows.append(state)
    return rows


# ----------------------------------------------------------------------------------------------------
# Public circle and ellipse schemes.


def euler_circle_states(R, alpha, beta, steps, scale="alpha"):
    """Full state per step of the arithmetized Euler circle (Schemes 1–3, Richard 2011 (4.5)–(4.7)).

    Returns
    -------
    ndarray
        ``(steps + 1, 2)`` rows ``(X, Y)`` at scale ``"omega"``; ``(steps + 1, 4)`` rows
        ``(X̃, Ỹ, X̂, Ŷ)`` at ``"alpha"`` (divisor β) or ``"beta"`` (divisor α).

    Examples
    --------
    Fig. 4.6(b), (R, α, β) = (1, 24, 22): the first states of Scheme 2.

    >>> euler_circle_states(1, 24, 22, 2).tolist()
    [[0, 24, 0, 0], [-2, 24, 20, 0], [-3, 23, 18, 20]]
    """
    return _ellipse_states(1, 1, circle_start(R, alpha, beta)[1], alpha, beta, steps, scale, "euler")


def euler_circle(R, alpha, beta, steps, scale="alpha"):
    """Pixels of the arithmetized Euler circle at scale ω, α or β (Schemes 1–3, Richard 2011 §4.1.3).

    Parameters
    ----------
    R : int, Fraction or decimal string
        The radius, exact (a float is refused: see :func:`symnum.digital.exact`).
    alpha, beta : int
        Scales, ω = αβ; the step is h = 1/β.
    steps : int
        Number of steps; ``steps + 1`` points are returned.
    scale : {"omega", "alpha", "beta"}

    Returns
    -------
    ndarray of shape (steps + 1, 2)
        Integer pixel coordinates (int64, or object ints when they would not fit).

    Examples
    --------
    Fig. 4.5 (ω-scale, R = 1, α = 2, β = 10): consecutive points are far apart.

    >>> euler_circle(1, 2, 10, 3, scale="omega").tolist()
    [[0, 20], [-2, 20], [-4, 19], [-6, 18]]
    >>> euler_circle("0.8", 20, 20, 3, scale="beta").tolist()
    [[0, 16], [-1, 16], [-2, 15], [-3, 15]]
    """
    return euler_circle_states(R, alpha, beta, steps, scale)[:, :2]


def heun_circle_states(R, alpha, beta, steps, scale="alpha"):
    """Full state per step of the arithmetized Heun circle (Schemes 4–6, Richard 2011 (5.4)–(5.6)).

    Examples
    --------
    >>> heun_circle_states(1, 25, 35, 2).tolist()
    [[0, 25, 0, 0], [-1, 24, 10, 34], [-2, 24, 20, 32]]
    """
    _, y0 = circle_start(R, alpha, beta)
    steps = _steps(steps)
    d = _divisor(scale, alpha, beta)
    start = (0, y0) if d is None else (0, y0 // d, 0, y0 % d)
    if d is None:
        rows = _run(lambda s: heun_step(s[0], s[1], beta), start, steps)
    else:
        rows = _run(lambda s: _split_step(s, lambda x, y: heun_increments(x, y, beta), d), start, steps)
    return as_int_array(rows)


def heun_circle(R, alpha, beta, steps, scale="alpha"):
    """Pixels of the arithmetized Heun circle (Schemes 4–6, Richard 2011 §5.1), shape ``(steps + 1, 2)``.

    Examples
    --------
    Fig. 5.1 (ω-scale, R = 1, ω = 20, β = 10):

    >>> heun_circle(1, 2, 10, 3, scale="omega").tolist()
    [[0, 20], [-2, 19], [-4, 18], [-6, 17]]
    """
    return heun_circle_states(R, alpha, beta, steps, scale)[:, :2]


def ellipse_ratio(a, b):
    """Integers (A, B) with A/B = a'/b' (Richard 2011, §5.2; spec §2.4 [R]: A = P·S, B = Q·R, reduced).

    Examples
    --------
    >>> ellipse_ratio(4, 2), ellipse_ratio("1.5", "2/3")
    ((2, 1), (9, 4))
    """
    ratio = exact(a, "a") / exact(b, "b")
    if ratio <= 0:
        raise ValueError("the semi-axes a and b must be positive")
    return ratio.numerator, ratio.denominator


def euler_ellipse_states(a, b, alpha, beta, steps, scale="alpha"):
    """Full state per step of the arithmetized Euler ellipse x²/a'² + y²/b'² = 1 ((5.19) and (5.20)).

    Starts at (0, ⌊ωb'⌋). At ``"alpha"`` this is the corrected (5.20): the printed
    ``X̃ + (X̃ + F¹) ÷ β`` reads ``X̃ + (X̂ + F¹) ÷ β`` (spec §8 item 4, ERRATA.md).

    Examples
    --------
    Fig. 5.7, E^(2)(0, 4, 2) with β = 7 (level 1):

    >>> euler_ellipse_states(4, 2, 2, 7, 3)[:, :2].tolist()
    [[0, 4], [-2, 4], [-3, 3], [-4, 3]]
    """
    A, B = ellipse_ratio(a, b)
    alpha, beta = _scale_param(alpha, "alpha"), _scale_param(beta, "beta")
    y0 = math.floor(alpha * beta * exact(b, "b"))
    return _ellipse_states(A, B, y0, alpha, beta, steps, scale, "euler")


def euler_ellipse(a, b, alpha, beta, steps, scale="alpha"):
    """Pixels of the Euler ellipse, shape ``(steps + 1, 2)`` ((5.19)/(5.20), Richard 2011 §5.2)."""
    return euler_ellipse_states(a, b, alpha, beta, steps, scale)[:, :2]


def _ellipse_states(A, B, y0, alpha, beta, steps, scale, kind):
    steps = _steps(steps)
    d = _divisor(scale, alpha, beta)
    if d is None:
        rows = _run(lambda s: euler_step(s[0], s[1], beta, A, B), (0, y0), steps)
    else:

        def increments(x, y):
            return euler_increments(x, y, beta, A, B)

        rows = _run(lambda s: _split_step(s, increments, d), (0, y0 // d, 0, y0 % d), steps)
    return as_int_array(rows)


def _steps(steps):
    if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 0:
        raise ValueError(f"steps must be a non-negative integer, got {steps!r}")
    return int(steps)


def as_int_array(rows):
    """Rows of ints as an int64 array when every value fits, else an object array of Python ints."""
    try:
        return np.array(rows, dtype=np.int64)
    except OverflowError:
        return np.array(rows, dtype=object)


# ----------------------------------------------------------------------------------------------------
# General C¹ right-hand side (Appendix D, Schemes 7–12).


def arithmetize(f, omega, backend="exact"):
    """Direct arithmetization F(T, Z) = ⌊ω f(T/ω, Z/ω)⌋ of f (Richard 2011, Def. 12).

    Parameters
    ----------
    f : callable
        ``f(t, z) -> sequence``. With ``backend="exact"`` it is called with a Fraction `t` and a tuple of
        Fractions `z` and must return exact rationals. With ``backend="mpmath"`` it gets mpmath reals and
        may be transcendental; each component is floored with the guarded floor of :func:`psi` (the same
        value at two precisions, away from an integer, else :class:`ValueError`).
    omega : int
    backend : {"exact", "mpmath"}

    Examples
    --------
    >>> F = arithmetize(lambda t, z: (-z[1], z[0]), 20)
    >>> F(0, (3, 7))
    (-7, 3)
    >>> import mpmath
    >>> G = arithmetize(lambda t, z: (mpmath.sin(z[0]),), 1000, backend="mpmath")
    >>> G(0, (1000,))
    (841,)
    """
    from fractions import Fraction

    omega = positive_int(omega, "omega")
    if backend == "mpmath":
        import mpmath

        def F_mp(T, Z):
            def component(i):
                # Re-evaluated by psi at each working precision, so the guard sees the true value.
                return lambda: f(mpmath.mpf(T) / omega, tuple(mpmath.mpf(z) / omega for z in Z))[i]

            size = len(f(mpmath.mpf(T) / omega, tuple(mpmath.mpf(z) / omega for z in Z)))
            return tuple(psi(omega, component(i)) for i in range(size))

        return F_mp
    if backend != "exact":
        raise ValueError(f"backend must be 'exact' or 'mpmath', got {backend!r}")

    def F(T, Z):
        values = f(Fraction(T, omega), tuple(Fraction(z, omega) for z in Z))
        return tuple(math.floor(omega * exact(v, "f(t, z)")) for v in values)

    return F


def _ode_start(a, b, alpha, beta):
    alpha, beta = _scale_param(alpha, "alpha"), _scale_param(beta, "beta")
    omega = alpha * beta
    return alpha, beta, psi(omega, a), tuple(psi(omega, v) for v in b)


def euler_scheme(F, a, b, alpha, beta, steps, scale="omega"):
    """Arithmetized Euler scheme for z' = f(t, z), z(a) = b (Schemes 7–9, Richard 2011 (D.4), (D.6), (D.7)).

    Parameters
    ----------
    F : callable
        The exact arithmetized right-hand side ``F(T, Z) -> tuple of ints`` at scale ω (see
        :func:`arithmetize`).
    a, b : exact rational, sequence of exact rationals
    alpha, beta, steps : int
    scale : {"omega", "alpha", "beta"}

    Returns
    -------
    ndarray
        ``(steps + 1, 1 + n)`` rows ``(T, Z¹…Zⁿ)`` at ``"omega"``; ``(steps + 1, 2 + 2n)`` rows
        ``(T̃, Z̃¹…Z̃ⁿ, T̂, Ẑ¹…Ẑⁿ)`` at ``"alpha"`` (divisor β) or ``"beta"`` (divisor α).

    Examples
    --------
    The circle is f(t, (x, y)) = (−y, x); Scheme 7 then equals Scheme 1.

    >>> F = arithmetize(lambda t, z: (-z[1], z[0]), 20)
    >>> euler_scheme(F, 0, (0, 1), 2, 10, 2).tolist()
    [[0, 0, 20], [2, -2, 20], [4, -4, 19]]
    """
    return _ode_scheme(F, a, b, alpha, beta, steps, scale, heun=False)


def heun_scheme(F, a, b, alpha, beta, steps, scale="omega"):
    """Arithmetized Heun scheme (Schemes 10–12, Richard 2011 (D.11), (D.13), (D.14)).

    (D.13)/(D.14) print ``T̂' = (T̂ + α) ÷ d``; the remainder ``mod d`` is meant (spec §8 item 7).

    Examples
    --------
    >>> F = arithmetize(lambda t, z: (-z[1], z[0]), 20)
    >>> heun_scheme(F, 0, (0, 1), 2, 10, 2).tolist()
    [[0, 0, 20], [2, -2, 19], [4, -4, 18]]
    """
    return _ode_scheme(F, a, b, alpha, beta, steps, scale, heun=True)


def _ode_scheme(F, a, b, alpha, beta, steps, scale, heun):
    alpha, beta, t0, z0 = _ode_start(a, b, alpha, beta)
    d = _divisor(scale, alpha, beta)
    steps = _steps(steps)

    def increment(T, Z):
        first = tuple(F(T, Z))
        if not heun:
            return tuple(v // beta for v in first)  # F_n = ⌊F(T_n, Z_n)/β⌋
        mid = tuple(z + v // beta for z, v in zip(Z, first, strict=True))
        second = tuple(F(T + alpha, mid))
        return tuple((u + v) // (2 * beta) for u, v in zip(first, second, strict=True))

    if d is None:

        def step(state):
            T, Z = state[0], state[1:]
            return (T + alpha, *(z + f for z, f in zip(Z, increment(T, Z), strict=True)))

        return as_int_array(_run(step, (t0, *z0), steps))
    n = len(z0)

    def split_step(state):
        tilde, hat = state[: n + 1], state[n + 1 :]
        full = [t * d + h for t, h in zip(tilde, hat, strict=True)]
        incs = (alpha, *increment(full[0], tuple(full[1:])))
        new_tilde = tuple(t + (h + f) // d for t, h, f in zip(tilde, hat, incs, strict=True))
        new_hat = tuple((h + f) % d for h, f in zip(hat, incs, strict=True))
        return new_tilde + new_hat

    start = tuple(v // d for v in (t0, *z0)) + tuple(v % d for v in (t0, *z0))
    return as_int_array(_run(split_step, start, steps))


# ----------------------------------------------------------------------------------------------------
# Batches (NumPy) and Ω-versions.


def int_dtype(max_abs_start, beta_min, steps, factor=8):
    """``np.int64`` when a growth bound proves every intermediate fits, else ``object``.

    The bound: one Euler or Heun step maps the max-norm M to at most M(1 + 1/β + 1/β²) + 2, and the
    largest intermediate of a step is below `factor`·M·max(A, B).
    """
    growth = steps * math.log2(1 + 1 / beta_min + 1 / beta_min**2)
    bits = math.log2(max_abs_start + 2 * beta_min + 2) + growth + math.log2(factor)
    return np.int64 if bits < _INT64_BITS else object


def circle_batch(R, alpha, beta, steps, scale="alpha", scheme="euler"):
    """Many circles at once: pixels of shape ``(steps + 1, batch, 2)`` (vectorised Schemes 1–6).

    `R`, `alpha`, `beta` broadcast against each other (exact radii, positive integer scales). The same
    recurrence as :func:`euler_circle` / :func:`heun_circle` runs on NumPy arrays: int64 when
    :func:`int_dtype` proves no overflow, object ints otherwise.

    Examples
    --------
    >>> circle_batch([1, "0.8"], 20, 20, 2, scale="beta")[:, 1].tolist()
    [[0, 16], [-1, 16], [-2, 15]]
    """
    # object arrays: NumPy would store a scale ≥ 2^63 as uint64 and wrap it to a negative int64, or
    # refuse it (found by tests/property/test_digital.py: a silently wrong circle at β = 2^63)
    rs, als, bes = np.broadcast_arrays(*(np.asarray(v, dtype=object) for v in (R, alpha, beta)))
    starts = [
        circle_start(r, int(a), int(b)) for r, a, b in zip(rs.ravel(), als.ravel(), bes.ravel(), strict=True)
    ]
    y0 = [s[1] for s in starts]
    steps = _steps(steps)
    alphas, betas = [int(a) for a in als.ravel()], [int(b) for b in bes.ravel()]
    # the divisors 2β (Heun) and α (β-scale) must fit as well as the values (found by the same test)
    largest = max(max(abs(v) for v in y0), 2 * max(betas), max(alphas))
    dtype = int_dtype(largest, min(betas), steps)
    beta_arr = np.array(betas, dtype=dtype)
    y0 = np.array(y0, dtype=dtype)
    d = _divisor(scale, np.array(alphas, dtype=dtype), beta_arr)
    incs = _increments_fn(scheme, beta_arr)
    out = np.empty((steps + 1, y0.size, 2), dtype=dtype)
    state = _batch_start(y0, d)
    out[0] = np.stack(state[:2], axis=-1)
    for n in range(1, steps + 1):
        state = _batch_step(state, incs, d)
        out[n] = np.stack(state[:2], axis=-1)
    return out


def _increments_fn(scheme, beta):
    if scheme == "euler":
        return lambda x, y: euler_increments(x, y, beta)
    if scheme == "heun":
        return lambda x, y: heun_increments(x, y, beta)
    raise ValueError(f"scheme must be 'euler' or 'heun', got {scheme!r}")


def _batch_start(y0, d):
    zero = np.zeros_like(y0)
    if d is None:
        return zero, y0
    return zero, y0 // d, zero.copy(), y0 % d


def _batch_step(state, incs, d):
    if d is None:
        f1, f2 = incs(*state)
        return state[0] + f1, state[1] + f2
    return _split_step(state, incs, d)


def omega_levels(alpha, beta, levels):
    """Level-wise standard parameters ``[(m, α_m, β_m)]`` of Ω-scales, skipping β_m ≤ 0 or α_m ≤ 0.

    Examples
    --------
    >>> from symnum.digital import OmegaInteger
    >>> n = OmegaInteger.identity()
    >>> omega_levels(2 * n, 9 * n, range(0, 3))
    [(1, 2, 9), (2, 4, 18)]
    """
    alpha, beta = as_omega(alpha), as_omega(beta)
    return [(m, alpha[m], beta[m]) for m in levels if alpha[m] > 0 and beta[m] > 0]


def omega_circle(R, alpha, beta, levels, steps=None, scale="alpha", scheme="euler"):
    """Ω-circle run level by level: ``{m: pixels}`` (Richard 2011, §5.2; spec §1.3, Ω version).

    An Ω-run equals independent standard runs with (α_m, β_m); `steps` defaults to one turn
    ``⌊2πβ_m⌋ − 1`` steps (``⌊2πβ_m⌋`` points) at each level.

    Examples
    --------
    Fig. 5.5, ((2), (2n), (9n)): start (0, 4m).

    >>> from symnum.digital import OmegaInteger
    >>> n = OmegaInteger.identity()
    >>> {m: p[0].tolist() for m, p in omega_circle(2, 2 * n, 9 * n, [1, 2]).items()}
    {1: [0, 4], 2: [0, 8]}
    """
    run = euler_circle if scheme == "euler" else heun_circle
    return {
        m: run(R, a, b, one_turn(b) - 1 if steps is None else steps, scale)
        for m, a, b in omega_levels(alpha, beta, levels)
    }


def omega_ellipse(a, b, alpha, beta, levels, steps=None, scale="alpha"):
    """Ω-ellipse E_d^α(0, a', b') level by level: ``{m: pixels}`` ((5.19)/(5.20), Richard 2011 §5.2)."""
    return {
        m: euler_ellipse(a, b, am, bm, one_turn(bm) - 1 if steps is None else steps, scale)
        for m, am, bm in omega_levels(alpha, beta, levels)
    }
