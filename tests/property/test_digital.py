"""Property tests of the batched integer schemes of :mod:`symnum.digital` at the edges of their ranges.

``circle_batch`` (Schemes 1–6 on NumPy arrays, int64 when a bound proves it exact) and the sweep's
``run_scale`` (β = 2^k, int64 or object ints, by steps or by events) against the exact Python-int
schemes, with radii and scales near the int64 switch (values up to 2^62) and beyond it. The property:
every row the batch calls valid (``mask``) equals the exact scheme, bit for bit; a masked-out row says why.
"""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from symnum.digital import circle_batch, euler_circle, heun_circle
from symnum.digital import sweep as sweep_module
from symnum.digital.sweep import run_scale

SCHEMES = {"euler": euler_circle, "heun": heun_circle}
# scales from 1 to far beyond int64, radii from tiny fractions to 2^60
SCALES = st.one_of(st.integers(1, 50), st.integers(2**20, 2**40), st.integers(2**61, 2**70))
RADII = st.one_of(
    st.builds(Fraction, st.integers(1, 10**6), st.integers(1, 10**3)),
    st.integers(2**30, 2**62),
)


@given(
    st.lists(st.tuples(RADII, SCALES, SCALES), min_size=1, max_size=4),
    st.integers(0, 30),
    st.sampled_from(["omega", "alpha", "beta"]),
    st.sampled_from(sorted(SCHEMES)),
)
def test_circle_batch_rows_equal_the_exact_scheme(rows, steps, scale, scheme):
    if scheme == "heun" and scale == "omega":
        scale = "alpha"  # heun_circle has the three scales too; keep the draw informative
    R, alpha, beta = (list(c) for c in zip(*rows, strict=True))
    out = circle_batch(R, alpha, beta, steps, scale=scale, scheme=scheme)
    assert out.shape == (steps + 1, len(rows), 2)
    for b, (r, a, be) in enumerate(rows):
        want = SCHEMES[scheme](r, a, be, steps, scale)
        assert out[:, b].tolist() == want.tolist(), (r, a, be)


@given(
    st.sampled_from(["euler", "heun"]),
    st.integers(0, 40),
    st.lists(st.one_of(st.integers(1, 200), st.integers(2**20, 2**45)), min_size=1, max_size=6),
    st.integers(0, 60),
    st.sampled_from(["steps", "events", "auto"]),
)
def test_run_scale_int64_equals_object_ints(scheme, k, radii, steps, method):
    radii = np.array(radii, dtype=np.int64)
    fast = run_scale(scheme, k, radii, steps=steps, method=method)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(sweep_module, "int_dtype", lambda *a, **kw: object)
        exact = run_scale(scheme, k, radii, steps=steps, method="steps")
    for key in ("breaks", "first_break", "violations", "closed", "covered", "mask"):
        assert np.array_equal(np.asarray(fast[key]), np.asarray(exact[key])), (key, fast[key], exact[key])
    assert np.all(fast["mask"])


# --- regression tests of what the properties found ---------------------------------------------------


def test_scale_2_63_is_not_wrapped_to_a_negative_int64():
    """Found: β = 2^63 was stored by NumPy as uint64 and cast to int64 as −2^63: circle_batch returned the
    start pixel (0, −2^30) instead of (0, 2^30), with nothing to say it was wrong."""
    out = circle_batch([2**30], 1, 2**63, 3, scale="alpha")
    assert out[:, 0].tolist() == euler_circle(2**30, 1, 2**63, 3).tolist()
    assert out[0, 0].tolist() == [0, 2**30]


def test_scales_beyond_int64_are_run_in_python_ints():
    """Found: α or β ≥ 2^64 raised OverflowError in circle_batch (euler_circle computes them exactly);
    a mixed batch whose small scale let the bound pick int64 must not overflow on the large one."""
    for alpha, beta in ((2**64, 1), (1, 2**64), (3, 2**70)):
        out = circle_batch([2**30, Fraction(1, 1000)], alpha, [beta, 5], 4, scale="beta")
        assert out[:, 0].tolist() == euler_circle(2**30, alpha, beta, 4, "beta").tolist()
        assert out[:, 1].tolist() == euler_circle(Fraction(1, 1000), alpha, 5, 4, "beta").tolist()
    out = circle_batch([1, Fraction(1, 1000)], 1, [3, 2**68], 0)
    assert (
        out.dtype == object and out[0, 1].tolist() == euler_circle(Fraction(1, 1000), 1, 2**68, 0).tolist()[0]
    )


def test_run_scale_masks_radii_that_are_not_radii():
    """Found: run_scale ran ρ = 0 and ρ = −3 as circles and called them closed, connected and covered by
    the theorem. They are now masked out with their reason, and summarise ignores them."""
    out = run_scale("euler", 5, [0, -3, 20, 31])
    assert out["mask"].tolist() == [False, False, True, True]
    assert not out["closed"][:2].any() and not out["covered"][:2].any()
    assert all("positive integer" in why for why in out["reason"][:2])
    ref = run_scale("euler", 5, [20, 31])
    for key in ("breaks", "first_break", "violations", "closed", "covered"):
        assert out[key][2:].tolist() == ref[key].tolist()
    assert sweep_module.summarise(out) == sweep_module.summarise(ref)
