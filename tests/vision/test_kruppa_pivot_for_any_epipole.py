"""The pivot of the Kruppa quadrics for any position of the epipole (Bondyfalat 2000, eqs. (2.13)–(2.14),
spec §6.1).

M = F K Fᵀ − k [e']×ᵀ K [e']× satisfies M e' = 0 for every K and k: J v = 0 on v = (M11, M22, M33, M12,
M13, M23), three relations. The three coefficients kept are those outside J's 3×3 minor of largest
|det|, so that they are a coordinate system of the solutions of J v = 0 and the two 2×2 minors in (a_s,
b_s) are independent quadrics. With the epipole far out in the image (the synthetic views of
tests/vision/test_kruppa.py) the choice is always the same minor; with the epipole near the image origin
(a camera translating towards the image corner) every minor of J competes and a wrong choice either
loses the best-conditioned one or, where the minor chosen is singular, makes the two quadrics dependent.
J is built here from its definition (the derivative of M e' in v), not from the formula of the module.
"""

import itertools

import numpy as np
import pytest

from symnum.vision import camera, epipolar, kruppa


def _pair_with_epipole(x, y, rng):
    """Two cameras with the thesis's intrinsics whose epipole in the second image is the pixel (x, y):
    P1 = A [I | 0], P2 = A [R | t] with A t ∝ (x, y, 1) (e' = P2 C1 = A t), R a small random rotation."""
    A = camera.intrinsic_matrix(*camera.THESIS_INTRINSICS)
    t = np.linalg.solve(A, [x, y, 1.0]) * rng.uniform(50, 150)
    w = rng.uniform(-0.2, 0.2, 3)  # rotation vector
    W = epipolar.skew(w)
    angle = np.linalg.norm(w)
    R = np.eye(3) + np.sin(angle) / angle * W + (1 - np.cos(angle)) / angle**2 * W @ W
    P1 = camera.projection_matrix(A, np.eye(3), np.zeros(3))
    P2 = camera.projection_matrix(A, R, t)
    K = A @ A.T
    return epipolar.fundamental_from_projections(P1, P2), K / K[2, 2]


def _J(e):
    """The matrix of v ↦ M(v) e' (M symmetric with entries v in kruppa.PAIRS order)."""
    J = np.zeros((3, 6))
    for m, (i, j) in enumerate(kruppa.PAIRS):
        E = np.zeros((3, 3))
        E[i, j] = E[j, i] = 1.0
        J[:, m] = E @ e
    return J


# epipoles from 0.3 pixel to 300 pixels from the image origin, ten of each scale
EPIPOLES = [
    (scale, tuple(scale * np.random.default_rng([17, k, int(10 * scale)]).uniform(-1, 1, 2)))
    for scale in (0.3, 1.0, 3.0, 30.0, 300.0)
    for k in range(10)
]


@pytest.mark.parametrize("scale", sorted({s for s, _ in EPIPOLES}))
def test_kept_coefficients_complement_a_largest_minor_of_J_for_epipoles_anywhere(scale):
    for k, (_, (x, y)) in enumerate(e for e in EPIPOLES if e[0] == scale):
        F, K = _pair_with_epipole(x, y, np.random.default_rng(k))
        _, e2 = epipolar.epipoles(epipolar.normalize_f(F))
        assert np.allclose(e2, [x, y, 1.0], rtol=1e-6, atol=1e-6)  # the scene is the one intended
        J = _J(e2)
        minors = {c: abs(np.linalg.det(J[:, c])) for c in itertools.combinations(range(6), 3)}
        Q, kept = kruppa.pair_quadrics(F)
        eliminated = tuple(s for s in range(6) if s not in kept)
        # a largest minor (ties between equal minors may go either way)
        assert minors[eliminated] >= max(minors.values()) * (1 - 1e-12)
        # what the pivot is for: two independent quadrics, both vanishing at the true K
        k6 = np.array([K[i, j] for i, j in kruppa.PAIRS])
        values = np.einsum("i,nij,j->n", k6, Q, k6)
        assert np.abs(values).max() <= 1e-10 * np.abs(Q).max() * (k6 @ k6)
        s = np.linalg.svd(Q.reshape(2, -1), compute_uv=False)
        assert s[1] > 1e-6 * s[0]
