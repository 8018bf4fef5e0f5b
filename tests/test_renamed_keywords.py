"""The house's argument names (DESIGN.md, "Arguments and results"): the old names still work, warn and agree.

``seed=`` became ``rng=``: each public function that draws at random takes ``rng`` (a seed or a numpy
Generator); ``seed=`` gives the same result with a DeprecationWarning naming ``rng``.
"""

import numpy as np
import pytest
import sympy as sp

from symnum._compat import python_random, renamed_keywords
from symnum.algebra.brackets import parse
from symnum.algebra.straighten import is_identity, is_identity_random
from symnum.polys import _core, gbsolve
from symnum.proving import binomial, noisy, order, parse_statement
from symnum.proving.alphageometry import sketch
from symnum.proving.alphageometry.reader import parse_problem, read_defs

PLUCKER = parse("[abc][ade] - [abd][ace] + [abe][acd]")  # a Grassmann–Plücker identity
TRIANGLE = parse_statement("expect: true\npoints A B C\nM = midpoint(A, B)\nshow collinear(A, B, M)")


def _same(a, b):
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, np.ndarray):
        return np.array_equal(a, b)
    return a == b


def _calls():
    """(name, call) pairs: ``call(**{keyword: 5})`` with keyword ``rng`` or ``seed``."""
    d = order.Description.parse("point P; plane H1 H2; on P H1; on P H2; perpendicular H1 H2")
    defs = read_defs()
    x, y = sp.symbols("x y")
    problem = parse_problem("t", "a b c = triangle a b c; d = midpoint d a b ? coll a b d", defs)
    return [
        ("constructive_order", lambda **kw: order.constructive_order(d, **kw).instance),
        ("build_in_order", lambda **kw: order.build_in_order(d, ["P", "H1", "H2"], **kw)),
        ("segments_on_circle", lambda **kw: noisy.segments_on_circle(n=4, sigma=0.1, **kw)),
        ("random_instance", lambda **kw: binomial.random_instance(TRIANGLE, **kw)),
        ("draw", lambda **kw: sketch.draw(problem, defs, **kw).points),
        ("is_identity_random", lambda **kw: is_identity_random(PLUCKER, **kw)),
        ("is_identity", lambda **kw: is_identity(PLUCKER, method="random", **kw)),
        (
            "modular_dimension",
            lambda **kw: gbsolve.modular_dimension(_core.terms([x * y - 1, x**2 - y], [x, y]), 2, **kw),
        ),
    ]


def _numeric(x):
    if isinstance(x, dict):
        return {k: _numeric(v) for k, v in x.items()}
    if isinstance(x, tuple):
        return tuple(_numeric(v) for v in x)
    return np.asarray(x, dtype=complex) if isinstance(x, np.ndarray) else x


@pytest.mark.parametrize("name, call", _calls(), ids=[n for n, _ in _calls()])
def test_seed_is_a_deprecated_alias_of_rng(name, call):
    new = call(rng=5)
    with pytest.warns(DeprecationWarning, match=r"\(seed=\.\.\.\) is deprecated: use rng=") as caught:
        old = call(seed=5)
    assert _same(_numeric(new), _numeric(old))
    assert caught[0].filename == __file__  # the warning points at the caller's line
    with pytest.raises(TypeError, match="both rng= and its deprecated alias seed="):
        call(seed=5, rng=5)


@pytest.mark.parametrize("name, call", _calls(), ids=[n for n, _ in _calls()])
def test_rng_takes_a_generator(name, call):
    # a Generator seeded like the integer draws a reproducible result
    a = call(rng=np.random.default_rng(11))
    b = call(rng=np.random.default_rng(11))
    assert _same(_numeric(a), _numeric(b))


def test_python_random_keeps_the_integer_streams():
    import random

    assert [python_random(7).random() for _ in range(2)] == [random.Random(7).random()] * 2
    r = random.Random(3)
    assert python_random(r) is r


def test_renamed_keywords_keeps_the_signature():
    import inspect

    @renamed_keywords(seed="rng")
    def f(x, rng=0):
        """Doc."""
        return x, rng

    assert list(inspect.signature(f).parameters) == ["x", "rng"]
    assert f.__doc__ == "Doc." and f(1, 2) == (1, 2)


# ``deadline=`` became ``timeout=`` (seconds, or a deadline an outer call already started)


def test_timeout_in_seconds_and_the_deadline_alias():
    from symnum.polys import SolverBudgetError, systems
    from symnum.polys.budget import Budget
    from symnum.polys.groebner import groebner
    from symnum.polys.ring import PolyRing

    polys, gens = systems.katsura(3)
    R = PolyRing(gens, "QQ", "grevlex")
    F = R.from_sympy_list(polys)
    with pytest.raises(SolverBudgetError, match="budget of 0.0 s"):
        groebner(F, timeout=0)
    with pytest.warns(DeprecationWarning, match=r"groebner\(deadline=\.\.\.\) is deprecated: use timeout="):
        old = groebner(F, deadline=Budget(60.0))
    assert old == groebner(F, timeout=60.0) == groebner(F)
    with pytest.raises(ValueError, match="timeout must be a number of seconds >= 0 or None, got 'soon'"):
        groebner(F, timeout="soon")


def test_provers_take_timeout_seconds():
    from symnum.proving import Deadline, Timeout, characteristic_set, prove_wu

    x, y = sp.symbols("x y")
    with pytest.raises(Timeout, match="time budget of 0.0 s spent"):
        characteristic_set([x**2 - y, x * y - 1], [x, y], timeout=0.0)
    with pytest.warns(DeprecationWarning, match=r"prove_wu\(deadline=\.\.\.\) is deprecated: use timeout="):
        old = prove_wu(TRIANGLE, deadline=Deadline(60.0))
    new = prove_wu(TRIANGLE, timeout=60.0)
    assert (
        (old.status, old.ndg, old.certificate)
        == (new.status, new.ndg, new.certificate)
        == ("proved",)
        + (
            new.ndg,
            new.certificate,
        )
    )


def test_solve_system_timeout_and_its_budget_alias():
    from symnum import polys
    from symnum.polys import systems

    system, gens = systems.katsura(3)
    with pytest.raises(polys.SolverBudgetError, match="zero-dimensional of degree 8"):
        polys.solve_system(system, gens, method="groebner", timeout=0.0)
    with pytest.warns(DeprecationWarning, match=r"solve_system\(budget=\.\.\.\) is deprecated: use timeout="):
        old = polys.solve_system(system, gens, method="groebner", budget=60.0, rng=0)
    new = polys.solve_system(system, gens, method="groebner", timeout=60.0, rng=0)
    assert np.array_equal(old.roots, new.roots) and len(new) == 8


def test_parametrisation_build_takes_rng():
    # a classmethod: the alias sits under @classmethod, the class passes through
    from symnum.vision import constrained as C
    from symnum.vision.scene_model import parse_model
    from tests.vision.test_constrained import BOX

    model = parse_model(BOX)
    new = C.Parametrisation.build(model, rng=3)
    with pytest.warns(DeprecationWarning, match=r"build\(seed=\.\.\.\) is deprecated: use rng="):
        old = C.Parametrisation.build(model, seed=3)
    assert (old.order, old.free, old.dependent) == (new.order, new.free, new.dependent)
    assert [str(p) for p in old.polynomials] == [str(p) for p in new.polynomials]
