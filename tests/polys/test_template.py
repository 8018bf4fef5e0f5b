"""The compiled batched solver agrees with solve_system (P3P, Bondyfalat 2000 (2.1))."""

import numpy as np
import pytest
import sympy as sp

from symnum import polys
from symnum.polys import systems

COUNT = 10**4


def _instances(count, rng):
    angles = rng.uniform(0.3, 1.2, size=(count, 3))
    sides = rng.uniform(0.8, 2.0, size=(count, 3))
    return np.column_stack([np.cos(angles), sides])


@pytest.fixture(scope="module")
def template():
    return polys.compile_solver(*systems.p3p(), systems.P3P_PARAMS)


@pytest.fixture(scope="module")
def batch(template):
    values = _instances(COUNT, np.random.default_rng(0))
    return values, template(values)


def _agree(template_roots, mask, values):
    sol = polys.solve_system(*systems.p3p(values), rng=0)
    ours = template_roots[mask]
    dist = np.linalg.norm(ours[:, None] - sol.roots[None], axis=2).min(axis=1)
    return len(sol) == 8 and mask.all() and np.all(dist < 1e-8)


def test_template_batch_agrees_with_solve_system(template, batch):
    values, out = batch
    assert out.roots.shape == (COUNT, 8, 3)
    assert out.mask.mean() > 0.99
    sample = np.random.default_rng(1).choice(COUNT, 50, replace=False)  # all of them: the slow test below
    assert all(_agree(out.roots[k], out.mask[k], values[k]) for k in sample)


@pytest.mark.slow
def test_template_agrees_with_solve_system_on_every_instance(template, batch):
    values, out = batch
    bad = [k for k in range(COUNT) if not _agree(out.roots[k], out.mask[k], values[k])]
    assert len(bad) == 0, bad[:20]


def test_template_chunks_give_the_same_roots(template):
    values = _instances(50, np.random.default_rng(2))
    whole, chunked = template(values), template(values, chunk=7)
    assert np.array_equal(whole.mask, chunked.mask) and np.allclose(whole.roots, chunked.roots)


def test_symbolic_schur_complement_is_exact(template):
    """M_{x_1} over Q(p, q, r, a, b, c), at a rational point, is exactly A − B D⁻¹ C of that instance."""
    assert template.multiplication is not None and len(template.multiplication) == 3
    point = [sp.Rational(1, 3), sp.Rational(2, 7), sp.Rational(-1, 5), 1, sp.Rational(3, 2), 2]
    ours = template.multiplication[0].subs(dict(zip(systems.P3P_PARAMS, point, strict=True)))
    system, gens = systems.p3p(point)
    mac = polys.macaulay_matrix(system, gens, f0=gens[0], format="sympy")
    assert mac.rows == template.macaulay.rows and mac.cols == template.macaulay.cols
    assert (ours - polys.multiplication_matrix(mac)).applyfunc(sp.simplify) == sp.zeros(8, 8)


def test_symbolic_and_numeric_routes_agree(template):
    numeric = polys.compile_solver(*systems.p3p(), systems.P3P_PARAMS, symbolic=False)
    assert numeric.multiplication is None and "batched D solves" in repr(numeric)
    values = _instances(200, np.random.default_rng(3))
    a, b = template.multiplication_matrices(values), numeric.multiplication_matrices(values)
    assert np.allclose(a, b, rtol=1e-9, atol=1e-9)
    ra, rb = template(values), numeric(values)
    dist = np.linalg.norm(ra.roots[:, :, None] - rb.roots[:, None], axis=-1).min(axis=2)
    assert np.array_equal(ra.mask, rb.mask) and dist.max() < 1e-8


def test_singular_D_is_masked(template):
    # α = 60°, β = 15°, γ = 45°: coplanar rays, D singular (roots at infinity, spec §2.3 step 9 [C])
    p, q, r = np.cos(np.radians([45.0, 15.0, 60.0]))
    values = np.array([[p, q, r, 1.5, 1.4, 1.7], [0.5, 0.4, 0.3, 1.0, 1.1, 1.2]])
    for t in (template, polys.compile_solver(*systems.p3p(), systems.P3P_PARAMS, symbolic=False)):
        out = t(values)
        assert out.mask[1].all() and not out.mask[0].any()


def test_template_keeps_the_symbolic_objects(template):
    mac = template.macaulay
    assert (template.size, template.delta) == (35, 8) and mac.kind == "symbolic"
    assert mac.matrix.free_symbols == set(systems.P3P_PARAMS)
    s = template.matrices(np.array([[0.5, 0.4, 0.3, 1.0, 1.1, 1.2]]))[0]
    values = dict(zip(systems.P3P_PARAMS, [0.5, 0.4, 0.3, 1.0, 1.1, 1.2], strict=True))
    assert np.allclose(s, np.array(mac.matrix.subs(values), dtype=float))
