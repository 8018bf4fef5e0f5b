"""P3P poses next to a double root of system (2.1) (Bondyfalat 2000, §2.1; the régionnement's boundary).

Two instances where a pair of real positive solutions of (2.1) is born: turning the third bearing by
2e-6 rad across the danger surface takes SymPy's exact count of real positive solutions from 0 to 2. On
the side with none, the pair is complex with a tiny imaginary part: Lambda Twist and the Macaulay
eigenvectors both hand over its real part as a candidate, and its pose reprojects within 1e-6. Newton
cannot bring such a point to a root, so the (2.1) residual test (≤ 1e-8 after the polish: ``_retry`` on
the fast path, ``_solve_flat`` on the Macaulay path) keeps it out; with ``tol=1e-6`` it would pass the
constraint check alone. The poses are the real positive roots: as many as SymPy counts, on both sides,
for both methods, batched (the path the residual test is on).
"""

import numpy as np
import pytest
import sympy as sp

from symnum.vision import p3p

# world points X_1, X_2, X_3; bearings y_1, y_2 and y_3 on the side with 0 solutions ("past") and 2e-6 rad
# away on the side with 2 ("before"); found by bisection on the solution count along a turn of y_3
INSTANCES = {
    "A": (
        [
            [11.649898756962045, 1.9873890432629666, -3.2539702050165777],
            [-2.7967611955862752, -5.406250929996185, -5.941126151386678],
            [1.93672737176123, 1.677887238510478, -1.674840939488322],
        ],
        [
            [-0.5405299237729606, 0.3885859613133213, 0.7462093219574514],
            [0.6276111294292025, -0.4481733786517865, 0.636588480012357],
        ],
        {
            "past": [0.39008780246001334, 0.5176004265943182, 0.7615256428783587],
            "before": [0.3900860516763329, 0.5176003306299248, 0.7615266049320679],
        },
    ),
    "B": (
        [
            [-6.822630545506351, -1.7536429698563945, 1.1840046974379672],
            [-10.011663837600054, -5.11035881523361, -7.845035378972824],
            [-4.933589509729337, -0.37091690967971536, 2.8279316763774425],
        ],
        [
            [-0.4442376363417888, -0.1856182639643403, 0.8764694989218536],
            [-0.40002909111197693, -0.5499893135659023, 0.7331360591509829],
        ],
        {
            "past": [-0.6981223949309129, -0.0023245623227715717, 0.7159746630335],
            "before": [-0.6981210380543027, -0.0023239275078605413, 0.7159759881357202],
        },
    ),
}  # fmt: skip
EXPECTED_COUNT = {"past": 0, "before": 2}


def _instance(name, side):
    world, (y1, y2), y3 = INSTANCES[name]
    return np.array(world), np.array([y1, y2, y3[side]])


def _parameters(world, y):
    """a², b², c², cos γ = y_1·y_2, cos β = y_1·y_3, cos α = y_2·y_3 of (2.1), in float64."""
    y = y / np.linalg.norm(y, axis=1, keepdims=True)

    def side2(i, j):
        return float(np.sum((world[i] - world[j]) ** 2))

    return side2(1, 2), side2(0, 2), side2(0, 1), float(y[0] @ y[1]), float(y[0] @ y[2]), float(y[1] @ y[2])


def _sympy_count(a2, b2, c2, p, q, r):
    """Real positive solutions of (2.1) for these float parameters taken exactly, by SymPy.

    With x_2 = u x_1, x_3 = v x_1, (2.1) is x_1² (1 + u² − 2up) = c², x_1² (1 + v² − 2vq) = b²,
    x_1² (u² + v² − 2uvr) = a²: a positive solution is a common root u, v > 0 of the two conics below
    (x_1 = c / √(1 + u² − 2up) > 0 then), and u is a real root of their resultant in v."""
    a2, b2, c2, p, q, r = map(sp.Rational, (a2, b2, c2, p, q, r))
    u, v = sp.symbols("u v")
    g1 = b2 * (1 + u**2 - 2 * u * p) - c2 * (1 + v**2 - 2 * v * q)
    g2 = a2 * (1 + u**2 - 2 * u * p) - c2 * (u**2 + v**2 - 2 * u * v * r)
    count = 0
    for root in sp.Poly(sp.resultant(g1, g2, v), u).real_roots():
        if not root > 0:
            continue
        u0 = root.evalf(60)
        for v0 in sp.Poly(g1.subs(u, u0), v).nroots(n=50):
            if abs(sp.im(v0)) < 1e-30 and sp.re(v0) > 0 and abs(g2.subs({u: u0, v: sp.re(v0)})) < 1e-30:
                count += 1
    return count


@pytest.mark.parametrize("name", sorted(INSTANCES))
@pytest.mark.parametrize("side", sorted(EXPECTED_COUNT))
def test_sympy_counts_a_pair_born_between_the_two_sides(name, side):
    world, y = _instance(name, side)
    assert _sympy_count(*_parameters(world, y)) == EXPECTED_COUNT[side]


@pytest.mark.parametrize("method", p3p.METHODS)
@pytest.mark.parametrize("name", sorted(INSTANCES))
@pytest.mark.parametrize("side", sorted(EXPECTED_COUNT))
def test_poses_at_a_loose_tolerance_are_the_real_roots(method, name, side):
    world, y = _instance(name, side)
    count = EXPECTED_COUNT[side]
    result = p3p.poses(world[None], y[None], method=method, tol=1e-6)  # a batch of one: the batched path
    assert int(result.mask.sum()) == count
    assert set(result.reason[~result.mask].tolist()) == {p3p.REASONS[p3p.NO_MORE]}
    # and the poses are solutions: the depths along each bearing solve (2.1)
    R, t = result.R[result.mask], result.t[result.mask]
    depth = np.linalg.norm(np.einsum("sij,kj->ski", R, world) + t[:, None], axis=-1)
    a2, b2, c2, cg, cb, ca = _parameters(world, y)
    a, b, c = np.sqrt([a2, b2, c2])
    res = p3p.residuals(depth, a, b, c, np.arccos(ca), np.arccos(cb), np.arccos(cg))
    assert res.shape == (count,) and (res < 1e-6).all()
