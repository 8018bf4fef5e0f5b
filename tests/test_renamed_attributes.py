"""One validity word (DESIGN.md, "Arguments and results"): ``mask`` (True = valid) is the stored field of
every batched result; the old words (``certified``, ``valid``, ``failed``) still read the same value
(``~mask`` for ``failed``) with a DeprecationWarning that names ``mask``, and a public result dataclass still
takes its old keyword.
"""

import dataclasses
import warnings
from typing import NamedTuple

import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation

from symnum import polys
from symnum._compat import deprecated_attribute, renamed_keywords
from symnum.rotations import rotations_from_angles
from symnum.rotations.baselines import InvariantSplit, invariant_split_rotation
from symnum.vision import camera, parallelepiped
from symnum.vision.box_vanishing import VanishingIntrinsics, intrinsics_from_vanishing

X, Y = sp.symbols("x y")
K = parallelepiped.square_pixel_matrix(*parallelepiped.TRUE_INTRINSICS)


def _old(result, name, message):
    """``result.<name>`` read under ``pytest.warns``: the value, after checking the warning's text and that
    it points at this file (the caller's line, the one to change)."""
    with pytest.warns(DeprecationWarning, match=message) as caught:
        value = getattr(result, name)
    assert len(caught) == 1 and caught[0].filename == __file__
    return value


def _field_names(cls):
    return cls._fields if hasattr(cls, "_fields") else [f.name for f in dataclasses.fields(cls)]


def test_solutions_certified_is_a_deprecated_alias_of_mask():
    # x² + y² = 5, xy = 2: four simple roots (±1, ±2), (±2, ±1), all certified; a double root is not
    sol = polys.solve_system([X**2 + Y**2 - 5, X * Y - 2], [X, Y], rng=0)
    double = polys.solve_system([(X - 1) ** 2, Y - 2], [X, Y], rng=0)
    assert sol.mask.tolist() == [True] * 4 and double.mask.tolist() == [False]
    assert "mask" in _field_names(polys.Solutions) and "certified" not in _field_names(polys.Solutions)
    for s in (sol, double):
        old = _old(s, "certified", r"^Solutions\.certified is deprecated: use Solutions\.mask$")
        assert old is s.mask
    fields = {f: getattr(sol, f) for f in _field_names(polys.Solutions) if f != "mask"}
    with pytest.warns(DeprecationWarning, match=r"Solutions\(certified=\.\.\.\) is deprecated: use mask="):
        rebuilt = polys.Solutions(**fields, certified=sol.mask)
    assert rebuilt.mask is sol.mask and repr(rebuilt) == repr(sol)
    assert "4 certified" in repr(sol)  # the repr keeps the word of the prose


def test_box_calibration_valid_is_a_deprecated_alias_of_mask():
    good = parallelepiped.project_box(K, *parallelepiped.random_box(np.random.default_rng(0)))
    frontal = parallelepiped.project_box(K, np.eye(3), [0.0, 0, 10], [1.0, 1, 1])  # vanishing points at ∞
    cal = parallelepiped.calibrate_box(np.stack([good, frontal]))
    assert cal.mask.tolist() == [True, False]
    assert "mask" in _field_names(parallelepiped.BoxCalibration)
    assert "valid" not in _field_names(parallelepiped.BoxCalibration)
    old = _old(cal, "valid", r"^BoxCalibration\.valid is deprecated: use BoxCalibration\.mask$")
    assert old is cal.mask
    fields = {f: getattr(cal, f) for f in _field_names(parallelepiped.BoxCalibration) if f != "mask"}
    with pytest.warns(DeprecationWarning, match=r"BoxCalibration\(valid=\.\.\.\) is deprecated: use mask="):
        rebuilt = parallelepiped.BoxCalibration(**fields, valid=cal.mask)
    assert rebuilt.mask is cal.mask and np.isnan(rebuilt.matrix()[1]).all()
    with pytest.raises(TypeError, match=r"both mask= and its deprecated alias valid="):
        parallelepiped.BoxCalibration(**fields, valid=cal.mask, mask=cal.mask)


def test_invariant_split_failed_is_the_deprecated_negation_of_mask():
    r = np.stack([rotations_from_angles([0.4, 1.3], np.eye(4)), rotations_from_angles([0.7, 0.7], np.eye(4))])
    split = invariant_split_rotation(r)  # the isoclinic one: clifford's code finds no left inverse
    assert split.mask.tolist() == [True, False] and split.mask.dtype == bool
    assert "mask" in _field_names(InvariantSplit) and "failed" not in _field_names(InvariantSplit)
    old = _old(split, "failed", r"^InvariantSplit\.failed is deprecated: use ~InvariantSplit\.mask$")
    assert old.tolist() == [False, True] and np.array_equal(old, ~split.mask)


def test_vanishing_intrinsics_valid_is_a_deprecated_alias_of_mask():
    good = (K @ Rotation.from_rotvec([0.3, 0.5, 0.2]).as_matrix()).T  # row i: K R[:, i], all finite
    at_infinity = np.array([[1.0, 0, 0], [0, 1, 1], [1, 1, 1]])
    out = intrinsics_from_vanishing(np.stack([good, at_infinity]))
    assert out.mask.tolist() == [True, False]
    assert VanishingIntrinsics._fields == ("f", "u0", "v0", "mask", "reason")
    f, u0, v0, mask, reason = out  # still the tuple it was
    assert mask is out.mask and reason[1] == "vanishing point at infinity"
    old = _old(out, "valid", r"^VanishingIntrinsics\.valid is deprecated: use VanishingIntrinsics\.mask$")
    assert old is out.mask


def test_intrinsics_valid_is_a_deprecated_alias_of_mask():
    # a camera, and Table 2.3's "*": K = A Aᵀ of a camera, and a K that is not positive definite
    A = camera.intrinsic_matrix(800.0, 900.0, 1.5, 256.0, 250.0)
    cam = camera.intrinsics_from_K(np.stack([A @ A.T, A @ np.eye(3)]))
    assert cam.mask.tolist() == [True, False] and cam.reason.tolist() == ["", "not positive definite"]
    assert "mask" in _field_names(camera.Intrinsics) and "valid" not in _field_names(camera.Intrinsics)
    assert _old(cam, "valid", r"^Intrinsics\.valid is deprecated: use Intrinsics\.mask$") is cam.mask
    fields = {f: getattr(cam, f) for f in _field_names(camera.Intrinsics) if f != "mask"}
    with pytest.warns(DeprecationWarning, match=r"Intrinsics\(valid=\.\.\.\) is deprecated: use mask="):
        rebuilt = camera.Intrinsics(**fields, valid=cam.mask)
    assert rebuilt.mask is cam.mask


def test_deprecated_attribute_on_a_dataclass_and_a_named_tuple():
    @dataclasses.dataclass
    class Result:
        mask: np.ndarray
        ok = deprecated_attribute("mask")
        bad = deprecated_attribute("mask", negate=True)

    class Pair(NamedTuple):  # a NamedTuple does not call __set_name__ (Python 3.11): the name is looked up
        mask: np.ndarray
        ok = deprecated_attribute("mask")

    r = Result(np.array([True, False, True]))
    assert _old(r, "ok", r"^Result\.ok is deprecated: use Result\.mask$") is r.mask
    assert _old(r, "bad", r"^Result\.bad is deprecated: use ~Result\.mask$").tolist() == [False, True, False]
    p = Pair(np.array([False]))
    assert _old(p, "ok", r"^Pair\.ok is deprecated: use Pair\.mask$") is p.mask
    assert Result.ok.__doc__ == "Deprecated alias of :attr:`mask` (the same value)."
    # an assignment to the old name sets the new one, not an attribute that would hide it
    with pytest.warns(DeprecationWarning, match=r"^Result\.bad is deprecated: use ~Result\.mask$"):
        r.bad = [True, True, False]
    assert r.mask.tolist() == [False, False, True] and "bad" not in vars(r)
    with pytest.warns(DeprecationWarning), pytest.raises(AttributeError):
        p.ok = np.array([True])  # a tuple's field cannot be set, by either name
    assert [f.name for f in dataclasses.fields(Result)] == ["mask"]  # the alias is no field


def test_renamed_keywords_on_a_class_renames_its_constructor_keyword():
    @renamed_keywords(certified="mask")
    @dataclasses.dataclass(frozen=True)
    class Result:
        roots: list
        mask: bool = True

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the new keyword and positional arguments do not warn
        assert Result([1], mask=False) == Result([1], False)
    with pytest.warns(
        DeprecationWarning, match=r"^Result\(certified=\.\.\.\) is deprecated: use mask=\.\.\.$"
    ):
        old = Result([1], certified=False)
    assert old == Result([1], mask=False)
    with pytest.raises(TypeError, match=r"Result\(\) got both mask= and its deprecated alias certified="):
        Result([1], certified=False, mask=False)
