"""Richard 2011 Part I, every worked example (spec §8): Aragón, Lemma 1, Example 4, the 3D, 4D, 4D
quasi-isoclinic and 6D decompositions by Algorithms 3 and 4, the Frobenius pair, the point cloud.

Planes are compared up to orientation: each computed plane is turned to the printed orientation
(``(P, θ) ~ (−P, −θ)``) before its coefficients and angle are compared. Every number comes from symnum's
own functions (``decompose``, ``svd_angles``, ``Rotation3D``, ``plane_rotation``, the rotor algebra), never
from a copy of a formula here; the two 3D rotations by an angle other than π that the thesis prints (the
rotor example of ch. 1 §1.2.3 and Aragón's composition, ch. 1 §2.1) fix the direction of rotation.
"""

import numpy as np

from symnum.algebra import Algebra
from symnum.reproduce import Repetitions, item
from symnum.rotations import Rotation3D, decompose, lqi, plane_rotation, svd_angles
from symnum.rotations import examples as ex
from symnum.rotations.baselines import aragon
from symnum.rotations.bisector import angular_length
from symnum.rotations.decompose import bivector_coefficients

PRINTED_PLANES = {
    "3d_ga": [[0.989, 0.048, -0.139]],
    "4d_ga": [[-0.433, -0.150, 0.510, 0.486, -0.212, 0.499], [-0.499, -0.212, -0.486, -0.510, -0.150, 0.433]],
    "4d_schur": [[0.501, 0.212, 0.478, 0.518, 0.152, -0.430], [0.429, 0.152, -0.517, -0.478, 0.212, -0.501]],
    "iso_ga": [[-0.004, -0.005, 1.000, 0, 0, 0], [0, 0, 0, 1.000, 0.005, -0.004]],
    "iso_schur": [
        [0.057, -0.006, 0.996, 0.003, -0.006, -0.055],
        [0.055, -0.006, -0.003, -0.997, -0.006, -0.057],
    ],
}


def aligned(d, printed):
    """Our planes (bivector coefficients) and angles in degrees, matched to the printed planes by |cos| and
    turned to their orientation."""
    coef = bivector_coefficients(d.planes)
    angles = d.degrees
    out_p, out_a = [], []
    for target in np.asarray(printed, float):
        t = target / np.linalg.norm(target)
        cos = coef @ t
        i = int(np.argmax(np.abs(cos)))
        sign = np.sign(cos[i])
        out_p.append(sign * coef[i])
        out_a.append(sign * angles[i])
    return np.array(out_p), np.array(out_a)


def _ga(y, beta=15.0, p=3):
    return decompose(y, "ga", beta, p, sort=False)


def _schur(y):
    return decompose(y, "schur", engine="scipy", angle_rule="thesis", sort=False)


def _lqi_lengths(y, beta, p=3):
    n = y.shape[0]
    s = np.linalg.svd(y - np.eye(n), compute_uv=False)
    tol = n * s[0] * 10.0**-p
    r = int(np.sum(s > tol)) // 2
    return [len(c) for c in lqi(svd_angles(s, r).tolist(), beta)]


def aragon_checks():
    axes, _ = aragon(ex.ARAGON)
    rounded = np.round(ex.ARAGON, 3)
    d = _ga(rounded, beta=15.0, p=3)
    exact = decompose(ex.ARAGON, "schur")
    return {
        "aragon_a1": axes[0],
        "aragon_a2": axes[1],
        "aragon_step3_identity": axes[2] is None,
        "aragon_angle_exact": float(np.abs(exact.degrees[0])),
        "aragon_angle_3_decimals": float(np.abs(d.degrees[0])),
    }


def lemma_1_checks():
    c, s = np.cos(np.pi / 4), np.sin(np.pi / 4)
    rot = np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])  # passive block, as in the thesis's proof
    x = np.array([1, 2, 3]) / np.sqrt(14)
    x2 = rot @ x
    z = np.array([1, (-1 - 5 * np.sqrt(2)) / 7, 0])
    z2 = rot @ z
    return {
        "lemma1_det_z": float(np.linalg.det(np.stack([x, x2, z]))),
        "lemma1_det_z2": float(np.linalg.det(np.stack([x, x2, z2]))),
    }


def decomposition_checks():
    out = {}
    s3 = np.linalg.svd(ex.Y3 - np.eye(3), compute_uv=False)
    d = _ga(ex.Y3)
    planes, angles = aligned(d, PRINTED_PLANES["3d_ga"])
    out |= {"3d_singular_values": s3, "3d_rank": int(np.sum(s3 > 3 * s3[0] * 1e-3)), "3d_ga_plane": planes[0],
            "3d_ga_angle": angles[0]}  # fmt: skip
    ds = _schur(ex.Y3)
    t = np.linalg.multi_dot([ds.planes[0, 0], ex.Y3, ds.planes[0, 0]])
    opposite = bool(bivector_coefficients(ds.planes)[0] @ planes[0] < -0.999)
    out |= {
        "3d_schur_t11": float(t),
        "3d_schur_angle": float(ds.degrees[0]),
        "3d_schur_plane_opposite": opposite,
    }
    planes, angles = aligned(_ga(ex.Y4), PRINTED_PLANES["4d_ga"])
    out |= {"4d_ga_planes": planes, "4d_ga_angles": angles}
    planes, angles = aligned(_schur(ex.Y4), PRINTED_PLANES["4d_schur"])
    out |= {"4d_schur_planes": planes, "4d_schur_angles": angles}
    s = np.linalg.svd(ex.Y4_P1 - np.eye(4), compute_uv=False)
    # svd_angles averages each singular pair; the thesis prints one angle per singular value here (§8.8),
    # so each value is given as its own pair
    out |= {"4d_p1_singular_values": s, "4d_p1_svd_angles": svd_angles(np.repeat(s, 2), len(s))}
    out |= {"iso_cqi_beta15": _lqi_lengths(ex.Y4_ISO, 15.0), "iso_cqi_beta2": _lqi_lengths(ex.Y4_ISO, 2.0)}
    planes, angles = aligned(_ga(ex.Y4_ISO), PRINTED_PLANES["iso_ga"])
    out |= {"iso_ga_planes": planes, "iso_ga_angles": angles}
    planes, angles = aligned(_schur(ex.Y4_ISO), PRINTED_PLANES["iso_schur"])
    out |= {"iso_schur_planes": planes, "iso_schur_angles": angles}
    return out


def six_d_checks(ctx):
    from symnum.rotations.experiments import mean_vector_error, positive_unit_vectors

    out = {}
    d4 = decompose(ex.rotation_6d_overlapping_planes(), "schur")
    out["example4_angles"] = np.sort(np.abs(d4.degrees[:2]))[::-1]
    ds, dg = _schur(ex.B6), _ga(ex.B6)
    out["6d_schur_angles"] = np.sort(ds.degrees)
    out["6d_ga_angles"] = np.sort(np.abs(dg.degrees))
    out["6d_ga_lqi"] = _lqi_lengths(ex.B6, 15.0)
    vectors = positive_unit_vectors(6, 500, np.random.default_rng(ctx.seed))
    for name, d in (("schur", ds), ("ga", dg)):
        out[f"6d_{name}_error_v"] = float(np.linalg.norm(ex.A6 @ ex.V6 - d.reconstruct() @ ex.V6))
        # criterion 2 per vector: the printed mean over 500 random vectors is held to our mean's band
        per_vector = np.array([mean_vector_error(ex.A6, d, vectors[:, [k]]) for k in range(vectors.shape[1])])
        out[f"6d_{name}_mean_error"] = Repetitions(per_vector.ravel())
    return out


def three_d_rotation_checks():
    """The printed 3D rotations by angles other than π (they fix the direction of rotation)."""
    c, s = np.cos(np.pi / 6), np.sin(np.pi / 6)
    rotor = Algebra(3).multivector({"e": c, "e13": -s})  # R = cos(π/6) − sin(π/6) e1∧e3 (ch. 1 §1.2.3)
    by_rotor = Rotation3D.from_rotor(rotor)
    e1, e3 = np.eye(3)[0], np.eye(3)[2]
    aragon = Rotation3D.from_axis_angle([0, 1, 0], np.pi / 6) * Rotation3D.from_axis_angle(
        [1, 0, 0], np.pi / 4
    )
    return {
        "rotor_example_e3": by_rotor.apply(e3),
        "rotor_example_matrix": by_rotor.as_matrix(),
        "plane_rotation_example_matrix": plane_rotation(e1, e3, np.pi / 3),
        "aragon_rotation_images": aragon.as_matrix().T,  # rows y1, y2, y3: the images of e1, e2, e3
    }


def other_checks():
    frob = decompose(np.stack([ex.FROB_M, ex.FROB_M2]), "schur")
    spectra = np.sort(np.abs(frob.degrees), axis=-1)
    cloud = decompose(ex.CLOUD_M, "schur")
    s_basis = np.linalg.svd(ex.CLOUD_M - np.eye(4), compute_uv=False)
    s_cloud = np.linalg.svd(ex.CLOUD_Y - ex.CLOUD_X, compute_uv=False)
    import scipy.linalg

    t, _ = scipy.linalg.schur(ex.CLOUD_Y[:, :4], output="real")
    return {
        "frobenius_distance": float(np.linalg.norm(ex.FROB_M - ex.FROB_M2)),
        "frobenius_same_spectrum": bool(np.allclose(spectra[0], spectra[1], atol=1.0)),
        "cloud_angles": np.sort(np.abs(cloud.degrees))[::-1],
        "cloud_basis_singular_values": s_basis,
        "cloud_basis_tol": float(4 * s_basis[0] * 1e-3),
        "cloud_singular_values": s_cloud,
        "cloud_schur_t21_t34": [float(t[1, 0]), float(t[2, 3])],
        "cloud_schur_block_diagonal": bool(abs(t[2, 3]) < 1e-3),
        "mgs_angular_length": float(
            angular_length(2 * np.sqrt(2) / (10 + np.sqrt(2)), np.pi / 4, 5.0, 5 + np.sqrt(2))
        ),
    }


@item("richard2011:examples", kind="exact", title="Part I worked examples (spec §8)")
def compute(ctx):
    out = {"quaternion_rotation": _quaternion()}
    out |= aragon_checks() | lemma_1_checks() | decomposition_checks() | six_d_checks(ctx) | other_checks()
    out |= three_d_rotation_checks()
    return out


def _quaternion():
    from symnum.rotations import Rotation3D

    q = Rotation3D.from_axis_angle([0, 0, 1], np.pi)
    return np.concatenate([[0.0], q.apply([1.0, 1.0, 0.0])])


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "richard2011:examples"]))
