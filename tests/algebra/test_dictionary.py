"""The bracket dictionary (spec §1.5) with the corrected lemmas (spec §12): checks of spec §11.2, items 6-12.

Every "zero on a constructed configuration" check is exact (rational, or sympy-exact for the circular
points); every "non-zero" check is on a random rational configuration with a fixed seed.
"""

import random

import pytest
import sympy

from symnum.algebra import dictionary as gd
from symnum.algebra.bracket_gc import points
from symnum.algebra.brackets import to_sympy
from symnum.algebra.straighten import is_identity, straighten

R = sympy.Rational


def rng_for(seed):
    return random.Random(seed)


def rand_vec(rng, n, size=20):
    return tuple(rng.randint(-size, size) for _ in range(n))


def homogeneous(affine, rng):
    """Homogeneous coordinates of an affine point, with a random non-zero scale (projective freedom)."""
    s = rng.choice([-3, -2, -1, 1, 2, 5])
    return tuple(s * sympy.sympify(x) for x in affine) + (s,)


def combo(rng, *vectors):
    """A random non-trivial integer combination of vectors."""
    coeffs = [rng.choice([-3, -2, -1, 1, 2, 3]) for _ in vectors]
    return tuple(sum(c * v[i] for c, v in zip(coeffs, vectors, strict=True)) for i in range(len(vectors[0])))


def symbolic(names, rank):
    return {n: sympy.symbols(f"{n}_1:{rank + 1}") for n in names}


# --- item 6: Cramer relation and Lemma 8 ----------------------------------------------------------------
def test_cramer_relation_is_identically_zero():
    expr = gd.cramer_relation(*"abce")
    assert expr.is_zero()
    coords = expr.plucker(symbolic("abce", 3))
    assert all(sympy.expand(c) == 0 for c in coords)


def test_lemma8_corrected_sign_expands_to_zero_printed_does_not():
    x = symbolic("abcef", 3)
    fixed, printed = gd.collinearity_identity(*"abcef"), gd.collinearity_identity(*"abcef", printed=True)
    assert sympy.expand(to_sympy(fixed, x)) == 0
    assert sympy.expand(to_sympy(printed, x)) != 0
    assert is_identity(fixed) and not is_identity(printed)


def test_lemma8_collinearity_both_forms():
    rng = rng_for(8)
    a, b, e, f = (rand_vec(rng, 3) for _ in range(4))
    cfg = {"a": a, "b": b, "c": combo(rng, a, b), "e": e, "f": f}
    assert gd.collinear(*"abc").evaluate(cfg) == 0
    assert gd.collinear(*"abcef").evaluate(cfg) == 0
    cfg["c"] = rand_vec(rng, 3)
    assert gd.collinear(*"abc").evaluate(cfg) != 0
    assert gd.collinear(*"abcef").evaluate(cfg) != 0


# --- item 7: Lemma 9 --------------------------------------------------------------------------------------
def test_lemma9_minus_vanishes_on_concurrent_lines_plus_does_not():
    rng = rng_for(9)
    o = rand_vec(rng, 3)
    cfg = {}
    for p, q in ("ab", "cd", "ef"):
        cfg[p] = rand_vec(rng, 3)
        cfg[q] = combo(rng, cfg[p], o)
    assert gd.concurrent(*"abcdef").evaluate(cfg) == 0
    assert gd.concurrent(*"abcdef", printed=True).evaluate(cfg) != 0
    cfg["f"] = rand_vec(rng, 3)
    assert gd.concurrent(*"abcdef").evaluate(cfg) != 0


def test_lemma9_is_the_bracket_of_the_meet():
    a, b, c, d, e, f = points("abcdef")
    x = (c ^ d) & (e ^ f)
    assert is_identity((a ^ b ^ x).to_brackets() - gd.concurrent(*"abcdef"))


# --- item 8: Lemma 10 -------------------------------------------------------------------------------------
def test_lemma10_cross_ratio_values():
    rng = rng_for(10)
    p0, p1, e = rand_vec(rng, 3), rand_vec(rng, 3), rand_vec(rng, 3)
    cfg = {
        n: tuple(x + t * y for x, y in zip(p0, p1, strict=True))
        for n, t in zip("abcd", (2, 5, -3, 7), strict=True)
    }
    cfg["e"] = e
    assert gd.cross_ratio(*"abcde").evaluate(cfg) == 4
    assert gd.cross_ratio(*"abcde", convention="classical").evaluate(cfg) == R(1, 4)
    cfg["e"] = rand_vec(rng, 3)  # any E off the line gives the same value
    assert gd.cross_ratio(*"abcde").evaluate(cfg) == 4


def test_lemma10_second_form_times_first_is_one():
    rng = rng_for(11)
    p1, p2, p3, p4, c, d = points(["p1", "p2", "p3", "p4", "c", "d"])
    a_point = (p1 ^ p2) & (c ^ d)
    b_point = (p3 ^ p4) & (c ^ d)
    first = gd.cross_ratio(a_point, b_point, "c", "d", "e")
    second = gd.cross_ratio_on_line("p1", "p2", "p3", "p4", "c", "d")
    printed = gd.cross_ratio_on_line("p1", "p2", "p3", "p4", "c", "d", printed=True)
    for _ in range(3):
        cfg = {n: rand_vec(rng, 3) for n in ["p1", "p2", "p3", "p4", "c", "d", "e"]}
        value = first.evaluate(cfg)
        assert value != 1
        assert (first * second.reciprocal()).evaluate(cfg) == 1  # second form == first form
        assert printed.evaluate(cfg) * value == 1  # the printed second form is the reciprocal


def test_harmonic_value_is_convention_independent():
    cfg = {"a": (0, 0, 1), "b": (2, 0, 1), "c": (1, 0, 1), "d": (1, 0, 0), "e": (0, 1, 1)}  # d at infinity
    assert gd.cross_ratio(*"abcde").evaluate(cfg) == -1
    assert gd.cross_ratio(*"abcde", convention="classical").evaluate(cfg) == -1


# --- Lemma 11: conic --------------------------------------------------------------------------------------
def test_lemma11_conic_through_five_points():
    rng = rng_for(111)
    m = sympy.Matrix(3, 3, lambda i, j: rng.randint(-5, 5))
    assert m.det() != 0
    ts = (0, 1, -1, 2, R(1, 3), -3)
    cfg = {n: tuple(m * sympy.Matrix([t * t, t, 1])) for n, t in zip("abcdef", ts, strict=True)}
    assert gd.conic(*"abcdef").evaluate(cfg) == 0
    cfg["f"] = rand_vec(rng, 3)
    assert gd.conic(*"abcdef").evaluate(cfg) != 0


# --- item 9: Lemma 12 and Lemma 13 --------------------------------------------------------------------------
def test_lemma12_printed_expression_is_abcd_times_efgh():
    diff = gd.coplanar_expansion(*"abcdefgh") - gd.coplanar(*"abcd") * gd.coplanar(*"efgh")
    assert straighten(diff) == 0
    x = symbolic("abcdefgh", 4)
    assert sympy.expand(to_sympy(diff, x)) == 0
    assert not is_identity(gd.coplanar_expansion(*"abcdefgh"))  # printed "identically 0" is false


def test_lemma12_coplanar():
    rng = rng_for(12)
    a, b, c = (rand_vec(rng, 4) for _ in range(3))
    cfg = {"a": a, "b": b, "c": c, "d": combo(rng, a, b, c)}
    cfg.update({n: rand_vec(rng, 4) for n in "efgh"})
    assert gd.coplanar(*"abcd").evaluate(cfg) == 0
    assert gd.coplanar_expansion(*"abcdefgh").evaluate(cfg) == 0
    cfg["d"] = rand_vec(rng, 4)
    assert gd.coplanar_expansion(*"abcdefgh").evaluate(cfg) != 0


def test_lemma13_four_concurrent_planes():
    rng = rng_for(13)
    o = rand_vec(rng, 4)
    cfg = {}
    for x, y, z in ("abc", "def", "ghi", "jkl"):
        cfg[x], cfg[y] = rand_vec(rng, 4), rand_vec(rng, 4)
        cfg[z] = combo(rng, cfg[x], cfg[y], o)  # every plane passes through o
    assert gd.concurrent_planes(*"abcdefghijkl").evaluate(cfg) == 0
    cfg["l"] = rand_vec(rng, 4)
    assert gd.concurrent_planes(*"abcdefghijkl").evaluate(cfg) != 0


def test_lemma13_is_the_meet_of_three_planes_on_the_fourth():
    pts = points("abcdefghijkl", rank=4)
    a, b, c, d, e, f, g, h, i, j, k, l = pts  # noqa: E741
    common = (a ^ b ^ c) & (d ^ e ^ f) & (g ^ h ^ i)
    on_fourth = (common ^ j ^ k ^ l).to_brackets()
    rng = rng_for(131)
    cfg = {n: rand_vec(rng, 4, size=5) for n in "abcdefghijkl"}
    ratio = sympy.Rational(gd.concurrent_planes(*"abcdefghijkl").evaluate(cfg), on_fourth.evaluate(cfg))
    assert ratio in (1, -1)


# --- Lemmas 14, 15 (affine plane) ---------------------------------------------------------------------------
def parallel_configuration(rng):
    a, b, c = (rand_vec(rng, 2) for _ in range(3))
    s = rng.choice([-2, R(1, 2), 3])
    d = tuple(ci + s * (bi - ai) for ai, bi, ci in zip(a, b, c, strict=True))
    return {n: homogeneous(p, rng) for n, p in zip("abcd", (a, b, c, d), strict=True)}


@pytest.mark.parametrize("form", ["hyperplane", "points"])
def test_lemma14_parallel_lines(form):
    rng = rng_for(14)
    cfg = parallel_configuration(rng)
    assert gd.parallel(*"abcd", form=form).evaluate(cfg) == 0
    # I, J: any two points spanning the line at infinity
    cfg_ij = {**cfg, "I": (*rand_vec(rng, 2), 0), "J": (*rand_vec(rng, 2), 0)}
    assert gd.parallel(*"abcd", H="IJ", form=form).evaluate(cfg_ij) == 0
    cfg["d"] = rand_vec(rng, 3)
    assert gd.parallel(*"abcd", form=form).evaluate(cfg) != 0


def test_lemma14_three_forms_agree_up_to_a_factor():
    """All three forms are the same condition: (AB), (CD), (IJ) concurrent."""
    by_points = gd.parallel(*"abcd", H="IJ", form="points")
    by_brackets = gd.parallel(*"abcd", H="IJ")
    a, b, c, d, i, j = points("abcdIJ")
    meet_form = (((a ^ b) & (c ^ d)) ^ i ^ j).to_brackets()
    assert is_identity(by_brackets - meet_form) or is_identity(by_brackets + meet_form)
    assert is_identity(by_points - meet_form) or is_identity(by_points + meet_form)


def test_lemma15_midpoint():
    rng = rng_for(15)
    a, b = rand_vec(rng, 2), rand_vec(rng, 2)
    c = tuple(R(x + y, 2) for x, y in zip(a, b, strict=True))
    cfg = {n: homogeneous(p, rng) for n, p in zip("abc", (a, b, c), strict=True)}
    for _ in range(3):  # for every E
        cfg["e"] = rand_vec(rng, 3)
        assert gd.midpoint(*"abce").evaluate(cfg) == 0
    cfg_ij = {**cfg, "I": (*rand_vec(rng, 2), 0), "J": (*rand_vec(rng, 2), 0)}
    assert gd.midpoint(*"abce", H="IJ").evaluate(cfg_ij) == 0
    cfg["c"] = homogeneous(rand_vec(rng, 2), rng)
    assert gd.midpoint(*"abce").evaluate(cfg) != 0


def test_lemma15_midpoint_with_another_line_at_infinity():
    """𝓗 configurable: in the chart h·X = 1 the midpoint is (A + B)/2 for h·A = h·B = 1."""
    h = (1, 2, 3)
    a, b, e = (1, 0, 0), (0, -1, 1), (4, 1, 7)  # h·a = h·b = 1
    c = tuple(R(x + y, 2) for x, y in zip(a, b, strict=True))
    cfg = {"a": a, "b": b, "c": c, "e": e}
    assert gd.midpoint(*"abce").evaluate(cfg, H=h) == 0
    assert gd.midpoint(*"abce").evaluate(cfg) != 0  # not the midpoint in the default chart


# --- item 10: Lemma 16, and Lemma 17 (affine space) ---------------------------------------------------------
def parallel_planes_configuration(rng):
    p, u, v = rand_vec(rng, 3), rand_vec(rng, 3), rand_vec(rng, 3)
    q = rand_vec(rng, 3)
    plane1 = [
        p,
        tuple(x + y for x, y in zip(p, u, strict=True)),
        tuple(x + 2 * y for x, y in zip(p, v, strict=True)),
    ]
    plane2 = [
        q,
        tuple(x - y + z for x, y, z in zip(q, u, v, strict=True)),
        tuple(x + 3 * z for x, z in zip(q, v, strict=True)),
    ]
    return {n: homogeneous(x, rng) for n, x in zip("abcdef", plane1 + plane2, strict=True)}


def test_lemma16_printed_is_identically_zero():
    assert gd.parallel_planes_printed(*"abcdef") == 0
    assert straighten(gd.parallel_planes_printed(*"abcdef", H="ijk")) == 0
    rng = rng_for(16)
    cfg = {n: rand_vec(rng, 4) for n in "abcdefijk"}
    assert gd.parallel_planes_printed(*"abcdef").evaluate(cfg) == 0  # random, non-parallel planes


def test_lemma16_fixed_pair_vanishes_exactly_on_parallel_planes():
    rng = rng_for(161)
    cfg = parallel_planes_configuration(rng)
    assert [p.evaluate(cfg) for p in gd.parallel_planes(*"abcdef")] == [0, 0]
    cfg["f"] = rand_vec(rng, 4)
    values = [p.evaluate(cfg) for p in gd.parallel_planes(*"abcdef")]
    assert all(v != 0 for v in values)


def test_lemma17_parallel_lines_in_space():
    rng = rng_for(17)
    a, b, c = (rand_vec(rng, 3) for _ in range(3))
    d = tuple(ci + 3 * (bi - ai) for ai, bi, ci in zip(a, b, c, strict=True))
    cfg = {n: homogeneous(p, rng) for n, p in zip("abcd", (a, b, c, d), strict=True)}
    condition = gd.parallel_lines_space(*"abcd")
    for _ in range(3):  # a 3-extensor equation: zero for every X
        cfg["x"] = rand_vec(rng, 4)
        assert condition.evaluate(cfg) == 0
    assert gd.coplanar(*"abcd").evaluate(cfg) == 0  # implied
    cfg["d"] = rand_vec(rng, 4)
    assert condition.evaluate(cfg) != 0


# --- item 11: Lemma 18 and the Euclidean plane --------------------------------------------------------------
def angle_configuration(theta_ab, theta_cd):
    a, c = (0, 0, 1), (1, 2, 1)
    b = (sympy.cos(theta_ab), sympy.sin(theta_ab), 1)
    d = (1 + sympy.cos(theta_cd), 2 + sympy.sin(theta_cd), 1)
    return {"a": a, "b": b, "c": c, "d": d, **gd.circular_points()}


def test_lemma18_laguerre_value():
    cfg = angle_configuration(R(3, 10), R(11, 10))
    value = complex(sympy.N(gd.angle_ratio(*"abcd").evaluate(cfg), 30))
    assert value == pytest.approx(complex(sympy.N(sympy.exp(sympy.I * R(16, 10)))), abs=1e-15)
    assert value == pytest.approx(-0.0292 + 0.99957j, abs=5e-5)


def test_lemma18_corrected_statement_vanishes_printed_does_not():
    cfg = angle_configuration(R(3, 10), R(11, 10))
    alpha = R(8, 10)  # from (AB) to (CD)
    fixed = complex(sympy.N(gd.angle(*"abcd", alpha).evaluate(cfg), 30))
    printed = complex(sympy.N(gd.angle(*"abcd", alpha, printed=True).evaluate(cfg), 30))
    assert abs(fixed) < 1e-25
    assert abs(printed) > 0.1
    assert abs(complex(sympy.N(gd.angle(*"abcd", -alpha, printed=True).evaluate(cfg), 30))) < 1e-25


def test_orthogonality_in_the_plane():
    cfg = {"a": (0, 0, 1), "b": (2, 1, 1), "c": (5, 5, 1), "d": (8, 14, 2), **gd.circular_points()}
    assert gd.orthogonal(*"abcd").evaluate(cfg) == 0
    cfg["d"] = (3, 1, 1)
    assert gd.orthogonal(*"abcd").evaluate(cfg) != 0


def test_lemma19_cocyclic():
    rng = rng_for(19)
    center, radius = rand_vec(rng, 2), 3
    cfg = {}
    for n, t in zip("abcd", (0, 1, R(-1, 2), 3), strict=True):
        x = (1 - t * t) / sympy.sympify(1 + t * t)
        y = 2 * t / sympy.sympify(1 + t * t)
        cfg[n] = homogeneous((center[0] + radius * x, center[1] + radius * y), rng)
    cfg.update(gd.circular_points())
    assert gd.cocyclic(*"abcd").evaluate(cfg) == 0
    cfg["d"] = homogeneous(rand_vec(rng, 2), rng)
    assert gd.cocyclic(*"abcd").evaluate(cfg) != 0


# --- item 12: Lemmas 20, 21 (Euclidean space) ---------------------------------------------------------------
def cross(u, v):
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def test_lemma20_orthogonal_lines():
    rng = rng_for(20)
    u, w = rand_vec(rng, 3), rand_vec(rng, 3)
    v = cross(u, w)
    a, c = rand_vec(rng, 3), rand_vec(rng, 3)
    b = tuple(x + y for x, y in zip(a, u, strict=True))
    d = tuple(x + y for x, y in zip(c, v, strict=True))
    cfg = {n: homogeneous(p, rng) for n, p in zip("abcd", (a, b, c, d), strict=True)}
    assert gd.orthogonal_lines(*"abcd").evaluate(cfg) == 0
    cfg["d"] = rand_vec(rng, 4)
    assert gd.orthogonal_lines(*"abcd").evaluate(cfg) != 0


def test_lemma20_with_another_metric():
    """𝓠 configurable: orthogonality for the metric M means uᵀ M v = 0."""
    rng = rng_for(201)
    m = sympy.diag(2, 3, 5)
    u, w = sympy.Matrix(rand_vec(rng, 3)), sympy.Matrix(rand_vec(rng, 3))
    v = m.inv() * u.cross(w)
    a = sympy.Matrix(rand_vec(rng, 3))
    c = sympy.Matrix(rand_vec(rng, 3))
    cfg = {n: homogeneous(tuple(p), rng) for n, p in zip("abcd", (a, a + u, c, c + v), strict=True)}
    metric = sympy.diag(2, 3, 5, 0)
    assert gd.orthogonal_lines(*"abcd").evaluate(cfg, metric=metric) == 0
    assert gd.orthogonal_lines(*"abcd").evaluate(cfg) != 0


def orthogonal_planes_configuration(rng):
    n1, w = rand_vec(rng, 3), rand_vec(rng, 3)
    n2 = cross(n1, w)
    cfg = {}
    for names, n in (("abc", n1), ("def", n2)):
        p = rand_vec(rng, 3)
        d1, d2 = cross(n, rand_vec(rng, 3)), cross(n, rand_vec(rng, 3))
        pts = (
            p,
            tuple(x + y for x, y in zip(p, d1, strict=True)),
            tuple(x - y for x, y in zip(p, d2, strict=True)),
        )
        cfg.update({name: homogeneous(x, rng) for name, x in zip(names, pts, strict=True)})
    return cfg


def test_lemma21_sign_patterns():
    rng = rng_for(21)
    for _ in range(3):
        cfg = orthogonal_planes_configuration(rng)
        assert gd.orthogonal_planes(*"abcdef").evaluate(cfg) == 0
        assert gd.orthogonal_planes(*"abcdef", printed=True).evaluate(cfg) != 0
    cfg["f"] = rand_vec(rng, 4)
    assert gd.orthogonal_planes(*"abcdef").evaluate(cfg) != 0
    assert gd.ORTHOGONAL_PLANES_SIGNS == tuple(tuple((-1) ** (i + j) for j in range(3)) for i in range(3))


# --- compiled dictionary entries ----------------------------------------------------------------------------
def test_dictionary_entries_compile():
    import numpy as np

    rng = rng_for(99)
    cfg = orthogonal_planes_configuration(rng)
    p = gd.orthogonal_planes(*"abcdef")
    kernel = p.compile()
    got = kernel(*[np.array([float(x) for x in cfg[n]]) for n in kernel.points])
    assert abs(float(got)) < 1e-6 * max(
        1.0, float(abs(gd.orthogonal_planes(*"abcdef", printed=True).evaluate(cfg)))
    )
    cfg["f"] = rand_vec(rng, 4)
    got = kernel(*[np.array([float(x) for x in cfg[n]]) for n in kernel.points])
    assert float(got) == pytest.approx(float(p.evaluate(cfg)))
