"""An instance the Macaulay route cannot solve (coplanar rays: the kernel of (M_{x1}ᵀ)² has a zero
denominator, Bondyfalat 2000 §2.1, Alg. 2) gets NaN roots, not the roots of whatever finite matrix stands in
for its kernel so that the batch's eigenproblem runs. ``complex_roots`` and ``h_function`` read the roots
without the mask, so a filler's eigenvectors would come out as an invented root (the all-ones filler's
(1, 1, 1))."""

import numpy as np

from symnum.vision import _p3p_macaulay, p3p

# two random scenes' (a², b², c², p, q, r) (p = 2 cos α, ...), one batch
WORLD, Y, _, _ = p3p.random_instances(2, 3)


def _params():
    y = Y / np.linalg.norm(Y, axis=-1, keepdims=True)
    sides = [np.sum((WORLD[:, i] - WORLD[:, j]) ** 2, axis=-1) for i, j in ((1, 2), (0, 2), (0, 1))]
    cosines = [2 * np.einsum("nk,nk->n", y[:, i], y[:, j]) for i, j in ((1, 2), (0, 2), (0, 1))]
    return sides + cosines


def test_a_kernel_that_is_not_finite_gives_nan_roots_and_no_solution():
    kernel = _p3p_macaulay._even_kernel((1, 0, 0))

    def second_not_finite(p, q, r, a2, b2, c2):
        t = np.array(kernel(p, q, r, a2, b2, c2), dtype=float)
        t[1, 0, 1] = np.inf  # as a zero denominator leaves it
        return t

    params = _params()
    lam, ok, _, _ = _p3p_macaulay._eigen_route(second_not_finite, *params, x1_from_eigenvalue=True)
    alone, ok_alone, _, _ = _p3p_macaulay._eigen_route(kernel, *params, x1_from_eigenvalue=True)
    assert not ok[1].any()
    assert np.isnan(lam[1]).any(axis=-1).all()  # every one of its 4 roots has a NaN coordinate
    # the other instance of the batch is solved as alone
    np.testing.assert_array_equal(lam[0], alone[0])
    np.testing.assert_array_equal(ok[0], ok_alone[0])
    assert ok[0].any()
