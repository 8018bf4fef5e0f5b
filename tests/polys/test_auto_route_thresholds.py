"""``solve_system(method="auto")`` hands a system to msolve only *beyond* the Macaulay size (documented:
"larger systems go to msolve"; :data:`AUTO_MACAULAY_SIZE` rows still take the Macaulay route, as in
``routes``, where the Gröbner fallback also starts strictly above it), and only real ones (rationals, floats
by their exact binary value).

The Macaulay size is C(ν + n, n), ν = Σ (d_i − 1) + 1; 500 is a binomial coefficient only as C(500, 1): one
unknown of degree 499, or 499 linear unknowns (ν = 1)."""

import sympy as sp

from symnum.polys import msolve
from symnum.polys.routes import AUTO_MACAULAY_SIZE, _check_input, _macaulay_size
from symnum.polys.solve import _wants_msolve

x = sp.Symbol("x")


def _wants(polys, gens):
    gens, t = _check_input(polys, gens)
    return _wants_msolve(t, gens)


def test_msolve_only_beyond_the_macaulay_size(monkeypatch):
    monkeypatch.setattr(msolve, "available", lambda: True)  # the decision, not the program
    at, beyond = [x**499 - 3 * x + 1], [x**500 - 3 * x + 1]
    assert _macaulay_size(at, [x]) == AUTO_MACAULAY_SIZE == 500
    assert _macaulay_size(beyond, [x]) == AUTO_MACAULAY_SIZE + 1
    assert not _wants(at, [x])
    assert _wants(beyond, [x])
    for n, wanted in ((499, False), (500, True)):  # x_k − k = 0, as term dicts (SymPy's Poly is slow here)
        gens = sp.symbols(f"x1:{n + 1}")
        linear = [{tuple(int(j == k) for j in range(n)): 1, (0,) * n: -k} for k in range(n)]
        assert _macaulay_size(linear, gens) == n + 1
        assert _wants(linear, gens) is wanted


def test_msolve_only_for_real_coefficients(monkeypatch):
    monkeypatch.setattr(msolve, "available", lambda: True)
    assert _wants([x**500 - 0.1 * x + 1], [x])  # a float by its exact binary value
    assert not _wants([x**500 - sp.I * x + 1], [x])
    monkeypatch.setattr(msolve, "available", lambda: False)
    assert not _wants([x**500 - 3 * x + 1], [x])
