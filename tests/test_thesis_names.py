"""Descriptive public names (DESIGN.md, "Names"; issue 18, item 5): the thesis-numbered names they replace
still import where they were documented, warn naming the new name and are the same function; the numbers
live in the docstrings and under papers/."""

import importlib.util
import inspect
import re
import warnings
from pathlib import Path

import numpy as np
import pytest

from symnum import algebra, rotations
from symnum._compat import deprecated_alias
from symnum.algebra import Algebra, dictionary
from symnum.rotations import experiments, isoclinic
from symnum.vision import gc_constraints as gc

PAPERS = Path(__file__).resolve().parents[1] / "papers"
RNG = np.random.default_rng(18)
LINE, LINE2, PLANE, X = RNG.normal(size=3), RNG.normal(size=3), RNG.normal(size=4), RNG.normal(size=4)
B = RNG.normal(size=(3, 4))
ROTATIONS = rotations.random_rotations(4, 3, RNG)
DECOMPOSITION = rotations.decompose(ROTATIONS + 1e-3 * RNG.normal(size=ROTATIONS.shape), "schur")
# two lines of the projective plane as pairs of points, for the meet
LINES = tuple(
    [Algebra(3).vector(v) for v in pair] for pair in (((1, 2, 0), (0, 1, 3)), ((2, 0, 1), (1, 1, 1)))
)
NUMBERED = re.compile(r"(^|_)(eq|corollary|bilinear_|property_|lemma|prop|criterion_|fig_)\d+", re.IGNORECASE)

# (module, old name, new name, arguments): every documented thesis-numbered name.
ALIASES = [
    (gc, "corollary3", "vertical_plane_parallelism", (RNG.normal(size=(3, 3)), PLANE, LINE, LINE2)),
    (gc, "corollary3_rows", "vertical_plane_parallelism_rows", (LINE, PLANE, LINE, LINE2)),
    (gc, "eq34", "vertical_plane_orthogonality", (B, PLANE, LINE, LINE2, 1.5, 0.2, -0.3)),
    (gc, "eq34_rows", "vertical_plane_orthogonality_rows", (B, PLANE, LINE)),
    (gc, "eq35", "horizontal_plane_orthogonality", (B, LINE, LINE2, 1.5, 0.2, -0.3)),
    (gc, "eq37", "horizontal_plane_parallelism", (B, LINE, LINE2, 1.5, 0.2, -0.3)),
    (gc, "eq37_rows", "horizontal_plane_parallelism_rows", (B, LINE, LINE2)),
    (gc, "eq44", "generic_vertical_plane_orthogonality", (B, PLANE, LINE, X, 0.4, -0.7)),
    (gc, "eq44_rows", "generic_vertical_plane_orthogonality_rows", (B, PLANE, LINE, X)),
    (gc, "eq45", "generic_horizontal_plane_orthogonality", (B, LINE, LINE2, X, 0.4, -0.7)),
    (gc, "eq46", "generic_horizontal_plane_parallelism", (B, LINE, LINE2, X, 0.4, -0.7)),
    (gc, "eq46_rows", "generic_horizontal_plane_parallelism_rows", (B, LINE, LINE2, X)),
    (gc, "bilinear_41", "match_bilinear_form", (B, RNG.normal(size=(3, 4)), LINE, LINE2)),
    (
        rotations,
        "property_9",
        "plane_rotation_isoclinic_factors",
        (np.eye(4)[[0, 1]], np.eye(4)[[2, 3]], 0.8),
    ),
    (
        isoclinic,
        "property_9",
        "plane_rotation_isoclinic_factors",
        (np.eye(4)[[0, 1]], np.eye(4)[[2, 3]], 0.8),
    ),
    (dictionary, "lemma8_identity", "collinearity_identity", tuple("abcef")),
    (algebra, "meet_prop24_printed", "meet_printed", LINES),
    (experiments, "criterion_1", "frobenius_error", (ROTATIONS, DECOMPOSITION)),
    (experiments, "criterion_2", "mean_vector_error", (ROTATIONS, DECOMPOSITION, np.eye(4)[:, :2])),
    # a sweep task draws from its rng: each call gets a fresh one with the same seed
    (experiments, "fig_3_3_task", "ga_schur_task", lambda: (np.random.default_rng(3), 3, 4, 6, 5)),
]


def _same(a, b):
    if isinstance(a, tuple):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, np.ndarray):
        return np.array_equal(a, b)
    return a == b


@pytest.mark.parametrize("module, old, new, args", ALIASES, ids=lambda v: v if isinstance(v, str) else "")
def test_old_name_warns_naming_the_new_one_and_is_the_same_function(module, old, new, args):
    alias, function = getattr(module, old), getattr(module, new)
    assert alias.__wrapped__ is function
    with pytest.warns(DeprecationWarning, match=rf"^{old}\(\) is deprecated: use {new}\(\)$") as caught:
        result = alias(*(args() if callable(args) else args))
    assert caught[0].filename == __file__  # the warning points at the line to change
    assert _same(result, function(*(args() if callable(args) else args)))


@pytest.mark.parametrize("module, old, new, args", ALIASES, ids=lambda v: v if isinstance(v, str) else "")
def test_new_name_is_documented_and_the_old_one_is_not(module, old, new, args):
    if hasattr(module, "__all__"):  # isoclinic and experiments have none (symnum.rotations lists the former)
        assert new in module.__all__ and old not in module.__all__


def test_symbolic_form_reads_the_old_keys_with_a_warning():
    for old, new in [("eq44", "generic_vertical_plane_orthogonality"), ("bilinear_41", "match_bilinear_form"),
                     ("eq46_printed", "generic_horizontal_plane_parallelism_printed")]:  # fmt: skip
        with pytest.warns(DeprecationWarning, match=f"use '{new}'"):
            exprs, inputs = gc.symbolic_form(old)
        assert (exprs, inputs) == gc.symbolic_form(new)
    assert not any(name[-1].isdigit() for name in gc.FORMS)


def test_symbolic_form_names_an_unknown_equation():
    with pytest.raises(ValueError, match=r"name: no compiled equation 'eq99'"):
        gc.symbolic_form("eq99")


def test_deprecated_alias_passes_keywords_and_keeps_the_signature():
    def scaled(x, factor=2):
        return factor * x

    old = deprecated_alias(scaled, "old_scaled")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        assert old(3, factor=5) == 15
    assert inspect.signature(old) == inspect.signature(scaled) and old.__name__ == "old_scaled"


def _papers_module(thesis):
    spec = importlib.util.spec_from_file_location(
        f"_thesis_names_{thesis}", PAPERS / thesis / "_thesis_names.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize(
    "thesis, author", [("bondyfalat2000", "Bondyfalat 2000"), ("richard2011", "Richard 2011")]
)
def test_papers_keep_the_thesis_numbers_and_the_docstrings_name_them(thesis, author):
    names = _papers_module(thesis)
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)  # the papers' aliases are the functions themselves
        for label, function in names.THESIS_NAMES.items():
            first_line = function.__doc__.strip().splitlines()[0]
            assert author in first_line and label in first_line, (label, first_line)
            assert not hasattr(function, "__wrapped__")
    numbered = {name: f for name, f in vars(names).items() if NUMBERED.search(name)}
    assert set(names.THESIS_NAMES.values()) <= set(numbered.values())
    assert all(f.__name__ != name and not NUMBERED.search(f.__name__) for name, f in numbered.items())


def test_no_public_name_is_a_thesis_number():
    for module in (gc, rotations, dictionary, algebra):
        assert not [name for name in module.__all__ if NUMBERED.search(name)], module.__name__
    assert not [name for name in vars(dictionary) if NUMBERED.search(name) and name.isupper()]
