"""Aragón's Cartan–Dieudonné steps on the §8.3 example at the thesis's precisions (Richard 2011 ch. 1
§2.1, spec §8.3): the 10⁻³ row is the printed one (a1 = −0.134e1 − 0.500e3, a2 = −0.293e2 − 0.707e3, step 3
the identity); at 10⁻² (a qualitative row) step 3 is no longer the identity, as printed, and a1 and a3 are
the printed ones; the geometric product table behind Perwass's estimation is that of the algebra."""

import numpy as np

from symnum.algebra import Algebra
from symnum.rotations.baselines import _product_matrices, aragon
from symnum.rotations.examples import ARAGON


def test_the_10e_3_row_is_the_printed_one():
    axes, product = aragon(ARAGON, decimals=3)
    assert np.allclose(axes[0], [-0.134, 0.0, -0.5], atol=1e-12)
    assert np.allclose(axes[1], [0.0, -0.293, -0.707], atol=1e-12)
    assert axes[2] is None
    assert np.abs(product - ARAGON).max() < 1e-3  # the rounding of the data, not more


def test_the_10e_2_row_needs_a_third_reflection():
    axes, product = aragon(ARAGON, decimals=2)
    assert np.allclose(axes[0], [-0.13, 0.0, -0.5], atol=1e-12)
    assert axes[2] is not None and np.allclose(axes[2], [-0.01, -0.01, 0.0], atol=1e-12)
    assert np.abs(product - ARAGON).max() > 0.1  # the precision study's point: far from R


def test_product_table_is_the_geometric_product():
    """Blade products are signed blades: one ±1 per (i, j); vectors square to 1 (Euclidean signature);
    e1 e2 = −e2 e1 = e12; the scalar blade is the unit."""
    alg = Algebra(3)
    g = _product_matrices(alg)
    masks = list(alg.blade_masks)
    nonzero = np.count_nonzero(g, axis=-1)
    assert np.all(nonzero == 1) and set(np.unique(g[g != 0])) == {-1.0, 1.0}
    scalar, e1, e2, e12 = (masks.index(m) for m in (0, 1, 2, 3))
    assert np.array_equal(g[scalar, :, :], np.eye(len(masks))) and np.array_equal(
        g[:, scalar, :], np.eye(len(masks))
    )
    for v in (e1, e2, masks.index(4)):
        assert g[v, v, scalar] == 1.0
    assert g[e1, e2, e12] == 1.0 and g[e2, e1, e12] == -1.0
