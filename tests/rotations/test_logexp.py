"""Rotor exp/log of non-simple bivectors (invariant decomposition, Richard 2011 §1 Prop. 3, spec §1, §4).

Exact (sympy) in 4D and 6D, mpmath at 100 digits in 4D–8D, float batches against the matrix route
(``scipy.linalg.expm``/``logm``); isoclinic, zero and near-π components.
"""

import warnings

import mpmath
import numpy as np
import pytest
import scipy.linalg
import sympy

from symnum.algebra import Algebra, rotor, rotor_to_matrix
from symnum.rotations import bivector_split, rotor_exp, rotor_log

pi = sympy.pi


def _exact_zero(mv):
    # simplify proves most zeros; nested radicals (cos(π/8) = sqrt(2 + √2)/2) may need sympy's equals
    return all(sympy.simplify(v) == 0 or v.equals(0) for v in mv.values)


def _check_split(b, parts):
    alg = b.algebra
    assert _exact_zero(sum(parts, alg.scalar(0)) - b)
    for i, p in enumerate(parts):
        assert _exact_zero(p * p - (p * p).grade(0))  # simple
        for q in parts[i + 1 :]:
            assert _exact_zero(p * q - q * p)  # commuting


def _cayley(alg, skew):
    """A rational rotation matrix (Cayley transform of a rational skew matrix) as a frame of vectors."""
    n = alg.n
    a = sympy.Matrix(skew)
    q = (sympy.eye(n) - a) * (sympy.eye(n) + a).inv()
    return [alg.vector(list(q[:, j])) for j in range(n)]


def _rational_bivector(alg, skew, alphas):
    """``Σ α_i f_{2i−1} ∧ f_{2i}`` in a rational orthonormal frame ``f`` (so its planes are rational)."""
    f = _cayley(alg, skew)
    return sum(((f[2 * i] ^ f[2 * i + 1]) * a for i, a in enumerate(alphas)), alg.scalar(0))


SKEW4 = [[0, 1, 0, 2], [-1, 0, 1, 0], [0, -1, 0, 1], [-2, 0, -1, 0]]
SKEW6 = [[0, 1, 0, 0, 2, 0], [-1, 0, 1, 0, 0, 1], [0, -1, 0, 1, 0, 0]]
SKEW6 += [[0, 0, -1, 0, 1, 0], [-2, 0, 0, -1, 0, 1], [0, -1, 0, 0, -1, 0]]


@pytest.mark.parametrize(
    "n, alphas",
    [
        (4, [pi / 3, pi / 8]),
        (4, [pi / 5, pi / 5]),  # isoclinic
        (4, [pi / 4, -pi / 4]),  # right-isoclinic
        (4, [2 * pi / 5, 0]),  # a zero component
        # ~15 s idle (70 s on the loaded machine): sympy simplification of the 6D rotor's images
        pytest.param(6, [pi / 3, pi / 4, pi / 6], marks=pytest.mark.slow),
        pytest.param(6, [pi / 6, pi / 6, pi / 4], marks=pytest.mark.slow),  # isoclinic pair in 6D
    ],
)
def test_exact_log_exp_roundtrip(n, alphas):
    alg = Algebra(n)
    b = _rational_bivector(alg, SKEW4 if n == 4 else SKEW6, alphas)
    parts = bivector_split(b)
    _check_split(b, parts)
    r = rotor_exp(b)
    assert _exact_zero(r * r.reverse() - 1)
    assert _exact_zero(rotor_log(r) - b)  # rotation angles 2|α| < π: the principal log


def test_exact_split_of_a_rational_bivector():
    alg = Algebra(4)
    b = 2 * alg.e12 + alg.e14 + 2 * alg.e23 + alg.e34
    assert bivector_split(b) == [2 * alg.e12 + 2 * alg.e23, alg.e14 + alg.e34]
    # algebraic parts: α² = 6 ± 2√5
    b = 3 * alg.e12 + alg.e34 + alg.e13 - alg.e24
    parts = bivector_split(b)
    _check_split(b, parts)
    assert [sympy.simplify(-(p * p)["e"]) for p in parts] == [6 + 2 * sympy.sqrt(5), 6 - 2 * sympy.sqrt(5)]


def test_exact_rotor_with_a_pi_plane_and_the_double_cover():
    alg = Algebra(4)
    for r in [
        rotor(alg.e12, pi) * rotor(alg.e34, pi / 3),  # θ = π in e12
        rotor(alg.e12, pi) * rotor(alg.e34, pi),  # R = e1234 up to sign: an isoclinic π part
        rotor(alg.e12, 3 * pi / 2) * rotor(alg.e34, pi / 2),  # needs the 2π shift of one angle
        alg.scalar(-1),
    ]:
        assert _exact_zero(rotor_exp(rotor_log(r)) - r)
        assert rotor_log(r).grades in ((), (2,))


@pytest.mark.parametrize("n", [4, 5, 6, 7, 8])
def test_mpmath_100_digits(n):
    rng = np.random.default_rng(n)
    alg = Algebra(n)
    k = n // 2
    with mpmath.workdps(100):
        for _ in range(2):
            # random planes from a random rotation (rational data, then mpmath), angles in (0, π/2)
            q, _ = np.linalg.qr(rng.normal(size=(n, n)))
            frame = [alg.vector([mpmath.mpf(float(x)) for x in q[:, j]]) for j in range(n)]
            frame = _gram_schmidt(frame)
            alphas = [mpmath.mpf(float(a)) for a in rng.uniform(0.05, 1.5, size=k)]
            b = sum(((frame[2 * i] ^ frame[2 * i + 1]) * a for i, a in enumerate(alphas)), alg.scalar(0))
            r = rotor_exp(b)
            assert _mp_max(r * r.reverse() - 1) < mpmath.mpf(10) ** -95
            assert _mp_max(rotor_log(r) - b) < mpmath.mpf(10) ** -95
            assert _mp_max(rotor_exp(rotor_log(r)) - r) < mpmath.mpf(10) ** -95
            parts = bivector_split(b)
            got = sorted((mpmath.sqrt(-(p * p)["e"]) for p in parts), reverse=True)
            assert max(abs(x - y) for x, y in zip(got, sorted(alphas, reverse=True), strict=True)) < 1e-95


def test_mpmath_isoclinic_and_near_pi():
    alg = Algebra(4)
    with mpmath.workdps(100):
        a = mpmath.mpf(3) / 4
        b = (alg.e12 + alg.e34) * a + (alg.e13 - alg.e24) * 0  # isoclinic
        r = rotor_exp(b)
        assert _mp_max(rotor_exp(rotor_log(r)) - r) < mpmath.mpf(10) ** -95
        near = mpmath.pi / 2 - mpmath.mpf(10) ** -30  # rotation angle π − 2·10^-30
        b = alg.e12 * near + alg.e34 * mpmath.mpf("0.4")
        assert _mp_max(rotor_log(rotor_exp(b)) - b) < mpmath.mpf(10) ** -95


def _gram_schmidt(frame):
    out = []
    for v in frame:
        for w in out:
            v = v - w * (v.scalar_product(w)["e"])
        out.append(v * (1 / mpmath.sqrt(v.scalar_product(v)["e"])))
    return out


def _mp_max(mv):
    return max((abs(v) for v in mv.values), default=mpmath.mpf(0))


def _skew(c, n):
    i, j = np.triu_indices(n, 1)
    a = np.zeros(c.shape[:-1] + (n, n))
    a[..., j, i], a[..., i, j] = c, -c
    return a


@pytest.mark.parametrize("n", [4, 5, 6, 8])
def test_float_batches_against_the_matrix_route(n):
    rng = np.random.default_rng(10 + n)
    alg = Algebra(n)
    c = rng.normal(size=(100, n * (n - 1) // 2))
    norms = np.stack([np.sqrt(-(p * p)["e"]) for p in bivector_split(alg.multivector(c, grade=2))], -1)
    c *= rng.uniform(0.05, 1.5, size=(100, 1)) / norms.max(-1, keepdims=True)  # |α| < π/2: |θ| < π
    b = alg.multivector(c, grade=2)
    r = rotor_exp(b)
    m = rotor_to_matrix(r)
    # x ⌋ B is the skew matrix A with A[j, i] = B_ij; R = exp(B) rotates by exp(−2A)
    expm = np.stack([scipy.linalg.expm(-2 * a) for a in _skew(c, n)])
    assert np.abs(m - expm).max() < 1e-12
    log = rotor_log(r)
    assert np.abs(log.coefficients(2) - c).max() < 1e-11
    logm = np.stack([np.real(scipy.linalg.logm(x)) for x in m])
    assert np.abs(-2 * _skew(log.coefficients(2), n) - logm).max() < 1e-10


def test_float_special_cases_batch():
    alg = Algebra(4)
    e12, e34, e13, e24 = (np.eye(6)[i] for i in (0, 5, 1, 4))
    c = np.array(
        [
            0.7 * (e12 + e34),  # isoclinic
            0.7 * (e12 - e34) + 0.0,  # right-isoclinic
            1.1 * e12,  # a zero component
            0 * e12,  # the identity
            (np.pi / 2 - 1e-7) * e12 + 0.3 * e34,  # near π
            (np.pi / 2 - 1e-9) * (e13 + e24),  # isoclinic near π
            0.4 * e12 + (0.4 + 1e-10) * e34,  # nearly equal angles
            1e-5 * e12 + 0.7 * e34,  # a tiny component (α² below the clustering tolerance)
        ]
    )
    b = alg.multivector(c, grade=2)
    r = rotor_exp(b)
    log = rotor_log(r)
    assert np.abs(log.coefficients(2) - c).max(-1).max() < 2e-8
    assert np.abs(sum(bivector_split(b), alg.scalar(0)).coefficients(2) - c).max() < 1e-14
    assert np.abs(log.coefficients(2) - c)[-1].max() < 1e-14
    assert np.abs(rotor_exp(log).coefficients() - r.coefficients()).max() < 1e-8
    # exactly π, twice: R = ±e1234 (isoclinic π part), the double cover fixed by the sign step
    for r in [alg.e12 * alg.e34 * 1.0, alg.e12 * alg.e34 * -1.0, alg.e12 * 1.0, alg.scalar(-1.0)]:
        assert rotor_exp(rotor_log(r)) == r


def test_errors():
    alg = Algebra(4)
    with pytest.raises(ValueError, match="bivector"):
        bivector_split(alg.e1)
    with pytest.raises(ValueError, match="even"):
        rotor_log(alg.e1 + 1)
    with pytest.raises(ValueError, match="Euclidean"):
        rotor_exp(Algebra(signature=(3, 1)).e12)


def test_float_log_of_minus_one_is_pi_e12_as_documented():
    """``rotor_log(−1) = π e12`` (the docstring), float as exact: both ``±π e12`` are logarithms of −1,
    the documented one is the result."""
    for n in (2, 3, 4, 5):
        alg = Algebra(n)
        log = rotor_log(alg.scalar(-1.0))
        assert log == alg.e12 * np.pi, n
        assert rotor_log(alg.scalar(-1)) == alg.e12 * pi


@pytest.mark.parametrize("n", [4, 5])
def test_float_exp_and_log_of_simple_inputs_raise_no_floating_point_warning(n):
    """The float path guards its 0/0 (``sin a / a`` at a = 0, ``θ / sin θ`` at cos θ = 1): the zero
    bivector, one plane, tiny angles and −1 give their values with no RuntimeWarning."""
    alg = Algebra(n)
    size = n * (n - 1) // 2
    one_plane, tiny = np.zeros(size), np.zeros(size)
    one_plane[0], tiny[0], tiny[-1] = 0.3, 1e-9, 2e-9
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert rotor_exp(alg.multivector(np.zeros(size), grade=2)) == alg.scalar(1.0)
        for c in (one_plane, tiny):
            log = rotor_log(rotor_exp(alg.multivector(c, grade=2)))
            assert np.abs(log.coefficients(2) - c).max() < 1e-15
        assert rotor_log(alg.scalar(-1.0)) == alg.e12 * np.pi


@pytest.mark.parametrize("n", [5, 6])
def test_float_split_of_an_axis_aligned_isoclinic_bivector(n):
    """``0.8 (e12 + e34)``: one eigenvalue cluster of multiplicity 4, deflated one plane at a time (Lemma 1);
    in 5D and 6D some basis vectors contract to zero, and the planes are still the two simple parts."""
    alg = Algebra(n)
    b = alg.multivector({"e12": 0.8, "e34": 0.8})
    parts = bivector_split(b)
    coeffs = np.stack([p.coefficients(2) for p in parts])
    np.testing.assert_allclose(coeffs.sum(0), b.coefficients(2), atol=1e-15)
    alphas = [float(-(p * p)["e"]) for p in parts]
    np.testing.assert_allclose(sorted(alphas, reverse=True)[:2], [0.64, 0.64], atol=1e-15)
    for p in parts:
        assert np.abs((p * p - (p * p).grade(0)).coefficients()).max() < 1e-15  # simple
    assert np.abs((parts[0] * parts[1] - parts[1] * parts[0]).coefficients()).max() < 1e-15  # commuting
    np.testing.assert_allclose(rotor_log(rotor_exp(b)).coefficients(2), b.coefficients(2), atol=1e-15)
