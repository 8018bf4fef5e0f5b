"""Theorem figures (issue 19 item 3): drawn from a numeric instance, the conclusion's objects highlighted."""

import math

import numpy as np
import pytest

from symnum.proving import load_corpus, parse_statement
from symnum.proving.figure import draw, instance
from symnum.proving.model import DegenerateConstruction

#: constructions that make a line or a circle, not a point
SHAPES = ("line", "parallel", "perpendicular", "bisector", "tangent", "circle", "circle3")
MIDLINE = """
theorem: midline
expect: true
points A B C
M = midpoint(A, B)
N = midpoint(A, C)
show parallel(M, N, B, C)
"""


def test_every_corpus_statement_has_an_instance():
    for st in load_corpus():
        fig = instance(st, rng=1, tries=5)
        named = [n for n in fig.points if not n.startswith("_")]
        points = {s.name for s in st.steps if s.call.name not in SHAPES}
        assert points <= set(fig.points), st.name
        assert np.all(np.isfinite([fig.points[n] for n in named])), st.name


def test_instance_is_the_construction():
    fig = instance(parse_statement(MIDLINE), rng=3)
    a, b, m = (np.array(fig.points[n]) for n in "ABM")
    assert np.allclose(m, (a + b) / 2, atol=1e-15)
    assert fig.highlight_points == {"M", "N", "B", "C"}
    assert fig.highlight_segments == [("M", "N"), ("B", "C")]


def test_cocyclic_conclusion_highlights_the_circle_through_its_points():
    st = next(s for s in load_corpus() if s.name == "nine-point-circle")
    fig = instance(st, rng=0)
    (centre, radius), *_ = fig.highlight_circles
    names = next(c for c in st.conclusions if c.name == "cocyclic").args
    for name in names:
        assert math.hypot(*(np.array(fig.points[name]) - centre)) == pytest.approx(radius, rel=1e-9)


def test_given_coordinates_are_used_as_they_are():
    values = {"x_A": 0.0, "y_A": 0.0, "x_B": 4.0, "y_B": 0.0, "x_C": 1.0, "y_C": 3.0}
    fig = instance(parse_statement(MIDLINE), values=values)
    assert fig.points["N"] == (0.5, 1.5)


def test_degenerate_given_instance_is_an_error():
    values = {"x_A": 0.0, "y_A": 0.0, "x_B": 1.0, "y_B": 1.0, "x_C": 2.0, "y_C": 2.0}
    st = parse_statement("expect: true\npoints A B C\nO = circumcentre(A, B, C)\nshow collinear(A, B, C)")
    with pytest.raises(DegenerateConstruction, match="no drawable instance"):
        instance(st, values=values)


def test_draw_writes_svg_and_png(tmp_path):
    st = parse_statement(MIDLINE)
    svg = draw(st, tmp_path / "midline.svg")
    assert svg.startswith("<?xml") and "<svg" in svg
    assert (tmp_path / "midline.svg").read_text() == svg
    png = draw(st, tmp_path / "midline.png")
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(ValueError, match="use .svg or .png"):
        draw(st, tmp_path / "midline.pdf")
