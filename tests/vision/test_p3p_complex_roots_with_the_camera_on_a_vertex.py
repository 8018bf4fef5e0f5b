"""complex_roots returns all 8 roots of (2.1) (Bondyfalat 2000, §2.1, Table 2.1), also where one of them
has a zero coordinate: the optical centre P on a vertex of the triangle. P = B is a root (PA, PB, PC) =
(c, 0, a) exactly when β = ∠APC is the triangle's angle at B (b² = a² + c² − 2ac cos β, the law of
cosines); P = C gives (b, a, 0) when γ = ∠ACB. The eigenvector of (M_{x1}ᵀ)² there reads
(1, x2x3, x1x3, x1x2) with x2x3 = 0, so x_1 must come from the eigenvalue x_1² (f_0 = x_1), not from the
ratio x1x2 · x1x3 / x2x3 = 0/0. P = A (x_1 = 0): the even eigenvector then gives only the product x2x3, and
x2 = x1x2 / x1 is 0/0; the route solves such instances again with two vertices swapped (its f_0 = x_1 is
then PB or PC), or reads the odd block of f_0 = FORM·x where that order has a repeated eigenvalue. P near
A (PA from 1e-4 to 1e-8 of the sides, either side of the switch) is found too, and so is its real positive
root by distances(method="macaulay")."""

import numpy as np
import pytest

from symnum.vision import _p3p_macaulay, p3p


def _camera_on(vertex, n=60, seed=0):
    """n instances (a, b, c, α, β, γ) with P at `vertex` a root of (2.1), and that root (n, 3)."""
    rng = np.random.default_rng(seed)
    a, b, c = rng.uniform(1, 3, (3, n))
    alpha, beta, gamma = rng.uniform(0.3, 2.5, (3, n))
    if vertex == "A":  # α = ∠BAC
        a = np.sqrt(b * b + c * c - 2 * b * c * np.cos(alpha))
        root = np.stack([0 * a, c, b], axis=-1)
    elif vertex == "B":  # β = ∠ABC
        b = np.sqrt(a * a + c * c - 2 * a * c * np.cos(beta))
        root = np.stack([c, 0 * a, a], axis=-1)
    else:  # γ = ∠ACB
        c = np.sqrt(a * a + b * b - 2 * a * b * np.cos(gamma))
        root = np.stack([b, a, 0 * a], axis=-1)
    return (a, b, c, alpha, beta, gamma), root


def _assert_all_roots(vertex):
    params, root = _camera_on(vertex)
    assert p3p.residuals(root[:, None], *params).max() <= 1e-14  # the construction: P on the vertex
    roots = p3p.complex_roots(*params)
    assert roots.shape == (60, 8, 3)
    assert p3p.residuals(roots, *params).max() <= 1e-10
    # the vertex root and its negative are among them
    for sign in (1, -1):
        err = np.abs(roots - sign * root[:, None]).max(axis=-1).min(axis=-1)
        assert err.max() <= 1e-12 * np.abs(root).max()


@pytest.mark.parametrize("vertex", ["B", "C"])
def test_complex_roots_include_the_camera_on_a_vertex(vertex):
    _assert_all_roots(vertex)


def test_complex_roots_include_the_camera_on_A():
    _assert_all_roots("A")


def test_complex_roots_include_the_camera_on_A_from_the_odd_block(monkeypatch):
    """Every eigenvalue taken as repeated: the swapped orders give way to (x3, x2, x1) read from the odd
    block (M_{f0}ᵀ)[ODD, EVEN] w / f_0(ζ), f_0 = FORM·x, which never divides by x_1."""
    monkeypatch.setattr(_p3p_macaulay, "_close", lambda w: np.ones(len(w), dtype=bool))
    _assert_all_roots("A")


def _camera_near_a(delta, n=200, seed=1):
    """n scenes with P at distance `delta` from A (sides ≈ 1), as (a, b, c, α, β, γ) and (PA, PB, PC)."""
    rng = np.random.default_rng(seed)
    A, B, C = rng.uniform(-1, 1, (3, n, 3))
    u = rng.standard_normal((n, 3))
    P = A + delta * u / np.linalg.norm(u, axis=-1, keepdims=True)
    rays = [X - P for X in (A, B, C)]
    dist = [np.linalg.norm(v, axis=-1) for v in rays]

    def angle(i, j):
        return np.arccos(np.clip((rays[i] * rays[j]).sum(-1) / (dist[i] * dist[j]), -1, 1))

    sides = [np.linalg.norm(U - V, axis=-1) for U, V in ((B, C), (A, C), (A, B))]
    return (*sides, angle(1, 2), angle(0, 2), angle(0, 1)), np.stack(dist, axis=-1)


@pytest.mark.parametrize("delta", [1e-4, 1e-6, 1e-8])
def test_complex_roots_find_the_camera_near_A(delta):
    params, root = _camera_near_a(delta)
    roots = p3p.complex_roots(*params)
    err = np.abs(roots - root[:, None]).max(axis=-1).min(axis=-1) / np.abs(root).max(axis=-1)
    assert err.max() <= 1e-10
    x, mask = p3p.distances(*params, method="macaulay")
    found = np.where(mask[..., None], x, np.inf)
    err = np.abs(found - root[:, None]).max(axis=-1).min(axis=-1) / np.abs(root).max(axis=-1)
    assert err.max() <= 1e-10
