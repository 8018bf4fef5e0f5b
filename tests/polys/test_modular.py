"""Exact rank decisions mod a prime (symnum.polys.modular) and the null-space route that uses them."""

import numpy as np
import pytest
import sympy as sp
from sympy.polys.matrices import DomainMatrix

from symnum import polys
from symnum.polys import _core, modular, systems
from symnum.polys.quotient import _exact_profile, _svd_profile, koszul_columns
from symnum.polys.routes import _eliminate_linear


def _rank_qq(a):
    return DomainMatrix.from_Matrix(sp.Matrix(a)).convert_to(sp.QQ).rank() if a.size else 0


@pytest.mark.parametrize("seed", range(12))
def test_column_rank_profile_matches_exact_ranks(seed):
    rng = np.random.default_rng(seed)
    m, n = rng.integers(2, 40, size=2)
    r = int(rng.integers(0, min(m, n) + 1))
    a = rng.integers(-5, 6, (m, r)) @ rng.integers(-5, 6, (r, n))
    a[:, rng.random(n) < 0.25] = 0  # zero columns: never pivots
    a = a[:, rng.permutation(n)]
    cols, rows = modular.column_rank_profile(a)
    assert len(cols) == _rank_qq(a) and np.all(np.diff(cols) > 0)
    for j in range(n + 1):  # the rank of every column prefix, read off the pivots
        assert np.sum(cols < j) == _rank_qq(a[:, :j])
    assert _rank_qq(a[np.ix_(rows, cols)]) == len(cols)  # pivot block invertible


def test_residues_of_rationals():
    p = modular.PRIME
    assert modular.residue(sp.Rational(11, 10)) * 10 % p == 11
    with pytest.raises(modular.NotModular, match="not rational"):
        modular.residue(sp.Float(1.5))


def _reduced(name, n):
    system, gens = getattr(systems, name)(n)
    reduced, rgens, _ = _eliminate_linear(system, gens)
    return _core.terms(reduced, rgens), rgens


@pytest.mark.parametrize("name, n, d", [("cyclic", 5, 8), ("noon", 3, 7), ("eco", 5, 6)])
def test_koszul_columns_keep_the_rank_profile(name, n, d):
    t, gens = _reduced(name, n)
    rows = _core.monomials(len(gens), d)
    full = [(i, a) for i, p in enumerate(t) for a in _core.monomials(len(gens), d - _core.degree(p))]
    kept = koszul_columns(t, len(gens), d)
    assert len(kept) < len(full)
    order = np.argsort([-sum(m) for m in rows], kind="stable")
    profiles = [
        modular.column_rank_profile(modular.multiples_mod_p(t, c, rows, transpose=True, row_order=order))[0]
        for c in (full, kept)
    ]
    assert np.array_equal(*profiles)


@pytest.mark.parametrize("name, n, d", [("noon", 3, 7), ("katsura", 3, 5), ("cyclic", 5, 9)])
def test_exact_profile_equals_svd_profile(name, n, d):
    t, gens = _reduced(name, n)
    rows, exact, null_fn = _exact_profile(t, len(gens), d)
    _, numeric, null = _svd_profile(t, gens, d, 1e-9)
    assert exact == numeric
    null_exact = null_fn()
    assert null_exact.shape == null.shape
    # the same subspace: projecting one orthonormal basis onto the other loses nothing
    q = np.linalg.qr(null_exact)[0]
    assert np.linalg.norm(null - q @ (q.T @ null)) < 1e-8


@pytest.mark.parametrize("exact", [True, False])
def test_nullspace_routes_agree_on_noon3(exact):
    system, gens = systems.noon(3)
    q = polys.nullspace_quotient(system, gens, exact=exact)
    assert q.dimension == 21 and q.info["gap"] == 4
    sol = polys.solve_system(system, gens, method="nullspace", rng=0)
    assert len(sol) == 21 and sol.residuals.max() <= 1e-10


def test_denominator_divisible_by_the_prime_falls_back_to_svd():
    x, y = sp.symbols("x y")
    p = modular.PRIME
    system = [x**2 + sp.Rational(1, p) * y**2 - 5, x**2 - 2 * y**2 + 1]  # 1/p has no residue mod p
    with pytest.raises(modular.NotModular):
        modular.residue_terms(_core.terms(system, [x, y]))
    q = polys.nullspace_quotient(system, [x, y])
    assert q.dimension == 4
    sol = polys.solve_system(system, [x, y], method="nullspace", rng=0)
    assert len(sol) == 4 and sol.residuals.max() <= 1e-10


def test_sing_ranks_exactly():
    """Spec §9.2 check 6, exact ranks (mod p): the square Macaulay matrix of (p; p_x, p_x + p_y) is 210×210
    of rank 189, and the corank of the degree-13 multiples is 21 for (p, p_x, p_x + p_y), 28 for (p, p_x,
    p_y) (7 spurious roots at infinity)."""
    system, (x, y) = systems.sing()
    p, px, py = system[0], sp.diff(system[0], x), sp.diff(system[0], y)
    mac = polys.macaulay_matrix([px, system[2]], [x, y], f0=p, format="sparse")
    assert mac.size == 210 and mac.delta == 42 and mac.nnz() == 5838
    square = modular.multiples_mod_p(mac.terms, mac.cols, mac.rows)
    assert len(modular.column_rank_profile(square)[0]) == 189
    for gens_polys, corank in (([p, px, system[2]], 21), ([p, px, py], 28)):
        t = _core.terms(gens_polys, [x, y])
        rows = _core.monomials(2, 13)
        cols = [(i, a) for i, f in enumerate(t) for a in _core.monomials(2, 13 - _core.degree(f))]
        rank = len(modular.column_rank_profile(modular.multiples_mod_p(t, cols, rows))[0])
        assert len(rows) - rank == corank
