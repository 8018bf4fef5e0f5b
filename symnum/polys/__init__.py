"""symnum.polys: polynomial systems by matrix methods (Bondyfalat 2000, Part I ch. 1).

Layers, low to high: ``_core`` (term dicts, monomials, number systems; coefficients may be expressions in
parameters) and :mod:`.modular` (exact rank decisions mod a prime) → :mod:`.resultants` (Sylvester,
Macaulay, Bézoutian matrices) → :mod:`.quotient` (multiplication matrices: Schur complement, Prop. 3;
over-determined, Prop. 9) → :mod:`.solve` (eigenvectors of Mᵀ, Algs. 1–2, Newton polishing) and
:mod:`.iterative` (power / inverse power, Algs. 3–4) → :mod:`.template` (a solver compiled once for a
parametric family, run on batches). :mod:`.systems` holds the benchmark systems.

Beside the thesis's matrices, the exact engine (:mod:`.ring`, :mod:`.groebner`) gives :mod:`.gbsolve`:
the dimension decided from a reduced Gröbner basis over ℚ, and the multiplication matrices from its normal
forms (``solve_system(..., method="groebner")``, which ``auto`` uses beyond small systems); every root of
every route is certified by the Krawczyk test in ball arithmetic (:mod:`.certify`); :mod:`.msolve` runs the
msolve program when it is installed (optional, ``method="msolve"``).

Examples
--------
>>> import sympy as sp
>>> from symnum import polys
>>> system, gens = polys.systems.katsura(3)
>>> sol = polys.solve_system(system, gens, rng=0)
>>> len(sol), bool(sol.mask.all()), bool(sol.residuals.max() < 1e-12)
(8, True, True)
"""

from . import certify, gbsolve, groebner, modular, systems
from .errors import (
    IllPosedError,
    InconsistentSystemError,
    InputError,
    PositiveDimensionalError,
    SolverBudgetError,
    SolverError,
)
from .evaluate import newton_polish
from .gbsolve import groebner_quotient, hilbert_dimension, modular_dimension
from .groebner import eliminate, ideal_member, is_groebner, normal_form, saturation
from .iterative import IterationResult, inverse_power, power_iteration
from .quotient import (
    OverdeterminedQuotient,
    Quotient,
    SingularBlockError,
    multiples_matrix,
    multiplication_matrix,
    normal_set,
    nullspace_quotient,
    overdetermined_multiplication_matrix,
    schur_quotient,
)
from .resultants import (
    MacaulayMatrix,
    bezout_bound,
    bezoutian,
    bezoutian_eigenvalues,
    has_roots_at_infinity,
    macaulay_matrix,
    multiplier_sets,
    sylvester,
    top_form_matrix,
)
from .routes import eigen_roots, groebner_roots, quotient
from .solutions import Solutions
from .solve import solve_system
from .template import SolverTemplate, compile_solver

__all__ = [
    "IllPosedError",
    "InconsistentSystemError",
    "InputError",
    "IterationResult",
    "MacaulayMatrix",
    "OverdeterminedQuotient",
    "PositiveDimensionalError",
    "Quotient",
    "SingularBlockError",
    "Solutions",
    "SolverBudgetError",
    "SolverError",
    "SolverTemplate",
    "bezout_bound",
    "bezoutian",
    "bezoutian_eigenvalues",
    "certify",
    "compile_solver",
    "eigen_roots",
    "eliminate",
    "gbsolve",
    "groebner",
    "groebner_quotient",
    "groebner_roots",
    "has_roots_at_infinity",
    "hilbert_dimension",
    "ideal_member",
    "inverse_power",
    "is_groebner",
    "macaulay_matrix",
    "multiples_matrix",
    "multiplication_matrix",
    "modular",
    "modular_dimension",
    "multiplier_sets",
    "newton_polish",
    "normal_form",
    "normal_set",
    "nullspace_quotient",
    "overdetermined_multiplication_matrix",
    "power_iteration",
    "quotient",
    "saturation",
    "schur_quotient",
    "solve_system",
    "sylvester",
    "systems",
    "top_form_matrix",
]
