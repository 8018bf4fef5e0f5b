"""Spec §14 checks 2–17 (../shared/spec/richard2011-part1-rotations.md); check 1 is tests/algebra's."""

import numpy as np
import pytest
import scipy.linalg

from symnum.algebra import Algebra, rotor, rotor_to_matrix
from symnum.rotations import (
    Rotation3D,
    decompose,
    elementary,
    isoclinic_angles,
    isoclinic_factors,
    isoclinic_signs,
    lqi,
    matrix_to_quat,
    quat_to_euler_zyx,
    quat_to_matrix,
    random_rotations,
    svd_angles,
)
from symnum.rotations import examples as ex
from symnum.rotations.baselines import aragon, perwass
from symnum.rotations.bisector import angular_length
from symnum.rotations.decompose import bivector_coefficients
from symnum.rotations.experiments import beta_task, ga_schur_task


def aligned_angle(d, i, target):
    """Angle of plane i turned to the orientation of the printed plane ``target``."""
    return np.sign(bivector_coefficients(d.planes)[i] @ np.asarray(target)) * d.degrees[i]


def test_check_2_quaternions():
    q = Rotation3D.from_axis_angle([0, 0, 1], np.pi)
    assert np.allclose(q.apply([1.0, 1.0, 0.0]), [-1, -1, 0])
    for theta in (1.1, 3.0):
        m = Rotation3D.from_axis_angle([1, 2, 3], theta).as_matrix()
        assert np.allclose(quat_to_matrix(matrix_to_quat(m)), m, atol=1e-14)
    passive = elementary("x", 0.3) @ elementary("y", 0.5) @ elementary("z", 0.9)
    assert np.allclose(quat_to_euler_zyx(matrix_to_quat(passive.T)), [0.3, 0.5, 0.9])


def test_check_3_lqi():
    assert lqi([130, 128, 76, 68, 60], 15) == [[130, 128], [76, 68], [60]]
    assert lqi([120, 110, 100, 90], 15) == [[120, 110], [100, 90]]
    assert lqi([90, 90, 45, 45, 45, 36, 30], 0) == [[90, 90], [45, 45, 45], [36], [30]]


def test_check_4_aragon():
    axes, product = aragon(ex.ARAGON)
    assert np.allclose(axes[0], [-0.134, 0, -0.5], atol=5e-4)
    assert np.allclose(axes[1], [0, -0.2929, -0.7071], atol=5e-5)
    assert axes[2] is None and np.allclose(product, ex.ARAGON)
    assert abs(abs(decompose(ex.ARAGON, "schur").degrees[0]) - 53.647) < 5e-4
    assert abs(abs(decompose(np.round(ex.ARAGON, 3), "ga", 15, 3).degrees[0]) - 53.670) < 5e-4


def test_check_5_lemma_1_counterexample():
    c = np.cos(np.pi / 4)
    rot = np.array([[c, c, 0], [-c, c, 0], [0, 0, 1]])
    x = np.array([1, 2, 3]) / np.sqrt(14)
    z = np.array([1, (-1 - 5 * np.sqrt(2)) / 7, 0])
    assert abs(np.linalg.det(np.stack([x, rot @ x, z]))) < 1e-12
    assert abs(np.linalg.det(np.stack([x, rot @ x, rot @ z])) + 0.396) < 5e-4


def test_check_6_example_4_overlapping_planes():
    d = decompose(ex.rotation_6d_overlapping_planes(), "schur")
    assert np.allclose(np.abs(d.degrees[:2]), [94.394, 66.991], atol=5e-4)
    printed = np.array([[0, 0, 0, 0, 0, 0.045, 0.220, -0.401, 0, 0.434, -0.760, 0, 0.155, 0, 0],
                        [0, 0, 0, 0, 0, 0.155, 0.760, 0.433, 0, -0.401, -0.220, 0, 0.045, 0, 0]])  # fmt: skip
    coef = bivector_coefficients(d.planes[:2])
    cos = np.abs(np.sum(coef * printed, -1)) / np.linalg.norm(printed, axis=-1)
    assert (cos >= 0.999).all()


def test_check_7_three_d_example():
    s = np.linalg.svd(ex.Y3 - np.eye(3), compute_uv=False)
    assert np.allclose(s, [1.881, 1.875, 0.003], atol=6e-4) and np.sum(s > 3 * s[0] * 1e-3) == 2
    d = decompose(ex.Y3, "ga", 15, 3)
    plane = [0.989, 0.048, -0.139]
    assert np.allclose(np.abs(bivector_coefficients(d.planes)[0]), np.abs(plane), atol=6e-4)
    assert abs(aligned_angle(d, 0, plane) - 140.269) < 6e-4
    t, _ = scipy.linalg.schur(ex.Y3, output="real")
    assert abs(t[0, 0] + 0.767) < 6e-4
    ds = decompose(ex.Y3, "schur", engine="scipy", angle_rule="thesis")
    assert abs(ds.degrees[0] + 140.085) < 6e-4
    assert bivector_coefficients(ds.planes)[0] @ plane < -0.99  # the opposite orientation


def test_check_8_four_d_general():
    d = decompose(ex.Y4, "ga", 15, 3, sort=False)
    p1 = [-0.433, -0.150, 0.510, 0.486, -0.212, 0.499]
    p2 = [-0.499, -0.212, -0.486, -0.510, -0.150, 0.433]
    assert abs(aligned_angle(d, 0, p1) - 140.077) < 6e-4
    assert abs(aligned_angle(d, 1, p2) - 41.528) < 6e-4
    ds = decompose(ex.Y4, "schur", engine="scipy", angle_rule="thesis", sort=False)
    q1 = [0.501, 0.212, 0.478, 0.518, 0.152, -0.430]
    q2 = [0.429, 0.152, -0.517, -0.478, 0.212, -0.501]
    assert abs(aligned_angle(ds, 0, q1) + 41.062) < 6e-4
    assert abs(aligned_angle(ds, 1, q2) + 139.818) < 6e-4


def test_check_9_strongly_noisy_singular_values():
    s = np.linalg.svd(ex.Y4_P1 - np.eye(4), compute_uv=False)
    assert np.allclose(s, [1.525, 1.443, 0.381, 0.344], atol=6e-4)


def test_check_10_quasi_isoclinic():
    n = 4
    s = np.linalg.svd(ex.Y4_ISO - np.eye(n), compute_uv=False)
    assert [len(c) for c in lqi(svd_angles(s, 2).tolist(), 15)] == [2]
    assert [len(c) for c in lqi(svd_angles(s, 2).tolist(), 2)] == [1, 1]
    d = decompose(ex.Y4_ISO, "ga", 15, 3, sort=False)
    p1, p2 = [-0.004, -0.005, 1, 0, 0, 0], [0, 0, 0, 1, 0.005, -0.004]
    assert np.allclose(bivector_coefficients(d.planes), [p1, p2], atol=6e-4)
    assert abs(aligned_angle(d, 0, p1) - 49.089) < 6e-4 and abs(aligned_angle(d, 1, p2) - 55.174) < 6e-4
    ds = decompose(ex.Y4_ISO, "schur", engine="scipy", angle_rule="thesis", sort=False)
    assert np.allclose(ds.degrees, [49.004, -55.319], atol=6e-4)


def test_check_11_six_d():
    ds = decompose(ex.B6, "schur", engine="scipy", angle_rule="thesis")
    # the third printed angle rests on round(T(5,5), 3) = 0.832; our LAPACK gives 0.831 (see expected.toml)
    assert np.allclose(np.sort(ds.degrees), [-59.801, 32.965, 33.695], atol=0.11)
    assert abs(np.linalg.norm(ex.A6 @ ex.V6 - ds.reconstruct() @ ex.V6) - 0.014) < 6e-4
    dg = decompose(ex.B6, "ga", 15, 3)
    assert np.allclose(np.sort(np.abs(dg.degrees)), [33.434, 33.840, 60.089], atol=0.7)
    e24 = bivector_coefficients(dg.planes)[:, 6]  # coefficient on e24
    i = int(np.argmax(np.abs(e24)))
    assert abs(np.sign(e24[i]) * dg.degrees[i] - 60.1) < 0.1  # −60.1° in P3 ≈ −e24 (errata 17)


def test_check_12_frobenius_pair():
    assert abs(np.linalg.norm(ex.FROB_M - ex.FROB_M2) - 2.807) < 5e-4
    d = decompose(np.stack([ex.FROB_M, ex.FROB_M2]), "schur")
    spectra = np.sort(np.abs(d.degrees), axis=-1)
    assert np.allclose(spectra, [[14.41, 71.06, 106.97], [9.06, 14.45, 22.07]], atol=0.1)


def test_check_13_point_cloud():
    assert np.allclose(
        np.linalg.svd(ex.CLOUD_M - np.eye(4), compute_uv=False), [1.669, 1.669, 0.025, 0.025], atol=6e-4
    )
    s = np.linalg.svd(ex.CLOUD_Y - ex.CLOUD_X, compute_uv=False)
    assert np.allclose(s, [2.459, 1.363, 0.049, 0.018], atol=6e-4)
    t, _ = scipy.linalg.schur(ex.CLOUD_Y[:, :4], output="real")
    assert abs(t[1, 0] + 0.483) < 1e-3 and abs(t[2, 3] - 0.233) < 1e-3
    assert abs(t[2, 1]) < 1e-12 and abs(t[3, 2]) < 1e-12


@pytest.mark.parametrize("p", [1, 2, 3, 4, 5])
def test_check_14_isoclinic(p):
    rng = np.random.default_rng(p)
    theta = rng.uniform(-np.pi, np.pi, size=(20, p))
    big = isoclinic_angles(theta)
    assert np.allclose(big @ isoclinic_signs(p), theta, atol=1e-15)
    r = random_rotations(2 * p + 1, 20, rng)
    factors, err = isoclinic_factors(decompose(r, "schur"))
    assert err.max() < 1e-12
    assert np.linalg.norm(r - _product(factors), axis=(-2, -1)).max() < 1e-12
    for k in range(p):  # every factor is isoclinic: all its |angles| are equal
        a = np.abs(decompose(factors[:, k], "schur").angles)
        assert np.ptp(a[:, :p], axis=-1).max() < 1e-9 or p == 1


def _product(f):
    out = f[:, 0]
    for k in range(1, f.shape[1]):
        out = out @ f[:, k]
    return out


def test_check_15_perwass_even_null_vector():
    alg = Algebra(3)
    r = rotor(alg.vector([1, 2, 2]).dual(), 0.8)
    m = rotor_to_matrix(r)
    assert m.dtype == np.float64
    v = perwass(np.eye(3), m)
    truth = np.array([float(r[b]) for b in ("e", "e12", "e13", "e23")])
    got = np.array([float(v[b]) for b in ("e", "e12", "e13", "e23")])
    assert np.allclose(got * np.sign(got @ truth), truth, atol=1e-12)


def test_check_16_mgs_angular_length():
    beta = 2 * np.sqrt(2) / (10 + np.sqrt(2))
    assert round(angular_length(beta, np.pi / 4, 5, 5 + np.sqrt(2)), 3) == 10.379


def test_check_17_statistical_ga_error_and_trends():
    rng = np.random.default_rng(0)
    cell = ga_schur_task(rng, 2, 3, count=200, vectors=200)
    assert 0.002 <= cell["ga"] <= 0.006
    errors = [ga_schur_task(np.random.default_rng(n), n, 3, count=100, vectors=100)["ga"] for n in (2, 4, 8)]
    assert errors[0] < errors[1] < errors[2]
    betas = [0, 2, 5, 10, 15, 30, 50]
    sweep = beta_task(np.random.default_rng(1), 4, 3, betas, count=300, vectors=100)  # uniform angles
    curve = np.array([sweep[f"beta_{b:g}"] for b in betas])  # the means (the task also reports spreads)
    best = int(np.argmin(curve))
    assert 0 < best < len(betas) - 1 and curve[0] > curve[best] and curve[-1] > curve[best]  # U-shaped
