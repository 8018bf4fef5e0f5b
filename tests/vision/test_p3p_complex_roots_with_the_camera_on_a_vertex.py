"""complex_roots returns all 8 roots of (2.1) (Bondyfalat 2000, §2.1, Table 2.1), also where one of them
has a zero coordinate: the optical centre P on a vertex of the triangle. P = B is a root (PA, PB, PC) =
(c, 0, a) exactly when β = ∠APC is the triangle's angle at B (b² = a² + c² − 2ac cos β, the law of
cosines); P = C gives (b, a, 0) when γ = ∠ACB. The eigenvector of (M_{x1}ᵀ)² there reads
(1, x2x3, x1x3, x1x2) with x2x3 = 0, so x_1 must come from the eigenvalue x_1² (f_0 = x_1), not from the
ratio x1x2 · x1x3 / x2x3 = 0/0. P = A (x_1 = 0) is not recovered: the even eigenvector then gives only the
product x2x3, and x2 = x1x2 / x1 is 0/0 (xfail below; reported for the lead)."""

import numpy as np
import pytest

from symnum.vision import p3p


def _camera_on(vertex, n=60, seed=0):
    """n instances (a, b, c, α, β, γ) with P at `vertex` a root of (2.1), and that root (n, 3)."""
    rng = np.random.default_rng(seed)
    a, b, c = rng.uniform(1, 3, (3, n))
    alpha, beta, gamma = rng.uniform(0.3, 2.5, (3, n))
    if vertex == "A":  # α = ∠BAC
        a = np.sqrt(b * b + c * c - 2 * b * c * np.cos(alpha))
        root = np.stack([0 * a, c, b], axis=-1)
    elif vertex == "B":  # β = ∠ABC
        b = np.sqrt(a * a + c * c - 2 * a * c * np.cos(beta))
        root = np.stack([c, 0 * a, a], axis=-1)
    else:  # γ = ∠ACB
        c = np.sqrt(a * a + b * b - 2 * a * b * np.cos(gamma))
        root = np.stack([b, a, 0 * a], axis=-1)
    return (a, b, c, alpha, beta, gamma), root


def _assert_all_roots(vertex):
    params, root = _camera_on(vertex)
    assert p3p.residuals(root[:, None], *params).max() <= 1e-14  # the construction: P on the vertex
    roots = p3p.complex_roots(*params)
    assert roots.shape == (60, 8, 3)
    assert p3p.residuals(roots, *params).max() <= 1e-10
    # the vertex root and its negative are among them
    for sign in (1, -1):
        err = np.abs(roots - sign * root[:, None]).max(axis=-1).min(axis=-1)
        assert err.max() <= 1e-12 * np.abs(root).max()


@pytest.mark.parametrize("vertex", ["B", "C"])
def test_complex_roots_include_the_camera_on_a_vertex(vertex):
    _assert_all_roots(vertex)


@pytest.mark.xfail(
    strict=True,
    reason="P = A makes x_1 = 0: the even eigenvector (1, x2x3, 0, 0) determines x2x3 only and the eigen "
    "route divides by x_1 (x2 = x1x2/x1 = 0/0); fix: read (x3, x2, x1) from the odd block "
    "(M_{f0}ᵀ)[ODD, EVEN] w / f0(ζ) with f0 = FORM there",
)
def test_complex_roots_include_the_camera_on_A():
    _assert_all_roots("A")
