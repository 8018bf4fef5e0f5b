"""Bondyfalat 2000, Part I ch. 1 §1.3.3, the `sing` example: singular points of a plane curve of degree 8.

The over-determined system (p, p_x, p_x + p_y) (Prop. 9 matrix, ν = 19, 210 × 210, rank 189), after the
scaling x = 4X, y = 4Y (spec §2.7 [C]); inverse iteration (Alg. 4) with f_0 = x − 4 finds the singular point
whose x is closest to 4; the eigenvectors of M_{x−4}ᵀ (Alg. 1, :func:`symnum.polys.eigen_roots`) give all 21
points, x and y, on the float path, compared with the closed form of the spec (§2.7 [C], itself checked
here through :func:`symnum.polys.systems.sing_points`). The thesis prints no coordinates, only the curve p.
"""

import numpy as np
import sympy as sp

from symnum import polys
from symnum.polys import systems
from symnum.reproduce import item


def scaled_quotient():
    system, gens = systems.sing()
    x, y = gens
    scaled = [sp.expand(f.subs({x: 4 * x, y: 4 * y}, simultaneous=True)) for f in system]
    scaled = [sp.expand(f / max(abs(c) for c in sp.Poly(f, x, y).coeffs())) for f in scaled]
    return polys.overdetermined_multiplication_matrix(scaled, gens, f0=x - 1, nu=19)


@item("bondyfalat2000:sing", kind="exact", title="sing: 21 singular points, inverse iteration towards x = 4")
def compute(ctx):
    q = scaled_quotient()
    res = polys.inverse_power(q, rng=ctx.seed, tol=1e-4)
    _, _, roots = polys.eigen_roots(q.matrix, q.basis, systems.sing()[1])
    points = 4 * roots[np.argsort(roots[:, 0].real)]  # x = 4X, y = 4Y
    closed = systems.sing_points()
    closed = closed[np.argsort(closed[:, 0])]
    return {
        "N": q.square.shape[0],
        "rank": q.rank,
        "D": q.delta,
        "points": len(points),
        "all_real": bool(np.all(np.abs(points.imag) < 1e-6)),
        "x_coordinates": points[:, 0].real,
        "y_coordinates": points[:, 1].real,
        "closest_to_4": 4 * res.root.real,
        "iterations": res.iterations,
        "closed_form_x": closed[:, 0],
        "closed_form_y": closed[:, 1],
    }


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "bondyfalat2000:sing"]))
