"""Grassmann–Cayley calibration equations as batched kernels (Bondyfalat 2000, Part II ch. 2–4).

Every equation is written once in SymPy — as brackets of the columns P¹…P⁴ of the projection matrix, of
image points and lines, of the plane Π = (π_1, π_2, π_3, π_4) — and compiled by :func:`symnum.kernels.compile`
into a straight-line numpy kernel that evaluates it on whole batches (symbolic once, numeric many times).
The public functions take arrays with leading batch axes and broadcast them.

Conventions (spec part2-3 §2): P is 3×4 with columns P¹…P⁴; **y is the vertical axis** of the scene; an image
line through image points a, b is u = a × b, so ⟨u, X⟩ = |a, b, X| (a bracket); the intersection of two image
lines is u × v. The map is the camera at infinity :data:`MAP_CAMERA` (it drops Y).

The structured matrices of ch. 3–4 are written with a *base matrix* ``B = (P_0¹, P², P_0³, P_0⁴)`` (3×4; the
second column is the vertical vanishing point P², the others the P_0^i of Prop. 43). Constraint "rows" are
the coefficients of an equation that is linear in the unknowns named in each docstring.

Errata implemented (spec §12): (4.6) with the minus sign; F_{P,Q} (4.2) with m_Qᵀ F m_P = 0; Prop. 35 in the
Cramer form of its proof; the recalled (2.8) of §4.2.1 read as (2.8) of §2.4.

Examples
--------
>>> import numpy as np
>>> from symnum.vision import camera, gc_constraints as gc
>>> P = camera.synthetic_views(1)[0][0]
>>> F = gc.photo_map_fundamental(P)            # (3.1)
>>> M = np.array([10.0, 20.0, 30.0, 1.0])
>>> bool(abs((P @ M) @ F @ (gc.MAP_CAMERA @ M)) < 1e-12 * np.linalg.norm(P @ M) * np.linalg.norm(F) * 40)
True
"""

import warnings
from fractions import Fraction

import numpy as np
import sympy

from symnum._compat import deprecated_alias
from symnum._sympy import as_sympy

from .gc_image_lines import (
    _back_projection,
    _orthogonality,
    _parallelism,
    back_projection,
    orthogonality,
    orthogonality_brackets,
    parallelism,
    parallelism_brackets,
)
from .gc_structured_cameras import (
    _generic_matrix,
    _map_match_rows,
    _photo_map_fundamental,
    _vertical_plane_parallelism,
    _vertical_plane_parallelism_rows,
    base_matrix,
    four_parameter_decomposition,
    four_parameter_matrix,
    fundamental_from_f,
    generic_matrix,
    map_match_rows,
    photo_map_fundamental,
    two_parameter_matrix,
    vertical_plane_parallelism,
    vertical_plane_parallelism_rows,
)
from .gc_structured_equations import (
    _generic_horizontal_plane_orthogonality,
    _generic_horizontal_plane_parallelism,
    _generic_horizontal_plane_parallelism_rows,
    _generic_vertical_plane_orthogonality,
    _generic_vertical_plane_orthogonality_rows,
    _horizontal_plane_orthogonality,
    _horizontal_plane_parallelism,
    _horizontal_plane_parallelism_rows,
    _vertical_plane_orthogonality,
    _vertical_plane_orthogonality_rows,
    generic_horizontal_plane_orthogonality,
    generic_horizontal_plane_parallelism,
    generic_horizontal_plane_parallelism_rows,
    generic_vertical_plane_orthogonality,
    generic_vertical_plane_orthogonality_rows,
    horizontal_plane_orthogonality,
    horizontal_plane_parallelism,
    horizontal_plane_parallelism_rows,
    vertical_plane_orthogonality,
    vertical_plane_orthogonality_rows,
)
from .gc_symbols import MAP_CAMERA
from .gc_two_cameras import (
    _fundamental_pq,
    _match_bilinear_form,
    _structured_basis,
    fundamental_pq,
    match_bilinear_form,
    structured_fundamental_basis,
    structured_fundamental_symbolic,
)

__all__ = [
    "MAP_CAMERA",
    "back_projection",
    "orthogonality",
    "parallelism",
    "orthogonality_brackets",
    "parallelism_brackets",
    "photo_map_fundamental",
    "fundamental_from_f",
    "map_match_rows",
    "vertical_plane_parallelism",
    "vertical_plane_parallelism_rows",
    "base_matrix",
    "four_parameter_decomposition",
    "four_parameter_matrix",
    "two_parameter_matrix",
    "generic_matrix",
    "vertical_plane_orthogonality",
    "vertical_plane_orthogonality_rows",
    "horizontal_plane_orthogonality",
    "horizontal_plane_parallelism",
    "horizontal_plane_parallelism_rows",
    "generic_vertical_plane_orthogonality",
    "generic_vertical_plane_orthogonality_rows",
    "generic_horizontal_plane_orthogonality",
    "generic_horizontal_plane_parallelism",
    "generic_horizontal_plane_parallelism_rows",
    "fundamental_pq",
    "match_bilinear_form",
    "structured_fundamental_basis",
    "structured_fundamental_symbolic",
    "symbolic_form",
    "FORMS",
]


#: The compiled equations by name, for :func:`symbolic_form`.
FORMS = {
    "back_projection": _back_projection,
    "orthogonality": _orthogonality,
    "parallelism": _parallelism,
    "photo_map_fundamental": _photo_map_fundamental,
    "map_match_rows": _map_match_rows,
    "vertical_plane_parallelism": _vertical_plane_parallelism,
    "vertical_plane_parallelism_rows": _vertical_plane_parallelism_rows,
    "generic_matrix": _generic_matrix,
    "vertical_plane_orthogonality": _vertical_plane_orthogonality,
    "vertical_plane_orthogonality_rows": _vertical_plane_orthogonality_rows,
    "horizontal_plane_orthogonality": _horizontal_plane_orthogonality,
    "horizontal_plane_parallelism": _horizontal_plane_parallelism,
    "horizontal_plane_parallelism_rows": _horizontal_plane_parallelism_rows,
    "generic_vertical_plane_orthogonality": _generic_vertical_plane_orthogonality,
    "generic_vertical_plane_orthogonality_rows": _generic_vertical_plane_orthogonality_rows,
    "generic_horizontal_plane_orthogonality": _generic_horizontal_plane_orthogonality,
    "generic_horizontal_plane_parallelism": _generic_horizontal_plane_parallelism[False],
    "generic_horizontal_plane_parallelism_printed": _generic_horizontal_plane_parallelism[True],
    "generic_horizontal_plane_parallelism_rows": _generic_horizontal_plane_parallelism_rows,
    "fundamental_pq": _fundamental_pq,
    "match_bilinear_form": _match_bilinear_form,
    "structured_fundamental_basis": _structured_basis,
}


# The thesis-numbered names these functions had (issue 18, item 5): importable here, where they were
# documented, as deprecated aliases (a DeprecationWarning naming the new one); the thesis's numbers are in
# each docstring and under papers/ (papers/bondyfalat2000/_thesis_names.py reads this same table, as the
# functions themselves).
THESIS_NUMBERED_NAMES = {
    "corollary3": vertical_plane_parallelism,
    "corollary3_rows": vertical_plane_parallelism_rows,
    "eq34": vertical_plane_orthogonality,
    "eq34_rows": vertical_plane_orthogonality_rows,
    "eq35": horizontal_plane_orthogonality,
    "eq37": horizontal_plane_parallelism,
    "eq37_rows": horizontal_plane_parallelism_rows,
    "eq44": generic_vertical_plane_orthogonality,
    "eq44_rows": generic_vertical_plane_orthogonality_rows,
    "eq45": generic_horizontal_plane_orthogonality,
    "eq46": generic_horizontal_plane_parallelism,
    "eq46_rows": generic_horizontal_plane_parallelism_rows,
    "bilinear_41": match_bilinear_form,
}
globals().update({old: deprecated_alias(new, old) for old, new in THESIS_NUMBERED_NAMES.items()})
# The old FORMS keys, still read by symbolic_form (with a DeprecationWarning).
_DEPRECATED_FORMS = {old: new.__name__ for old, new in THESIS_NUMBERED_NAMES.items()} | {
    "eq46_printed": "generic_horizontal_plane_parallelism_printed"
}


def symbolic_form(name, *values):
    """The SymPy form of a compiled equation: ``(exprs, inputs)``, or its exact value at `values`.

    ``inputs`` lists ``(argument name, sympy.Matrix of symbols)`` in call order. With `values` (one
    array-like of numbers per input: ints, Fractions, sympy Rationals), the expression is evaluated exactly
    by substitution — for exact tests of the thesis's identities.

    Examples
    --------
    >>> exprs, inputs = symbolic_form("parallelism")
    >>> [name for name, _ in inputs]
    ['P', 'plane', 'u', 'v']
    >>> from fractions import Fraction
    >>> symbolic_form("back_projection", [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1]], [0, 0, 1, -2], [1, 2, 1])
    [-3, -6, -2, -1]
    """
    if name in _DEPRECATED_FORMS:
        new = _DEPRECATED_FORMS[name]
        warnings.warn(f"symbolic_form({name!r}) is deprecated: use {new!r}", DeprecationWarning, 2)
        name = new
    if name not in FORMS:
        raise ValueError(f"name: no compiled equation {name!r}; FORMS has {', '.join(FORMS)}")
    exprs, inputs = FORMS[name].symbolic()
    if not values:
        return exprs, inputs
    subs = {}
    for (arg, m), v in zip(inputs, values, strict=True):
        flat = np.asarray(v, dtype=object).reshape(-1)
        if flat.size != len(m):
            raise ValueError(f"argument {arg!r}: expected {len(m)} numbers, got {flat.size}")
        subs.update(
            {
                s: sympy.Rational(x.numerator, x.denominator) if isinstance(x, Fraction) else as_sympy(x)
                for s, x in zip(m, flat, strict=True)
            }
        )
    if isinstance(exprs, sympy.MatrixBase):
        return [exprs.xreplace(subs).applyfunc(sympy.expand)]
    if isinstance(exprs, (list, tuple)):
        return [sympy.expand(e.xreplace(subs)) for e in exprs]
    return sympy.expand(exprs.xreplace(subs))
