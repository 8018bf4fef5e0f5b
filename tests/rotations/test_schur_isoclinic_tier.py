"""Tier (2) of the batched Schur engine (``_schur_batched``): equal or opposite angles (an isoclinic
cluster), with or without planes at π or 0, are decomposed by pairing each eigenvector ``u`` of
``S = (M + Mᵀ)/2`` with ``K u`` (Lemma 1: ``span(u, M u)`` is invariant on such a cluster), deflating the
planes already built, and ``_partner`` taking the nearest eigenvector's partner where ``K u = 0`` (θ = π
or 0). The docstring promises these inputs to tier 2, not to LAPACK: ``fallbacks`` counts the matrices
redone by LAPACK, and it is 0 here. Tiers (0) and (1) cannot do these: the Krylov space of S closes
early on a repeated eigenvalue, and consecutive eigenvectors of a 4-dimensional eigenspace of S need not
span invariant planes. (A mutation sample found the deflation count, the normalisation of u, the tier's
acceptance test and the partner's score unchecked: each sent these matrices to LAPACK, still right.)"""

import numpy as np
import pytest

from symnum.rotations import decompose, haar_rotations, rotations_from_angles

PI = np.pi
CLUSTERS = {
    "4d_isoclinic": [1.0, 1.0],
    "4d_opposite": [1.0, -1.0],
    "6d_isoclinic": [0.7, 0.7, 0.7],
    "6d_pair_and_one": [0.7, 0.7, 2.0],
    "6d_pair_and_pi": [0.7, 0.7, PI],
    "7d_pair_and_pi": [0.7, 0.7, PI],
    "8d_pair_and_two_pi": [0.7, 0.7, PI, PI],
    "8d_pair_pi_and_zero": [0.7, 0.7, PI, 0.0],
    "8d_four_equal": [2.2, 2.2, 2.2, 2.2],
}


def batch(name):
    angles = CLUSTERS[name]
    n = int(name[0])
    q = haar_rotations(n, 20, np.random.default_rng(n))
    return np.stack([rotations_from_angles(np.asarray(angles, float), b) for b in q]), angles


@pytest.mark.parametrize("name", CLUSTERS)
def test_isoclinic_clusters_are_decomposed_without_lapack(name):
    m, angles = batch(name)
    n = m.shape[-1]
    d = decompose(m, "schur")
    assert d.fallbacks == 0
    assert np.all(d.error <= 1e-14 * n) and d.mask.all()
    # the angles themselves, up to the orientation of each plane (π and −π are one rotation)
    expected = np.broadcast_to(np.sort(np.abs(angles))[::-1], d.angles.shape)
    np.testing.assert_allclose(np.sort(np.abs(d.angles), -1)[:, ::-1], expected, atol=1e-12)
    w = d.planes.reshape(len(m), -1, n)  # the planes are completely orthogonal: an orthonormal family
    assert np.abs(w @ np.swapaxes(w, 1, 2) - np.eye(w.shape[1])).max() <= 1e-13
