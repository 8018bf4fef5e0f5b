"""The baseline circles and the comparison of symnum.digital.baselines against brute force from their
definitions: the Andres circle is {(2r − 1)² ≤ 4(x² + y²) < (2r + 1)²}, the midpoint circle keeps every
pixel within half a pixel of the circle, paving counts holes and overlaps pixel by pixel, and the
arithmetized circles of the comparison are one turn of R = 1, α = r, β = 4r + 4."""

import math

import numpy as np
import pytest

from symnum.digital import baselines
from symnum.digital.connectivity import breaks
from symnum.digital.schemes import euler_circle, heun_circle, one_turn


def _andres_brute(r):
    return {
        (x, y)
        for x in range(-r - 1, r + 2)
        for y in range(-r - 1, r + 2)
        if (2 * r - 1) ** 2 <= 4 * (x * x + y * y) < (2 * r + 1) ** 2
    }


@pytest.mark.parametrize("r", [1, 2, 3, 7, 12, 25])
def test_andres_circle_and_ring_are_the_definition(r):
    expected = _andres_brute(r)
    assert set(map(tuple, baselines.andres_circle(r).tolist())) == expected
    assert set(map(tuple, baselines.andres_ring(r).tolist())) == expected


@pytest.mark.parametrize("n", [0, -3, 1, 2, 3, 4, 5, 15, 16, 17, 99, 100, 101])
def test_ceil_sqrt_quarter_is_the_smallest_root(n):
    y = baselines._ceil_sqrt_quarter(n)
    assert y >= 0 and 4 * y * y >= n
    assert y == 0 or 4 * (y - 1) ** 2 < n


@pytest.mark.parametrize("r", [1, 2, 5, 10, 23])
def test_bresenham_is_symmetric_within_half_a_pixel_and_closed(r):
    pixels = baselines.bresenham_circle(r)
    pts = set(map(tuple, pixels.tolist()))
    assert pts == {(y, x) for x, y in pts} == {(-x, y) for x, y in pts} == {(x, -y) for x, y in pts}
    assert baselines.max_distance(pixels, r) < 0.5
    assert (0, r) in pts and (r, 0) in pts
    assert baselines.closed_connected(pixels)


def test_positive_radius_is_required_by_name():
    for circle in (baselines.bresenham_circle, baselines.andres_circle, baselines.andres_ring):
        with pytest.raises(ValueError, match=r"^r must be a positive integer, got 0$"):
            circle(0)
    with pytest.raises(ValueError, match=r"^r must be a positive integer, got -2$"):
        baselines.arithmetized_circle(-2)


def test_paving_counts_holes_and_overlaps_by_brute_force():
    n = 6
    disc = {
        (x, y)
        for x in range(-n, n + 1)
        for y in range(-n, n + 1)
        if 0 < 4 * (x * x + y * y) < (2 * n - 1) ** 2
    }
    hits = {}
    for r in range(1, n + 1):
        for p in set(map(tuple, baselines.bresenham_circle(r).tolist())):
            hits[p] = hits.get(p, 0) + 1
    holes = len(disc - set(hits))
    overlaps = sum(c - 1 for p, c in hits.items() if p in disc)
    assert baselines.paving(baselines.bresenham_circle, n) == (holes, overlaps)
    assert holes > 0
    assert baselines.paving(baselines.andres_circle, n) == (0, 0)


@pytest.mark.parametrize("scheme, run", [("euler", euler_circle), ("heun", heun_circle)])
def test_arithmetized_circle_is_one_turn_at_beta_4r_plus_4(scheme, run):
    r = 5
    curve = baselines.arithmetized_circle(r, scheme)
    assert np.array_equal(curve, run(1, r, 24, one_turn(24) - 1))
    assert len(curve) == math.floor(2 * math.pi * 24)
    assert breaks(curve).size == 0  # Corollaries 1 and 2: αR = 5 < β − 2
    assert np.array_equal(baselines.arithmetized_circle(r, scheme, beta=30), run(1, r, 30, one_turn(30) - 1))


def test_angular_order_and_closed_connected():
    ring = [(1, 1), (-1, -1), (0, 1), (1, -1), (-1, 0), (-1, 1), (1, 0), (0, -1), (1, 1)]  # one duplicate
    walk = baselines.angular_order(ring)
    angles = np.arctan2(walk[:, 1], walk[:, 0])
    assert len(walk) == 8 and np.all(np.diff(angles) > 0)
    assert baselines.closed_connected(ring)
    assert not baselines.closed_connected([(3, 0), (0, 3), (-3, 0), (0, -3)])


def test_max_distance_is_the_worst_radial_gap():
    assert baselines.max_distance([(3, 4), (0, 6), (1, 0)], 5) == pytest.approx(4.0)
    assert baselines.max_distance([(3, 4)], 5) == 0.0


def test_compare_baselines_rows_match_their_parts():
    radii = range(1, 6)
    rows = {row["method"]: row for row in baselines.compare_baselines(radii, paving_n=5)}
    assert set(rows) == {"bresenham", "andres", "euler (alpha=r, beta=4r+4)", "heun (alpha=r, beta=4r+4)"}
    for name, circle in (("bresenham", baselines.bresenham_circle), ("andres", baselines.andres_circle)):
        row = rows[name]
        assert (row["holes"], row["overlaps"]) == baselines.paving(circle, 5)
        assert row["max_distance"] == max(baselines.max_distance(circle(r), r) for r in radii)
        assert row["connected"] == np.mean([baselines.closed_connected(circle(r)) for r in radii])
    euler = rows["euler (alpha=r, beta=4r+4)"]
    assert euler["connected"] == 1.0
    assert euler["max_distance"] == max(
        baselines.max_distance(baselines.arithmetized_circle(r), r) for r in radii
    )


def test_closing_is_last_pixel_next_to_the_first():
    assert baselines._closes([(0, 5), (1, 5), (2, 4), (1, 4)])
    assert not baselines._closes([(0, 5), (1, 5), (2, 4), (3, 3)])  # a connected arc that does not close


def test_max_distance_of_object_integer_pixels():
    """Pixels as object ints (what the schemes return when int64 cannot hold them)."""
    pixels = np.array([[3, 4], [0, 6]], dtype=object)
    assert baselines.max_distance(pixels, 5) == pytest.approx(1.0)
