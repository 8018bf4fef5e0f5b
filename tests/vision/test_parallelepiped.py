"""Prop. 55 and Algorithm 7 (Bondyfalat 2000, Part III ch. 4 §4.1): spec part 2-3 §11.2 check 20."""

from fractions import Fraction

import numpy as np
import pytest
import sympy
from scipy.spatial.transform import Rotation

from symnum.vision import parallelepiped as pp
from symnum.vision.camera import THESIS_INTRINSICS, add_noise, projection_matrix

F, U0, V0 = pp.TRUE_INTRINSICS
K = pp.square_pixel_matrix(F, U0, V0)


def rational_rotation(a, b, c):
    """Cayley transform (I − S)⁻¹(I + S) of a rational skew matrix: an exact rotation."""
    S = sympy.Matrix([[0, -c, b], [c, 0, -a], [-b, a, 0]])
    return (sympy.eye(3) - S).inv() * (sympy.eye(3) + S)


def exact_camera():
    f, u0, v0 = (sympy.Rational(str(v)) for v in pp.TRUE_INTRINSICS)
    return f, u0, v0, sympy.Matrix([[f, 0, u0], [0, f, v0], [0, 0, 1]])


def test_true_camera_is_table_2_3_camera_with_square_pixels():
    # Table 4.1's σ = 0 row is α_u, u_0, v_0 of the Table 2.3 camera, to the 4 printed decimals.
    alpha_u, _, _, u0, v0 = THESIS_INTRINSICS
    assert np.round([alpha_u, u0, v0], 4).tolist() == list(pp.TRUE_INTRINSICS)


@pytest.mark.parametrize("abc", [(1, 2, 3), (sympy.Rational(1, 3), -2, sympy.Rational(5, 7)), (3, 1, -1)])
def test_check20_exact_vanishing_points_give_orthocentre_and_focal(abc):
    # The vanishing point of direction i is P (r_i, 0) = K r_i, in exact rationals.
    f, u0, v0, Kx = exact_camera()
    V = Kx * rational_rotation(*abc)
    ijk = [np.array([V[0, c] / V[2, c], V[1, c] / V[2, c]], dtype=object) for c in range(3)]
    f2, p = pp.focal_from_vanishing(*ijk)
    assert p.tolist() == [u0, v0]
    assert f2 == f**2
    i, j, k = ijk
    # The three pairs give the same f² (p is the orthocentre), and C is on the three spheres (Prop. 55).
    assert -((i - p) * (k - p)).sum() == f2 and -((j - p) * (k - p)).sum() == f2


def test_prop55_in_mpmath_at_50_digits():
    # The same formula on mpmath numbers: the residual is at the working precision.
    import mpmath

    with mpmath.workdps(50):
        f, u0, v0 = (mpmath.mpf(str(v)) for v in pp.TRUE_INTRINSICS)
        R = mpmath.matrix(Rotation.from_rotvec([0.4, -0.7, 1.1]).as_matrix().tolist())
        Kx = mpmath.matrix([[f, 0, u0], [0, f, v0], [0, 0, 1]])
        Q, _ = mpmath.qr(R)  # R is orthogonal only to float precision: orthogonalise at 50 digits
        V = Kx * Q
        ijk = [np.array([V[0, c] / V[2, c], V[1, c] / V[2, c]], dtype=object) for c in range(3)]
        f2, p = pp.focal_from_vanishing(*ijk)
        assert (
            abs(f2 - f**2) < mpmath.mpf(10) ** -40
            and max(abs(p[0] - u0), abs(p[1] - v0)) < mpmath.mpf(10) ** -44
        )


def test_orthocentre_with_fractions():
    i, j, k = (np.array([Fraction(x), Fraction(y)]) for x, y in [(0, 0), (6, 0), (2, 4)])
    p = pp.orthocentre(i, j, k)
    assert p.tolist() == [Fraction(2), Fraction(2)]
    assert ((p - i) * (j - k)).sum() == 0 and ((p - j) * (i - k)).sum() == 0


def test_float_vanishing_points_of_exact_box_are_the_images_of_the_directions():
    R = Rotation.from_rotvec([[0.3, 0.5, 0.2], [-1.0, 0.4, 2.0]]).as_matrix()
    centre = np.array([[0.2, -0.1, 8.0], [0.0, 0.3, 12.0]])
    dims = np.array([[1.0, 2.0, 1.5], [0.7, -1.1, 0.9]])
    v = pp.vanishing_points(pp.project_box(K, R, centre, dims))
    P = projection_matrix(K, np.eye(3), np.zeros(3))
    exact = np.einsum("ij,...jk->...ki", P, np.concatenate([R, np.zeros((2, 1, 3))], axis=-2))
    assert np.abs(np.cross(v, exact / np.linalg.norm(exact, axis=-1, keepdims=True))).max() < 1e-12
    f, u0, v0, valid, reason = pp.intrinsics_from_vanishing(v)
    assert valid.all() and (reason == "").all()
    np.testing.assert_allclose(np.stack([f, u0, v0], -1), [[F, U0, V0]] * 2, rtol=1e-10)


def test_algorithm7_at_sigma_zero_reproduces_the_camera_with_zero_residuals():
    rng = np.random.default_rng(20)
    boxes = [pp.random_box(rng) for _ in range(6)]
    R, centre, dims = (np.stack(parts) for parts in zip(*boxes, strict=True))
    points = pp.project_box(K, R, centre, dims).reshape(2, 3, 8, 2)  # a (2, 3) batch
    cal = pp.calibrate_box(points)
    assert cal.mask.shape == (2, 3) and cal.mask.all() and cal.converged.all()
    for got in (cal.f_linear, cal.f):
        np.testing.assert_allclose(got, F, rtol=1e-9)
    for got, want in ((cal.u0_linear, U0), (cal.v0_linear, V0), (cal.u0, U0), (cal.v0, V0)):
        np.testing.assert_allclose(got, want, rtol=1e-8)
    assert cal.r1.max() < 1e-18 and cal.r2.max() < 1e-18
    assert pp.fixed_camera_residual(points).max() < 1e-18
    # The refined box is the true one up to scale (gauge centre_z = 1) and the vertex symmetries.
    truth = pp.box_vertices(R, centre, dims).reshape(2, 3, 8, 3)
    fitted = pp.box_vertices(cal.R, cal.centre, cal.dims)
    np.testing.assert_allclose(fitted * truth[..., :1, 2:3] / fitted[..., :1, 2:3], truth, atol=1e-7)
    np.testing.assert_allclose(np.linalg.det(cal.R), 1.0)


def test_with_noise_refinement_never_increases_the_residual_and_beats_the_fixed_true_camera():
    rng = np.random.default_rng(7)
    for sigma in (0.01, 0.1, 0.5):
        points = np.stack([add_noise(pp.project_box(K, *pp.random_box(rng)), sigma, rng) for _ in range(8)])
        cal = pp.calibrate_box(points)
        ok = cal.mask
        assert ok.sum() >= 6
        assert (cal.r2[ok] <= cal.r1[ok]).all()
        assert (cal.r2[ok] <= pp.fixed_camera_residual(points[ok]) * (1 + 1e-9)).all()
        assert np.isnan(cal.f[~ok]).all() and (cal.reason[~ok] != "").all()


def test_table41_trends_residuals_are_sigma_squared_chi_square_and_errors_grow():
    # r2 ≈ σ² χ²(16 − 11) and r3 ≈ σ² χ²(16 − 8) in the linear regime: means 5 and 8.
    rows = [pp.box_trial(np.random.default_rng([3, k]), 0.01) for k in range(60)]
    r2 = np.array([r["r2"] for r in rows]) / 0.01**2
    r3 = np.array([r["r3"] for r in rows]) / 0.01**2
    assert abs(r2.mean() - 5) < 1.5 and abs(r3.mean() - 8) < 2
    errors = [
        np.median([pp.box_trial(np.random.default_rng([4, k]), s)["err_f"] for k in range(10)])
        for s in (1e-3, 1e-2, 1e-1)
    ]
    assert errors[0] < errors[1] < errors[2]
    # about linear in σ: a decade of noise is about a decade of error
    assert all(3 < b / a < 30 for a, b in zip(errors, errors[1:], strict=False))


def test_match_vertices_labels_shuffled_points():
    rng = np.random.default_rng(11)
    points = pp.project_box(K, *pp.random_box(rng))
    perm = rng.permutation(8)
    shuffled = points[perm]
    order = pp.match_vertices(shuffled)
    cal = pp.calibrate_box(shuffled, order="match")
    assert (cal.order == order).all() and sorted(order) == list(range(8))
    np.testing.assert_allclose([cal.f, cal.u0, cal.v0], [F, U0, V0], rtol=1e-8)
    assert cal.r1 < 1e-18
    # with noise, the labelling found is the true one up to the box's symmetries: same residual
    noisy = add_noise(points, 0.05, rng)
    matched = pp.calibrate_box(noisy[perm], order="match")
    given = pp.calibrate_box(noisy)
    np.testing.assert_allclose([matched.f, matched.r2], [given.f, given.r2], rtol=1e-6)


def test_direction_parallel_to_the_image_plane_is_reported_not_a_camera():
    # An axis-aligned box: two directions parallel to the image plane, vanishing points at infinity.
    cal = pp.calibrate_box(pp.project_box(K, np.eye(3), [0.1, 0.2, 10.0], [1.0, 2.0, 3.0]))
    assert not cal.mask and cal.reason == "vanishing point at infinity"
    assert np.isnan([cal.f, cal.u0, cal.v0, cal.f_linear, cal.r2]).all()
    assert np.isnan(cal.matrix()).all()


def test_obtuse_and_collinear_vanishing_triangles_give_no_camera():
    obtuse = np.array([[0.0, 0, 1], [100, 0, 1], [10, 5, 1]])
    collinear = np.array([[0.0, 0, 1], [100, 0, 1], [50, 0, 1]])
    f, _, _, valid, reason = pp.intrinsics_from_vanishing(np.stack([obtuse, collinear]))
    assert not valid.any() and np.isnan(f).all()
    assert reason.tolist() == ["non-positive f²", "collinear vanishing points"]
    f2, _ = pp.focal_from_vanishing(*(np.array(v[:2], dtype=object) for v in obtuse.astype(int).tolist()))
    assert f2 <= 0


def test_bad_input_is_refused_with_a_clear_error():
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 8, 2\)"):
        pp.calibrate_box(np.zeros((7, 2)))
    with pytest.raises(ValueError, match="permutation of 0..7"):
        pp.calibrate_box(np.zeros((8, 2)), order=[0, 1, 2, 3, 4, 5, 6, 6])
    with pytest.raises(ValueError, match=r"order must have shape \(\.\.\., 8\)"):
        pp.calibrate_box(np.zeros((8, 2)), order=[0, 1, 2])
    with pytest.raises(ValueError, match="'given', 'match'"):
        pp.calibrate_box(np.zeros((8, 2)), order="sorted")
    points = pp.project_box(K, *pp.random_box(np.random.default_rng(0)))
    points[3, 0] = np.nan
    cal = pp.calibrate_box(points)
    assert not cal.mask and cal.reason == "not finite"


def test_refine_with_fixed_camera_keeps_the_camera():
    rng = np.random.default_rng(5)
    points = add_noise(pp.project_box(K, *pp.random_box(rng)), 0.1, rng)
    R = pp.rotation_from_vanishing(K, pp.vanishing_points(points))
    centre, dims = pp.linear_box(points, K, R)
    fit = pp.refine_box(points, pp.TRUE_INTRINSICS, R, centre, dims, fix_camera=True)
    assert fit.intrinsics.tolist() == list(pp.TRUE_INTRINSICS) and fit.centre[2] == 1.0 and fit.converged
    assert fit.residual <= pp.box_residual(points, K, R, centre, dims)
    assert np.isnan(fit.std).all()
    with pytest.raises(ValueError, match="in front of the camera"):
        pp.refine_box(points, pp.TRUE_INTRINSICS, R, -centre, dims)


def test_reported_standard_error_of_f_matches_the_spread_of_f():
    # Same box, 40 noise draws: the Gauss–Newton standard error predicts the scatter of f.
    rng = np.random.default_rng(9)
    clean = pp.project_box(K, *pp.random_box(rng))
    cal = pp.calibrate_box(np.stack([add_noise(clean, 0.01, rng) for _ in range(40)]))
    assert cal.mask.all()
    z = (cal.f - F) / cal.std[:, 0]
    assert 0.6 < np.sqrt(np.mean(z**2)) < 1.6
