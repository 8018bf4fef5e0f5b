"""Richard 2011, ch. 5 §1.2, Fig. 5.2: Heun circles at the α- and β-scales, squares R_β and R_{β−2}.

Theorem 13: arcs inside R_{β−2} are 8-connected. The thesis adds that simulations suggest R_β suffices
("cela reste à prouver"). That conjecture is false (spec §5.3, ERRATA.md): R = 1, α = 8, β = 7, step 7
goes from (−7, 4) ∈ R_7 to (−8, 2). R_{β−1} shows no failure on our grid (empirical, not proven).
"""

import numpy as np

from symnum.digital import circle_batch, heun_circle, one_turn
from symnum.digital.connectivity import (
    adjacent,
    breaks,
    closes,
    in_square,
    initial_arc_condition,
    violations,
)
from symnum.digital.render import new_axes, plot_circle_with_squares
from symnum.reproduce import item

GRID_RADII = ["1", "4/5", "6/5", "2", "1/2", "37/10", "1/3", "7/4", "5"]  # spec §5.2
#: Spec §5.2's grid for the corollaries: R = k/10 (k = 1..29), α, β ∈ 3..39.
COROLLARY_GRID = [(f"{k}/10", a, b) for k in range(1, 30) for a in range(1, 40) for b in range(3, 40)]


def failures_by_region(max_alpha, max_beta, scale="alpha", turns=3):
    """Heun breaks over the grid, counted by the region their start lies in (R_{β−2}, R_{β−1}, R_β)."""
    counts = {"R_beta-2": 0, "R_beta-1": 0, "R_beta": 0, "steps": 0}
    alphas = np.arange(1, max_alpha + 1)
    radii = np.repeat(np.array(GRID_RADII, dtype=object), alphas.size)
    for beta in range(3, max_beta + 1):
        pts = circle_batch(
            radii, np.tile(alphas, len(GRID_RADII)), beta, turns * one_turn(beta), scale, "heun"
        )
        jump = np.abs(np.diff(pts, axis=0)).max(axis=2) > 1  # (steps, batch)
        starts = pts[:-1][jump]
        counts["steps"] += jump.size
        for key, shrink in (("R_beta-2", 2), ("R_beta-1", 1), ("R_beta", 0)):
            counts[key] += int(in_square(starts, beta, shrink).sum())
    return counts


@item(
    "richard2011:fig-5.2",
    kind="qualitative",
    title="Heun circles, squares R_beta and R_(beta-2); R_beta conjecture refuted",
)
def compute(ctx):
    n = one_turn(35) - 1
    a1, a2 = heun_circle(1, 25, 35, n), heun_circle(1, 24, 22, one_turn(22) - 1)
    b1 = heun_circle("0.8", 20, 20, one_turn(20) - 1, scale="beta")
    b2 = heun_circle("1.2", 20, 20, one_turn(20) - 1, scale="beta")
    fig, axes = new_axes(4, size=4)
    for ax, pts, beta, title in (
        (axes[0], a1, 35, "(a) Heun alpha-scale (1, 25, 35)"),
        (axes[1], a2, 22, "(a) (1, 24, 22)"),
        (axes[2], b1, 20, "(b) Heun beta-scale (0.8, 20, 20)"),
        (axes[3], b2, 20, "(b) (1.2, 20, 20)"),
    ):
        plot_circle_with_squares(ax, pts, beta, shrinks=(0, 2), title=title)
    ctx.save_figure(fig)
    counter = heun_circle(1, 8, 7, 8)
    grid = failures_by_region(*((12, 16) if ctx.quick else (60, 60)))
    grid_beta = failures_by_region(*((12, 16) if ctx.quick else (60, 60)), scale="beta")
    fig, (ax,) = new_axes(size=5)
    plot_circle_with_squares(
        ax, heun_circle(1, 8, 7, one_turn(7) - 1), 7, shrinks=(0, 1, 2), title="R=1, alpha=8, beta=7"
    )
    ctx.save_figure(fig, "counterexample")
    return {
        "a_connected": bool(breaks(a1).size == 0),
        "a_end": a1[-1].tolist(),
        "a_closes": bool(closes(a1)),
        "a2_breaks": int(breaks(a2).size),
        "a2_first_break": int(breaks(a2)[0]),
        "b_connected": bool(breaks(b1).size == 0),
        "b_end": b1[-1].tolist(),
        "b2_breaks": int(breaks(b2).size),
        "theorem_13_violations": int(
            sum(violations(p, in_square(p, beta, 2)).size for p, beta in ((a1, 35), (a2, 22)))
        ),
        "conjecture_r_beta_holds": bool(grid["R_beta"] == grid["R_beta-1"]),
        "counterexample_step": [tuple(counter[7].tolist()), tuple(counter[8].tolist())],
        "counterexample_start_in_r_beta": bool(in_square(counter[7:8], 7)[0]),
        "counterexample_adjacent": bool(adjacent(counter[7], counter[8])),
        "grid_breaks_from_r_beta_minus_2": grid["R_beta-2"],
        "grid_breaks_from_r_beta_minus_1": grid["R_beta-1"],
        "grid_breaks_from_r_beta": grid["R_beta"],
        "grid_beta_scale_breaks_from_r_beta_minus_1": grid_beta["R_beta-1"],
        "grid_beta_scale_breaks_from_r_beta": grid_beta["R_beta"],
        "beta_scale_counterexample_break": bool(
            21 in breaks(heun_circle(1, 1, 3, 22, scale="beta")).tolist()
        ),
        "a_corollary_2": bool(initial_arc_condition(1, 25, 35, "heun")),
        "a2_corollary_2": bool(initial_arc_condition(1, 24, 22, "heun")),
        **corollary_2_counts(),
    }


def corollary_2_counts():
    """Corollary 2 of ch. 5 (Heun, αR < β − 2 ⇒ connected initial arc) on the spec's grid, through
    initial_arc_condition: its violations, and how many cases it covers."""
    inside = [c for c in COROLLARY_GRID if initial_arc_condition(*c, "heun")]
    broken = 0
    for beta in sorted({b for _, _, b in inside}):
        cases = [(r, a) for r, a, b in inside if b == beta]
        pts = circle_batch([r for r, _ in cases], [a for _, a in cases], beta, 1, "alpha", "heun")
        broken += int((np.abs(pts[1] - pts[0]).max(axis=1) > 1).sum())
    return {"corollary_2_violations": broken, "corollary_2_cases": len(inside)}


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "richard2011:fig-5.2"]))
