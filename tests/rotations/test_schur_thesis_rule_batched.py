"""The batched Schur engine with the thesis's angle rule (sign(T_ba) · arccos(round(T_aa, 3)), Richard 2011
Alg. 4): the reconstruction error it reports is the error of the planes and angles it returns, on the
printed matrices and on exact rotations (a mutation sample found this branch of the batched engine
unchecked: every test ran the batched engine with the atan2 rule)."""

import numpy as np
import pytest

from symnum.rotations import decompose, random_rotations
from symnum.rotations import examples as ex
from symnum.rotations.planar import plane_error


@pytest.mark.parametrize("name", ["Y3", "Y4", "B6"])
def test_thesis_rule_error_on_the_printed_matrices_is_the_error_of_its_result(name):
    m = getattr(ex, name)
    d = decompose(m, "schur", angle_rule="thesis")
    own = plane_error(m[None], d.angles[None], d.planes[None])[0]
    assert d.error == pytest.approx(own, rel=1e-9, abs=1e-15)


def test_thesis_rule_error_is_the_error_of_its_planes_and_angles():
    rng = np.random.default_rng(3)
    m = random_rotations(6, 20, rng)
    d = decompose(m, "schur", angle_rule="thesis")
    np.testing.assert_allclose(d.error, plane_error(m, d.angles, d.planes), rtol=1e-9, atol=1e-15)
    # rounding cos θ to 3 decimals moves θ by up to ~1e-3 rad: an error of that order, not 0 and not O(1)
    assert np.all(d.error > 1e-9) and np.all(d.error < 0.1)
