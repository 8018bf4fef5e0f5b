"""symnum.rotations: nD rotations split into planar and isoclinic rotations (Richard 2011 Part I).

- 3D representations (ch. 1 §1.1, App. C, corrected): :class:`Rotation3D` (matrix, quaternion,
  axis–angle, rotation vector, the 12 Euler sequences, rotor), batched, active convention.
- Decomposition (ch. 2): :func:`decompose` with ``method="ga"`` (Alg. 1–3: SVD, LQI by β, planes,
  angles by contraction) or ``method="schur"`` (Alg. 4: real Schur form), on batches of ``n × n``
  (near-)rotations, ``n ≤ 15``; :func:`lqi` (Alg. 1). By default the GA route's β follows the data
  (:func:`noise_beta`); every :class:`Decomposition` carries ``error``, ``mask`` (True = within
  ``tolerance``, what the input's noise and the rounding explain) and ``reason``.
- Isoclinic decomposition (ch. 2 §5, Theorem 9 corrected): :func:`isoclinic_factors`.
- Rotor exponential and logarithm of any bivector (ch. 1 §1.2 Prop. 3, the invariant decomposition), exact,
  mpmath or float: :func:`bivector_split`, :func:`rotor_exp`, :func:`rotor_log`.
- Baselines (ch. 1 §2): :mod:`symnum.rotations.baselines` (``aragon``, ``fontijne``, ``perwass``, ``dorst``,
  ``kabsch``, ``cheng_swing_twist``, ``cheng_longitude_latitude``, ``invariant_split_rotation`` —
  clifford's rotor_split re-implemented).
- The thesis's worked examples as data: :mod:`symnum.rotations.examples`.
- Experiments (ch. 3): :mod:`symnum.rotations.experiments` (noise models, criteria, sweep tasks).
- Generalized perpendicular bisector (ch. 3 §6): :mod:`symnum.rotations.bisector` (membership, generalized
  symmetry, ``SimplifiedBisector`` with its characteristic points, pencils and bands).

Conventions: matrices hold the images of ``e_1..e_n`` as columns; a plane ``(u, v)`` with angle ``θ`` rotates
``u`` towards ``v`` (rotor ``cos(θ/2) − (u∧v) sin(θ/2)``, Richard 2011 §0).

Examples
--------
>>> import numpy as np
>>> from symnum.rotations import decompose, random_rotations
>>> R = random_rotations(5, 100, np.random.default_rng(0))
>>> d = decompose(R, "schur")
>>> d.angles.shape, d.planes.shape, bool(d.error.max() < 1e-12), bool(d.mask.all())
((100, 2), (100, 2, 2, 5), True, True)
"""

from ._validate import NotARotationError, as_rotations
from .decompose import (
    Decomposition,
    contraction_angles,
    decompose,
    lqi,
    noise_beta,
    plane_rotation,
    schur_angle,
    svd_angles,
)
from .generate import adversarial_rotations, haar_rotations, random_rotations, rotations_from_angles
from .isoclinic import (
    isoclinic_angles,
    isoclinic_factors,
    isoclinic_signs,
    plane_rotation_isoclinic_factors,
    property_9,  # noqa: F401 (the deprecated alias of plane_rotation_isoclinic_factors stays importable)
)
from .logexp import bivector_split, rotor_exp, rotor_log
from .three_d import SEQUENCES, Rotation3D, elementary, matrix_to_quat, quat_to_euler_zyx, quat_to_matrix

__all__ = [
    "Decomposition",
    "NotARotationError",
    "Rotation3D",
    "SEQUENCES",
    "adversarial_rotations",
    "as_rotations",
    "bivector_split",
    "contraction_angles",
    "decompose",
    "elementary",
    "haar_rotations",
    "isoclinic_angles",
    "isoclinic_factors",
    "isoclinic_signs",
    "lqi",
    "matrix_to_quat",
    "noise_beta",
    "plane_rotation",
    "plane_rotation_isoclinic_factors",
    "quat_to_euler_zyx",
    "quat_to_matrix",
    "random_rotations",
    "rotations_from_angles",
    "rotor_exp",
    "rotor_log",
    "schur_angle",
    "svd_angles",
]
