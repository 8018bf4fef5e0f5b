"""Pencils and bands of the simplified generalized perpendicular bisector (Richard 2011 ch. 3 §6.1.1,
spec §10): Property 10 (at most 10 pieces, 8 characteristic points), Lemma 2, Properties 11–12, Fig. 3.9a."""

import numpy as np
import pytest

from symnum.rotations.bisector import SimplifiedBisector, corner_distances, in_mgs, reflect_in_line

GENERAL = [(3, 4), (5, 2), (7, 3), (2, 9), (6, 6), (0, 3), (4, -3), (-5, 2)]


def _same_line(l1, l2):
    return np.allclose(l1, l2, atol=1e-9) or np.allclose(l1, -l2, atol=1e-9)


def _parallel(l1, l2):
    return abs(l1[0] * l2[1] - l1[1] * l2[0]) < 1e-9


def _random_mgs_lines(m, count, rng):
    """Random lines near the pixels that lie entirely in the MGS, checked by sampling (3.2) along them."""
    out = []
    lo, hi = np.minimum(m.p1, m.p2) - 8, np.maximum(m.p1, m.p2) + 8
    while len(out) < count:
        x, phi = rng.uniform(lo, hi), rng.uniform(0, np.pi)
        a, b = -np.sin(phi), np.cos(phi)
        line = np.array([a, b, -(a * x[0] + b * x[1])])
        if m.contains_line(line):
            t = np.linspace(-300, 300, 1201)[:, None]
            assert in_mgs(x + t * [np.cos(phi), np.sin(phi)], m.p1, m.p2).all()
            out.append(line)
    return out


@pytest.mark.parametrize("p2", GENERAL)
def test_property_10_pieces_and_characteristic_points(p2):
    m = SimplifiedBisector.of([0, 0], p2)
    segments, half_lines = m.pieces()
    assert len(m.points) <= 8 and segments <= 6 and half_lines == 4
    c1, f1 = corner_distances(m.points, m.p1)
    c2, f2 = corner_distances(m.points, m.p2)
    # P_1..P_4 bound C_1 (d(X, C2) = d(X, F1)), P_5..P_8 bound C_2 (d(X, C1) = d(X, F2)), all in the MGS
    assert np.allclose(c2[: m.split], f1[: m.split], atol=1e-12)
    assert np.allclose(c1[m.split :], f2[m.split :], atol=1e-12)
    assert np.all(c2 <= f1 + 1e-12) and np.all(c1 <= f2 + 1e-12)  # (3.2), on its boundary


def test_property_10_reaches_eight_points():
    m = SimplifiedBisector.of([0, 0], [5, 2])
    assert len(m.points) == 8 and m.pieces() == (6, 4)


@pytest.mark.parametrize("p2", GENERAL)
def test_lemma_2_shared_support_lines(p2):
    d1, d5, d6, d10 = SimplifiedBisector.of([0, 0], p2).support_lines()
    assert _same_line(d1, d10) and _same_line(d5, d6)


def test_lemma_2_exception_gives_parallel_lines():
    """a_1 + 0.5 = b_1 − 0.5 (touching columns): D_5 and D_6 are parallel, not the same line."""
    d1, d5, d6, d10 = SimplifiedBisector.of([0, 0], [1, 3]).support_lines()
    assert _parallel(d5, d6) and not _same_line(d5, d6)
    assert _same_line(d1, d10)


@pytest.mark.parametrize("p2", GENERAL[:3])
def test_property_11_every_mgs_line_is_in_a_pencil_or_a_band(p2):
    m = SimplifiedBisector.of([0, 0], p2)
    pencils, bands = m.pencils(), m.bands()
    assert len(pencils) == len(m.points) and bands
    lines = _random_mgs_lines(m, 60, np.random.default_rng(1))
    in_pencil = [any(f.contains(line, 1e-7) for f in pencils) for line in lines]
    in_band = [any(b.contains(line, 1e-7) for b in bands) for line in lines]
    assert all(p or b for p, b in zip(in_pencil, in_band, strict=True))
    # a random line misses the characteristic points, so it is in a band; the pencils' own lines are
    # recognised as such
    assert all(f.contains(line) for f in pencils for line in f.lines(7))


@pytest.mark.parametrize("p2", GENERAL[:4])
def test_pencils_and_bands_hold_only_mgs_lines(p2):
    m = SimplifiedBisector.of([0, 0], p2)
    rng = np.random.default_rng(2)
    for f in m.pencils():
        assert all(m.contains_line(line) for line in f.lines(25))
    for b in m.bands():
        assert all(m.contains_line(line) for line in b.lines(25, rng))


@pytest.mark.parametrize("p2", GENERAL[:3])
def test_property_12_the_pencils_cover_the_mgs(p2):
    m = SimplifiedBisector.of([0, 0], p2)
    pencils = m.pencils()
    rng = np.random.default_rng(3)
    pts = rng.uniform(-8, 14, size=(3000, 2))
    pts = pts[in_mgs(pts, m.p1, m.p2)][:100]
    for x in pts:
        phi = [np.arctan2(*(x - f.point)[::-1]) for f in pencils]
        lines = [(-np.sin(a), np.cos(a), np.sin(a) * x[0] - np.cos(a) * x[1]) for a in phi]
        assert any(f.contains(line, 1e-9) for f, line in zip(pencils, lines, strict=True))


def test_pencil_image_of_a_pixel_is_in_its_annulus():
    """Fig. 3.9a: the reflections of a pixel in the lines of a pencil through P lie in the annulus
    d_min(P, pixel) ≤ |X − P| ≤ d_max(P, pixel)."""
    m = SimplifiedBisector.of([0, 0], [3, 4])
    rng = np.random.default_rng(4)
    pixel = np.array([12.0, 16.0])  # the pixel of Fig. 3.8
    x = pixel + rng.uniform(-0.5, 0.5, size=(400, 2))
    for f in m.pencils():
        r_in, r_out = f.image_radii(pixel)
        images = np.concatenate([reflect_in_line(x, *line) for line in f.lines(15)])
        r = np.linalg.norm(images - f.point, axis=-1)
        assert r_in - 1e-9 <= r.min() and r.max() <= r_out + 1e-9
        assert r.max() - r.min() > 0.5 * (r_out - r_in)  # and fill most of it
