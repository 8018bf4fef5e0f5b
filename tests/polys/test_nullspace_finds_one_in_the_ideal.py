"""The null-space route (spec §2.8 [R] step 4) on systems without an affine root (1 ∈ I): it says so
(InconsistentSystemError) at the first degree whose multiples x^α f_i reach the monomial 1, with float
coefficients (ranks by SVD) as with exact ones (ranks mod p), and builds no quotient."""

import itertools

import pytest
import sympy as sp

from symnum import polys

X, Y = sp.symbols("x y")


def _in_span(system, d, target=1):
    """Exactly (sympy ranks): is `target` a combination of the multiples x^α f_i of degree ≤ d?"""
    monos = [X**i * Y**j for i, j in itertools.product(range(d + 1), repeat=2) if i + j <= d]
    cols = []
    for f in system:
        k = sp.Poly(f, X, Y).total_degree()
        cols += [sp.Poly(m * f, X, Y) for m in monos if sp.Poly(m, X, Y).total_degree() <= d - k]
    mat = sp.Matrix([[p.coeff_monomial(m) for p in cols] for m in monos])
    vec = sp.Matrix([1 if m == target else 0 for m in monos])
    return mat.rank() == mat.row_join(vec).rank()


@pytest.mark.parametrize(
    "system", [[X - 1.0, X - 2.0, Y], [X**2 - 1.0, X * Y - 2.0, Y - 1.0]], ids=["parallel", "overdetermined"]
)
@pytest.mark.parametrize("exact", [None, False])
def test_float_systems_with_one_in_the_ideal_are_inconsistent(system, exact):
    assert list(sp.groebner([sp.nsimplify(f) for f in system], X, Y)) == [1]
    with pytest.raises(polys.InconsistentSystemError, match="span every monomial: 1 lies in the ideal"):
        polys.nullspace_quotient(system, [X, Y], exact=exact)


@pytest.mark.parametrize("exact", [True, False])
@pytest.mark.parametrize("one", [1, 1.0], ids=["rational", "float"])
def test_the_monomial_one_is_found_at_the_degree_of_its_certificate(exact, one):
    f1, f2 = X**2, X * Y - one
    # 1 = y² f1 − (x y + 1) f2 has degree 4, and no combination of degree 3 gives 1
    assert sp.expand(Y**2 * f1 - (X * Y + 1) * f2) == one
    assert _in_span([X**2, X * Y - 1], 4) and not _in_span([X**2, X * Y - 1], 3)
    # while y (= y³ f1 − (x y² + y) f2, degree 5) is not in the span: the multiples miss some monomial
    assert not _in_span([X**2, X * Y - 1], 4, Y)
    with pytest.raises(polys.InconsistentSystemError, match="^at degree 4 the monomial 1 is in the ideal"):
        polys.nullspace_quotient([f1, f2], [X, Y], exact=exact)
