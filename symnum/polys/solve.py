"""The front door of the polynomial solver: :func:`solve_system` checks the input and picks a route
(Bondyfalat 2000, Algs. 1 and 2).

The routes are in :mod:`.routes` (the matrix routes, ``"macaulay"`` and ``"nullspace"``, on the quotient
operators of :mod:`.quotient`; the exact ones, ``"groebner"`` by :mod:`.gbsolve` and ``"msolve"`` by
:mod:`.msolve`); what they return, the polished, clustered and certified roots, is :class:`.Solutions`
(:mod:`.solutions`); the errors are in :mod:`.errors`.
"""

import numpy as np  # noqa: F401  (used by the doctests)
import sympy as sp  # noqa: F401  (used by the doctests)

from symnum._compat import renamed_keywords

# Names defined here before the split into errors, evaluate, quotient, routes and solutions: still importable
# from this module, where code written against it finds them.
from .errors import *  # noqa: F403 (the solver errors were defined here)
from .evaluate import PolyEval, newton_polish  # noqa: F401
from .quotient import Quotient, nullspace_quotient, schur_quotient  # noqa: F401
from .routes import (  # noqa: F401
    AUTO_MACAULAY_SIZE,
    _check_input,
    _delegate,
    _is_exact,
    _macaulay_size,
    _solve_matrices,
    balance,
    eigen_roots,
    groebner_roots,
    quotient,
)
from .solutions import CONVERGED, MAX_CONDITION, Solutions  # noqa: F401

METHODS = ("auto", "macaulay", "nullspace", "groebner", "msolve")


@renamed_keywords(budget="timeout")
def solve_system(
    polys,
    gens,
    method="auto",
    *,
    rng=None,
    polish=True,
    dps=None,
    tol=1e-10,
    linear_form=None,
    real=False,
    timeout=None,
):
    """All roots of a zero-dimensional polynomial system (Bondyfalat 2000, Algs. 1 and 2).

    Parameters
    ----------
    polys : sequence of sympy expressions (rational, float or mpmath coefficients), Polys or term dicts
    gens : sequence of sympy Symbols
    method : {"auto", "macaulay", "nullspace", "groebner", "msolve"}
        ``macaulay`` is the thesis's route (Schur complement of the Macaulay matrix, Prop. 3);
        ``nullspace`` the null space of a matrix of multiples (§1.4); ``groebner`` the multiplication
        matrices from a reduced Gröbner basis over ℚ (:mod:`.gbsolve`), which also decides the dimension
        exactly; ``msolve`` the external msolve program (:mod:`.msolve`, optional). ``auto`` takes the
        Macaulay route for small square systems (:data:`AUTO_MACAULAY_SIZE`) and verifies it, falling back
        to the null-space and then the Gröbner route; larger systems go to msolve when it is installed
        (``info["delegated"] == "msolve"``; ``SYMNUM_MSOLVE=off`` switches that off), else to the Gröbner
        route.
    rng : seed or numpy Generator
        For the random linear form f_0 (the eigenproblem of M_{f0}ᵀ).
    polish : bool
        Newton polishing of every root (float64; mpmath at `dps` digits when `dps` is given).
    tol : float
        Backward-error threshold for a root to be certified.
    linear_form : sequence of n + 1 numbers, optional
        Coefficients (u_0, u_1..u_n) of f_0 instead of a random one; when its values collide at two
        different roots, a random form is used instead.
    real : bool
        Only the real roots, each in a box proven (Krawczyk test centred on the real axis) to hold exactly
        one root, which is real (:attr:`Solutions.boxes`); roots that are neither proven real nor proven
        non-real are kept, uncertified, with the reason.
    timeout : float, optional
        CPU seconds for the Gröbner basis; SolverBudgetError when it runs out. ``budget=`` is its deprecated
        alias.

    Returns
    -------
    Solutions

    Raises
    ------
    InputError
        An equation is not a polynomial with finite coefficients in `gens` (the message names it).
    PositiveDimensionalError, InconsistentSystemError
        Only when proven: a reduced Gröbner basis over ℚ of Hilbert dimension > 0 (named in the message),
        or {1}.
    SolverBudgetError
        A route reached its cap without deciding (nothing is claimed about the system).
    IllPosedError

    Examples
    --------
    Example 1 (§1.2.3): two double roots, found with their multiplicities.

    >>> x, y = sp.symbols("x y")
    >>> f = 13*x**2 + 8*x*y + 4*y**2 - 8*x - 8*y + 2
    >>> g = x**2 + x*y - x - sp.Rational(1, 6)
    >>> sol = solve_system([f, g], [x, y], rng=0)
    >>> order = np.argsort(sol.roots[:, 0].real)
    >>> sol.roots[order].real.round(6).tolist(), sol.multiplicity[order].tolist(), sol.dimension
    ([[-0.333333, 0.833333], [0.333333, 1.166667]], [2, 2], 4)

    Roots six orders of magnitude apart, by the Gröbner route, each proven by the Krawczyk test:

    >>> sol = solve_system([x**2 - 10**12, y**2 - sp.Rational(1, 10**6) * x], [x, y], method="groebner")
    >>> len(sol), bool(sol.mask.all()), sorted(np.round(sol.roots[:, 1] ** 2, 6).real.tolist())
    (4, True, [-1.0, -1.0, 1.0, 1.0])
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(map(repr, METHODS))}, got {method!r}")
    gens, t = _check_input(polys, gens)
    if method == "msolve":
        from . import msolve

        out = msolve.solve(t, gens, polish=polish, tol=tol)
    elif method == "auto" and dps is None and _wants_msolve(t, gens):

        def fallback(why):
            return _solve_matrices(t, gens, "groebner", rng, polish, dps, tol, linear_form, timeout, why)

        out = _delegate(t, gens, polish, tol, fallback)
    else:
        out = _solve_matrices(t, gens, method, rng, polish, dps, tol, linear_form, timeout)
    return out.real_roots() if real else out


def _wants_msolve(t, gens):
    """`auto` beyond the Macaulay size with msolve installed and real rational coefficients (decided on
    the input as given, before the SymPy elimination and balancing that msolve does not need)."""
    from . import msolve

    big = len(t) >= len(gens) and _macaulay_size(t, gens) > AUTO_MACAULAY_SIZE
    return big and msolve.available() and _is_exact(t, gens)
