"""The figures of Part II draw what their captions say (Richard 2011, Fig. 4.6–4.8, 5.4–5.7): each
pixel is the unit square around its centre, the regions R_{l,w} cover the pixels −l ≤ X < l, each level
of an Ω-curve has one colour shared by its pixels, its region and its legend entry, and the order plot
marks the measured points."""

import matplotlib
import numpy as np
import pytest
from matplotlib.collections import PatchCollection
from matplotlib.colors import to_rgba
from matplotlib.patches import Rectangle

from symnum.digital import render
from symnum.digital.analysis import order_study


@pytest.fixture
def ax():
    matplotlib.use("Agg")  # no display: as tests/digital/test_digital_core.py
    fig, (ax,) = render.new_axes(1)
    yield ax
    matplotlib.pyplot.close(fig)


def _outlines(ax):
    return [p for p in ax.patches if isinstance(p, Rectangle)]


def test_levels_pixels_regions_and_legend_share_the_level_colour(ax):
    runs = {1: np.array([[0, 3], [1, 3], [-1, 2]]), 2: np.array([[0, 6], [1, 6]])}
    alphas = {1: 2, 2: 4}
    rectangles = {1: (3, 2), 2: (6, 4)}
    render.plot_levels(ax, runs, alphas, rectangles=rectangles, title="Fig. 5.5")
    assert ax.get_title() == "Fig. 5.5"
    collections = [c for c in ax.collections if isinstance(c, PatchCollection)]
    outlines = _outlines(ax)
    handles, labels = ax.get_legend_handles_labels()
    assert labels == ["level 1", "level 2"] and len(collections) == len(outlines) == 2
    for m, coll, outline, handle in zip((1, 2), collections, outlines, handles, strict=True):
        s = 1.0 / alphas[m]  # mode "alpha": pixels of side 1/α_m
        hx, hy = rectangles[m]
        assert outline.get_xy() == pytest.approx(((-hx - 0.5) * s, (-hy - 0.5) * s))
        assert (outline.get_width(), outline.get_height()) == pytest.approx((2 * hx * s, 2 * hy * s))
        colour = to_rgba(handle.get_color())
        assert to_rgba(outline.get_edgecolor()) == pytest.approx(colour)
        assert coll.get_facecolor()[0][:3] == pytest.approx(colour[:3])
        assert coll.get_edgecolor()[0][:3] == pytest.approx(colour[:3])
    assert to_rgba(handles[0].get_color()) != to_rgba(handles[1].get_color())


def test_quadtree_levels_use_pixels_of_side_two_to_the_minus_m(ax):
    render.plot_levels(ax, {3: np.array([[2, 5]])}, {3: 99}, mode="quadtree", rectangles={3: (4, 4)})
    (outline,) = _outlines(ax)
    s = 1 / 8
    assert outline.get_xy() == pytest.approx(((-4.5) * s, (-4.5) * s))
    assert outline.get_width() == pytest.approx(8 * s)


def test_region_squares_cover_the_half_open_pixel_range(ax):
    """R_β of plot_circle_with_squares covers pixel centres −β ≤ X < β: [−β − ½, β − ½)."""
    points = np.array([[0, 5], [-1, 5], [-2, 4]])
    render.plot_circle_with_squares(ax, points, 5, shrinks=(0, 2), title="Fig. 4.6")
    assert ax.get_title() == "Fig. 4.6"
    squares = {p.get_label(): p for p in _outlines(ax)}
    for label, half in (("R_beta", 5), ("R_(beta-2)", 3)):
        sq = squares[label]
        assert sq.get_xy() == pytest.approx((-half - 0.5, -half - 0.5))
        assert (sq.get_width(), sq.get_height()) == pytest.approx((2 * half, 2 * half))


def test_order_plot_marks_the_measured_points_on_log_axes(ax):
    study = order_study("euler", [5, 10, 20], 1)
    render.plot_order(ax, {"Euler": study})
    (line,) = ax.get_lines()
    assert line.get_marker() == "o"
    assert list(line.get_xdata()) == [5, 10, 20] and list(line.get_ydata()) == study["error"]
    assert ax.get_xscale() == ax.get_yscale() == "log"
    assert ax.get_legend_handles_labels()[1] == [f"Euler: order {study['order']:.2f}"]
    assert all(g.get_visible() for g in ax.xaxis.get_gridlines())


def test_each_pixel_is_the_unit_square_around_its_centre(ax):
    points = np.array([[0, 5], [-1, 5], [-2, 4], [-2, 4]])  # a repeated pixel is drawn once
    render.plot_pixels(ax, points, region=(5, 5))
    pixels = next(c for c in ax.collections if isinstance(c, PatchCollection))
    squares = sorted(
        (tuple(path.vertices.min(axis=0)), tuple(path.vertices.max(axis=0))) for path in pixels.get_paths()
    )
    expected = sorted(((x - 0.5, y - 0.5), (x + 0.5, y + 0.5)) for x, y in {(0, 5), (-1, 5), (-2, 4)})
    assert np.allclose(squares, expected)
