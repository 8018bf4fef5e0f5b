"""Richard 2011, ch. 4 §1.3, Fig. 4.6: Euler circles at the α-scale (Scheme 2) and the square R_β.

(a) (R, α, β) = (1, 25, 35): αR < β (Corollary 1), 8-connected; (b) (1, 24, 22): not 8-connected, and
every break starts outside R_22 (Theorem 10). Steps are green when they start inside R_β, red otherwise.
Corollary 1 itself (:func:`~symnum.digital.connectivity.initial_arc_condition`) is checked on the spec's
grid (§5.2): no violation, and not necessary (254 of the 25,402 cases outside it have a connected first
step).
"""

import numpy as np

from symnum.digital import circle_batch, euler_circle, euler_circle_states, one_turn
from symnum.digital.connectivity import breaks, in_square, initial_arc_condition, violations
from symnum.digital.render import new_axes, plot_circle_with_squares
from symnum.reproduce import item

#: Spec §5.2's grid for the corollaries: R = k/10 (k = 1..29), α, β ∈ 1..39.
GRID = [(f"{k}/10", a, b) for k in range(1, 30) for a in range(1, 40) for b in range(1, 40)]


def first_step_connected(scheme, grid=GRID):
    """{(R, α, β): is the first step of the α-scale circle 8-connected}, batched per β."""
    out = {}
    for beta in sorted({b for _, _, b in grid}):
        cases = [(r, a) for r, a, b in grid if b == beta]
        pts = circle_batch([r for r, _ in cases], [a for _, a in cases], beta, 1, "alpha", scheme)
        step = np.abs(pts[1] - pts[0]).max(axis=1) <= 1
        out.update({(r, a, beta): bool(s) for (r, a), s in zip(cases, step, strict=True)})
    return out


@item("richard2011:fig-4.6", kind="exact", title="Euler circles at the alpha-scale and the square R_beta")
def compute(ctx):
    a = euler_circle(1, 25, 35, one_turn(35) - 1)
    b = euler_circle(1, 24, 22, one_turn(22) - 1)
    fig, axes = new_axes(2)
    plot_circle_with_squares(axes[0], a, 35, title="(a) (R, alpha, beta) = (1, 25, 35)")
    plot_circle_with_squares(axes[1], b, 22, title="(b) (1, 24, 22)")
    ctx.save_figure(fig)
    return {
        "a_connected": bool(breaks(a).size == 0),
        "a_points": len(a),
        "a_start": a[0].tolist(),
        "a_end": a[-1].tolist(),
        "a_distinct_pixels": len({tuple(p) for p in a.tolist()}),
        "b_connected": bool(breaks(b).size == 0),
        "b_breaks": int(breaks(b).size),
        "b_first_break": int(breaks(b)[0]),
        "b_breaks_from_inside_square": int(violations(b, in_square(b, 22)).size),
        "b_first_states": euler_circle_states(1, 24, 22, 2).tolist(),
        "a_corollary_1": bool(initial_arc_condition(1, 25, 35)),
        "b_corollary_1": bool(initial_arc_condition(1, 24, 22)),
        **corollary_1_counts(),
    }


def corollary_1_counts():
    """Corollary 1 (αR < β ⇒ connected initial arc) on the spec's grid, through initial_arc_condition:
    its violations, and the cases outside it whose first step is connected all the same."""
    connected = first_step_connected("euler")
    inside = {c: initial_arc_condition(*c) for c in GRID}
    return {
        "corollary_1_violations": sum(inside[c] and not connected[c] for c in GRID),
        "corollary_1_not_necessary": [
            sum(not v for v in inside.values()),
            sum(not inside[c] and connected[c] for c in GRID),
        ],
    }


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "richard2011:fig-4.6"]))
