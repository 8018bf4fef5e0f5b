"""3D conversions of Richard 2011 ch. 1 / App. C at their edges: Kuipers' zyx extraction (corrected,
spec §2 item 7) at the gimbal lock, where rounding pushes sin θ just past ±1, gives finite angles whose
rotation is the quaternion's."""

import numpy as np
import pytest

from symnum.rotations import three_d


@pytest.mark.parametrize("sign", [1, -1])
def test_zyx_extraction_at_the_gimbal_lock_is_finite_and_exact(sign):
    rng = np.random.default_rng(7)
    h = np.pi / 4
    q = np.array([np.cos(h), 0.0, sign * np.sin(h), 0.0]) + rng.uniform(-1e-9, 1e-9, (500, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    angles = three_d.quat_to_euler_zyx(q)
    assert np.all(np.isfinite(angles))
    assert np.allclose(angles[:, 1], sign * np.pi / 2, atol=1e-4)
    for (phi, theta, psi), qi in zip(angles[:20], q[:20], strict=True):
        m = three_d.elementary("x", phi) @ three_d.elementary("y", theta) @ three_d.elementary("z", psi)
        assert np.allclose(m.T, three_d.quat_to_matrix(qi), atol=1e-6)
