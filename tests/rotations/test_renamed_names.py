"""The rotations names that carried a number from the literature (issue 18, item 5; DESIGN.md, "Names"):
``examples.example_4`` and ``baselines.cheng1``/``cheng2`` still import, warn naming the new name and give
the same result; the new names say what the matrix is and what each of Cheng's methods does."""

import numpy as np
import pytest

from symnum import rotations
from symnum.rotations import baselines, decompose, examples

A = np.array([np.cos(0.4), np.sin(0.4) * np.cos(0.3), np.sin(0.4) * np.sin(0.3)])
B = np.array([np.cos(1.1), np.sin(1.1) * np.cos(1.0), np.sin(1.1) * np.sin(1.0)])
RENAMED = [
    (examples, "example_4", "rotation_6d_overlapping_planes", ()),
    (baselines, "cheng1", "cheng_swing_twist", ([0, 0, 1.0], [1.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0])),
    (baselines, "cheng2", "cheng_longitude_latitude", (A, B)),
]


def _same(a, b):
    if isinstance(a, tuple):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    return np.array_equal(a, b)


@pytest.mark.parametrize("module, old, new, args", RENAMED, ids=[r[1] for r in RENAMED])
def test_old_name_warns_naming_the_new_one_and_gives_the_same_result(module, old, new, args):
    alias, function = getattr(module, old), getattr(module, new)
    assert alias.__wrapped__ is function
    with pytest.warns(DeprecationWarning, match=rf"^{old}\(\) is deprecated: use {new}\(\)$") as caught:
        result = alias(*args)
    assert caught[0].filename == __file__
    assert _same(result, function(*args))


@pytest.mark.parametrize("module, old, new, args", RENAMED, ids=[r[1] for r in RENAMED])
def test_the_number_is_in_the_new_names_docstring(module, old, new, args):
    first = getattr(module, new).__doc__.strip().splitlines()[0]
    label = {"example_4": "Example 4", "cheng1": "Cheng's first method", "cheng2": "Cheng's second method"}
    assert label[old] in first and "Richard 2011" in first
    assert old not in rotations.__all__ and not any(name[-1].isdigit() for name in rotations.__all__)


def test_the_overlapping_planes_rotation_is_the_printed_product():
    """``R_{e2∧e4}(73°) R_{e3∧e5}(272°) R_{e3∧e4}(23°)`` by the closed form of each planar factor (not
    by :func:`plane_rotation`), and its Schur angles are the printed 94.394° and 66.991° (§8.5)."""

    def givens(i, j, degrees):
        g, t = np.eye(6), np.radians(degrees)
        g[i, i] = g[j, j] = np.cos(t)
        g[j, i], g[i, j] = np.sin(t), -np.sin(t)  # active: e_i -> cos e_i + sin e_j
        return g

    r = examples.rotation_6d_overlapping_planes()
    np.testing.assert_allclose(r, givens(1, 3, 73) @ givens(2, 4, 272) @ givens(2, 3, 23), atol=1e-15)
    angles = np.sort(np.abs(decompose(r, "schur").degrees))[::-1][:2]
    np.testing.assert_allclose(angles, [94.394, 66.991], atol=5e-4)
