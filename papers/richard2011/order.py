"""Richard 2011, ch. 4 §1.4 and ch. 5 §1.3: the order of the arithmetized Euler and Heun schemes.

R = 1, one turn (N = ⌊2πβ⌋), error max_n ‖Z_n/ω − z(n/β)‖∞ with α tied to β (spec §5.4). Theorem 12 and
Cor. 2: Euler has order 1 when β/α is limited; Theorem 14 and Cor. 3: Heun has order 2 when β²/α is
limited, order 1 at α = β; Cor. 4: order 2 (α ≳ β²) and the connectivity condition αR < β − 2 exclude each
other. The bound (4.21) holds and is loose.
"""

from symnum.digital.analysis import circle_error, error_bound, order_study
from symnum.digital.connectivity import initial_arc_condition
from symnum.digital.render import new_axes, plot_order
from symnum.reproduce import item

BETAS = [25, 50, 100, 200, 400, 800, 1600]


@item(
    "richard2011:order",
    kind="exact",
    title="order of the arithmetized Euler and Heun schemes (alpha tied to beta)",
)
def compute(ctx):
    studies = {
        "Euler, alpha=beta": order_study("euler", BETAS, 1),
        "Euler, alpha=beta^2": order_study("euler", BETAS[:-1], 2),
        "Heun, alpha=beta^2": order_study("heun", BETAS[:-1], 2),
        "Heun, alpha=beta^3": order_study("heun", BETAS[:4], 3),
        "Heun, alpha=beta": order_study("heun", BETAS, 1),
    }
    fig, (ax,) = new_axes(size=5.5)
    plot_order(ax, studies)
    ctx.save_figure(fig)
    euler, heun2, heun1 = (
        studies["Euler, alpha=beta"],
        studies["Heun, alpha=beta^2"],
        studies["Heun, alpha=beta"],
    )
    euler2, heun3 = studies["Euler, alpha=beta^2"], studies["Heun, alpha=beta^3"]
    bounds = [error_bound(1, b, b) for b in BETAS]
    return {
        "euler_order": euler["order"],
        "euler_errors": euler["error"],
        "euler_scaled_min": min(euler["scaled"]),
        "euler_scaled_max": max(euler["scaled"]),
        "heun_beta2_order": heun2["order"],
        "heun_beta2_errors": heun2["error"],
        "heun_beta2_scaled_min": min(heun2["scaled"]),
        "heun_beta2_scaled_max": max(heun2["scaled"]),
        "heun_beta_order": heun1["order"],
        "heun_beta_errors": heun1["error"],
        "heun_beta_scaled_min": min(heun1["scaled"]),
        "heun_beta_scaled_max": max(heun1["scaled"]),
        "euler_beta2_errors": euler2["error"],
        "heun_beta3_errors": heun3["error"],
        "euler_pure_limit": euler2["scaled"][-1],
        "heun_pure_limit": heun3["scaled"][-1],
        "bound_421": bounds,
        "bound_holds": all(e <= b for e, b in zip(euler["error"], bounds, strict=True)),
        "order_2_excludes_connectivity": not any(initial_arc_condition(1, b * b, b, "heun") for b in BETAS),
        "heun_beta_error_at_25_mpmath": circle_error(1, 25, 25, "heun", backend="mpmath"),
    }


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "richard2011:order"]))
