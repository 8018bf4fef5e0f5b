"""solve_system and the quotients: reference root counts, named errors, multiplicities, precision."""

import numpy as np
import pytest
import sympy as sp

from symnum import polys
from symnum.polys import _core, systems
from symnum.polys.evaluate import PolyEval
from symnum.polys.routes import _back_substitute, _eliminate_linear

SEEDS_DEFAULT, SEEDS_ALL = 20, 100
REFERENCE = [
    ("katsura", 2, 4),
    ("katsura", 3, 8),
    ("katsura", 4, 16),
    ("katsura", 5, 32),
    ("katsura", 6, 64),
    ("noon", 3, 21),
    ("noon", 4, 73),
    ("cyclic", 5, 70),
    ("eco", 6, 16),
]


def _seeded_roots(name, n, want, seeds):
    system, gens = getattr(systems, name)(n)
    reduced, rgens, subs = _eliminate_linear(system, gens)
    q = polys.quotient(reduced, rgens)  # the seed-independent part, once
    ev = PolyEval(_core.terms(system, gens), len(gens))
    for seed in range(seeds):
        raw, _, _ = q.roots(seed)  # a random linear form per seed
        roots, _ = polys.newton_polish(ev, _back_substitute(raw, rgens, subs, gens))
        assert len(roots) == want == q.dimension
        assert ev.backward_error(roots).max() <= 1e-10, (name, n, seed)
        dist = np.linalg.norm(roots[:, None] - roots[None], axis=2) + np.eye(want)
        assert dist.min() > 1e-6, (name, n, seed)  # all distinct: no root found twice, none missing


@pytest.mark.parametrize("name, n, want", REFERENCE, ids=[f"{a}-{b}" for a, b, _ in REFERENCE])
def test_reference_root_counts(name, n, want):
    _seeded_roots(name, n, want, SEEDS_DEFAULT)


@pytest.mark.slow
@pytest.mark.parametrize("name, n, want", REFERENCE, ids=[f"{a}-{b}" for a, b, _ in REFERENCE])
def test_reference_root_counts_100_seeds(name, n, want):
    _seeded_roots(name, n, want, SEEDS_ALL)


@pytest.mark.parametrize("n, want", [(3, 8), (4, 16)])
def test_solve_system_end_to_end(n, want):
    system, gens = systems.katsura(n)
    for seed in range(3):
        sol = polys.solve_system(system, gens, rng=seed)
        assert len(sol) == want and sol.mask.all() and sol.residuals.max() <= 1e-10
        assert sol.roots.shape == (want, n + 1) and sol.method == "macaulay"
    nsol = polys.solve_system(system, gens, method="nullspace", rng=0)
    assert len(nsol) == want and nsol.residuals.max() <= 1e-10


def test_noon3_auto_falls_back_to_nullspace():
    system, gens = systems.noon(3)
    sol = polys.solve_system(system, gens, rng=0)
    assert sol.method == "nullspace" and len(sol) == 21 and sol.bezout == 27 and sol.mask.all()
    with pytest.raises(polys.SingularBlockError):
        polys.solve_system(system, gens, method="macaulay")


def test_positive_dimensional_cyclic4():
    system, gens = systems.cyclic(4)
    with pytest.raises(polys.PositiveDimensionalError, match="positive-dimensional"):
        polys.solve_system(system, gens)
    x, y, z = sp.symbols("x y z")
    with pytest.raises(polys.PositiveDimensionalError):
        polys.solve_system([x**2 + y**2 - 1], [x, y])


def test_inconsistent_systems():
    x, y = sp.symbols("x y")
    with pytest.raises(polys.InconsistentSystemError):
        polys.solve_system([x**2 + y**2 - 1, x**2 + y**2 - 2], [x, y])
    with pytest.raises(polys.InconsistentSystemError):
        polys.solve_system([x * y - 1, x * y - 2, x - y], [x, y])
    with pytest.raises(polys.InconsistentSystemError):
        polys.solve_system([x + y - 1, x + y - 2], [x, y])


def test_float_and_rational_coefficients_agree():
    x, y = sp.symbols("x y")
    exact = [x**2 + y**2 - sp.Rational(5, 2), x * y - sp.Rational(3, 4)]
    floats = [x**2 + y**2 - 2.5, x * y - 0.75]
    a, b = polys.solve_system(exact, [x, y], rng=0), polys.solve_system(floats, [x, y], rng=0)
    key = lambda r: np.lexsort((r[:, 1].real, r[:, 0].real))  # noqa: E731
    assert np.allclose(a.roots[key(a.roots)], b.roots[key(b.roots)], atol=1e-12)


def test_multiplicity_of_example1():
    x, y = sp.symbols("x y")
    f = 13 * x**2 + 8 * x * y + 4 * y**2 - 8 * x - 8 * y + 2
    g = x**2 + x * y - x - sp.Rational(1, 6)
    sol = polys.solve_system([f, g], [x, y], rng=3)
    assert sol.multiplicity.tolist() == [2, 2] and not sol.mask.any() and sol.dimension == 4
    assert np.allclose(np.sort(sol.roots[:, 0].real), [-1 / 3, 1 / 3], atol=1e-6)


def test_mpmath_polishing():
    system, gens = systems.katsura(3)
    sol = polys.solve_system(system, gens, rng=0, dps=40)
    assert sol.roots_mp.shape == (8, 4) and sol.residuals.max() < 1e-30


def test_given_linear_form_with_collisions_is_replaced():
    x, y = sp.symbols("x y")
    system = [x**2 - 1, y**2 - 4]  # f0 = x takes each value at two roots
    sol = polys.solve_system(system, [x, y], linear_form=[0, 1, 0], rng=0)
    assert len(sol) == 4 and sol.mask.all()
