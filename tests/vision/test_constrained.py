"""Constrained models driven by the triangular set (Bondyfalat 2000, III §4.2, spec §8; check 31)."""

from pathlib import Path

import numpy as np
import pytest
import sympy
from scipy.spatial.transform import Rotation

from symnum.vision import constrained as C
from symnum.vision.scene_model import parse_model, read_model

ARCADES = Path(__file__).resolve().parents[2] / "papers" / "bondyfalat2000" / "data" / "arcades.mpl"
BOX = """
seq(point(q.i), i=1..8), seq(plane(F.i), i=1..6):
op(map(OnObject, [q1,q2,q3,q4], F1)), op(map(OnObject, [q5,q6,q7,q8], F2)),
op(map(OnObject, [q1,q2,q6,q5], F3)), op(map(OnObject, [q4,q3,q7,q8], F4)),
op(map(OnObject, [q1,q4,q8,q5], F5)), op(map(OnObject, [q2,q3,q7,q6], F6)):
ParallelConstraint(F1,F2), ParallelConstraint(F3,F4), ParallelConstraint(F5,F6),
PerpendicularConstraint(F1,F3), PerpendicularConstraint(F1,F5), PerpendicularConstraint(F3,F5):
"""
MOTION = (Rotation.from_euler("xyz", [0.4, 0.3, -0.6]).as_matrix(), np.array([3.0, 5.0, -7.0]))


@pytest.fixture(scope="module")
def box():
    """A rectangular box 4 x 3 x 2 in a generic pose, its parametrisation and five cameras."""
    model = parse_model(BOX)
    par = C.Parametrisation.build(model)
    a, b, c = 4.0, 3.0, 2.0
    natural = np.array([[0, 0, 0], [a, 0, 0], [a, b, 0], [0, b, 0]] * 2, dtype=float)
    natural[4:, 2] = c
    R0, t0 = MOTION
    points = dict(zip(par.points, natural @ R0.T + t0, strict=True))
    truth = C.approximate_model(model.objects, model.statements, points)
    A, poses = C.ring_views([2.0, 1.5, 1.0], 14.0, 5, motion=MOTION)
    return model, par, truth, A, poses


def _images(par, truth, A, poses, sigma, seed):
    X = par.point_array(truth)
    P = np.stack([A @ np.c_[R, t] for R, t in poses])
    h = np.einsum("vij,nj->vni", P, np.c_[X, np.ones(len(X))])
    pix = h[..., :2] / h[..., 2:]
    return X, P, pix + sigma * np.random.default_rng(seed).standard_normal(pix.shape)


def test_box_parametrisation_counts(box):
    model, par, *_ = box
    assert len(par.free) == 9  # 7 (similarity) + 2 aspect ratios of a rectangular box
    assert len(par.free) + len(par.dependent) == 8 * 3 + 6 * 3 == len(set(par.free) | set(par.dependent))
    assert len(par.polynomials) == len(par.dependent)


def test_triangular_set_rebuilds_a_consistent_model_from_its_free_parameters(box):
    model, par, truth, *_ = box
    assert C.constraint_residuals(model.objects, par.statements, truth).max() < 1e-14
    coords = par.coordinates(par.free_from(truth))
    assert max(np.abs(coords[n] - truth[n]).max() for n in model.objects) < 1e-12


def test_every_free_parameter_vector_satisfies_every_constraint_batched(box):
    model, par, truth, *_ = box
    free = par.free_from(truth) + 0.05 * np.random.default_rng(3).standard_normal((200, len(par.free)))
    coords = par.coordinates(free)
    assert coords["q1"].shape == (200, 3)
    assert C.constraint_residuals(model.objects, par.statements, coords).max() < 1e-10
    # and the members of the triangular set vanish, exactly as written
    values = {s: v for n in model.objects for s, v in zip(par.symbols(n), coords[n][7], strict=True)}
    assert (
        max(abs(float(p.xreplace({s: sympy.Float(v) for s, v in values.items()}))) for p in par.polynomials)
        < 1e-9
    )


def test_fit_at_sigma_zero_recovers_the_model(box):
    model, par, truth, A, poses = box
    X, P, obs = _images(par, truth, A, poses, 0.0, 0)
    noisy = C.triangulate(P, _images(par, truth, A, poses, 1.0, 0)[2])  # start: a 1-pixel-noise model
    approx = C.approximate_model(model.objects, model.statements, dict(zip(par.points, noisy, strict=True)))
    free0 = par.free_near(approx)
    assert np.abs(free0 - par.free_from(truth)).max() > 1e-3
    res = C.fit(par, obs, A, poses, free0)
    assert res.success and res.rms < 1e-8 and res.constraint_max < 1e-10
    assert np.abs(par.point_array(res.coordinates) - X).max() < 1e-8


@pytest.mark.parametrize("refine_cameras", [False, True])
def test_fit_with_noise_is_exactly_constrained_and_matches_the_images(box, refine_cameras):
    model, par, truth, A, poses = box
    sigma = 1.0
    X, P, obs = _images(par, truth, A, poses, sigma, 2)
    triangulated = C.triangulate(P, obs)
    approx = C.approximate_model(
        model.objects, model.statements, dict(zip(par.points, triangulated, strict=True))
    )
    res = C.fit(par, obs, A, poses, par.free_near(approx), refine_cameras=refine_cameras)
    assert res.success and res.constraint_max < 1e-10
    assert 1 / 1.5 < res.rms / sigma < 1.5
    fitted = par.point_array(res.coordinates)
    if not refine_cameras:  # same frame as the truth: the constraints halve the 3-D error of triangulation
        assert np.sqrt(np.mean((fitted - X) ** 2)) < 0.75 * np.sqrt(np.mean((triangulated - X) ** 2))


def test_draw_model_draws_points_and_lines(box):
    import matplotlib

    matplotlib.use("Agg")
    model = parse_model("seq(point(p.i), i=1..3), line(l): op(map(OnObject, [p1, p2], l)):")
    par = C.Parametrisation.build(model)
    coords = par.coordinates(np.arange(1.0, 1.0 + len(par.free)))
    ax = C.draw_model(par, coords)
    assert len(ax.lines) == 1 and len(ax.texts) == 3


# Spec §7.3: the printed variable lists (independent, then non-free) of the Place des Arcades.
PRINTED_FREE = """
p6[1] p6[2] p6[3] l1[1] l1[2] p4[1] l2[1] p3[1] p10[1] p11[2] p2[1] p7[1] p12[1] p14[1] l6[1] p8[1]
p13[1] p16[1] H10[1] p20[1] p23[1] p21[1] p17[1] p18[1] p18[2] p19[1] p1[1] p1[2] p5[1] p5[2]""".split()
PRINTED_DEPENDENT = """
l1[3] l1[4] p4[2] p4[3] l2[2] l2[3] l2[4] p3[2] p3[3] H2[1] H2[2] H2[3] H1[1] H1[2] H1[3] H11[1]
H11[2] H11[3] H3[1] H3[2] H3[3] p10[2] p10[3] H5[1] H5[2] H5[3] l4[1] l4[2] l4[3] l4[4] l15[1]
l15[2] l15[3] l15[4] p11[2] p11[3] p2[2] p2[3] p7[2] p7[3] p12[2] p12[3] p14[2] p14[3] l6[2] l6[3]
l6[4] l3[1] l3[2] l3[3] l3[4] p8[2] p8[3] H4[1] H4[2] H4[3] l5[1] l5[2] l5[3] l5[4] p9[1] p9[2]
p9[3] H6[1] H6[2] H6[3] l8[1] l8[2] l8[3] l8[4] p13[2] p13[3] l7[1] l7[2] l7[3] l7[4] l9[1] l9[2]
l9[3] l9[4] p16[2] p16[3] l10[1] l10[2] l10[3] l10[4] p15[1] p15[2] p15[3] H10[2] H10[3] l12[1]
l12[2] l12[3] l12[4] p20[2] p20[3] l11[1] l11[2] l11[3] l11[4] p23[2] p23[3] l14[1] l14[2] l14[3]
l14[4] l16[1] l16[2] l16[3] l16[4] p21[2] p21[3] l13[1] l13[2] l13[3] l13[4] p22[1] p22[2] p22[3]
p17[2] p17[3] p18[3] l17[1] l17[2] l17[3] l17[4] p19[2] p19[3] p1[3] p5[3]""".split()


def test_erratum_printed_free_list_has_p11_2_for_p11_1():
    model = read_model(ARCADES)
    charts = {f"{n}[{k}]" for n, kind in model.objects.items() for k in range(1, C.SIZES[kind] + 1)}
    assert (len(PRINTED_FREE), len(PRINTED_DEPENDENT), len(charts)) == (30, 131, 161)
    printed = PRINTED_FREE + PRINTED_DEPENDENT
    assert charts - set(printed) == {"p11[1]"} and printed.count("p11[2]") == 2
    fixed = [("p11[1]" if v == "p11[2]" else v) for v in PRINTED_FREE] + PRINTED_DEPENDENT
    assert set(fixed) == charts and len(fixed) == 161  # spec §12: p11[2] -> p11[1] in the free list


@pytest.fixture(scope="module")
def arcades():
    model = read_model(ARCADES)
    return model, C.Parametrisation.build(model)


def test_31_arcades_triangular_set(arcades):
    model, par = arcades
    assert (len(par.free), len(par.dependent), len(par.polynomials)) == (30, 131, 131)
    assert {str(s) for s in par.free} | {str(s) for s in par.dependent} == {
        f"{n}[{k}]" for n, kind in model.objects.items() for k in range(1, C.SIZES[kind] + 1)
    }
    free_per_object = {}
    for s in par.free:
        free_per_object[str(s).split("[")[0]] = free_per_object.get(str(s).split("[")[0], 0) + 1
    fixed = [("p11[1]" if v == "p11[2]" else v) for v in PRINTED_FREE]
    printed_per_object = {}
    for v in fixed:
        printed_per_object[v.split("[")[0]] = printed_per_object.get(v.split("[")[0], 0) + 1
    assert free_per_object == printed_per_object
    S = {str(s): s for n in model.objects for s in par.symbols(n)}
    p6, l1, p5, h2, p1, h1 = (
        [S[f"{o}[{k}]"] for k in range(1, 5) if f"{o}[{k}]" in S] for o in "p6 l1 p5 H2 p1 H1".split()
    )
    first = [p6[2] * l1[2] - p6[0] + l1[0], p6[1] - l1[1] - p6[2] * l1[3]]  # as printed, spec §7.3
    last = [
        p1[0] * h1[0] + p1[1] * h1[1] + p1[2] * h1[2] + 1,
        p5[0] * h2[0] + p5[1] * h2[1] + p5[2] * h2[2] + 1,
    ]
    for ours, printed in zip(par.polynomials[:2], first, strict=True):
        assert sympy.expand(ours - printed) == 0 or sympy.expand(ours + printed) == 0  # up to sign
    assert [sympy.expand(p) for p in par.polynomials[-2:]] == [sympy.expand(p) for p in last]


def test_arcades_fit_satisfies_every_constraint_and_matches_the_images(arcades):
    model, par = arcades
    truth = C.arcades_scene(model)
    assert C.constraint_residuals(model.objects, par.statements, truth).max() < 1e-13
    coords = par.coordinates(par.free_from(truth))
    assert max(np.abs(coords[n] - truth[n]).max() for n in model.objects) < 1e-9
    A, poses = C.arcades_views(3)
    sigma = 1.0
    X, P, obs = _images(par, truth, A, poses, sigma, 1)
    triangulated = C.triangulate(P, obs)
    approx = C.approximate_model(
        model.objects, model.statements, dict(zip(par.points, triangulated, strict=True))
    )
    near = par.point_array(par.coordinates(par.free_near(approx)))
    naive = par.point_array(par.coordinates(par.free_from(approx)))
    assert np.abs(par.free_near(truth) - par.free_from(truth)).max() < 1e-9
    # free coordinates read off the noisy model can throw dependent objects far away; free_near does not
    assert np.abs(near - X).max() < 1.0 < 10.0 < np.abs(naive - X).max()
    for refine in (False, True):
        res = C.fit(par, obs, A, poses, par.free_near(approx), refine_cameras=refine)
        assert res.success and res.constraint_max < 1e-10
        assert 1 / 1.5 < res.rms / sigma < 1.5
    res = C.fit(par, obs, A, poses, par.free_near(approx))
    rms3d = np.sqrt(np.mean((par.point_array(res.coordinates) - X) ** 2))
    assert rms3d < 0.75 * np.sqrt(np.mean((triangulated - X) ** 2))
