"""Which roots and which inputs the P3P distances accept (Bondyfalat 2000, system (2.1); ``distances``).

- Input: a side that is not finite makes the instance "not finite", a side of length 0 "ill-posed",
  whichever side it is (the reason is the documented one for each of a, b, c).
- ``tol`` is inclusive: "True where the slot holds a real positive root whose relative residual of (2.1)
  is ≤ tol", so a tol equal to a root's residual keeps that root.
- Positive means positive: a root of (2.1) with PC = 0 exactly (the centre P at C) satisfies the
  equations to the last bit but is not a real positive solution, whichever route proposes it.
- A side of length 0 is a boundary of the régionnement's map: its complex roots and h are computed
  without a RuntimeWarning (the residual of the polish, divided by the side squared, is not read there).
"""

import warnings

import numpy as np
import pytest

from symnum.vision import _p3p_distances as dist
from symnum.vision import p3p_regions
from symnum.vision._p3p_common import REASONS

ANGLES = tuple(np.radians([30, 30, 45]))
SIDES = (150.0, 140.0, 170.0)  # Table 2.1, first parameter set: two real positive solutions


@pytest.mark.parametrize("side", range(3))
@pytest.mark.parametrize(
    ("value", "reason"), [(np.nan, "not finite"), (np.inf, "not finite"), (0.0, "ill-posed")]
)
def test_a_bad_side_gives_its_reason_whichever_side(side, value, reason):
    sides = list(SIDES)
    sides[side] = value
    batch = [np.array([s, v]) for s, v in zip(SIDES, sides, strict=True)]  # a good instance beside it
    out = dist.distances(*batch, *ANGLES)
    assert out.mask[0].sum() == 2 and not out.mask[1].any()
    (expected,) = [text for text in REASONS if text.startswith(reason)]
    assert out.reason[1].tolist() == [expected] * 4


@pytest.mark.parametrize("method", ["fast", "macaulay"])
def test_tol_equal_to_a_residual_keeps_that_root(method):
    args = (*SIDES, *np.radians([40, 39, 45]))  # four real positive solutions (Table 2.1)
    out = dist.distances(*args, method=method)
    residuals = out.residual[out.mask]
    assert len(residuals) >= 2
    for tol in residuals:
        kept = dist.distances(*args, method=method, tol=float(tol))
        assert kept.mask.sum() == (residuals <= tol).sum()
        np.testing.assert_array_equal(kept.residual[kept.mask], residuals[residuals <= tol])


# a = 3, b = 4, c = 5 with ∠APB = 90°: (PA, PB, PC) = (4, 3, 0) satisfies (2.1) exactly in floats
# (cos 90° = 6e-17 vanishes in c² = 25), besides the real positive root (2.5637, 4.2927, 4.4461)
CENTRE_AT_C = (3.0, 4.0, 5.0, 0.7, 1.1, np.pi / 2)


def _with_exact_centre_at_c(original, layout):
    """The route's candidate generator, its candidate with PC ≈ 0 replaced by the exact root (4, 3, 0)."""
    target = np.array([4.0, 3.0, 0.0])

    def candidates(*vals):
        out = original(*vals)
        lam = out[0] if layout == "macaulay" else out
        rows = lam[0] if layout == "macaulay" else lam[:, :, 0].T  # (4, 3) candidates of instance 0
        k = np.argmin(np.abs(np.nan_to_num(rows[:, 2], nan=np.inf)))
        assert abs(rows[k, 2]) < 1e-12  # the route proposes a candidate with PC = 0 to rounding
        if layout == "macaulay":
            lam[0, k] = target
            out[1][0, k] = True
        else:
            lam[:, k, 0] = target
        return out

    return candidates


@pytest.mark.parametrize("method", ["fast", "macaulay"])
def test_a_root_with_pc_exactly_zero_is_not_a_positive_solution(monkeypatch, method):
    par = [np.atleast_1d(v) for v in dist._params(*CENTRE_AT_C)]
    assert all(np.array(dist._equations(4.0, 3.0, 0.0, *par)).ravel() == 0)  # an exact root of (2.1)
    name = "_lambda_twist" if method == "fast" else "_macaulay"
    monkeypatch.setattr(dist, name, _with_exact_centre_at_c(getattr(dist, name), method))
    out = dist.distances(*CENTRE_AT_C, method=method)
    x = out[0][out.mask]
    assert len(x) == 1 and (x > 0).all()
    np.testing.assert_allclose(x[0], [2.563691955135781, 4.292724491412427, 4.446137516801119], rtol=1e-12)


@pytest.mark.parametrize("sides", [(150.0, 140.0, 0.0), (0.0, 140.0, 170.0), (150.0, 140.0, 1e-200)])
def test_the_regionnement_takes_a_side_of_length_zero_without_a_warning(sides):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        roots = p3p_regions.complex_roots(*sides, *ANGLES)
        h, full = p3p_regions.h_function(*sides, *ANGLES)
    assert np.isfinite(roots).all() and np.isfinite(h) and np.isfinite(full) and full >= 0
    a2, b2, c2, p, q, r = dist._params(*sides, *ANGLES)
    f = np.array(dist._equations(*roots.T, a2, b2, c2, p, q, r))
    assert np.abs(f).max() < 1e-9 * max(a2, b2, c2)  # they are roots of (2.1)


@pytest.mark.parametrize("side", range(3))
def test_a_negative_side_is_ill_posed(side):
    """distances' docstring: a non-positive side is ill-posed (it was solved as |side|: (2.1) reads a²)."""
    sides = list(SIDES)
    sides[side] = -sides[side]
    out = dist.distances(*sides, *ANGLES)
    assert not out.mask.any() and out.reason.tolist() == [REASONS[3]] * 4
    assert np.isnan(dist.residuals(dist.distances(*SIDES, *ANGLES)[0], *sides, *ANGLES)).all()


@pytest.mark.parametrize("side", range(3))
def test_the_regionnement_refuses_a_negative_side(side):
    sides = list(SIDES)
    sides[side] = -sides[side]
    for function in (p3p_regions.complex_roots, p3p_regions.h_function):
        with pytest.raises(ValueError, match=f"side {'abc'[side]} must be a length"):
            function(*sides, *ANGLES)
