"""`quotient._apply_q` applies Q of a Householder QR (LAPACK ``ormqr``, ``unmqr`` for complex matrices)
without forming it: the same product as SciPy's explicit Q, in real and complex arithmetic."""

import numpy as np
import pytest
import scipy.linalg as sla

from symnum.polys.quotient import _apply_q


@pytest.mark.parametrize("complex_", [False, True], ids=["real", "complex"])
def test_apply_q_is_the_explicit_q_times_c(complex_):
    rng = np.random.default_rng(7)
    a = rng.standard_normal((9, 4))
    c = rng.standard_normal((9, 3))
    if complex_:
        a = a + 1j * rng.standard_normal((9, 4))
        c = c + 1j * rng.standard_normal((9, 3))
    (qr, tau), _ = sla.qr(a, mode="raw")
    q = sla.qr(a)[0]  # the full 9 x 9 Q of the same reflectors
    np.testing.assert_allclose(_apply_q(qr, tau, c), q @ c, atol=1e-12)
