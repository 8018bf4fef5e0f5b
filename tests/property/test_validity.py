"""One validity convention across symnum's batched numeric results (issue 20): ``mask`` (True = valid),
an error or residual, and a ``reason`` for every masked-out entry. For each batched API, an input it
cannot solve next to one it can: the first must come back with ``mask`` False and its reason, the
second with ``mask`` True, in the same batch.
"""

import numpy as np
import pytest
import sympy as sp

from symnum import polys
from symnum.digital.sweep import run_scale
from symnum.rotations import decompose, haar_rotations, rotations_from_angles
from symnum.vision import camera, p3p, parallelepiped


def test_decompose_reflection_and_wrong_beta_are_masked():
    """A reflection (orthogonal: distance 0) is no rotation, so no decomposition can reproduce it; the
    thesis's β = 15° on angles 33° and 34° in a random basis is wrong by O(1°). Both are masked."""
    q = haar_rotations(6, 1, np.random.default_rng(0))[0]
    good = rotations_from_angles(np.radians([60.0, 34.0, 33.0]), q)
    flip = good @ np.diag([1.0, 1, 1, 1, 1, -1])
    d = decompose(np.stack([good, flip]), max_distance=np.inf)
    assert d.mask.tolist() == [True, False] and d.error[1] >= 2 - 1e-12  # every reflection is 2 away
    assert d.reason[0] == "" and "reconstruction error" in d.reason[1]
    for method in ("ga", "schur"):
        assert not decompose(flip, method, max_distance=np.inf).mask
    thesis = decompose(good, beta=15.0)
    assert not thesis.mask and "beta = 15 deg" in str(thesis.reason)


def test_p3p_poses_collinear_and_nan_are_masked():
    world, y, _, _ = p3p.random_instances(3, 0)
    world[1, 2] = 2 * world[1, 1] - world[1, 0]  # collinear world points
    y[2, 0, 0] = np.nan
    out = p3p.poses(world, y)
    assert out.mask[0].any() and not out.mask[1:].any()
    assert out.reason[1, 0].startswith("collinear") and out.reason[2, 0] == "not finite"
    assert np.all(np.isfinite(out.residual[out.mask])) and np.all(np.isnan(out.residual[~out.mask]))


def test_p3p_distances_parallel_rays_are_masked():
    out = p3p.distances([150, 150], 140, 170, np.radians([40, 0]), np.radians([39, 39]), np.radians([45, 45]))
    assert out.mask[0].sum() == 4 and not out.mask[1].any()
    assert all(why.startswith("ill-posed") for why in out.reason[1])


def test_solve_system_multiple_root_is_masked():
    """Bondyfalat 2000 Example 1: two double roots, found with their multiplicity and not certified."""
    x, y = sp.symbols("x y")
    f = 13 * x**2 + 8 * x * y + 4 * y**2 - 8 * x - 8 * y + 2
    g = x**2 + x * y - x - sp.Rational(1, 6)
    sol = polys.solve_system([f, g], [x, y], rng=0)
    assert not sol.mask.any() and all("multiple root (multiplicity 2)" in why for why in sol.reason)
    sol = polys.solve_system([x**2 + y**2 - 5, x * y - 2], [x, y], rng=0)
    assert sol.mask.all() and all(why == "" for why in sol.reason)


def test_compiled_solver_singular_instance_is_masked():
    """P3P through compile_solver: three parallel rays (p = q = r = 1) put roots at infinity, D is
    singular for that instance."""
    system, gens = polys.systems.p3p()
    template = polys.compile_solver(system, gens, polys.systems.P3P_PARAMS)
    p, q, r = np.cos(np.radians([45, 39, 40]))
    out = template(np.array([[p, q, r, 1.5, 1.4, 1.7], [1.0, 1.0, 1.0, 1.5, 1.4, 1.7]]))
    assert out.mask[0].any() and not out.mask[1].any()
    assert all(why != "" for why in out.reason[1]) and all(out.reason[0][out.mask[0]] == "")


def test_intrinsics_not_positive_definite_is_masked():
    K = np.stack([camera.K_from_vector(camera.THESIS_K), np.eye(3) * [1, -1, 1]])
    cam = camera.intrinsics_from_K(K)
    assert cam.mask.tolist() == [True, False] and cam.reason[1] == "not positive definite"
    assert cam.residual[0] < 1e-12 and np.isnan(cam.residual[1])


def test_box_calibration_vanishing_point_at_infinity_is_masked():
    K = parallelepiped.square_pixel_matrix(*parallelepiped.TRUE_INTRINSICS)
    rng = np.random.default_rng(0)
    good = parallelepiped.project_box(K, *parallelepiped.random_box(rng))
    frontal = parallelepiped.project_box(K, np.eye(3), [0.0, 0, 10], [1.0, 1, 1])
    cal = parallelepiped.calibrate_box(np.stack([good, frontal]))
    assert cal.mask.tolist() == [True, False] and cal.reason[1] == "vanishing point at infinity"
    assert cal.residual[0] < 1e-12 and np.isnan(cal.residual[1])


def test_digital_sweep_radius_0_is_masked():
    out = run_scale("heun", 4, [0, 5])
    assert out["mask"].tolist() == [False, True] and out["reason"][1] == ""
    assert np.all(out["error"] == 0)


def test_ga_redo_of_a_reflection_keeps_orthonormal_planes():
    """Found: on a reflection the GA route's Schur step on a non-invariant block accepted a basis with a
    zero partner vector (its in-basis error assumed an orthonormal basis): the "planes" held a zero vector
    and their product was a reflection (error 0.82 < 2, the distance from any rotation)."""
    q = haar_rotations(6, 1, np.random.default_rng(0))[0]
    flip = rotations_from_angles(np.radians([60.0, 34.0, 33.0]), q) @ np.diag([1.0, 1, 1, 1, 1, -1])
    d = decompose(flip, max_distance=np.inf)
    w = d.planes.reshape(6, 6)
    assert np.abs(w @ w.T - np.eye(6)).max() <= 1e-13
    assert np.linalg.det(d.reconstruct()) > 0 and d.error >= 2 - 1e-12 and not d.mask


def test_clifford_baseline_isoclinic_rotation_is_masked():
    pytest.importorskip("clifford")  # the baseline needs it (symnum[baselines])
    from symnum.rotations.baselines import invariant_split_rotation

    r = np.stack([rotations_from_angles([0.4, 1.3], np.eye(4)), rotations_from_angles([0.7, 0.7], np.eye(4))])
    split = invariant_split_rotation(r)  # the isoclinic one: clifford refuses the left inverse
    assert split.mask.tolist() == [True, False]
    assert split.error[0] < 1e-12


def test_intrinsics_from_vanishing_mask_is_valid():
    from symnum.vision.box_vanishing import intrinsics_from_vanishing

    K = parallelepiped.square_pixel_matrix(*parallelepiped.TRUE_INTRINSICS)
    from scipy.spatial.transform import Rotation

    good = (K @ Rotation.from_rotvec([0.3, 0.5, 0.2]).as_matrix()).T  # row i: K R[:, i], all three finite
    out = intrinsics_from_vanishing(np.stack([good, np.array([[1.0, 0, 0], [0, 1, 1], [1, 1, 1]])]))
    assert out.mask.tolist() == [True, False] and out[3] is out.mask  # the tuple's fourth entry
    assert out.reason[1] == "vanishing point at infinity" and np.isfinite(out.f[0]) and np.isnan(out.f[1])
