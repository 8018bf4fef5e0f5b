"""Single-line mutations of symnum's code make ``symnum reproduce`` fail (issue 17).

Each test applies one mutation by monkeypatching (in every module that imported the function), reloads the
item scripts so they bind the mutated function, runs the affected items through the harness and asserts the
run exits 1 on a named check. The first five are the audit's mutations that went unnoticed or were noticed
only by a non-gating item; the others are more of the same kind. ``.ci/run-mutation`` does this
systematically with a mutation tool.
"""

import importlib
import sys

import numpy as np
import pytest

from symnum.reproduce import default_papers_dir, run


def mutate(monkeypatch, module, name, replacement):
    """Replace `module.name` everywhere it was imported (``from module import name`` copies the binding)."""
    original = getattr(importlib.import_module(module), name)
    for mod in list(sys.modules.values()):
        if getattr(mod, name, None) is original:
            monkeypatch.setattr(mod, name, replacement)
    return original


def failed(items, tmp_path):
    """Run `items` (quick) and return the report and the set of (item, check) that failed."""
    report = run(items, papers_dir=default_papers_dir(), quick=True, progress=False, out_dir=tmp_path)
    bad = {(r.id, c.name) for r in report.items for c in r.checks if c.status == "fail"}
    bad |= {(r.id, "error") for r in report.items if r.verdict == "error"}
    return report, bad


@pytest.fixture(autouse=True)
def fresh_scripts(clean_registry):
    """Every test reloads the item scripts after its mutation (they bind the functions at import)."""


def test_unmutated_items_pass(tmp_path):
    ids = ["bondyfalat2000:table-2.3", "bondyfalat2000:sing", "richard2011:examples", "richard2011:fig-4.7"]
    report, bad = failed(ids, tmp_path)
    assert report.exit_code == 0, report.summary()


def test_kruppa_minor_sign(monkeypatch, tmp_path):
    from symnum.vision import kruppa

    def plus(a_map, b_map, s, t):  # E = a_s b_t + a_t b_s instead of the minor a_s b_t − a_t b_s
        q = np.outer(a_map[s], b_map[t]) + np.outer(a_map[t], b_map[s])
        return (q + q.T) / 2

    monkeypatch.setattr(kruppa, "_minor", plus)
    report, bad = failed(["bondyfalat2000:table-2.3"], tmp_path)
    assert report.exit_code == 1
    assert ("bondyfalat2000:table-2.3", "matrix_method_intrinsics") in bad


def test_cos_theta_sign_in_the_intrinsics(monkeypatch, tmp_path):
    from symnum.vision import camera

    original = camera.intrinsics_from_K

    def flipped(K):  # cos θ = +c / √(ab): θ becomes π − θ, the α's do not change
        cam = original(K)
        return camera.Intrinsics(
            cam.alpha_u, cam.alpha_v, np.pi - cam.theta, cam.u0, cam.v0, cam.mask, cam.reason
        )

    mutate(monkeypatch, "symnum.vision.camera", "intrinsics_from_K", flipped)
    report, bad = failed(["bondyfalat2000:table-2.3"], tmp_path)
    assert report.exit_code == 1
    # θ = 1.5714 instead of 1.5702: the 'theoretical' row (2 decimals, θ ≈ π/2) cannot see it, the matrix
    # method's intrinsics (to 1e-4) do
    assert ("bondyfalat2000:table-2.3", "matrix_method_intrinsics") in bad
    assert ("bondyfalat2000:table-2.3", "theoretical") not in bad


@pytest.mark.slow
def test_kruppa_and_cos_theta_mutations_fail_table_2_4(monkeypatch, tmp_path):
    """Table 2.4's noise-0 row sees both: α_u (Kruppa minor) and θ to 4 decimals (cos θ sign)."""
    from symnum.vision import camera

    original = camera.intrinsics_from_K

    def flipped(K):
        cam = original(K)
        return camera.Intrinsics(
            cam.alpha_u, cam.alpha_v, np.pi - cam.theta, cam.u0, cam.v0, cam.mask, cam.reason
        )

    mutate(monkeypatch, "symnum.vision.camera", "intrinsics_from_K", flipped)
    report, bad = failed(["bondyfalat2000:table-2.4"], tmp_path)
    assert ("bondyfalat2000:table-2.4", "noise_0_theta") in bad


def _perturbed_float_matrix(original):
    def perturbed(rows, cols, data, shape, fmt):  # every entry of the float Macaulay matrix off by 1e-3
        signs = np.random.default_rng(0).choice([-1.0, 1.0], size=np.shape(data))
        return original(rows, cols, data * (1 + 1e-3 * signs), shape, fmt)

    return perturbed


def test_float_macaulay_matrix_perturbed(monkeypatch, tmp_path):
    from symnum.polys import _core

    monkeypatch.setattr(_core, "_float_matrix", _perturbed_float_matrix(_core._float_matrix))
    report, bad = failed(["bondyfalat2000:sing"], tmp_path)
    assert report.exit_code == 1
    assert {item for item, _ in bad} == {"bondyfalat2000:sing"}


@pytest.mark.slow
def test_float_macaulay_matrix_perturbed_table_1_1(monkeypatch, tmp_path):
    """Table 1.1 now checks the roots it finds on the float path, not only sizes and iteration counts."""
    from symnum.polys import _core

    monkeypatch.setattr(_core, "_float_matrix", _perturbed_float_matrix(_core._float_matrix))
    report, bad = failed(["bondyfalat2000:table-1.1"], tmp_path)
    assert report.exit_code == 1
    assert ("bondyfalat2000:table-1.1", "root_backward_error") in bad


def test_3d_rotation_direction_reversed(monkeypatch, tmp_path):
    from symnum.rotations import three_d

    original = three_d.Rotation3D.from_axis_angle.__func__

    def reversed_angle(cls, axis, angle):
        return original(cls, axis, -np.asarray(angle, float))

    monkeypatch.setattr(three_d.Rotation3D, "from_axis_angle", classmethod(reversed_angle))
    report, bad = failed(["richard2011:examples", "richard2011:fig-1.4"], tmp_path)
    assert report.exit_code == 1
    assert ("richard2011:examples", "aragon_rotation_images") in bad  # a rotation by pi cannot tell


def test_3d_rotation_matrix_transposed(monkeypatch, tmp_path):
    from symnum.rotations import three_d

    original = three_d.quat_to_matrix
    mutate(
        monkeypatch, "symnum.rotations.three_d", "quat_to_matrix", lambda q: np.swapaxes(original(q), -1, -2)
    )
    report, bad = failed(["richard2011:examples"], tmp_path)
    assert report.exit_code == 1
    assert ("richard2011:examples", "rotor_example_matrix") in bad


def test_svd_angles_one_percent_off(monkeypatch, tmp_path):
    decompose = importlib.import_module("symnum.rotations.decompose")

    original = decompose.svd_angles
    mutate(monkeypatch, "symnum.rotations.decompose", "svd_angles", lambda s, r: 1.01 * original(s, r))
    report, bad = failed(["richard2011:examples"], tmp_path)
    assert report.exit_code == 1
    assert ("richard2011:examples", "4d_p1_svd_angles") in bad


# --- more of the same kind ---------------------------------------------------------------------------------


def test_schur_angle_sign(monkeypatch, tmp_path):
    decompose = importlib.import_module("symnum.rotations.decompose")

    original = decompose.schur_angle
    mutate(monkeypatch, "symnum.rotations.decompose", "schur_angle", lambda *a, **k: -original(*a, **k))
    report, bad = failed(["richard2011:examples"], tmp_path)
    assert report.exit_code == 1


def test_euler_step_truncating_division(monkeypatch, tmp_path):
    """⌊·⌋ replaced by truncation towards 0 in Euler's step (Notation 1: floor semantics are mandatory)."""

    def trunc(X, Y, beta, A=1, B=1):
        return int(-A * Y / (B * beta)), int(B * X / (A * beta))

    mutate(monkeypatch, "symnum.digital.schemes", "euler_increments", trunc)
    report, bad = failed(["richard2011:fig-4.6", "richard2011:fig-4.7"], tmp_path)
    assert report.exit_code == 1


def test_p3p_cosine_law_sign(monkeypatch, tmp_path):
    """The P3P distances computed with cos → −cos of one angle (a sign slip in (2.1))."""
    from symnum.vision import p3p

    original = p3p.distances

    def slipped(a, b, c, alpha, beta, gamma, **kwargs):
        return original(a, b, c, np.pi - np.asarray(alpha), beta, gamma, **kwargs)

    mutate(monkeypatch, "symnum.vision.p3p", "distances", slipped)
    report, bad = failed(["bondyfalat2000:table-2.1"], tmp_path)
    assert report.exit_code == 1
