"""Multi-camera calibration from photographs, a map and scene geometry (Bondyfalat 2000, Part II ch. 3–5).

The pipeline of spec part2-3 §2.4–2.5, every linear step a homogeneous least-squares problem solved by SVD
(as the thesis's MAPLE code, §5.1.2), on the constraint rows of :mod:`symnum.vision.gc_constraints`:

1. per photograph, P² (the vertical vanishing point) from the images of vertical segments (§3.1);
2. per photograph, the photo↔map fundamental matrix F = [P²]_× f from photo/map matches and Cor. 3 (§3.2),
   then the base matrix B = (P_0¹, P², P_0³, P_0⁴) (Prop. 43);
3. the 9-unknown (for three cameras) linear system of the photo↔photo matches (Prop. 49, §4.1.3);
4. the two global parameters l_1, l_3 from (4.4) and (4.6) (§4.2.2);
5. l_2, l_4 from two points of known height (§4.2.2);

(with one photograph, steps 1, 2, 4, 5 are the one-photograph method of chapter 3), then a
Levenberg–Marquardt refinement (:func:`scipy.optimize.least_squares`, MINPACK, as the thesis's C++
code) of the cameras and of the unknown heights, with the scene geometry built into the parametrisation
(points of a vertical segment share the map position, points of a horizontal segment share a height), which
reports residuals and a covariance-style standard deviation of every camera entry; optionally with one
intrinsic matrix shared by all photographs (``shared_intrinsics=True``).

Image and world coordinates are normalised internally (a similarity of each photograph, and a similarity
of the world that keeps the vertical axis) — the thesis does not say so; it keeps the SVD steps well
conditioned and changes no constraint (all are similarity invariant).

:func:`mire_scene` builds the synthetic two-face 8×8 "mire" of §5.1 (Table 5.1's records, the map, three
cameras, Gaussian pixel noise) on :func:`symnum.vision.camera.calibration_target`.

Examples
--------
>>> from symnum.vision import gc_calibrate
>>> scene = gc_calibrate.mire_scene(sigma=0.0)
>>> result = gc_calibrate.calibrate(scene, refine=False)
>>> float(gc_calibrate.relative_error(result.P, scene.cameras).max()) < 1e-10
True
"""

import numpy as np

from symnum.vision import camera
from symnum.vision import gc_constraints as gc

from .gc_linear import (
    _linear,
    calibrate_linear,
    camera_intrinsics,
    fit_line,
    homogeneous_lstsq,
    normalize_camera,
    relative_error,
)
from .gc_refine import (
    _height_groups,
    _initial_heights,
    refine,
)
from .gc_scene import (
    TABLE_5_2_SIGMAS,
    Calibration,
    Scene,
    mire_scene,
    scene_from_files,
    write_scene,
)

__all__ = [
    "Scene",
    "Calibration",
    "TABLE_5_2_SIGMAS",
    "mire_scene",
    "homogeneous_lstsq",
    "fit_line",
    "calibrate",
    "calibrate_linear",
    "refine",
    "normalize_camera",
    "relative_error",
    "camera_intrinsics",
    "scene_from_files",
    "write_scene",
]


def calibrate(scene, refine=True, shared_intrinsics=False):
    """Calibrate every camera of `scene`: the SVD pipeline, then (``refine=True``) LM refinement.

    Parameters
    ----------
    scene : Scene
    refine : bool
        Run :func:`refine` after the SVD steps.
    shared_intrinsics : bool
        Refine with one intrinsic matrix for all photographs (one physical camera).

    Returns
    -------
    Calibration

    Examples
    --------
    >>> scene = mire_scene(sigma=0.5, rng=0)
    >>> result = calibrate(scene)
    >>> 0.3 < result.residuals["reprojection_rms"] < 0.7
    True
    """
    P_lin, cond, _ = _linear(scene)
    residuals = {"conditioning": cond, "reprojection_rms_linear": _reprojection_rms(scene, P_lin)}
    if not refine:
        residuals["reprojection_rms"] = residuals["reprojection_rms_linear"]
        return Calibration(P_lin, P_lin, None, {}, residuals, False)
    P, std, heights, rms = _refine(scene, P_lin, shared_intrinsics)
    residuals["reprojection_rms"] = rms
    residuals["epipolar_rms"] = _epipolar_rms(scene, P)
    return Calibration(P, P_lin, std, heights, residuals, True)


_refine = refine


def _reprojection_rms(scene, P):
    """RMS reprojection error (pixels) with points at their map position and heights triangulated."""
    group_of = {p: g for p, g in _height_groups(scene).items() if scene.map_position(p) is not None}
    groups = sorted(set(group_of.values()), key=repr)
    ys = dict(zip(groups, _initial_heights(scene, P, group_of, groups), strict=True))
    err = []
    for k in range(scene.n_cameras):
        for p, g in group_of.items():
            if p in scene.images[k]:
                X, Z = scene.map_position(p)
                err.append(camera.project(P[k], [[X, ys[g], Z]])[0] - scene.images[k][p])
    return float(np.sqrt(np.mean(np.square(err))))


def _epipolar_rms(scene, P):
    """RMS distance (pixels) of matched points to their epipolar lines, F_{P,Q} of (4.2)."""
    d = []
    for a in range(scene.n_cameras):
        for b in range(a + 1, scene.n_cameras):
            common = [p for p in scene.images[a] if p in scene.images[b]]
            F = gc.fundamental_pq(P[a], P[b])
            ma = np.array([(*scene.images[a][p], 1.0) for p in common])
            mb = np.array([(*scene.images[b][p], 1.0) for p in common])
            lines = ma @ F.T
            d.append(np.einsum("ni,ni->n", mb, lines) / np.hypot(lines[:, 0], lines[:, 1]))
    return float(np.sqrt(np.mean(np.concatenate(d) ** 2))) if d else float("nan")
