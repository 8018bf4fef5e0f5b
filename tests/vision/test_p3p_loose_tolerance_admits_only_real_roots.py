"""The thesis's P3P route (Bondyfalat 2000, §2.1, Alg. 2) passes on to the Newton polish only the real
eigen-solutions of (M_{x1}ᵀ)²: a candidate counts as real when max |Im λ_i| ≤ 1e-2 max |λ_i| over its own
three coordinates (``_p3p_macaulay._eigen_route``: loose, so that a real root blurred by the eigenproblem
is recovered), whatever the rest of the batch. The polish then decides by the relative residual of (2.1)
against `tol`. So a loose `tol` (0.1, 1: noisy data) may accept the polished real part of a near-real
pair (a near-double root), but never that of a root with a sizeable imaginary part, and a batch mixing
units of length (millimetres beside kilometres) gives each instance its own solutions."""

import numpy as np
import pytest

from symnum.vision import p3p

PAIRS = ((1, 2), (0, 2), (0, 1))  # a = |BC|, b = |AC|, c = |AB| and α, β, γ at the opposite rays


def _instances(n, seed):
    """(a, b, c, α, β, γ) of n random scenes (Lambda Twist's protocol: random_instances)."""
    world, y, _, _ = p3p.random_instances(n, seed)
    y = y / np.linalg.norm(y, axis=-1, keepdims=True)
    sides = [np.linalg.norm(world[:, i] - world[:, j], axis=-1) for i, j in PAIRS]
    angles = [np.arccos(np.clip(np.einsum("nk,nk->n", y[:, i], y[:, j]), -1, 1)) for i, j in PAIRS]
    return sides + angles


def test_at_the_default_tol_the_solutions_are_the_real_positive_roots():
    params = _instances(400, 7)
    out = p3p.distances(*params, method="macaulay")
    # the count is the closed form's (Lambda Twist: no eigenproblem, no realness test)
    assert out.mask.sum(axis=-1).tolist() == p3p.distances(*params).mask.sum(axis=-1).tolist()
    assert out.residual[out.mask].max() <= 1e-12


@pytest.mark.parametrize("tol", [0.1, 1.0])
def test_a_loose_tol_accepts_no_root_with_a_sizeable_imaginary_part(tol):
    """Per instance, no more solutions than representatives of the 8 roots (complex_roots: all four,
    unmasked) with a positive real part and max |Im| ≤ 5e-2 max |z|, five times the realness bound."""
    params = _instances(400, 7)
    z = p3p.complex_roots(*params)[:, :4]
    near_real = (np.abs(z.imag).max(axis=-1) <= 5e-2 * np.abs(z).max(axis=-1)) & (z.real > 0).all(axis=-1)
    out = p3p.distances(*params, method="macaulay", tol=tol)
    assert (out.mask.sum(axis=-1) <= near_real.sum(axis=-1)).all()
    assert out.residual[out.mask].max() <= tol
    strict = p3p.distances(*params, method="macaulay")
    assert (out.mask.sum(axis=-1) >= strict.mask.sum(axis=-1)).all()  # the real roots stay


@pytest.mark.parametrize("tol", [1e-10, 0.1, 1.0])
def test_each_instance_keeps_its_own_solutions_in_a_batch_of_mixed_units(tol):
    """The same 200 scenes in millimetres, metres and kilometres, solved in one batch: each copy has the
    solutions of the scene solved alone at the same tol (its realness test is relative to its own roots,
    the residual of (2.1) is relative), scaled."""
    params = _instances(200, 8)
    scales = np.repeat([1e-3, 1.0, 1e3], 200)
    batch = [np.tile(v, 3) * scales if k < 3 else np.tile(v, 3) for k, v in enumerate(params)]
    out = p3p.distances(*batch, method="macaulay", tol=tol)
    alone = p3p.distances(*params, method="macaulay", tol=tol)
    for k, scale in enumerate([1e-3, 1.0, 1e3]):
        part = slice(200 * k, 200 * (k + 1))
        np.testing.assert_array_equal(out.mask[part], alone.mask)
        assert np.allclose(out.x[part][alone.mask], scale * alone.x[alone.mask], rtol=1e-9)
