"""The multivector core: construction, storage, text, batches against exact instances, errors."""

import itertools
from fractions import Fraction

import numpy as np
import pytest
import sympy

from symnum.algebra import Algebra, Multivector, bracket


def test_blade_names_and_canonical_order():
    alg = Algebra(4)
    assert alg.blade_names() == [
        "e", "e1", "e2", "e3", "e4", "e12", "e13", "e14", "e23", "e24", "e34",
        "e123", "e124", "e134", "e234", "e1234",
    ]  # fmt: skip
    assert alg.e12 * alg.e12 == -1
    assert alg.e2 * alg.e1 == -alg.e12
    assert alg.blade(3, 1, 2) == alg.e123
    assert Algebra(3) is Algebra(signature=(3, 0, 0)) is Algebra(metric=[1, 1, 1])
    assert Algebra(metric=[0, 1, 1, 1], start=0).blade_names(1) == ["e0", "e1", "e2", "e3"]
    assert Algebra(10).blade_names(2)[:2] == ["e1_2", "e1_3"]
    with pytest.raises(AttributeError, match="e5"):
        alg.e5  # noqa: B018


def test_signatures():
    alg = Algebra(signature=(1, 1, 1))
    assert [(b * b) for b in (alg.e1, alg.e2, alg.e3)] == [1, -1, 0]
    assert repr(alg) == "Algebra(signature=(1, 1, 1))"


def test_sparse_storage_and_coefficients():
    alg = Algebra(5)
    m = 3 * alg.e12 + alg.e345
    assert m.masks == (0b00011, 0b11100)
    assert m.values == (3, 1)
    assert m.grade(2).coefficients() == [3, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    assert m.grade(3).coefficients()[-1] == 1
    assert m.grade(4).coefficients() == [0] * 5
    assert (m - m).masks == ()
    assert m["e12"] == 3 and m["e13"] == 0
    floats = alg.vector(np.arange(10.0).reshape(2, 5))
    got = floats.grade(1).coefficients()
    assert isinstance(got, np.ndarray) and got.shape == (2, 5)
    assert np.array_equal(got, np.arange(10.0).reshape(2, 5))
    assert floats.grade(2).coefficients().shape == (2, 10)


def test_exact_coefficient_types_stay_exact():
    alg = Algebra(3)
    x = sympy.Symbol("x")
    v = alg.vector([Fraction(1, 2), x, 2])
    w = v * v
    assert w.exact and w.coefficients() == [Fraction(1, 4) + x**2 + 4]
    assert isinstance((alg.vector([1, 2, 3]).inverse()).values[0], Fraction)
    assert bracket([Fraction(1, 2), 0], [0, Fraction(2, 3)]) == Fraction(1, 3)


def test_scalars_mix_from_both_sides():
    alg = Algebra(2)
    x = sympy.Symbol("x")
    assert 2 * alg.e1 == alg.e1 * 2 == alg.e1 + alg.e1
    assert x * alg.e1 == alg.vector([x, 0])
    assert Fraction(1, 2) * alg.e1 == alg.e1 / 2
    batch = np.array([1.0, 2.0]) * alg.e1
    assert batch.batch_shape == (2,)
    assert (1 + alg.e12) - 1 == alg.e12


def test_text_and_latex():
    alg = Algebra(3)
    x = sympy.Symbol("x")
    m = 1 - 2 * alg.e1 + (x + 1) * alg.e23
    assert str(m) == "1 - 2*e1 + (x + 1)*e23"
    assert repr(alg.scalar(0)) == "Multivector(Algebra(3): 0)"
    assert m._repr_latex_() == r"$1 - 2 e_{1} + \left(x + 1\right) e_{23}$"
    assert alg.vector([Fraction(1, 2), 0, 0])._repr_latex_() == r"$\frac{1}{2} e_{1}$"
    batch = alg.vector(np.ones((5, 3)))
    assert "batch (5,)" in batch._repr_latex_() and "batch (5,)" in repr(batch)


def random_batch(alg, shape, grades, rng):
    masks = [m for m in alg.blade_masks if bin(m).count("1") in grades]
    values = {m: rng.integers(-5, 6, size=shape).astype(float) for m in masks}
    return Multivector(alg, values)


def instance(m, index):
    """The exact (int) multivector at one batch index."""
    return Multivector(m.algebra, {k: int(v[index]) for k, v in zip(m.masks, m.values, strict=True)})


OPERATIONS = {
    "geometric": lambda a, b: a * b,
    "outer": lambda a, b: a ^ b,
    "meet": lambda a, b: a & b,
    "left": lambda a, b: a.left_contraction(b),
    "right": lambda a, b: a.right_contraction(b),
    "scalar": lambda a, b: a.scalar_product(b),
    "sum": lambda a, b: a + 2 * b,
    "reverse-dual-hodge": lambda a, b: a.reverse().dual() - b.involute().hodge() + a.conjugate(),
    "sandwich": lambda a, b: (a.grade(0) + a.grade(2)) >> b.grade(1),
}


@pytest.mark.parametrize("shape", [(5,), (2, 3)])
@pytest.mark.parametrize("name", OPERATIONS)
def test_batches_agree_with_exact_instances(shape, name):
    alg, rng = Algebra(signature=(3, 1)), np.random.default_rng(len(shape) + len(name))
    a, b = random_batch(alg, shape, {0, 1, 2}, rng), random_batch(alg, shape, {1, 3}, rng)
    result = OPERATIONS[name](a, b)
    assert result.batch_shape == shape
    for index in itertools.product(*(range(s) for s in shape)):
        expected = OPERATIONS[name](instance(a, index), instance(b, index))
        got = Multivector(alg, {m: v[index] for m, v in zip(result.masks, result.values, strict=True)})
        assert got == expected, (name, index)


def test_batch_broadcasts_with_a_single_instance():
    alg = Algebra(3)
    batch = alg.vector(np.random.default_rng(0).normal(size=(4, 3)))
    single = alg.vector([1.0, 0.0, 0.0])
    assert (batch ^ single).batch_shape == (4,)
    assert np.allclose((single * batch).grade(0).coefficients()[:, 0], batch.grade(1).coefficients()[:, 0])


def test_errors_name_both_operands():
    a3, a4 = Algebra(3), Algebra(4)
    with pytest.raises(
        TypeError,
        match=r"left operand is a multivector of Algebra\(3\).*right operand a multivector of Algebra\(4\)",
    ):
        a3.e1 * a4.e1
    for op in (
        lambda x, y: x ^ y,
        lambda x, y: x & y,
        lambda x, y: x + y,
        lambda x, y: x.left_contraction(y),
    ):
        with pytest.raises(TypeError, match=r"Algebra\(4\).*Algebra\(3\)"):
            op(a4.e1, a3.e2)
    x, y = a3.vector(np.ones((5, 3))), a3.vector(np.ones((2, 3, 3)))
    with pytest.raises(ValueError, match=r"batch shapes do not broadcast.*\(5,\).*\(2, 3\)"):
        x * y
    with pytest.raises(ValueError, match=r"needs 3 grade-1 coefficients, got shape \(2,\)"):
        a3.vector([1, 2])
    with pytest.raises(ValueError, match="needs 3 grade-1"):
        a3.vector(np.ones((5, 4)))
    with pytest.raises(ValueError, match="needs 3 vectors, got 2"):
        bracket(a3.e1, a3.e2)
    with pytest.raises(TypeError, match=r"unsupported operands: left multivector of Algebra\(3\).*right str"):
        a3.e1 * "e2"
    with pytest.raises(TypeError, match="exactly one of"):
        Algebra(3, signature=(3, 0))
    with pytest.raises(ValueError, match="symmetric"):
        Algebra(metric=[[1, 2], [0, 1]])
    with pytest.raises(TypeError, match="even or odd"):
        (1 + a3.e1) >> a3.e2
    with pytest.raises(TypeError, match="ambiguous"):
        bool(a3.e1)


def test_generated_code_is_cached_per_support_pair():
    alg = Algebra(6)
    a, b = alg.vector([1, 2, 3, 4, 5, 6]), alg.e123 + alg.e456
    c = 2 * alg.e123 + 3 * alg.e456
    before = len(alg._cache)
    a * b
    middle = len(alg._cache)
    a * c  # same supports: no new code
    assert middle == before + 1 and len(alg._cache) == middle
    code = alg._product_code("geometric", a.masks, b.masks)
    assert "for " not in code.source  # straight-line


def test_coefficient_array_sandwich_ignores_zero_blades():
    # Issue 8 bug (b): exact arrays store non-zero blades only; a float array keeps its zero blades, and the
    # versor parity is read from the blades with a value.
    alg = Algebra(3)
    exact = alg.multivector([1, 0, 0, 0, 2, 0, 0, 0])
    assert exact.masks == (0, 3)
    assert (exact >> alg.e1) == alg.vector([-3, -4, 0])
    floats = alg.multivector(np.array([1.0, 0, 0, 0, 2.0, 0, 0, 0]))
    assert len(floats.masks) == 8
    assert (floats >> alg.e1) == alg.vector([-3, -4, 0])
    batch = alg.multivector(np.array([[1.0, 0, 0, 0, 2.0, 0, 0, 0], [0.0, 0, 0, 0, 0, 0, 1, 0]]))
    assert np.allclose((batch >> alg.e1).coefficients(), [[-3, -4, 0], [1, 0, 0]])
    mixed = alg.multivector(np.array([1.0, 0.5, 0, 0, 2.0, 0, 0, 0]))
    with pytest.raises(TypeError, match="even or odd"):
        mixed >> alg.e1


def test_single_float_sandwich_equals_each_row_of_the_batched_one():
    # The one-instance path (float coefficients, no arrays) runs the same generated code as a batch: the
    # values must agree to the last bit, and a zero float blade (an odd one, e1) does not change the parity.
    alg = Algebra(signature=(4, 1))
    rng = np.random.default_rng(5)
    a, b, x = rng.normal(size=(3, 4, 5))
    a[:, 4], b[:, 4] = 0.5 * a[:, 0], 0.5 * b[:, 0]  # spacelike vectors: a unit rotor a b / |a||b|
    batch = alg.vector(a) * alg.vector(b)
    batch = batch * (1 / np.sqrt(batch.norm2()))
    out = (batch >> alg.vector(x)).coefficients()
    for k in range(4):
        rotor = Multivector(alg, {m: float(v[k]) for m, v in zip(batch.masks, batch.values, strict=True)})
        single = rotor >> alg.vector([float(t) for t in x[k]])
        np.testing.assert_array_equal(single.coefficients(), out[k])
        padded = Multivector(alg, {**dict(zip(rotor.masks, rotor.values, strict=True)), alg.e1.masks[0]: 0.0})
        np.testing.assert_array_equal((padded >> alg.vector(x[k].tolist())).coefficients(), out[k])
    assert alg._parity(rotor.masks) == 0 and alg._parity(alg.e1.masks) == 1
    assert alg._parity((0, 1)) is None


def test_zero_tests_are_the_coefficient_contexts():
    """Exact coefficients are zero when their expansion is (a polynomial identity, not a trigonometric one);
    the non-scalar part of a numeric A Ã below 1e-9 of its scalar part (whatever the units), the scalar part
    itself below 1e-9."""
    import mpmath

    alg = Algebra(3)
    x = sympy.Symbol("x")
    assert alg.vector([(x + 1) ** 2, 0, 0]) == alg.vector([x**2 + 2 * x + 1, 0, 0])
    assert not alg.vector([sympy.sin(x) ** 2 + sympy.cos(x) ** 2, 0, 0]) == alg.vector([1, 0, 0])
    rotor = 1e6 * (np.cos(0.3) + np.sin(0.3) * alg.e12)  # A Ã = 1e12: rounding errors of ~1e-4
    assert rotor * rotor.inverse() == 1
    for scale in (1e-3, 1.0, 1e6):
        near = scale * (alg.e1 + 2.5e-10 * alg.e12)  # A Ã = scale² (1 + ε²) − scale² · 2ε e2, 2ε = 5e-10
        assert np.isclose((near * near.inverse())["e"], 1.0, rtol=1e-12)
        with pytest.raises(ValueError, match="A\\*~A is not a scalar"):
            (scale * (alg.e1 + 1e-3 * alg.e12)).inverse()
    with pytest.raises(ValueError, match="A\\*~A = 0"):
        (1e-5 * alg.e1).inverse()  # A Ã = 1e-10
    with mpmath.workdps(30):
        mp = alg.vector([mpmath.mpf(3), 4, 0])
        assert mp * mp.inverse() == 1 and mp.inverse()["e1"] == mpmath.mpf(3) / 25
    with pytest.raises(ValueError, match="A\\*~A = 0"):
        alg.vector(np.array([[1.0, 0, 0], [0, 0, 0]])).inverse()  # zero for one element of the batch
