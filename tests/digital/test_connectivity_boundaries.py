"""Connectivity tools of Part II at their boundaries (Richard 2011, §4.1.3, §5.1.2, §5.2): 8-adjacency
with negative coordinates, arcs that partition a curve, the half-open regions R_{l,w} of Theorem 15, its
integer half sides, and the strict inequalities of Corollaries 1 and 2 and Theorem 11."""

import numpy as np
import pytest

from symnum.digital import euler_circle
from symnum.digital.connectivity import (
    adjacent,
    arcs,
    breaks,
    ellipse_rectangle,
    in_rectangle,
    initial_arc_condition,
    step_adjacent,
    violations,
)


def test_adjacency_is_on_differences_of_signed_coordinates():
    assert adjacent((-1, 0), (0, 0)) and adjacent((0, -1), (-1, 0))
    assert not adjacent((1, 0), (-1, 0)) and not adjacent((0, 1), (0, -1))
    assert not adjacent((-3, 5), (-1, 5))


def test_step_adjacency_of_short_curves():
    for points in ([], [(3, 4)]):
        out = step_adjacent(points)
        assert out.shape == (0,) and out.dtype == bool
        assert breaks(points).size == 0
    assert step_adjacent([(0, 0), (1, 1), (3, 1)]).tolist() == [True, False]


@pytest.mark.parametrize(
    "points",
    [
        [(0, 0)],
        [(0, 0), (5, 0)],
        [(0, 0), (1, 0), (3, 0), (4, 1)],
        [(0, 0), (1, 0), (2, 0), (9, 9)],  # a break at the last step
        [(0, 0), (9, 9), (9, 10), (9, 11)],  # a break at the first step
    ],
)
def test_arcs_partition_the_curve_into_connected_pieces(points):
    pieces = arcs(points)
    covered = [i for start, stop in pieces for i in range(start, stop + 1)]
    assert covered == list(range(len(points)))
    for start, stop in pieces:
        assert breaks(points[start : stop + 1]).size == 0
    for (_, stop), (start, _) in zip(pieces, pieces[1:], strict=False):
        assert start == stop + 1 and not adjacent(points[stop], points[start])


def test_arcs_of_fig_4_7a_are_nine():
    """Fig. 4.7(a): 8 breaks in one turn of (1, 25, 24) give 9 arcs covering the 150 points."""
    points = euler_circle(1, 25, 24, 149)
    pieces = arcs(points)
    assert len(pieces) == 9 and pieces[0][0] == 0 and pieces[-1][1] == 149


def test_rectangle_is_half_open():
    """R_{l,w} = {−l ≤ X < l, −w ≤ Y < w}: the low sides belong to it, the high sides do not."""
    points = [(-3, 0), (3, 0), (2, 0), (0, -2), (0, 2), (0, 1), (-4, 0), (0, -3)]
    inside = in_rectangle(points, 3, 2)
    assert inside.dtype == bool
    assert inside.tolist() == [True, False, True, True, False, True, False, False]


def test_ellipse_rectangle_half_sides_are_floors():
    """(l, w) = (Aβ ÷ B, Bβ ÷ A): integers even when B does not divide Aβ."""
    half_x, half_y = ellipse_rectangle(3, 2, 7)
    assert (half_x, half_y) == (10, 4) and type(half_x) is int and type(half_y) is int


def test_violations_reads_a_region_given_as_integers():
    points = [(0, 0), (2, 0), (2, 1), (5, 1)]  # breaks at steps 0 and 2
    assert breaks(points).tolist() == [0, 2]
    out = violations(points, [0, 1, 1, 0])  # 0/1 flags, not indices
    assert out.tolist() == [2] and out.dtype.kind == "i"
    empty = violations(points, [0, 0, 0, 0])
    assert empty.shape == (0,) and empty.dtype.kind == "i"


def test_initial_arc_conditions_are_strict():
    assert initial_arc_condition(1, 24, 25) and not initial_arc_condition(1, 25, 25)  # αR < β (Cor. 1)
    assert initial_arc_condition("1/2", 49, 25) and not initial_arc_condition("1/2", 50, 25)
    assert initial_arc_condition("0.99", 7, 3, scale="beta")  # R < 1 (Th. 11), whatever α, β
    assert not initial_arc_condition(1, 1, 30, scale="beta")
    assert initial_arc_condition(1, 22, 25, "heun") and not initial_arc_condition(1, 23, 25, "heun")


def test_initial_arc_condition_errors_name_the_problem():
    with pytest.raises(NotImplementedError, match=r"leaves the Heun beta-scale condition open"):
        initial_arc_condition(1, 2, 3, "heun", scale="beta")
    with pytest.raises(ValueError, match=r"^scheme must be 'euler' or 'heun', got 'rk4'$"):
        initial_arc_condition(1, 2, 3, "rk4")
    with pytest.raises(TypeError, match=r"^R: the float 1\.0 is not exact"):
        initial_arc_condition(1.0, 2, 3)


def test_region_flags_index_the_step_starts():
    points = np.array([(0, 0), (2, 0), (2, 1), (5, 1)])
    region = np.array([True, False, False, False])
    assert violations(points, region).tolist() == [0]


def test_is_connected_means_no_break():
    from symnum.digital.connectivity import is_connected

    assert is_connected([(0, 0), (1, 1), (2, 1)]) and is_connected([(5, 5)])
    assert not is_connected([(0, 0), (2, 0)]) and not is_connected([(0, 0), (2, 0), (3, 0), (5, 0)])
