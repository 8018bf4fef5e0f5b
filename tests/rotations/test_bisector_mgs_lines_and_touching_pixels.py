"""The lines of the simplified generalized bisector and the generalized symmetry built on them (Richard
2011 ch. 3 §6, (3.2); spec §10), and the bisector of touching pixels.

mgs_lines samples lines near the pixels' bisector whose points along the segment between the pixels lie
in MGS(P1, P2) (the membership test (3.2)); generalized_symmetry reflects points of P3 in those lines
(Prop. 13). Pixels that share an edge or a corner have a corner in common: its bisector condition is
0 ≤ 0, which the half-plane description of the convex regions C_1, C_2 must drop (it has no direction).
"""

import numpy as np
import pytest

from symnum.rotations.bisector import (
    SimplifiedBisector,
    generalized_symmetry,
    in_mgs,
    mgs_lines,
    reflect_in_line,
)

PAIRS = [((0, 0), (3, 4)), ((0, 0), (5, 2)), ((2, -1), (-4, 3)), ((0, 0), (7, 0))]


@pytest.mark.parametrize(("p1", "p2"), PAIRS)
def test_mgs_lines_are_unit_normal_lines_near_the_bisector_that_meet_the_mgs(p1, p2):
    """Each line (a, b, c) has a unit normal, passes within √2 of the pixels' midpoint (it goes through a
    point of the unit box around it), turns at most 0.5 rad from the perpendicular bisector of the
    centres, and crosses the MGS there (its sampled points between the pixels are in it)."""
    lines = mgs_lines(p1, p2, 25, np.random.default_rng(3))
    assert lines.shape == (25, 3)
    a, b, c = lines.T
    assert np.allclose(a * a + b * b, 1.0)
    p1, p2 = np.asarray(p1, float), np.asarray(p2, float)
    mid, d = (p1 + p2) / 2, p2 - p1
    along = np.array([-d[1], d[0]]) / np.linalg.norm(d)  # direction of the perpendicular bisector
    reach = np.sqrt(2) + 2 * np.linalg.norm(d)
    for a_, b_, c_ in lines:
        direction = np.array([b_, -a_])
        assert abs(a_ * mid[0] + b_ * mid[1] + c_) <= np.sqrt(2) + 1e-12
        assert abs(direction @ along) >= np.cos(0.5) - 1e-12
        foot = mid - (a_ * mid[0] + b_ * mid[1] + c_) * np.array([a_, b_])
        t = np.linspace(-reach, reach, 2001)
        assert in_mgs(foot + t[:, None] * direction, p1, p2).any()


@pytest.mark.parametrize(("p1", "p2"), PAIRS[:2])
def test_generalized_symmetry_is_points_of_p3_reflected_in_mgs_lines(p1, p2):
    """Reflecting the output back in the same lines (the reflection is an involution) lands in P3."""
    p3 = np.array([6.0, -2.0])
    count, samples = 12, 7
    out = generalized_symmetry(p1, p2, p3, count=count, samples=samples, rng=np.random.default_rng(5))
    lines = mgs_lines(p1, p2, count, np.random.default_rng(5))  # the same draws, in the same order
    assert out.shape == (count * samples, 2)
    for k, line in enumerate(lines):
        back = reflect_in_line(out[k * samples : (k + 1) * samples], *line)
        assert np.all(np.abs(back - p3) <= 0.5 + 1e-9)


@pytest.mark.parametrize("p2", [(1, 1), (1, 0), (0, 1), (1, -1), (-1, 1)])
def test_touching_pixels_give_a_bisector_without_empty_conditions(p2):
    """Pixels sharing an edge or a corner: no 0/0 anywhere (the shared corner's condition 0 ≤ 0 has no
    normal direction), and the end directions of the boundary are unit vectors."""
    with np.errstate(all="raise"):
        m = SimplifiedBisector.of([0, 0], p2)
    assert np.all(np.isfinite(m.points)) and len(m.points) >= 2
    assert np.allclose(np.linalg.norm(m.ends, axis=1), 1.0)
