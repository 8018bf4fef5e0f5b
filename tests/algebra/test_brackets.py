"""BracketPolynomial: canonical form, arithmetic, printing, parsing, exact and compiled evaluation."""

import itertools
import random

import numpy as np
import pytest
import sympy

from symnum.algebra.bracket_gc import meet, points
from symnum.algebra.bracket_parse import BracketSyntaxError
from symnum.algebra.brackets import (
    BracketPolynomial,
    bracket,
    compile_polynomial,
    constant,
    dot,
    hyperplane,
    infinity_points,
    parse,
    to_sympy,
)
from symnum.algebra.straighten import straighten


def random_points(names, rank, seed=0, size=50):
    rng = random.Random(seed)
    return {n: tuple(rng.randint(-size, size) for _ in range(rank)) for n in names}


# --- canonical form ---------------------------------------------------------------------------------
def test_bracket_sorts_letters_with_sign_and_vanishes_on_repeats():
    for perm in itertools.permutations("abcd"):
        inversions = sum(1 for i, j in itertools.combinations(range(4), 2) if perm[i] > perm[j])
        assert bracket(*perm) == (-1) ** inversions * bracket("abcd")
    assert bracket("aba") == 0
    assert bracket("abca") == 0
    assert str(bracket("cba")) == "-[abc]"


def test_natural_order_of_multi_letter_names():
    assert str(bracket("p10", "p2", "p1")) == "-[p1,p2,p10]"
    assert bracket("p1,p2,p10") == bracket("p1", "p2", "p10")


def test_arithmetic_is_exact_and_commutative():
    p = parse("[abc][ade] - [abd][ace]")
    q = parse("1/3 [abe][acd] + 2")
    assert p + q == q + p
    assert p * q == q * p
    assert (p + q) * (p - q) == p * p - q * q
    assert 3 * q - 6 == bracket("abe") * bracket("acd")
    assert p**2 == p * p
    assert (q * sympy.Rational(3, 2)).coefficient("abe", "acd") == sympy.Rational(1, 2)
    assert p - p == 0 and not (p - p)


def test_mixing_ranks_is_an_error():
    with pytest.raises(ValueError, match="rank"):
        bracket("abc") + bracket("abcd")
    assert (constant(2, 3) * bracket("abcd")).rank == 4


def test_text_is_never_a_coefficient():
    with pytest.raises(TypeError):
        bracket("abc") * "2"
    with pytest.raises(TypeError):
        BracketPolynomial({((("a", "b", "c"),), ()): "1+1"})


def test_str_and_latex():
    p = parse("[abc][ade] - [abd][ace]")
    assert str(p) == "[abc][ade] - [abd][ace]"
    assert p._repr_latex_() == "$[a\\,b\\,c][a\\,d\\,e] - [a\\,b\\,d][a\\,c\\,e]$"
    assert str(hyperplane("a") * bracket("bcd") ** 2) == "H(a)[bcd]^2"
    assert "\\mathcal{H}(a)" in hyperplane("a")._repr_latex_()
    assert str(2 * dot("b", "a", rank=4)) == "2Q(a,b)"
    assert str(constant(0)) == "0"
    assert repr(bracket("abc")) == "BracketPolynomial('[abc]', rank=3)"


# --- parser -------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "text",
    [
        "[abc][ade] - [abd][ace]",
        "|a,b,c| |a,d,e| - |a b d|*|a c e|",
        "-(-[abc][ade] + [abd][ace])",
        "[abc]*[ade] - 1/1 [abd][ace]",
    ],
)
def test_parse_forms_agree(text):
    assert parse(text) == bracket("abc") * bracket("ade") - bracket("abd") * bracket("ace")


def test_parse_primes_powers_forms():
    p = parse("2[a'bc]^2 - 1/3 H(a)[bcd] + Q(a,b)")
    assert p.coefficient("a'bc", "a'bc") == 2
    assert str(parse("[a1b1c1]")) == "[a1,b1,c1]"
    assert parse("H(x)", rank=4) == hyperplane("x", rank=4)


@pytest.mark.parametrize(
    "text, position, message",
    [
        ("[abc] + [ab", 11, "expected ']'"),
        ("[abc] + ", 8, "unexpected end"),
        ("[abc] $ [abd]", 6, "unexpected '\\$'"),
        ("[abc][abcd]", 5, "bracket of 4 points"),
        ("[abc]^x", 6, "integer exponent"),
        ("[ab-c]", 3, "bad point name"),
        ("(([abc])", 8, "expected '\\)'"),
        ("H(a)", 0, "needs the rank"),
        ("[abc]/0", 5, "unexpected"),
    ],
)
def test_parse_errors_name_the_position(text, position, message):
    with pytest.raises(BracketSyntaxError, match=message) as err:
        parse(text)
    assert err.value.position == position
    assert f"at position {position}" in str(err.value)


def test_parse_refuses_non_text():
    with pytest.raises(TypeError):
        parse(42)


# --- exact evaluation --------------------------------------------------------------------------------
def test_evaluate_is_the_determinant():
    pts = {"a": (1, 2, 3), "b": (4, 5, 6), "c": (7, 8, 10)}
    want = sympy.Matrix([pts["a"], pts["b"], pts["c"]]).T.det()
    assert bracket("abc").evaluate(pts) == want == -3
    assert bracket("bac").evaluate(pts) == 3


def test_evaluate_rationals_and_complex():
    pts = {"a": (sympy.Rational(1, 2), 0, 1), "b": (0, 1, 1), "I": (1, sympy.I, 0)}
    assert bracket("abI").evaluate(pts) == sympy.expand(sympy.Matrix([pts["a"], pts["b"], pts["I"]]).T.det())


def test_hyperplane_is_the_last_coordinate_by_default_and_configurable():
    x = {"x": (3, 5, 7, 11)}
    assert hyperplane("x", rank=4).evaluate(x) == 11
    assert hyperplane("x", rank=4).evaluate(x, H=(1, 0, 2, 0)) == 17
    assert hyperplane("x", rank=3).evaluate({"x": (3, 5, 7)}) == 7
    assert set(infinity_points(3)) == {"∞1", "∞2"}


def test_metric_is_configurable():
    pts = {"a": (1, 2, 3, 4), "b": (5, 6, 7, 8)}
    assert dot("a", "b", rank=4).evaluate(pts) == 5 + 12 + 21
    assert dot("a", "b", rank=4).evaluate(pts, metric=sympy.eye(4)) == 5 + 12 + 21 + 32


def test_missing_point_is_named():
    with pytest.raises(KeyError, match="'c'"):
        bracket("abc").evaluate({"a": (1, 0, 0), "b": (0, 1, 0)})


# --- compiled kernels ---------------------------------------------------------------------------------
PAPPUS_TEXT = None


def pappus_polynomial():
    a, b, c, d, e, f = points("abcdef")
    x, y, z = (a ^ e) & (d ^ b), (a ^ f) & (d ^ c), (b ^ f) & (e ^ c)
    return (x ^ y ^ z).to_brackets()


def test_kernel_agrees_with_exact_evaluation():
    p = pappus_polynomial() + parse("1/7 [abc]^2[def]")
    kernel = compile_polynomial(p)
    assert kernel.points == tuple("abcdef")
    rng = random.Random(3)
    configs = [random_points("abcdef", 3, seed=rng.randint(0, 10**9), size=9) for _ in range(25)]
    arrays = [np.array([cfg[n] for cfg in configs], dtype=float) for n in kernel.points]
    got = kernel(*arrays)
    want = np.array([float(p.evaluate(cfg)) for cfg in configs])
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(kernel(dict(zip(kernel.points, arrays, strict=True))), want, rtol=1e-12)


def test_kernel_with_forms_metric_and_constants():
    p = hyperplane("a", rank=4) * dot("b", "c", rank=4) - bracket("abcd") + dot("a", "d", rank=4)
    metric = sympy.diag(1, 2, 3, 0)
    kernel = p.compile(metric=metric, H=(0, 1, 0, 1))
    cfg = random_points("abcd", 4, seed=7)
    got = kernel(*[np.array(cfg[n], dtype=float) for n in kernel.points])
    assert got.shape == ()
    assert float(got) == pytest.approx(float(p.evaluate(cfg, metric=metric, H=(0, 1, 0, 1))))


def test_kernel_complex_constants():
    p = bracket("abI") * bracket("cdJ")
    consts = {"I": (1, sympy.I, 0), "J": (1, -sympy.I, 0)}
    kernel = compile_polynomial(p, constants=consts)
    assert kernel.points == tuple("abcd")
    cfg = random_points("abcd", 3, seed=2)
    got = kernel(*[np.array(cfg[n], dtype=float) for n in "abcd"])
    want = complex(p.evaluate({**cfg, **consts}))
    assert got == pytest.approx(want)


def test_kernel_batch_of_noisy_points_drifts_with_noise():
    """Collinearity [abc] on noisy collinear points: |value| grows like the noise level."""
    rng = np.random.default_rng(0)
    n = 20000
    t = rng.uniform(-1, 1, size=(3, n))
    base = np.stack([t, 2 * t + 1, np.ones_like(t)], axis=-1)  # points of y = 2x + 1
    kernel = bracket("abc").compile()
    assert np.max(np.abs(kernel(*base))) < 1e-12
    medians = []
    for sigma in (1e-6, 1e-4, 1e-2):
        noisy = base + sigma * rng.standard_normal(base.shape) * np.array([1, 1, 0])
        values = kernel(noisy[0], noisy[1], noisy[2])
        assert values.shape == (n,)
        np.testing.assert_allclose(values, np.linalg.det(np.stack(list(noisy), axis=-1)), atol=1e-12)
        medians.append(np.median(np.abs(values)))
    ratios = np.array(medians[1:]) / np.array(medians[:-1])
    assert np.all((ratios > 30) & (ratios < 300))  # linear in sigma: x100 per step


def test_kernel_shape_errors():
    kernel = bracket("abc").compile()
    with pytest.raises(
        ValueError, match=r"input 'a': expected an array of shape batch \+ \(3,\), got shape \(5, 4\)"
    ):
        kernel(np.zeros((5, 4)), np.zeros((5, 3)), np.zeros((5, 3)))
    with pytest.raises(TypeError):
        kernel(np.zeros(3))


def test_to_sympy_matches_matrix_determinant():
    x = {n: sympy.symbols(f"{n}1:5") for n in "abcd"}
    assert sympy.expand(to_sympy(bracket("abcd"), x) - sympy.Matrix([x[n] for n in "abcd"]).T.det()) == 0


# --- join / meet expansion (Def. 12, corrected Prop. 24) -------------------------------------------------
def test_meet_of_two_lines_in_the_plane():
    a, b, c, d = points("abcd")
    x = (a ^ b) & (c ^ d)
    assert str(x) == "-[bcd] a + [acd] b"
    # x lies on both lines, and is the thesis's point up to sign (spec §1.3)
    assert straighten((x ^ a ^ b).to_brackets()) == 0
    assert straighten((x ^ c ^ d).to_brackets()) == 0


def test_meet_numerically_is_the_intersection():
    a, b, c, d = points("abcd")
    kernel = ((a ^ b) & (c ^ d)).compile()
    pts = {"a": (0, 0, 1), "b": (2, 2, 1), "c": (0, 2, 1), "d": (2, 0, 1)}  # diagonals of a square
    x = kernel(*[np.array(pts[n], float) for n in "abcd"])
    np.testing.assert_allclose(x / x[2], [1, 1, 1])


def test_line_meets_plane_in_space():
    a, b, c, d, e = points("abcde", rank=4)
    x = (a ^ b) & (c ^ d ^ e)
    assert x.step == 1
    assert straighten((x ^ c ^ d ^ e).to_brackets()) == 0
    plane_line = (a ^ b ^ c) & (d ^ e ^ points("f", rank=4)[0])
    assert plane_line.step == 2


@pytest.mark.parametrize("rank", [3, 4])
def test_def12_equals_corrected_prop24_and_printed_is_off_by_sign(rank):
    names = "abcdefgh"
    for k in range(1, rank + 1):
        for h in range(1, rank + 1):
            if k + h < rank:
                continue
            pts = points(names[: k + h], rank=rank)
            x, y = pts[0], pts[k]
            for p in pts[1:k]:
                x = x ^ p
            for p in pts[k + 1 :]:
                y = y ^ p
            a_split = meet(x, y)
            assert a_split.equivalent(meet(x, y, form="B"))
            sign = (-1) ** ((rank - k) * (k + h - rank))
            assert a_split.equivalent(sign * meet(x, y, form="B-printed"))


def test_graded_commutativity_of_the_meet():
    a, b, c, d, e = points("abcde", rank=4)
    x, y = a ^ b, c ^ d ^ e  # steps 2 and 3 in rank 4: sign (-1)^((4-2)(4-3)) = 1
    assert meet(y, x).equivalent(meet(x, y))
    u, v = a ^ b ^ c, points("d", rank=4)[0] ^ e ^ points("f", rank=4)[0]
    assert meet(v, u).equivalent(-meet(u, v))  # (-1)^((4-3)(4-3)) = -1
