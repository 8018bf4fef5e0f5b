"""The Gröbner route, exact dimension claims, bad input, certification (issue 16's checks that must hold)."""

import numpy as np
import pytest
import sympy as sp

from symnum import polys
from symnum.polys import _core, certify, gbsolve, msolve, systems
from symnum.polys.evaluate import PolyEval

X, Y, Z = sp.symbols("x y z")


def family(name, n):
    return getattr(systems, name)(n)


def _check_complete(sol, system, gens, count):
    """`count` distinct roots, all certified with backward error ≤ 1e-10, and they are roots."""
    assert len(sol) == count == sol.dimension
    assert sol.mask.all(), sol.reason[~sol.mask]
    assert sol.residuals.max() <= 1e-10
    ev = PolyEval(_core.terms(system, gens), len(gens))
    assert ev.backward_error(sol.roots).max() <= 1e-10
    # the Krawczyk boxes are disjoint: no root counted twice
    assert certify.disjoint(sol.roots, sol.radius).all() and np.isfinite(sol.radius).all()


# known root counts with multiplicity (katsura-n: 2^n; cyclic-5 70, cyclic-6 156; eco-n: 2^(n−2);
# noon-n: 3^n − 2n; reimer-n: PoSSo)
SMALL = [
    ("katsura", 4, 16),
    ("katsura", 5, 32),
    ("cyclic", 5, 70),
    ("eco", 5, 8),
    ("eco", 6, 16),
    ("noon", 3, 21),
    ("noon", 4, 73),
    ("reimer", 3, 12),
    ("reimer", 4, 36),
]
LARGE = [
    ("katsura", 6, 64),
    ("katsura", 7, 128),
    ("cyclic", 6, 156),
    ("eco", 7, 32),
    ("noon", 5, 233),
    ("reimer", 5, 144),
]


@pytest.mark.parametrize("name, n, count", SMALL, ids=[f"{a}-{b}" for a, b, _ in SMALL])
def test_groebner_route_finds_every_root(name, n, count):
    system, gens = family(name, n)
    sol = polys.solve_system(system, gens, method="groebner", rng=0)
    _check_complete(sol, system, gens, count)
    assert sol.method == "groebner"


@pytest.mark.slow
@pytest.mark.parametrize("name, n, count", LARGE, ids=[f"{a}-{b}" for a, b, _ in LARGE])
def test_auto_finds_every_root_of_the_large_members(name, n, count):
    system, gens = family(name, n)
    sol = polys.solve_system(system, gens, rng=0)
    _check_complete(sol, system, gens, count)


def test_auto_on_katsura4_and_noon3_agrees_with_groebner():
    for name, n in [("katsura", 4), ("noon", 3)]:
        system, gens = family(name, n)
        a = polys.solve_system(system, gens, rng=0)
        b = polys.solve_system(system, gens, method="groebner", rng=1)
        dist = np.abs(a.roots[:, None] - b.roots[None]).max(axis=2)
        assert len(a) == len(b) and dist.min(axis=1).max() <= 1e-10


def test_roots_six_orders_of_magnitude_apart():
    """x² − 10¹², y² − 10⁻⁶x: (10⁶, ±1) and (−10⁶, ±i); the Macaulay route found two roots with y = 0."""
    system = [X**2 - 10**12, Y**2 - sp.Rational(1, 10**6) * X]
    want = np.array([[1e6, 1], [1e6, -1], [-1e6, 1j], [-1e6, -1j]])
    for method in ("auto", "groebner"):
        sol = polys.solve_system(system, [X, Y], method=method, rng=0)
        assert len(sol) == 4 and sol.mask.all() and sol.multiplicity.tolist() == [1] * 4
        dist = np.abs(sol.roots[:, None] - want[None]) / np.maximum(1, np.abs(want[None]))
        assert dist.max(axis=2).min(axis=0).max() <= 1e-12


def test_large_coefficients():
    """Coefficients of size 1e12: x² + 10¹² y − 3·10¹², y² − 1 (roots (±√(3e12 ∓ 1e12), ±1))."""
    system = [X**2 + 10**12 * Y - 3 * 10**12, 10**12 * Y**2 - 10**12]
    sol = polys.solve_system(system, [X, Y], rng=0)
    want = [(s * np.sqrt(2e12), 1) for s in (1, -1)] + [(s * np.sqrt(4e12), -1) for s in (1, -1)]
    assert len(sol) == 4 and sol.mask.all()
    for z in want:
        assert np.abs(sol.roots - np.array(z)).max(axis=1).min() <= 1e-9 * np.sqrt(4e12)


def test_triple_root_has_multiplicity_three():
    system = [(X - 1) ** 3 * (X + 2), Y - X**2]
    for method in ("auto", "groebner"):
        sol = polys.solve_system(system, [X, Y], method=method, rng=0)
        order = np.argsort(sol.roots[:, 0].real)
        assert sol.multiplicity[order].tolist() == [1, 3] and sol.dimension == 4
        assert np.allclose(sol.roots[order], [[-2, 4], [1, 1]], atol=1e-12)
        assert sol.mask[order].tolist() == [True, False]
        assert "multiple root (multiplicity 3)" in sol.reason[order][1]


def test_two_double_roots_of_example1_are_exact():
    f = 13 * X**2 + 8 * X * Y + 4 * Y**2 - 8 * X - 8 * Y + 2
    g = X**2 + X * Y - X - sp.Rational(1, 6)
    sol = polys.solve_system([f, g], [X, Y], method="groebner", rng=0)
    order = np.argsort(sol.roots[:, 0].real)
    assert sol.multiplicity.tolist() == [2, 2]
    assert np.allclose(sol.roots[order], [[-1 / 3, 5 / 6], [1 / 3, 7 / 6]], atol=1e-13)


def test_line_of_roots_plus_isolated_points_is_positive_dimensional():
    """The line (1, y, 0) plus the points (0, 0, 0) and (0, 2, 0); then the line x = 0 plus two points."""
    system = [X * (X - 1), (X - 1) * Y * (Y - 2), X * Z, (X - 1) * Z]
    with pytest.raises(polys.PositiveDimensionalError, match="dimension 1 and degree 1"):
        polys.solve_system(system, [X, Y, Z])
    line = [X * (X - 1), X * (Y - 2) * (Y - 3)]  # x = 0 (a line) and (1, 2), (1, 3)
    for method in ("auto", "groebner", "nullspace"):
        with pytest.raises((polys.PositiveDimensionalError, polys.SolverBudgetError)) as info:
            polys.solve_system(line, [X, Y], method=method)
        if method != "nullspace":
            assert isinstance(info.value, polys.PositiveDimensionalError)
            assert "dimension 1" in str(info.value)


def test_cyclic4_names_its_dimension():
    system, gens = systems.cyclic(4)
    # two conics (Backelin–Fröberg): dimension 1, degree 4
    with pytest.raises(polys.PositiveDimensionalError, match="dimension 1 and degree 4"):
        polys.solve_system(system, gens, method="groebner")


def test_underdetermined_is_decided_not_assumed():
    with pytest.raises(polys.PositiveDimensionalError, match="dimension 1 and degree 2"):  # a circle
        polys.solve_system([X**2 + Y**2 - 1], [X, Y])
    with pytest.raises(polys.PositiveDimensionalError, match="dimension 1 and degree 3"):  # three lines
        polys.solve_system([X * Y * Z, X + Y + Z - 1], [X, Y, Z])
    # fewer equations than unknowns and no root: inconsistent, not "positive-dimensional"
    with pytest.raises(polys.InconsistentSystemError, match=r"\{1\}"):
        polys.solve_system([X * Y - 1, X * Y - 2], [X, Y, Z])


def test_inconsistent_only_when_the_basis_is_one():
    with pytest.raises(polys.InconsistentSystemError, match=r"\{1\}"):
        polys.solve_system([X**2 + Y**2 - 1, X**2 + Y**2 - 2], [X, Y], method="groebner")
    with pytest.raises(polys.InconsistentSystemError):
        polys.solve_system([X * Y - 1, X**2, Y - 3], [X, Y])


def test_macaulay_cap_is_a_budget_error_not_a_claim():
    """noon-5 (233 roots) has no gap in the null space up to degree 7: the route says so."""
    system, gens = systems.noon(3)
    with pytest.raises(polys.SolverBudgetError, match="undecided"):
        polys.nullspace_quotient(system, gens, max_degree=4)


@pytest.mark.parametrize(
    "bad, match",
    [
        ([X**2 - sp.nan, Y - 1], r"equation 0 .*non-finite"),
        ([X**2 - 1, Y - sp.oo], r"equation 1 .*non-finite"),
        ([X**2 - 1, Y * float("inf") - 1], r"equation 1 .*non-finite"),
        ([X**2 - 1, sp.sin(Y)], r"equation 1 .*not a polynomial"),
        ([X**2 - 1, 1 / Y - 1], r"equation 1 .*not a polynomial"),
        ([X**2 - 1, Y - Z], r"equation 1 .*contains z"),
        ([X**2 - 1, "y - 1"], r"equation 1 is text"),
        ([{(2, 0): 1.0, (0, 0): float("nan")}, Y - 1], r"equation 0: coefficient nan"),
    ],
)
def test_bad_input_is_an_input_error_naming_the_equation(bad, match):
    with pytest.raises(polys.InputError, match=match):
        polys.solve_system(bad, [X, Y])
    assert issubclass(polys.InputError, polys.SolverError)


def test_real_roots_are_isolated_in_certified_boxes():
    """x² + y² = 4, y = x² − 1: two real roots (±1.2496, 0.5616) and two complex ones."""
    system = [X**2 + Y**2 - 4, Y - X**2 + 1]
    sol = polys.solve_system(system, [X, Y], rng=0, real=True)
    assert len(sol) == 2 and sol.mask.all() and sol.info["real"]["complete"]
    assert np.all(sol.roots.imag == 0)
    y0 = (-1 + np.sqrt(13)) / 2
    boxes = sol.boxes
    for z in [(np.sqrt(y0 + 1), y0), (-np.sqrt(y0 + 1), y0)]:
        inside = np.all((boxes[:, :, 0] <= z) & (z <= boxes[:, :, 1]), axis=1)
        assert inside.sum() == 1


def test_krawczyk_proves_and_refuses():
    t = _core.terms([X**2 - 2, Y - X], [X, Y])
    ok, r = certify.krawczyk(t, np.array([[2**0.5, 2**0.5], [1.3, 1.3]]))
    assert ok.tolist() == [True, False] and r[0] < 1e-10 and np.isinf(r[1])


def test_exact_dimension_helpers():
    assert gbsolve.hilbert_dimension([(1, 0, 0)], 3) == 2
    info = gbsolve.modular_dimension(_core.terms([X**2 - 2, Y**2 - X], [X, Y]), 2, primes=3, rng=1)
    assert info["dimension"] == 0 and info["degree"] == 4 and info["agree"] and len(info["primes"]) == 3


@pytest.mark.parametrize("seed", range(6))
def test_seeded_random_dense_systems(seed):
    """Dense systems of degrees 2–4 in 2–3 unknowns (random integer coefficients): Bézout-many roots."""
    rng = np.random.default_rng(seed)
    n = 2 + seed % 2
    gens = [X, Y, Z][:n]
    degrees = [int(d) for d in rng.integers(2, 5 - (n == 3), n)]
    system = []
    for d in degrees:
        terms = [int(rng.integers(-9, 10)) * _mono(gens, m) for m in _monomials(n, d)]
        system.append(sum(terms))
    sol = polys.solve_system(system, gens, rng=0)
    count = int(np.prod(degrees))
    assert sol.dimension == count and len(sol) == count
    assert sol.residuals.max() <= 1e-10 and (sol.mask | (sol.reason != "")).all()
    assert sol.mask.sum() == count  # generic: every root simple and well separated


def _mono(gens, m):
    return sp.Mul(*[g**e for g, e in zip(gens, m, strict=True)])


def _monomials(n, d):
    if n == 1:
        return [(k,) for k in range(d + 1)]
    return [(k, *m) for k in range(d + 1) for m in _monomials(n - 1, d - k)]


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(6))
def test_seeded_random_dense_systems_up_to_6_unknowns(seed):
    rng = np.random.default_rng(100 + seed)
    n = 4 + seed % 3
    gens = list(sp.symbols(f"u0:{n}"))
    degrees = [2] * n if n > 4 else [int(d) for d in rng.integers(2, 4, n)]
    system = [sum(int(rng.integers(-9, 10)) * _mono(gens, m) for m in _monomials(n, d)) for d in degrees]
    sol = polys.solve_system(system, gens, rng=0)
    count = int(np.prod(degrees))
    assert sol.dimension == count and len(sol) == count and sol.mask.all()


needs_msolve = pytest.mark.skipif(
    not msolve.available(), reason="msolve not installed (PATH or `pip install symnum[msolve]`)"
)


def test_msolve_writer_and_parser_without_msolve():
    text = msolve.write_input(_core.terms([X**2 - sp.Rational(1, 2), 3 * X * Y - 1], [X, Y]), 2)
    assert text == "x0,x1\n0\n2*x0^2-1,\n3*x0*x1-1\n"
    out = msolve.parse_output(
        "[0, [0, \n2, \n2, \n['x0', 'x1'], \n[0, 1], \n[1, \n[[2, [-2, 0, 1]], \n"
        "[1, [0, 2]], \n[\n[[1, [0, -1]], \n1]\n]]]],[1, [[[3 / 2^1, 7 / 2^2]]]]]:"
    )
    degree, w, dw, per = msolve.parametrization(out, 2)
    assert degree == 2 and w.degree() == 2 and per[1] == "t"
    with pytest.raises(polys.PositiveDimensionalError):
        msolve.parametrization(msolve.parse_output("[1, 2, -1, []]:"), 2)
    with pytest.raises(polys.InconsistentSystemError):
        msolve.parametrization(msolve.parse_output("[-1]:"), 2)
    with pytest.raises(msolve.MsolveError):
        msolve.parse_output("[0, __import__('os')]")


@needs_msolve
@pytest.mark.parametrize("name, n, count", SMALL[:6], ids=[f"{a}-{b}" for a, b, _ in SMALL[:6]])
def test_msolve_backend_agrees(name, n, count):
    system, gens = family(name, n)
    sol = polys.solve_system(system, gens, method="msolve")
    _check_complete(sol, system, gens, count)
    ref = polys.solve_system(system, gens, method="groebner", rng=0)
    dist = np.abs(sol.roots[:, None] - ref.roots[None]).max(axis=2)
    assert dist.min(axis=1).max() <= 1e-9 * max(1, np.abs(ref.roots).max())


@needs_msolve
def test_msolve_errors_are_surfaced():
    with pytest.raises(polys.PositiveDimensionalError):
        polys.solve_system([X * Y, X**2 - X * Y], [X, Y], method="msolve")
    with pytest.raises(polys.InconsistentSystemError):
        polys.solve_system([X * Y - 1, X * Y - 2], [X, Y], method="msolve")


@needs_msolve
def test_auto_delegates_large_systems_to_msolve_and_can_be_switched_off(monkeypatch):
    system, gens = systems.katsura(6)
    sol = polys.solve_system(system, gens, rng=0)
    assert sol.info.get("delegated") == "msolve" and len(sol) == 64 and sol.mask.all()
    monkeypatch.setenv("SYMNUM_MSOLVE", "off")
    assert not msolve.available()
    own = polys.solve_system(system, gens, rng=0)
    assert own.method == "groebner" and "delegated" not in own.info and len(own) == 64


def test_multiplication_matrices_are_the_normal_forms():
    """Each column of M_{x_i} is NF_G(x_i b_j) (the fraction-free reduction with a marker variable
    against FLINT's division), and the matrices commute (they represent one commutative algebra)."""
    from fractions import Fraction

    from symnum.polys.groebner import normal_form

    system, gens = systems.katsura(3)
    t = _core.terms(system, gens)
    ring, basis, leads = gbsolve.exact_basis(t, len(gens))
    normal, mats = gbsolve.multiplication_matrices(ring, basis, leads)
    for i, g in enumerate(ring.gens):
        for j, b in enumerate(normal):
            nf = normal_form(ring.from_dict({b: 1}) * g, basis).raw.to_dict()
            want = {normal.index(tuple(m)): Fraction(int(c.p), int(c.q)) for m, c in nf.items()}
            assert mats[i][j] == want
    dense = [gbsolve._fmpq_mat(m) for m in mats]
    for a in dense:
        for b in dense:
            assert a * b == b * a


def test_budget_exhausted_gives_the_modular_verdict_with_its_bound():
    system, gens = systems.cyclic(4)
    with pytest.raises(
        polys.PositiveDimensionalError, match=r"dimension 1, decided over 3 random primes.*\(U"
    ):
        polys.solve_system(system, gens, method="groebner", timeout=0.0)
    system, gens = systems.katsura(3)
    with pytest.raises(polys.SolverBudgetError, match="zero-dimensional of degree 8"):
        polys.solve_system(system, gens, method="groebner", timeout=0.0)


def test_modular_lift_is_the_exact_basis():
    """The basis lifted from primes (CRT + rational reconstruction, checked) equals the one over ℚ."""
    from symnum.polys.groebner import groebner

    for name, n in [("katsura", 4), ("cyclic", 5)]:
        system, gens = family(name, n)
        t = _core.terms(system, gens)
        ring, eqs = gbsolve.exact_ring(t, len(gens))
        basis, how = gbsolve.modular_lift(ring, eqs, t, len(gens))
        assert basis == groebner(eqs) and "unlucky" in how
    assert gbsolve._ratrec(3 * pow(7, -1, 10007) % 10007, 10007) == sp.Rational(3, 7)
    # {1} modulo the primes: no lift, the exact basis decides
    t = _core.terms([X * Y - 1, X * Y - 2], [X, Y])
    ring, eqs = gbsolve.exact_ring(t, 2)
    assert gbsolve.modular_lift(ring, eqs, t, 2) is None
