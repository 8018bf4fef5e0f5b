"""Decomposition (Richard 2011 Alg. 1–4): exactness on random and adversarial rotations, input errors."""

import numpy as np
import pytest

from symnum.algebra import Algebra
from symnum.rotations import (
    NotARotationError,
    adversarial_rotations,
    contraction_angles,
    decompose,
    plane_rotation,
    random_rotations,
    rotations_from_angles,
)

# The issue asks for 10^4 rotations per n; the default suite runs 200 per n and kind, --runslow the 10^4.
QUICK, FULL = 200, 10_000
DIMENSIONS = range(3, 16)
# With beta = 0 the GA method refines Alg. 2 (decompose(refine=...)): near-equal singular pairs are merged
# and each plane is built from a Ritz vector of the symmetric part, so angles 1e-12 apart (and within 1e-12
# of π) reconstruct to rounding like the Schur method. Without the refinement the literal Alg. 2 has the
# O(δ) bias of spec §5 (test_literal_alg2_bias_on_near_equal_angles).


def _check(d, bound, kind):
    assert d.error.max() <= bound, (kind, d.method, d.error.max())
    assert d.commutator_error().max() <= 1e-12, (kind, d.method)


def _run(n, count, seed):
    rng = np.random.default_rng(seed)
    cases = {"haar": random_rotations(n, count, rng), **adversarial_rotations(n, count, rng)}
    for kind, r in cases.items():
        _check(decompose(r, "schur"), 1e-12, kind)
        _check(decompose(r, "ga", beta=0), 1e-12, kind)


@pytest.mark.parametrize("n", DIMENSIONS)
def test_exact_rotations_reconstruct(n):
    _run(n, QUICK, n)


@pytest.mark.slow
@pytest.mark.parametrize("n", DIMENSIONS)
def test_exact_rotations_reconstruct_full(n):
    _run(n, FULL, 100 + n)


def test_literal_alg2_bias_on_near_equal_angles():
    """Spec §5 [R]: grouped angles δ apart leave x̄ ∧ ȳ invariant only to O(δ); the refinement removes it."""
    rng = np.random.default_rng(11)
    basis = random_rotations(6, 50, rng)
    delta = 1e-6
    angles = np.array([1.0, 1.0 + delta, 1.0 - delta])
    r = np.stack([rotations_from_angles(angles, q) for q in basis])
    literal = decompose(r, "ga", beta=1e-3, refine=False)  # groups the three angles (β in degrees)
    refined = decompose(r, "ga", beta=1e-3, refine=True)
    assert 1e-3 * delta < literal.error.max() < 10 * delta
    assert refined.error.max() < 1e-12
    assert np.allclose(np.sort(np.abs(refined.angles), -1), np.sort(angles), atol=1e-12)


def test_scipy_engine_and_thesis_rule_agree_on_exact_rotations():
    r = random_rotations(6, 50, np.random.default_rng(0))
    a = decompose(r, "schur", engine="scipy")
    assert a.error.max() < 1e-12
    assert np.allclose(np.abs(a.degrees), np.abs(decompose(r, "schur").degrees), atol=1e-9)


def test_shapes_and_batch_axes():
    r = random_rotations(5, 6, np.random.default_rng(1)).reshape(2, 3, 5, 5)
    d = decompose(r, "ga", beta=0)
    assert d.angles.shape == (2, 3, 2) and d.planes.shape == (2, 3, 2, 2, 5)
    assert d.reconstruct().shape == (2, 3, 5, 5) and d.error.shape == (2, 3)
    blades = d.blades()
    assert blades.algebra is Algebra(5) and np.shape(blades.coefficients(2)) == (2, 3, 2, 10)


def test_rotor_of_the_decomposition_gives_the_matrix():
    from symnum.algebra import rotor_to_matrix

    r = random_rotations(4, 3, np.random.default_rng(2))
    d = decompose(r, "schur")
    assert np.allclose(rotor_to_matrix(d.rotor()), r, atol=1e-12)


def test_contraction_identities_match_the_algebra():
    """x ⌋ P, (x ⌋ P) ⌋ P = −x∥ and x∥ ∧ y∥ = λ P, as used by Alg. 3, checked against symnum.algebra."""
    rng = np.random.default_rng(3)
    alg = Algebra(4)
    q, _ = np.linalg.qr(rng.normal(size=(4, 4)))
    u, v = q[:, 0], q[:, 1]
    p = alg.vector(u.tolist()) ^ alg.vector(v.tolist())
    x, y = rng.normal(size=4), rng.normal(size=4)
    xv = alg.vector(x.tolist())
    assert np.allclose((xv.left_contraction(p)).coefficients(1), (x @ u) * v - (x @ v) * u)
    x_par = (x @ u) * u + (x @ v) * v
    assert np.allclose((xv.left_contraction(p)).left_contraction(p).coefficients(1), -x_par)
    y_par = (y @ u) * u + (y @ v) * v
    lam = ((alg.vector(x_par.tolist()) ^ alg.vector(y_par.tolist())) * p.inverse()).grade(0)
    ours = (x @ u) * (y @ v) - (x @ v) * (y @ u)
    assert np.isclose(float(lam[0]), ours)
    m = plane_rotation(u, v, 0.7)
    assert np.isclose(contraction_angles(np.array([[u]]), np.array([[v]]), m[None])[0, 0], 0.7)


def test_noisy_rotation_is_accepted_and_its_distance_reported():
    rng = np.random.default_rng(4)
    r = random_rotations(5, 1, rng)[0]
    noisy = r + 1e-3 * rng.normal(size=(5, 5))
    for method in ("ga", "schur"):
        d = decompose(noisy, method, precision=3)
        assert 1e-4 < float(d.distance) < 1e-2
        assert float(d.error) < 0.02


REFLECTION_4D = np.diag([1.0, 1.0, 1.0, -1.0]) @ random_rotations(4, 1, np.random.default_rng(9))[0]


@pytest.mark.parametrize("method", ["ga", "schur"])
@pytest.mark.parametrize(
    ("matrix", "message"),
    [
        (np.ones((3, 4)), "square"),
        (np.ones(3), "square"),
        (np.full((3, 3), np.nan), "NaN"),
        (np.array([[1.0, 0, 0], [0, np.inf, 0], [0, 0, 1]]), "NaN or infinite"),
        (2 * np.eye(3), "not orthogonal"),
        (np.diag([1.0, 1.0, -1.0]), "det <= 0"),
        (REFLECTION_4D, "det <= 0"),
        (REFLECTION_4D + 1e-3, "det <= 0"),  # a noisy reflection
        (np.zeros((4, 4)), "not orthogonal|det <= 0"),
        (np.eye(16), "outside 2..15"),
    ],
)
def test_bad_input_gets_a_clear_error(matrix, message, method):
    with pytest.raises(NotARotationError, match=message):
        decompose(matrix, method)


def test_bad_matrix_is_named_by_its_batch_index():
    r = random_rotations(5, 6, np.random.default_rng(10)).reshape(2, 3, 5, 5)
    r[1, 2] = np.diag([1.0, 1.0, 1.0, 1.0, -1.0]) @ r[1, 2]
    for method in ("ga", "schur"):
        with pytest.raises(NotARotationError, match=r"matrix \(1, 2\) has det <= 0"):
            decompose(r, method)
    r[1, 2] = 1.5 * r[0, 0]
    with pytest.raises(NotARotationError, match=r"matrix \(1, 2\) is not orthogonal"):
        decompose(r, "schur")


def test_bad_options():
    with pytest.raises(ValueError, match="method"):
        decompose(np.eye(3), "svd")
    with pytest.raises(ValueError, match="engine"):
        decompose(np.eye(3), "schur", engine="lapack")
    with pytest.raises(ValueError, match="angle_rule"):
        decompose(np.eye(3), "schur", angle_rule="acos")


def test_identity_and_pi_rotations():
    for n in (2, 3, 4, 7):
        d = decompose(np.eye(n), "ga")
        assert np.all(d.count == 0) and d.error < 1e-15
    r = np.diag([-1.0, -1.0, -1.0, -1.0, 1.0])
    for method in ("ga", "schur"):
        d = decompose(r, method)
        assert np.allclose(np.abs(d.degrees), 180) and d.error < 1e-13


def test_schur_planes_sorted_by_decreasing_angle():
    """The batched engine skips the sort for rows eigh already ordered; the rest must still be sorted."""
    rng = np.random.default_rng(5)
    for n in (4, 7, 12):
        cases = {"haar": random_rotations(n, 100, rng), **adversarial_rotations(n, 100, rng)}
        for r in cases.values():
            for engine in ("batched", "scipy"):
                d = decompose(r, "schur", engine=engine)
                mag = np.abs(d.angles)
                assert np.all(mag[:, :-1] >= mag[:, 1:])
                raw = decompose(r, "schur", engine=engine, sort=False)
                assert np.allclose(np.sort(np.abs(raw.angles), -1)[:, ::-1], mag, atol=0, rtol=0)
                assert d.error.max() <= 1e-12


def test_schur_chunks_give_the_same_result(monkeypatch):
    import sys

    module = sys.modules["symnum.rotations.decompose"]
    rng = np.random.default_rng(12)
    r = np.concatenate([random_rotations(6, 300, rng), *adversarial_rotations(6, 30, rng).values()])
    whole = decompose(r, "schur")
    monkeypatch.setattr(module, "SCHUR_CHUNK", 64)
    parts = decompose(r, "schur")
    assert np.array_equal(whole.angles, parts.angles) and np.array_equal(whole.planes, parts.planes)
    assert np.array_equal(whole.count, parts.count) and whole.fallbacks == parts.fallbacks
