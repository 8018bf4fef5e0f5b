"""Property tests of :func:`symnum.polys.solve_system` (float route; Bondyfalat 2000 Algs. 1–2).

Systems are built from known roots: ``f_1 = Π (x − x_j)^{m_j}``, ``f_2 = y − L(x)`` (``L`` interpolates
the ``y_j``), then a random rational change of variables makes them dense (and puts roots at infinity:
the Bézout number exceeds the affine count), equations are scaled by large or tiny factors and the roots
by ``10^s``. Root sets: generic, clustered (gaps down to 1e-8), multiple (multiplicity 2–3). The property:
every certified root (``mask``) is a root to the accuracy its residual and condition promise, every
well-separated simple root is found and certified, and every other root says why it is not certified.
"""

import numpy as np
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from symnum.polys import PositiveDimensionalError, SolverBudgetError, solve_system

X, Y = sp.symbols("x y")
KINDS = ("generic", "clustered", "multiple")


def _rational(v, digits=6):
    return sp.Rational(int(round(v * 10**digits)), 10**digits)


@st.composite
def systems(draw):
    """(polys, true roots (k, 2) complex, multiplicities, kind)."""
    kind = draw(st.sampled_from(KINDS))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    k = draw(st.integers(1, 4))
    xs = [_rational(v) for v in rng.uniform(-3, 3, k)]
    if kind == "clustered" and k > 1:
        gap = sp.Rational(1, 10 ** draw(st.integers(2, 8)))
        xs = [xs[0] + j * gap for j in range(k)]
    mult = [1] * k
    if kind == "multiple":
        mult[0] = draw(st.integers(2, 3))
    ys = [_rational(v) for v in rng.uniform(-3, 3, k)]
    f1 = sp.Mul(*[(X - a) ** m for a, m in zip(xs, mult, strict=True)])
    lagrange = sp.interpolate(list(zip(xs, ys, strict=True)), X) if k > 1 else ys[0]
    f2 = Y - lagrange
    # a rational change of variables (x, y) = (u + a v, b u + v), det 1 − ab ≠ 0: dense equations
    a, b = (_rational(v, 2) for v in rng.uniform(-1, 1, 2))
    if 1 - a * b == 0:
        a += sp.Rational(1, 3)
    u, v = sp.symbols("u v")
    change = {X: u + a * v, Y: b * u + v}
    g1 = sp.expand(f1.subs(change, simultaneous=True))
    g2 = sp.expand((f2 + draw(st.sampled_from([0, 1])) * f1).subs(change, simultaneous=True))
    # scale the unknowns by 10^s (roots × 10^s) and the equations by 10^e
    s = draw(st.integers(-4, 4))
    ten = sp.Integer(10) ** s
    g1, g2 = (sp.expand(g.subs({u: u / ten, v: v / ten}, simultaneous=True)) for g in (g1, g2))
    e1, e2 = draw(st.integers(-8, 8)), draw(st.integers(-8, 8))
    polys = [sp.expand(g1 * sp.Integer(10) ** e1), sp.expand(g2 * sp.Integer(10) ** e2)]
    polys = [p.subs({u: X, v: Y}, simultaneous=True) for p in polys]
    det = 1 - a * b
    roots = []
    for x0, y0 in zip(xs, ys, strict=True):  # invert the change, then scale
        u0, v0 = (x0 - a * y0) / det, (y0 - b * x0) / det
        roots.append([complex(u0 * 10**s), complex(v0 * 10**s)])
    return polys, np.array(roots), np.array(mult), kind, 10.0**s


@given(systems())
def test_certified_roots_are_roots_and_simple_roots_are_found(system):
    polys, true, mult, kind, scale = system
    sol = solve_system(polys, [X, Y], rng=0)
    assert sol.dimension == int(mult.sum())
    assert int(sol.multiplicity.sum()) == sol.dimension
    dist = np.abs(sol.roots[:, None, :] - true[None, :, :]).max(axis=-1)  # (found, true)
    ok = sol.mask
    # a certified root has a residual ≤ tol and is within condition × residual of a true root
    assert np.all(sol.residuals[ok] <= 1e-10)
    rho = np.maximum(1.0, np.abs(sol.roots).max(axis=1))
    bound = (10 * sol.condition * np.maximum(sol.residuals, 1e-16) + 1e-13) * rho
    assert np.all(dist.min(axis=1)[ok] <= bound[ok]), (dist.min(axis=1)[ok], bound[ok])
    reasons = sol.reason
    assert all(str(r) == "" for r in reasons[ok]) and all(str(r) != "" for r in reasons[~ok])
    # every simple root whose condition leaves float64 1e-10 is found and certified
    kappa = _condition(polys, true)
    for j in np.flatnonzero((mult == 1) & (kappa < 1e6)):
        rho_j = max(1.0, np.abs(true[j]).max())
        assert np.any(ok & (dist[:, j] <= 1e-8 * rho_j)), (kind, j, dist[:, j], kappa[j], reasons)


def _condition(polys, points):
    """√n ‖(D⁻¹ J)⁻¹‖₂ / ρ with D_i = Σ|c_α| ρ^{|α|}, ρ = max(1, ‖ζ‖_∞) (the root's condition number)."""
    jac = sp.lambdify([X, Y], sp.Matrix(polys).jacobian([X, Y]))
    out = []
    for z in points:
        rho = max(1.0, float(np.abs(z).max()))
        rows = [sum(abs(complex(c)) * rho ** sum(m) for m, c in sp.Poly(p, X, Y).terms()) for p in polys]
        sv = np.linalg.svd(np.array(jac(*z), dtype=complex) / np.array(rows)[:, None], compute_uv=False)
        out.append(np.sqrt(2) / sv[-1] / rho if sv[-1] > 0 else np.inf)
    return np.array(out)


# --- regression tests of what the property above found -----------------------------------------------


def test_linear_system_is_solved_not_a_type_error():
    """Found: a system of linear equations only (every unknown eliminated) raised TypeError in the back
    substitution."""
    sol = solve_system([X - sp.Rational(23, 25) * Y - 1, -sp.Rational(97, 100) * X + Y + 2], [X, Y])
    assert sol.mask.all() and sol.method == "linear"
    x0 = sp.solve([X - sp.Rational(23, 25) * Y - 1, -sp.Rational(97, 100) * X + Y + 2], [X, Y])
    assert np.allclose(sol.roots[0], [complex(x0[X]), complex(x0[Y])], rtol=1e-15)


def test_root_already_exact_before_newton_is_certified():
    """Found: when the eigenvector gave a root to rounding, every Newton step raised the residual a little,
    was rejected, and the root kept "last step = inf": uncertified ("Newton did not converge")."""
    r = sp.Rational
    f = [
        10 * X**2
        + r(63, 5) * X * Y
        + r(55951, 10000) * X
        + r(3969, 1000) * Y**2
        + r(3524913, 10**6) * Y
        - r(709434041, 62500000),
        r(3363713, 4406100) * X + r(2814193, 2937400) * Y + r(61880830997, 22030500000),
    ]
    sol = solve_system(f, [X, Y], rng=0)
    assert sol.mask.all() and np.all(sol.steps <= 1e-13)


def test_scaling_an_equation_does_not_uncertify_its_roots():
    """Found: the condition number was that of the raw Jacobian, so an equation times 1e13 made four
    well-separated simple roots "ill-conditioned" (1e13 > 1e12) and uncertified."""
    f = [X**2 + Y**2 - 5, X * Y - 2]
    ref = solve_system(f, [X, Y], rng=0)
    scaled = solve_system([f[0], f[1] * sp.Integer(10) ** 13], [X, Y], rng=0)
    assert ref.mask.all() and scaled.mask.all()
    assert np.allclose(np.sort(scaled.condition), np.sort(ref.condition), rtol=1e-6)


def _scaled_system(e, mult):
    """Roots ``(x_j − y_j/3, y_j) · 10^e`` of ``Π (x + y/3 − a_j 10^e)^{m_j} / 10^{e Σm}`` and a line
    through them times 1e9: coefficients from 10^{-e Σm} to 1e9."""
    s = sp.Integer(10) ** e
    xs = [sp.Rational(-1018, 100), sp.Rational(-519, 100), sp.Rational(915, 100)]
    ys = [sp.Rational(916, 100), sp.Rational(1532, 100), sp.Rational(-2156, 100)]
    f1 = sp.expand(
        sp.Mul(*[(X + Y / 3 - a * s) ** m for a, m in zip(xs, mult, strict=True)]) / s ** sum(mult)
    )
    lagrange = sp.interpolate(list(zip(xs, ys, strict=True)), X)
    f2 = sp.expand((Y - s * lagrange.subs(X, (X + Y / 3) / s)) * sp.Integer(10) ** 9)
    true = np.array([[float((a - b / 3) * s), float(b * s)] for a, b in zip(xs, ys, strict=True)])
    return [f1, f2], true


def _certified_near(sol, z):
    return bool(np.any(sol.mask & (np.abs(sol.roots - z).max(axis=1) <= 1e-8 * np.abs(z).max())))


def test_roots_of_size_1e5_are_certified():
    """Found: roots of size 1e5 (coefficients from 1e-24 to 1e9) were found but none certified: the raw
    Jacobian's condition number exceeded 1e12 although the roots are well-conditioned."""
    f, true = _scaled_system(4, [1, 1, 1])
    sol = solve_system(f, [X, Y], rng=0)
    assert len(sol) == 3 and all(_certified_near(sol, z) for z in true)


def test_balancing_keeps_simple_roots_next_to_a_triple_root_at_scale_1e6():
    """Found: with roots of size 1e6 next to a triple root (coefficients down to 1e-30) the null-space
    route lost a simple root; :func:`symnum.polys.routes.balance` scales unknowns and equations by powers
    of 2 first."""
    f, true = _scaled_system(6, [3, 1, 1])
    sol = solve_system(f, [X, Y], rng=0)
    assert sol.dimension == 5
    assert _certified_near(sol, true[1]) and _certified_near(sol, true[2])
    # the triple root: one root of multiplicity 3, or three uncertified ones that say they are a cluster
    near = np.abs(sol.roots - true[0]).max(axis=1) <= 1e-2 * np.abs(true[0]).max()
    assert sol.multiplicity[near].sum() == 3 and not sol.mask[near].any()
    assert all("multiple root" in why or "3 uncertified roots" in why for why in sol.reason[near])


def test_numerically_singular_d_is_not_taken_for_a_quotient():
    """Found (once the balancing was in): for a system with roots at infinity whose D rounds to a pivot of
    ~ε instead of 0, the Macaulay route returned "6 roots, dimension 6" for 3 affine roots (the spurious
    ones huge and uncertified). D was taken as regular unless a pivot was exactly 0; a lower bound of
    cond(D) now sends such systems to the null-space route."""
    r = sp.Rational
    f = [
        X**3 / 1000
        + 63 * X**2 * Y / 100000
        - r(246831, 10**8) * X**2
        + 1323 * X * Y**2 / 10**7
        - r(5183451, 5 * 10**9) * X * Y
        + r(20308504187, 10**13) * X
        + 9261 * Y**3 / 10**9
        - r(108852471, 10**12) * Y**2
        + r(426478587927, 10**15) * Y
        - r(556973717817933, 10**18),
        r(4183543, 2) * X**2
        + r(87854403, 100) * X * Y
        - r(344478189761, 100000) * X
        + r(1844942463, 20000) * Y**2
        - r(7234032950981, 10**7) * Y
        + r(28364719892520747, 2 * 10**10),
    ]
    sol = solve_system(f, [X, Y], rng=0)
    # not the Macaulay route; its ill-conditioned root left uncertified sends `auto` on to the Gröbner route
    assert sol.dimension == 3 and sol.method == "groebner" and "uncertified" in sol.info["fallback"]
    assert solve_system(f, [X, Y], rng=0, method="nullspace").dimension == 3
    true = np.array([[1.58395521, -3.6294534], [0.47382067, 1.66166349], [0.33617232, 2.32189373]])
    for z in true:  # the first is ill-conditioned (condition ~1e11): found to 1e-5, and not certified
        assert np.abs(sol.roots - z).max(axis=1).min() <= 1e-4


# --- issue 16: a zero-dimensional system is never called positive-dimensional ---------------------------


@st.composite
def three_unknowns(draw):
    """(polys, roots, multiplicities): Π (x − a_j)^{m_j}, y − L_1(x), z − L_2(x), made dense by a random
    unimodular rational change of variables and by adding multiples of the first equation."""
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    k = draw(st.integers(1, 4))
    xs = sorted({_rational(v, 3) for v in rng.uniform(-3, 3, k)})
    mult = [int(m) for m in rng.integers(1, 3, len(xs))]
    z_ = sp.Symbol("z")
    f1 = sp.Mul(*[(X - a) ** m for a, m in zip(xs, mult, strict=True)])
    lines = [_line(xs, rng, X) for _ in range(2)]
    polys = [f1, Y - lines[0], z_ - lines[1] + int(rng.integers(0, 2)) * f1]
    a, b = (_rational(v, 1) for v in rng.uniform(-1, 1, 2))
    change = {X: X + a * Y, Y: Y + b * z_}  # unimodular: det 1
    polys = [sp.expand(p.subs(change, simultaneous=True)) for p in polys]
    polys[1] = sp.expand(polys[1] + polys[0] * int(rng.integers(0, 2)))
    return polys, [X, Y, z_], int(sum(mult))


def _line(xs, rng, var):
    ys = [_rational(v, 3) for v in rng.uniform(-3, 3, len(xs))]
    return sp.interpolate(list(zip(xs, ys, strict=True)), var) if len(xs) > 1 else ys[0]


@settings(max_examples=60)  # three routes per example; the class above runs 200
@given(systems(), st.sampled_from(["auto", "groebner", "nullspace"]))
def test_zero_dimensional_systems_are_never_called_positive_dimensional(system, method):
    polys, true, mult, kind, scale = system
    try:
        sol = solve_system(polys, [X, Y], method=method, rng=0)
    except PositiveDimensionalError as exc:  # pragma: no cover - the property
        raise AssertionError(f"a zero-dimensional system was called positive-dimensional: {exc}") from None
    except SolverBudgetError:
        assert method == "nullspace"  # a numerical route may give up, saying so, but never claim
        return
    if method != "nullspace":
        assert sol.dimension == int(mult.sum()) == int(sol.multiplicity.sum())


@settings(max_examples=60)
@given(three_unknowns())
def test_zero_dimensional_systems_in_three_unknowns(system):
    polys, gens, count = system
    sol = solve_system(polys, gens, rng=0)  # never PositiveDimensionalError
    assert sol.dimension == count == int(sol.multiplicity.sum())
    assert np.all(sol.residuals[sol.multiplicity == 1] <= 1e-10)
