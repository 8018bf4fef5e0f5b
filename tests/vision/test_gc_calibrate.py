"""Multi-camera calibration from photographs + map (Bondyfalat 2000, Part II ch. 3–5; spec §11.2 check 19)."""

import numpy as np
import pytest

from symnum.vision import camera
from symnum.vision import gc_calibrate as gcc


@pytest.fixture(scope="module")
def exact():
    scene = gcc.mire_scene(sigma=0.0)
    return scene, gcc.calibrate(scene)


def test_check19_sigma0_recovers_the_three_cameras(exact):
    scene, result = exact
    assert gcc.relative_error(result.P_linear, scene.cameras).max() < 1e-10  # the SVD-only (MAPLE) method
    assert gcc.relative_error(result.P, scene.cameras).max() < 1e-10
    np.testing.assert_allclose(result.P[:, 2, 3], 1.0)
    assert result.residuals["reprojection_rms"] < 1e-9
    assert result.residuals["epipolar_rms"] < 1e-6  # 4×4 minors of pixel matrices: cancellation
    # every SVD step is determined (smallest singular value far below the next one)
    assert max(result.residuals["conditioning"].values()) < 1e-10


def test_sigma0_heights_and_intrinsics(exact):
    scene, result = exact
    for p, y in result.heights.items():
        assert abs(y - scene.points[p][1]) < 1e-8
    ours = np.array(gcc.camera_intrinsics(result.P).as_tuple())
    np.testing.assert_allclose(ours, np.array(camera.THESIS_INTRINSICS)[:, None] * np.ones(3), rtol=1e-9)


def _errors(sigma, seeds):
    lin, ref, rms, z = [], [], [], []
    for seed in seeds:
        scene = gcc.mire_scene(sigma, rng=seed)
        r = gcc.calibrate(scene)
        lin.append(gcc.relative_error(r.P_linear, scene.cameras))
        ref.append(gcc.relative_error(r.P, scene.cameras))
        rms.append(r.residuals["reprojection_rms"])
        truth = gcc.normalize_camera(scene.cameras)
        z.append(((r.P - truth) / r.std_P)[:, :, :3].ravel())  # P[3,4] = 1 is fixed (NaN std)
    return np.median(lin), np.median(ref), np.median(rms), np.concatenate(z)


def test_error_grows_linearly_with_sigma():
    sigmas = [0.05, 0.2, 1.0]
    errs = [_errors(s, range(3)) for s in sigmas]
    slope_refined = np.polyfit(np.log(sigmas), np.log([e[1] for e in errs]), 1)[0]
    slope_linear = np.polyfit(np.log(sigmas), np.log([e[0] for e in errs]), 1)[0]
    assert 0.8 < slope_refined < 1.2, slope_refined
    assert 0.4 < slope_linear < 1.3, slope_linear  # the SVD steps are noisier and saturate
    for e in errs:
        assert e[1] < e[0]  # refinement helps at every level


def test_residuals_and_uncertainty_are_calibrated():
    lin, ref, rms, z = _errors(0.5, range(4))
    # reprojection RMS per coordinate ≈ σ (a few dozen parameters against 768 residuals)
    assert 0.4 < rms < 0.55
    # the covariance-style standard deviations describe the actual errors: |z| has RMS ~ 1
    assert 0.5 < np.sqrt(np.mean(z**2)) < 2.0


def test_bad_scenes_get_clear_errors():
    scene = gcc.mire_scene()
    scene.vertical = {}
    with pytest.raises(ValueError, match="vertical segments"):
        gcc.calibrate(scene)
    scene = gcc.mire_scene()
    scene.heights = {1: 0.0}
    scene.images = {k: {p: v for p, v in img.items() if p != 1} for k, img in scene.images.items()}
    with pytest.raises(ValueError, match="known height"):
        gcc.calibrate(scene)
    scene = gcc.mire_scene()
    scene.images = {}
    with pytest.raises(ValueError, match="no photograph"):
        gcc.calibrate(scene)
    scene = gcc.mire_scene()
    scene.orthogonal_vertical = []
    with pytest.raises(ValueError, match="'o'"):
        gcc.calibrate(scene)


def test_fit_line_and_homogeneous_lstsq():
    pts = np.array([[0.0, 1.0], [1.0, 3.0], [2.0, 5.0]])
    a, b, c = gcc.fit_line(pts)
    np.testing.assert_allclose(a * pts[:, 0] + b * pts[:, 1] + c, 0, atol=1e-12)
    with pytest.raises(ValueError, match="two points"):
        gcc.fit_line([[0.0, 0.0]])
    with pytest.raises(ValueError, match="cannot determine"):
        gcc.homogeneous_lstsq([[1.0, 2.0, 3.0, 4.0]])


def test_shared_intrinsics_refinement_exact_at_sigma0():
    scene = gcc.mire_scene(sigma=0.0)
    result = gcc.calibrate(scene, shared_intrinsics=True)
    assert gcc.relative_error(result.P, scene.cameras).max() < 1e-10
    cam = np.array(gcc.camera_intrinsics(result.P).as_tuple())
    np.testing.assert_allclose(cam, cam[:, :1] * np.ones(3), rtol=1e-12)  # one intrinsic matrix


def test_unreduced_f_system_has_a_four_dimensional_null_space():
    # F = [P²]_× f leaves f + P² gᵀ free: "least squares with ‖f‖ = 1" (§3.2) is not determined as
    # printed; calibrate() solves for f in P²⊥ (6 unknowns) instead, whose null space is 1-dimensional.
    from symnum.vision import gc_constraints as gc

    scene = gcc.mire_scene(sigma=0.0)
    P = scene.cameras[0]
    p2 = P[:, 1] / np.linalg.norm(P[:, 1])
    rows = []
    for X, Y, Z in scene.points.values():
        m_p = P @ [X, Y, Z, 1.0]
        rows.append(
            gc.map_match_rows(p2, m_p / np.linalg.norm(m_p), gc.MAP_CAMERA @ [X / 100, Y, Z / 100, 1.0])
        )
    s = np.linalg.svd(np.array(rows), compute_uv=False)
    assert np.sum(s < 1e-10 * s[0]) == 4
    basis = np.linalg.svd(p2[None, :])[2][1:].T
    reduced = np.einsum("nij,ia->naj", np.array(rows).reshape(-1, 3, 3), basis).reshape(len(rows), 6)
    s6 = np.linalg.svd(reduced, compute_uv=False)
    assert np.sum(s6 < 1e-10 * s6[0]) == 1


def test_orthogonality_records_of_one_face_do_not_determine_l1():
    scene = gcc.mire_scene(sigma=0.1, rng=0)
    scene.orthogonal_vertical = [r for r in scene.orthogonal_vertical if r[0] == 400]  # plane X = 0 only
    with pytest.raises(ValueError, match="not determined"):
        gcc.calibrate(scene)


def test_one_photograph_and_the_map_chapter3():
    scene = gcc.mire_scene(sigma=0.0)
    scene.images = {0: scene.images[0]}
    scene.cameras = scene.cameras[:1]
    result = gcc.calibrate(scene)
    assert gcc.relative_error(result.P_linear, scene.cameras).max() < 1e-10
    assert gcc.relative_error(result.P, scene.cameras).max() < 1e-10


def test_scene_files_round_trip_gives_the_same_calibration(tmp_path):
    """Scene → Table 5.1 files → read back (strict) → Scene: the calibration is the same to the last bit."""
    from symnum.vision import scene_files

    scene = gcc.mire_scene(sigma=0.5, rng=3)
    paths = gcc.write_scene(scene, tmp_path)
    files = scene_files.read_scene(paths["geometry"], paths["photos"], paths["map"], strict=True)
    back = gcc.scene_from_files(files, scene.heights)
    assert back.images == scene.images and back.map_points == scene.map_points
    assert back.orthogonal_vertical == scene.orthogonal_vertical
    direct, via_files = gcc.calibrate(scene, refine=False), gcc.calibrate(back, refine=False)
    np.testing.assert_array_equal(direct.P, via_files.P)
    with pytest.raises(ValueError, match="heights"):
        gcc.scene_from_files(files, {1: 0.0})
