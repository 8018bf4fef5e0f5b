"""Grassmann–Cayley calibration equations (Bondyfalat 2000, Part II ch. 2–4; spec part2-3 §11.2 checks 13–18).

Exact checks substitute random rationals into the SymPy forms (:func:`gc.symbolic_form`); batched-kernel
checks run on the synthetic mire (:func:`symnum.vision.gc_calibrate.mire_scene`).
"""

import random
from fractions import Fraction

import numpy as np
import pytest
import sympy

from symnum.algebra.brackets import to_sympy
from symnum.vision import gc_constraints as gc
from symnum.vision.gc_calibrate import mire_scene

R = random.Random(7)


def rat(*shape):
    n = int(np.prod(shape)) if shape else 1
    vals = [Fraction(R.randint(-9, 9), R.randint(1, 5)) for _ in range(n)]
    return np.array(vals, dtype=object).reshape(shape) if shape else vals[0]


def smat(a):
    return sympy.Matrix(
        np.vectorize(lambda x: sympy.Rational(x.numerator, x.denominator), otypes=[object])(a)
    )


def cross(a, b):
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]], dtype=object
    )


def image(P, X):
    return P.dot(np.append(X, Fraction(1)))


def plane_frame():
    """A random rational plane Π with a point X0 and orthogonal in-plane directions d1, d2 (exact)."""
    n = rat(3)
    X0 = rat(3)
    d1 = cross(n, rat(3))
    d2 = cross(n, d1)
    plane = np.append(n, -n.dot(X0))
    return plane, X0, d1, d2


# ---- check 13: Prop. 35 back-projection by Cramer ---------------------------------------------------------


def test_check13_cramer_back_projection_exact():
    for _ in range(3):
        P, plane, a = rat(3, 4), rat(4), rat(3)
        A = np.array(gc.symbolic_form("back_projection", P, plane, a), dtype=object)
        G = smat(np.vstack([P, plane]))
        expected = G.det() * G.inv() * smat(np.append(a, Fraction(0)))
        assert list(A) == list(expected)
        PA = smat(P) * sympy.Matrix(A)
        assert sympy.Matrix.hstack(PA, smat(a)).rank() == 1  # P A ∝ a
        assert (smat(plane).T * sympy.Matrix(A))[0] == 0  # A ∈ Π


def test_check13_minor_identity_of_prop37_proof():
    # |A_1 B_1; A_4 B_4| = det(G) (π_3⟨u,P²⟩ − π_2⟨u,P³⟩), u = a × b (spec §2.2, key intermediate)
    P, plane, a, b = rat(3, 4), rat(4), rat(3), rat(3)
    A = gc.symbolic_form("back_projection", P, plane, a)
    B = gc.symbolic_form("back_projection", P, plane, b)
    detG = smat(np.vstack([P, plane])).det()
    u = smat(cross(a, b))
    Pm, pi = smat(P), smat(plane)
    rhs = pi[2] * (u.T * Pm[:, 1])[0] - pi[1] * (u.T * Pm[:, 2])[0]
    assert A[0] * B[3] - B[0] * A[3] == detG * rhs
    assert rhs != 0


def test_back_projection_kernel_is_batched():
    rng = np.random.default_rng(0)
    P, plane, a = rng.normal(size=(50, 3, 4)), rng.normal(size=(50, 4)), rng.normal(size=(50, 3))
    A = gc.back_projection(P, plane, a)
    G = np.concatenate([P, plane[:, None, :]], axis=1)
    rhs = np.concatenate([a, np.zeros((50, 1))], 1)[..., None]
    expected = np.linalg.det(G)[:, None] * np.linalg.solve(G, rhs)[..., 0]
    assert A.shape == (50, 4)
    np.testing.assert_allclose(A, expected, rtol=1e-9, atol=1e-9)


# ---- check 14: (2.5) orthogonality and (2.8) parallelism --------------------------------------------------


def test_check14_orthogonality_25_exact():
    for _ in range(3):
        P = rat(3, 4)
        plane, X0, d1, d2 = plane_frame()
        a, b = image(P, X0), image(P, X0 + d1)
        c, d = image(P, X0 + d1 + d2), image(P, X0 + d1 + 3 * d2)  # direction d2 ⊥ d1
        u, v = cross(a, b), cross(c, d)
        assert gc.symbolic_form("orthogonality", P, plane, u, v) == 0
        w = cross(c, image(P, X0 + 2 * d1 + 5 * d2))  # direction d1 + 4 d2: not orthogonal to d1
        assert gc.symbolic_form("orthogonality", P, plane, u, w) != 0


def test_check14_parallelism_28_exact():
    for _ in range(3):
        P = rat(3, 4)
        plane, X0, d1, d2 = plane_frame()
        u = cross(image(P, X0), image(P, X0 + d1))
        v = cross(image(P, X0 + d2), image(P, X0 + d2 + 3 * d1))
        assert gc.symbolic_form("parallelism", P, plane, u, v) == 0
        w = cross(image(P, X0 + d2), image(P, X0 + d1 + d2 * 2))
        assert gc.symbolic_form("parallelism", P, plane, u, w) != 0


def _bracket_value(poly, P, plane, pts):
    coords = {f"P{i + 1}": [sympy.Rational(x.numerator, x.denominator) for x in P[:, i]] for i in range(3)}
    coords.update({k: [sympy.Rational(x.numerator, x.denominator) for x in v] for k, v in pts.items()})
    pis = {
        sympy.Symbol(f"pi{i + 1}"): sympy.Rational(plane[i].numerator, plane[i].denominator) for i in range(4)
    }
    return sympy.expand(to_sympy(poly, coords).xreplace(pis))


def test_bracket_forms_equal_the_line_forms():
    # (2.5) and (2.8) as bracket polynomials of image points (⟨a×b, X⟩ = |a, b, X|; the meet for u×v)
    for _ in range(3):
        P, plane = rat(3, 4), rat(4)
        pts = {k: rat(3) for k in "abcd"}
        u, v = cross(pts["a"], pts["b"]), cross(pts["c"], pts["d"])
        ortho = _bracket_value(gc.orthogonality_brackets(), P, plane, pts)
        par = _bracket_value(gc.parallelism_brackets(), P, plane, pts)
        assert ortho == gc.symbolic_form("orthogonality", P, plane, u, v) != 0
        assert par == gc.symbolic_form("parallelism", P, plane, u, v) != 0


def test_orthogonality_and_parallelism_kernels_on_the_mire():
    s = mire_scene()
    P = s.cameras
    img = lambda i: np.einsum("kij,j->ki", P, [*s.points[i], 1.0])  # noqa: E731
    line = lambda i, j: np.cross(img(i), img(j))  # noqa: E731
    face1 = np.array([1.0, 0, 0, 0])
    row, col, diag = line(1, 8), line(1, 57), line(1, 64)
    ortho, oblique = gc.orthogonality(P, face1, row, col), gc.orthogonality(P, face1, row, diag)
    assert ortho.shape == (3,)
    assert np.all(np.abs(ortho) < 1e-12 * np.abs(oblique))
    par, crossing = gc.parallelism(P, face1, row, line(9, 16)), gc.parallelism(P, face1, row, col)
    assert np.all(np.abs(par) < 1e-12 * np.abs(crossing))


# ---- check 15: the map camera and the photo↔map fundamental matrix (3.1) -------------------------------


def test_check15_photo_map_fundamental_exact():
    P = rat(3, 4)
    F = sympy.Matrix(gc.symbolic_form("photo_map_fundamental", P)[0])
    Pm = smat(P)
    assert (Pm[:, 1].T * F).is_zero_matrix  # P² is a left kernel (Remark 23)
    assert F.rank() == 2
    Pc = sympy.Matrix(gc.MAP_CAMERA.astype(int))
    for _ in range(4):
        M = smat(rat(4))
        assert ((Pm * M).T * F * (Pc * M))[0] == 0  # (3.2)
    # P² lies on the image of every vertical line (Prop. 40)
    M = smat(rat(4))
    up = M + sympy.Matrix([0, 1, 0, 0])
    assert sympy.Matrix.hstack(Pm * M, Pm * up, Pm[:, 1]).det() == 0


def test_check15_vertical_plane_parallelism_and_fundamental_from_f():
    s = mire_scene()
    P = s.cameras[1]
    F = gc.photo_map_fundamental(P)
    img = lambda i: P @ [*s.points[i], 1.0]  # noqa: E731
    face2 = np.array([0.0, 0, 1, 0])  # the vertical plane Z = 0
    u, v, w = np.cross(img(65), img(72)), np.cross(img(73), img(80)), np.cross(img(65), img(128))
    assert abs(gc.vertical_plane_parallelism(F, face2, u, v)) < 1e-12 * abs(
        gc.vertical_plane_parallelism(F, face2, u, w)
    )
    # F = [P²]_× f: the rows in f reproduce the value of Cor. 3 and of (3.2)
    f = np.random.default_rng(3).normal(size=(3, 3))
    Ff = gc.fundamental_from_f(P[:, 1], f)
    assert np.isclose(
        gc.vertical_plane_parallelism_rows(P[:, 1], face2, u, v) @ f.ravel(),
        gc.vertical_plane_parallelism(Ff, face2, u, v),
    )
    mp, mc = img(70), gc.MAP_CAMERA @ [*s.points[70], 1.0]
    assert np.isclose(gc.map_match_rows(P[:, 1], mp, mc) @ f.ravel(), mp @ Ff @ mc)
    assert abs(mp @ F @ mc) < 1e-12 * np.linalg.norm(mp) * np.linalg.norm(F) * np.linalg.norm(mc)


# ---- check 16: P_0^i recipe ------------------------------------------------------------------------------


def test_check16_p0_recipe():
    rng = np.random.default_rng(5)
    P = rng.normal(size=(4, 3, 4))
    P = P / np.linalg.norm(P[:, :, 1], axis=-1)[:, None, None]
    lam = rng.uniform(0.5, 3.0, size=4)
    F_tilde = gc.photo_map_fundamental(P) / lam[:, None, None]
    B = gc.base_matrix(P[:, :, 1], F_tilde)
    for i in (0, 2, 3):
        p2 = P[:, :, 1]
        rebuilt = lam[:, None] * B[:, :, i] + np.einsum("ki,ki->k", P[:, :, i], p2)[:, None] * p2
        np.testing.assert_allclose(rebuilt, P[:, :, i], rtol=1e-12, atol=1e-12)


# ---- check 17: (3.4), (3.5), (3.7), (4.4), (4.5), (4.6) on exact synthetic data ------------------------


@pytest.fixture(scope="module")
def structured():
    s = mire_scene()
    A, (lamA, *muA) = gc.four_parameter_decomposition(s.cameras[0])
    B, (lamB, *muB) = gc.four_parameter_decomposition(s.cameras[1])
    # scale camera B's P_0 so that its λ is not 1 (λ P_0 is what the camera fixes)
    B = B.copy()
    B[:, [0, 2, 3]] /= 2.5
    lamB = 2.5 * lamB
    # global parameters from camera A (x_A = (0, 1, 0, 0)), constants of B from (4.3)
    l2 = lamA
    lg = np.array([muA[0], l2, muA[1], muA[2]]) / np.array([l2, 1, l2, l2])  # (l_1, l_2, l_3, l_4)
    xB = np.array([lg[0] - muB[0] / l2, lamB / l2, lg[2] - muB[1] / l2, lg[3] - muB[2] / l2])
    return s, A, B, (lamA, *muA), (lamB, *muB), lg, xB


def _lines(s, k):
    P = s.cameras[k]
    img = lambda i: P @ [*s.points[i], 1.0]  # noqa: E731
    return lambda i, j: np.cross(img(i), img(j))


def test_generic_matrix_reproduces_the_cameras(structured):
    s, A, B, _, _, lg, xB = structured
    PA = gc.generic_matrix(A, [0.0, 1, 0, 0], lg)
    PB = gc.generic_matrix(B, xB, lg)
    for P, truth in ((PA, s.cameras[0]), (PB, s.cameras[1])):
        ratio = P / truth
        np.testing.assert_allclose(ratio, ratio[0, 0], rtol=1e-12)


def test_check17_chapter3_equations(structured):
    s, A, _, (lam, mu1, mu3, _), _, _, _ = structured
    line = _lines(s, 0)
    face1 = [1.0, 0, 0, 0]
    row, col, other = line(1, 8), line(1, 57), line(1, 64)
    assert abs(gc.vertical_plane_orthogonality(A, face1, row, col, lam, mu1, mu3)) < 1e-12 * abs(
        gc.vertical_plane_orthogonality(A, face1, other, col, lam, mu1, mu3)
    )
    ortho, oblique = line(1, 8), line(65, 72)  # rows at height 0 on the two faces: orthogonal horizontals
    assert abs(gc.horizontal_plane_orthogonality(A, ortho, oblique, lam, mu1, mu3)) < 1e-12 * abs(
        gc.horizontal_plane_orthogonality(A, ortho, line(65, 128), lam, mu1, mu3)
    )
    u, v = line(1, 66), line(9, 74)  # parallel horizontal lines
    assert abs(gc.horizontal_plane_parallelism(A, u, v, lam, mu1, mu3)) < 1e-12 * abs(
        gc.horizontal_plane_parallelism(A, u, line(1, 74), lam, mu1, mu3)
    )
    # the rows are the linear forms of the equations
    assert np.isclose(
        gc.vertical_plane_orthogonality_rows(A, face1, other) @ [lam, mu1, mu3],
        gc.vertical_plane_orthogonality(A, face1, other, col, lam, mu1, mu3)
        / (col @ (face1[2] * A[:, 0] - face1[0] * A[:, 2])),
    )
    assert np.isclose(
        gc.horizontal_plane_parallelism_rows(A, u, line(1, 74)) @ [lam, mu1, mu3],
        gc.horizontal_plane_parallelism(A, u, line(1, 74), lam, mu1, mu3),
    )


def test_check17_chapter4_equations_and_the_46_erratum(structured):
    s, _, B, _, _, lg, xB = structured
    line = _lines(s, 1)
    face2 = [0.0, 0, 1, 0]
    row, other = line(65, 72), line(65, 128)
    ref = abs(gc.generic_vertical_plane_orthogonality(B, face2, other, xB, lg[0], lg[2]))
    assert abs(gc.generic_vertical_plane_orthogonality(B, face2, row, xB, lg[0], lg[2])) < 1e-12 * ref
    assert np.isclose(
        gc.generic_vertical_plane_orthogonality_rows(B, face2, other, xB) @ [1, lg[0], lg[2]],
        gc.generic_vertical_plane_orthogonality(B, face2, other, xB, lg[0], lg[2]),
    )
    u, v = line(1, 8), line(65, 72)
    assert abs(gc.generic_horizontal_plane_orthogonality(B, u, v, xB, lg[0], lg[2])) < 1e-12 * abs(
        gc.generic_horizontal_plane_orthogonality(B, u, line(65, 128), xB, lg[0], lg[2])
    )
    u, v, w = line(1, 66), line(9, 74), line(1, 74)
    fixed, printed = (
        gc.generic_horizontal_plane_parallelism(B, u, v, xB, lg[0], lg[2]),
        gc.generic_horizontal_plane_parallelism(B, u, v, xB, lg[0], lg[2], printed=True),
    )
    scale = abs(gc.generic_horizontal_plane_parallelism(B, u, w, xB, lg[0], lg[2]))
    assert abs(fixed) < 1e-12 * scale
    assert abs(printed) > 1e-3 * scale  # spec §12: the printed "+" does not vanish
    assert np.isclose(
        gc.generic_horizontal_plane_parallelism_rows(B, u, w, xB) @ [1, lg[0], lg[2]],
        gc.generic_horizontal_plane_parallelism(B, u, w, xB, lg[0], lg[2]),
    )


def test_check17_44_is_25_on_the_generic_camera_symbolically():
    # (2.5) on camera (4.3), vertical plane (π_2 = 0), vertical image line v = P² × r (⟨v, P²⟩ = 0):
    # (2.5) = l_2 · (4.4) · ⟨v, π_1P³ − π_3P¹⟩ identically (Prop. 44 → Prop. 50)
    P = gc.symbolic_form("generic_matrix")[0]
    ortho, inputs = gc.symbolic_form("orthogonality")
    generic_vertical, inputs44 = gc.symbolic_form("generic_vertical_plane_orthogonality")
    Psym, pi, u, v = (m for _, m in inputs)
    B, pi44, u44, x, l13 = (m for _, m in inputs44)
    r = sympy.Matrix(sympy.symbols("r1:4"))
    v_vertical = P[:, 1].cross(r)
    subs = {**dict(zip(Psym, P, strict=True)), pi[1]: 0, **dict(zip(v, v_vertical, strict=True))}
    lhs = ortho.xreplace(subs)
    l_sym = gc.symbolic_form("generic_matrix")[1][2][1]
    factor = (v_vertical.T * (pi[0] * P[:, 2] - pi[2] * P[:, 0]))[0]
    rhs = (
        l_sym[1]
        * generic_vertical.xreplace(
            {
                **dict(zip(pi44, pi, strict=True)),
                **dict(zip(u44, u, strict=True)),
                l13[0]: l_sym[0],
                l13[1]: l_sym[2],
            }
        )
        * factor
    )
    assert sympy.expand(lhs - rhs.xreplace({pi[1]: 0})) == 0


# ---- check 18: F_{P,Q} (4.2), its orientation, (4.1), Prop. 49 ------------------------------------------


def test_check18_fundamental_pq_orientation_and_rank_exact():
    P, Q = rat(3, 4), rat(3, 4)
    F = sympy.Matrix(gc.symbolic_form("fundamental_pq", P, Q)[0])
    assert F.rank() == 2
    Pm, Qm = smat(P), smat(Q)
    for _ in range(3):
        M = smat(rat(4))
        mp, mq = Pm * M, Qm * M
        assert (mq.T * F * mp)[0] == 0  # m_Qᵀ F m_P = 0 (printed orientation, spec §12)
        assert (mp.T * F * mq)[0] != 0  # the transposed reading fails


def test_check18_det41_equals_the_bilinear_form_symbolically():
    P, Q = rat(3, 4), rat(3, 4)
    exprs, inputs = gc.symbolic_form("match_bilinear_form")
    subs = {
        s: sympy.Rational(x.numerator, x.denominator)
        for (name, m), val in zip(inputs[:2], (P, Q), strict=True)
        for s, x in zip(m, np.asarray(val).ravel(), strict=True)
    }
    mp, mq = inputs[2][1], inputs[3][1]
    F = sympy.Matrix(gc.symbolic_form("fundamental_pq", P, Q)[0])
    assert sympy.cancel(exprs.xreplace(subs) - (mq.T * F * mp)[0]) == 0


def test_check18_prop49_structured_factorisation():
    basis, q, quotient = gc.structured_fundamental_symbolic()
    for entry in quotient:
        _, den = sympy.fraction(sympy.together(entry))
        assert den.free_symbols.isdisjoint(q)  # a polynomial in q (the l_2 k_2 factor divided out)
        poly = sympy.Poly(sympy.expand(entry), *q)
        assert poly.is_homogeneous and poly.total_degree() == 1  # linear homogeneous in q
    assert sympy.expand(
        sum((s * b for s, b in zip(q, basis, strict=True)), sympy.zeros(3, 3)) - quotient
    ).is_zero_matrix


def test_check18_prop49_on_the_original_structured_cameras():
    basis, _, _ = gc.structured_fundamental_symbolic()
    # on the *original* structured cameras (l_1, l_3, l_4, k_i symbolic, rational B, C):
    # F_{P,Q} = l_2 k_2 Σ q_j F'_j with q = (l_2, k_2, k_1 − l_1, k_3 − l_3, k_4 − l_4)
    l1, l2, l3, l4, k1, k2, k3, k4 = sympy.symbols("l1 l2 l3 l4 k1 k2 k3 k4")
    Bm, Cm = smat(rat(3, 4)), smat(rat(3, 4))

    def structured(M, a, b, c, d):
        return sympy.Matrix.hstack(
            b * M[:, 0] + a * M[:, 1], M[:, 1], b * M[:, 2] + c * M[:, 1], b * M[:, 3] + d * M[:, 1]
        )

    exprs, inputs = gc.symbolic_form("fundamental_pq")
    P, Q = structured(Bm, l1, l2, l3, l4), structured(Cm, k1, k2, k3, k4)
    F = exprs.xreplace({**dict(zip(inputs[0][1], P, strict=True)), **dict(zip(inputs[1][1], Q, strict=True))})
    sub = dict(zip(_matrix_symbols("B"), Bm, strict=True)) | dict(zip(_matrix_symbols("C"), Cm, strict=True))
    qv = [l2, k2, k1 - l1, k3 - l3, k4 - l4]
    rebuilt = l2 * k2 * sum((v * b.xreplace(sub) for v, b in zip(qv, basis, strict=True)), sympy.zeros(3, 3))
    assert (F - rebuilt).applyfunc(sympy.expand).is_zero_matrix


def _matrix_symbols(name):
    return [sympy.Symbol(f"{name}{r}{c}") for r in (1, 2, 3) for c in (1, 2, 3, 4)]


def test_structured_basis_kernel_matches_fundamental_pq():
    rng = np.random.default_rng(11)
    Bm, Cm = rng.normal(size=(2, 3, 4))
    lg, k = rng.normal(size=4), rng.normal(size=4)
    P = gc.four_parameter_matrix(Bm, lg[1], lg[0], lg[2], lg[3])
    Q = gc.four_parameter_matrix(Cm, k[1], k[0], k[2], k[3])
    q = [lg[1], k[1], k[0] - lg[0], k[2] - lg[2], k[3] - lg[3]]
    F1 = lg[1] * k[1] * np.einsum("j,jab->ab", q, gc.structured_fundamental_basis(Bm, Cm))
    np.testing.assert_allclose(F1, gc.fundamental_pq(P, Q), rtol=1e-10, atol=1e-12)


def test_bad_argument_shape_names_the_argument():
    with pytest.raises(
        ValueError, match=r"input 'plane': expected an array of shape batch \+ \(4,\), got shape \(3,\)"
    ):
        gc.orthogonality(np.eye(3, 4), [1.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0])
