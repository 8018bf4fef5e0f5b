"""symnum.vision: computer vision from Bondyfalat 2000 — P3P, the camera model, epipolar geometry and Kruppa
self-calibration (Part I ch. 2), Grassmann–Cayley calibration from photographs and a map (Part II ch. 2–5),
the parallelepiped and constrained 3-D models (Part III ch. 4).

Submodules:

- :mod:`.p3p`: all real solutions of system (2.1), poses, the régionnement;
- :mod:`.camera`: intrinsics A, K = AAᵀ, projections, the calibration target;
- :mod:`.epipolar`: fundamental matrix by "Svd", "Bezout", "Optim"; epipoles;
- :mod:`.kruppa`: the Kruppa quadrics, three-view solving, coefficient balancing, calibration by
  multi-start least squares over positive-definite K;
- :mod:`.trials`: randomised trials of the Table 2.2 / 2.4 experiments and of self-calibration on a
  perspective set-up (``standard_views``), for :func:`symnum.experiments.sweep`;
- :mod:`.gc_constraints`: the Grassmann–Cayley calibration equations of Part II ch. 2–4, compiled to
  batched kernels;
- :mod:`.gc_calibrate`: calibration from photographs, a map and the scene's geometry (SVD steps, then
  Levenberg–Marquardt); the synthetic two-face target of ch. 5;
- :mod:`.scene_files`: the point, map and ``Geom.data`` files of Table 5.1 (reader, strict mode, writer);
- :mod:`.parallelepiped`: Prop. 55 and Algorithm 7 (f, u_0, v_0 from the image of a rectangular
  parallelepiped; residuals r₁, r₂, r₃ of Table 4.1);
- :mod:`.scene_model`: the MAPLE-like scene description (our own parser);
- :mod:`.constrained`: constrained models driven by Algorithm 5's triangular set and their bundle
  adjustment (§4.2, the Place des Arcades).

Examples
--------
>>> import numpy as np
>>> from symnum import vision
>>> x, mask = vision.p3p.distances(150, 140, 170, *np.radians([40, 39, 45]))
>>> int(mask.sum())
4
"""

from . import (
    camera,
    constrained,
    epipolar,
    gc_calibrate,
    gc_constraints,
    kruppa,
    p3p,
    parallelepiped,
    scene_files,
    scene_model,
    trials,
)
from .camera import Intrinsics, intrinsic_matrix, intrinsics_from_K
from .constrained import Parametrisation, draw_model
from .gc_calibrate import mire_scene
from .p3p import distances, poses
from .parallelepiped import BoxCalibration, calibrate_box
from .scene_files import (
    SceneFileError,
    read_geometry,
    read_map,
    read_points,
    read_scene,
    write_geometry,
    write_points,
)
from .scene_model import SceneModelError, parse_model, read_model

__all__ = [
    "BoxCalibration",
    "Intrinsics",
    "Parametrisation",
    "SceneFileError",
    "SceneModelError",
    "calibrate_box",
    "camera",
    "constrained",
    "distances",
    "draw_model",
    "epipolar",
    "gc_calibrate",
    "gc_constraints",
    "intrinsic_matrix",
    "intrinsics_from_K",
    "kruppa",
    "mire_scene",
    "p3p",
    "parallelepiped",
    "parse_model",
    "poses",
    "read_geometry",
    "read_map",
    "read_model",
    "read_points",
    "read_scene",
    "scene_files",
    "scene_model",
    "trials",
    "write_geometry",
    "write_points",
]
