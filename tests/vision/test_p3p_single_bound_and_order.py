"""The plain-float P3P path (``symnum.vision._p3p_single``, issue 18 item 6) against the batched one
(Bondyfalat 2000, §2.1, system (2.1); Lambda Twist): the violation bound it returns as the residual is the
batch's to the last bits (not only to 1e-12 absolute), a rounding bound equal to the tolerance is still
verifiable (the UNVERIFIABLE test is strict), and its Lambda Twist gives the batch's candidates in the
batch's slot order where the adjugate's diagonal entries tie exactly."""

import numpy as np
import pytest

from symnum.vision import _p3p_lambda_twist, _p3p_single, p3p

EPS = np.finfo(float).eps


def _stretched(n, seed):
    """Generic instances, and the same scenes stretched along X (the edge X_1 − X_2 along x then dominates
    the size of the scene in the rounding bound), bearings recomputed from the true pose."""
    rng = np.random.default_rng(seed)
    world, y, R, t = p3p.random_instances(n, rng)
    far = world * np.array([30.0, 1.0, 1.0])
    cam = np.einsum("nij,nkj->nki", R, far) + t[:, None, :]
    return np.concatenate([world, far]), np.concatenate(
        [y, cam / np.linalg.norm(cam, axis=-1, keepdims=True)]
    )


@pytest.mark.parametrize("seed", [5, 6])
def test_the_single_bound_is_the_batched_bound(seed):
    """The residual of a fast pose is its violation bound max(2√3·reprojection, 5·orthogonality) + the
    rounding of R X_i + t (_p3p_poses._pose_and_bound, _rounding_bound); the single path computes it
    operation for operation as the batch, so the two agree to 1e-12 relative (they are equal here)."""
    world, y = _stretched(150, seed)
    batch = p3p.poses(world, y)
    compared = 0
    for k in range(len(world)):
        single = p3p.poses(world[k], y[k])
        assert np.array_equal(single.mask, batch.mask[k]), k
        mask = single.mask
        ours, theirs = single.residual[mask], batch.residual[k][mask]
        assert (ours >= 0).all() and (theirs >= 0).all(), k  # a bound of a violation is never negative
        assert np.all(np.abs(ours - theirs) <= 1e-12 * np.abs(theirs)), k
        compared += int(mask.sum())
    assert compared >= 300


# Integer points at integer distances from the origin, seen from the origin with R = I: λ_i y_i is X_i to
# the last bit, R = I and t = 0 exactly, so the bound is the rounding term alone, 20ε·size/min λ_i with
# size = |X_1|_∞ + max(|X_1 − X_2|_∞, |X_1 − X_3|_∞) (found by a search over such triples).
EXACT = [
    [[-4.0, -4.0, 7.0], [4.0, 8.0, 1.0], [4.0, -8.0, 1.0]],
    [[-4.0, 0.0, 3.0], [-4.0, 8.0, 1.0], [8.0, 0.0, 6.0]],
]


@pytest.mark.parametrize("points", EXACT)
def test_a_rounding_bound_equal_to_tol_is_verifiable(points):
    world = np.array(points)
    y = world / np.linalg.norm(world, axis=1, keepdims=True)
    size = np.abs(world[0]).max() + np.abs(world[0] - world[1:]).max()
    rounding = size * (20 * EPS / np.linalg.norm(world, axis=1).min())
    out = p3p.poses(world, y)
    Rs, ts, mask = out
    assert mask.tolist() == [True, False, False, False]
    assert np.array_equal(Rs[0], np.eye(3)) and np.array_equal(ts[0], np.zeros(3))
    assert abs(out.residual[0] - rounding) <= 1e-15 * rounding
    # at tol = that bound the pose is accepted and the instance verifiable; just below it float64 cannot
    # check the pose to tol: UNVERIFIABLE (the batch's full polish still finds it). Single = batch.
    for tol, code in ((out.residual[0], p3p.NO_MORE), (out.residual[0] * (1 - 1e-6), p3p.UNVERIFIABLE)):
        single, batch = p3p.poses(world, y, tol=tol), p3p.poses(world[None], y[None], tol=tol)
        assert int(single.code) == int(batch.code[0]) == code, tol
        assert np.array_equal(single.mask, batch.mask[0]) and single.mask[0], tol


# a2, b2, c2, p, q, r of the points (0, 0, 8), (3, −6, 6), (−2, 1, 2) seen from the origin (p = q, r = 0):
# in the second eigenvector's adjugate the diagonal entries |c11| = |c22| tie exactly, and the blend
# keeps column 1 (numpy's ``d2 > max(d0, d1)``); column 2 is the same line with the other sign, which
# would swap the two lines, hence the candidates' slots.
TIE = (90.0, 41.0, 49.0, 2 / 3, 2 / 3, 0.0)


def test_lambda_twist_candidates_in_the_batched_order_on_an_exact_tie():
    single = np.array(_p3p_single._lambda_twist(*TIE))  # (4 slots, 3)
    batch = np.array(_p3p_lambda_twist._lambda_twist(*(np.array([v]) for v in TIE)))[..., 0].T
    assert np.array_equal(np.isnan(single), np.isnan(batch))
    assert np.abs(np.nan_to_num(single - batch)).max() <= 1e-12 * np.abs(np.nan_to_num(batch)).max()
    # the instance's roots of (2.1): (8, 9, 3), and (0, 7, √41) with the optical centre at A
    assert np.abs(single[2] - [8, 9, 3]).max() <= 1e-12
    assert np.abs(single[1] - [0, 7, np.sqrt(41)]).max() <= 1e-12


TIE_WORLD = np.array([[0.0, 0.0, 8.0], [3.0, -6.0, 6.0], [-2.0, 1.0, 2.0]])


def test_single_equals_batched_on_the_tie_instance():
    y = TIE_WORLD / np.linalg.norm(TIE_WORLD, axis=1, keepdims=True)
    single, batch = p3p.poses(TIE_WORLD, y), p3p.poses(TIE_WORLD[None], y[None])
    assert np.array_equal(single.mask, batch.mask[0]) and int(single.code) == int(batch.code[0])
    for ours, theirs in (
        (single.R, batch.R[0]),
        (single.t, batch.t[0]),
        (single.residual, batch.residual[0]),
    ):
        assert np.array_equal(np.isnan(ours), np.isnan(theirs))
        assert np.abs(np.nan_to_num(ours - theirs)).max() <= 1e-12 * (1 + np.abs(np.nan_to_num(theirs)).max())
    # the true pose (R = I, t = 0) is among them
    Rs, ts, mask = single
    assert (mask & (np.abs(Rs - np.eye(3)).max(axis=(1, 2)) < 1e-12) & (np.abs(ts).max(axis=1) < 1e-12)).any()


@pytest.mark.parametrize("batched", [False, True])
def test_a_pose_through_a_world_point_is_not_valid(batched):
    """The root (0, 7, √41) of (2.1) (optical centre at A) comes out of Lambda Twist with λ1 = 1.2e-15 > 0;
    the Newton step takes λ1 to ≤ 0 and the rounding bound 20ε·size / min λ with it (it was accepted with
    residual −207.8, A not in front: s25 V3). Only real positive roots are camera positions (Remark 9):
    of the roots (±(4, 9, −3), ±(0, 7, √41), ±(8, 9, 3), ±(0, 7, −√41)) only (8, 9, 3), the pose R = I,
    t = 0, is one."""
    y = TIE_WORLD / np.linalg.norm(TIE_WORLD, axis=1, keepdims=True)
    out = p3p.poses(TIE_WORLD[None], y[None]) if batched else p3p.poses(TIE_WORLD, y)
    Rs, ts, mask = (v[0] for v in out) if batched else out
    residual = out.residual[0] if batched else out.residual
    assert (residual[mask] >= 0).all()  # a bound of a violation is never negative
    assert p3p.pose_residuals(Rs[mask], ts[mask], TIE_WORLD, y).max() <= 1e-9
    assert mask.sum() == 1
    assert np.abs(Rs[mask][0] - np.eye(3)).max() <= 1e-12 and np.abs(ts[mask][0]).max() <= 1e-12


# More integer scenes seen from the origin (R = I, t = 0) where a candidate of Lambda Twist passes through a
# world point and was accepted with a negative residual (12 of 50 000 random integer scenes in [−8, 8]³,
# these four among them; the fix changes nothing else on those 50 000)
THROUGH_A_POINT = [
    [[-5.0, 2.0, 7.0], [-1.0, 3.0, 2.0], [-4.0, 2.0, 6.0]],
    [[-3.0, 7.0, 6.0], [2.0, 5.0, 1.0], [-7.0, 2.0, 4.0]],
    [[-2.0, -1.0, 3.0], [0.0, 0.0, 6.0], [4.0, -6.0, 3.0]],
    [[2.0, -2.0, 5.0], [-2.0, 2.0, 4.0], [2.0, -8.0, 8.0]],
]


@pytest.mark.parametrize("batched", [False, True])
@pytest.mark.parametrize("points", THROUGH_A_POINT)
def test_no_pose_through_a_world_point_on_integer_scenes(points, batched):
    world = np.array(points)
    y = world / np.linalg.norm(world, axis=1, keepdims=True)
    out = p3p.poses(world[None], y[None]) if batched else p3p.poses(world, y)
    Rs, ts, mask = (v[0] for v in out) if batched else out
    residual = out.residual[0] if batched else out.residual
    assert (residual[mask] >= 0).all()
    assert p3p.pose_residuals(Rs[mask], ts[mask], world, y).max() <= 1e-9
    # the true pose is still found
    assert ((np.abs(Rs - np.eye(3)).max(axis=(1, 2)) < 1e-12) & (np.abs(ts).max(axis=1) < 1e-12) & mask).any()
