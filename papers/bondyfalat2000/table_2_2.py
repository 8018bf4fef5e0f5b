"""Bondyfalat 2000, Part I ch. 2 §2.2.2, Table 2.2: fundamental matrices from two synthetic photographs with
Gaussian pixel noise of standard deviation err, by "Svd", "Bezout" and "Optim" (F33 = 1).

The thesis's scene (cameras, points, their number) is unknown, so its F's cannot be recomputed. Two kinds of
checks stand in:

- On the printed matrices themselves (``data/table_2_2.tsv``, the table verbatim): what they determine
  alone — the three methods print the same F at err = 0; the Svd and Optim F's have rank 2 up to their
  printed digits (σ₃ at most the 2-norm of the half-unit rounding matrix, Weyl's bound), and so should the
  Bezout ones (the rank constraint det F = 0 is part of that system); Svd and Optim stay closer to each
  other than to Bezout, and Bezout drifts from F(err = 0) more than Svd at every noise level.
- On our experiment (two 512×512 views of the two-grid target with the §6.3 camera; 8 seeded noise draws
  per cell, also with ``--quick``): the same claims of the text, by :func:`symnum.vision.epipolar.estimate`
  — every method exact at err = 0, Optim closer to Svd than Bezout is, Bezout drifting. "Bezout" is a
  reconstruction (spec §5 [R]: 7 matches + det F = 0 by the Bézoutian).
"""

from pathlib import Path

import numpy as np

from symnum.reproduce import item
from symnum.vision import trials

DATA = Path(__file__).resolve().parent / "data" / "table_2_2.tsv"
ERRS = [0.0, 0.01, 0.05, 0.1, 0.3, 0.5, 1.0, 1.5, 2.0]
METHODS = ["Svd", "Bezout", "Optim"]
REPEATS = 8


def half_unit(text):
    """Half a unit of the last printed digit of a number written like '2.0570e-7' or '1'."""
    mantissa, _, exponent = text.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 0.5 * 10.0 ** (int(exponent or 0) - decimals)


def printed_table():
    """{(err, method): (F, half-unit matrix)} read from the verbatim table (our own reader, no eval)."""
    lines = [line for line in DATA.read_text(encoding="utf-8").splitlines() if not line.startswith("#")]
    out = {}
    for line in lines[1:]:
        err, method, *entries = line.split("\t")
        F = np.array([float(e) for e in entries]).reshape(3, 3)
        rounding = np.array([half_unit(e) for e in entries]).reshape(3, 3)
        rounding[2, 2] = 0.0  # F33 = 1 is the normalisation, exact
        out[float(err), method] = F, rounding
    return out


def rank_two_within_rounding(F, rounding):
    """σ₃(F) ≤ ‖E‖₂ for the rounding matrix E: some rank-2 matrix rounds to the printed F (Weyl)."""
    return bool(np.linalg.svd(F, compute_uv=False)[2] <= np.linalg.norm(rounding, 2))


def printed_checks():
    table = printed_table()
    noisy = ERRS[1:]
    F0 = table[0.0, "Svd"][0]
    distance = {key: np.linalg.norm(F - F0) for key, (F, _) in table.items()}
    return {
        "printed_identical_at_0": all(np.array_equal(table[0.0, m][0], F0) for m in METHODS),
        "printed_rank_two_svd_optim": all(
            rank_two_within_rounding(*table[e, m]) for e in ERRS for m in ("Svd", "Optim")
        ),
        "printed_rank_two_bezout": all(rank_two_within_rounding(*table[e, "Bezout"]) for e in ERRS),
        "printed_bezout_drifts": all(distance[e, "Bezout"] > distance[e, "Svd"] for e in noisy),
        "printed_svd_optim_agree": all(
            np.linalg.norm(table[e, "Svd"][0] - table[e, "Optim"][0])
            < np.linalg.norm(table[e, "Svd"][0] - table[e, "Bezout"][0])
            for e in noisy
        ),
    }


@item(
    "bondyfalat2000:table-2.2", kind="statistical", title="Table 2.2: fundamental matrices under pixel noise"
)
def compute(ctx):
    frame = ctx.sweep(trials.fundamental_trial, {"err": ERRS, "method": METHODS}, repeats=REPEATS)
    med = frame.groupby(["err", "method"]).median(numeric_only=True).reset_index()
    table = med[
        ["err", "method"] + [f"F{i}{j}" for i in (1, 2, 3) for j in (1, 2, 3)] + ["rel_error", "epipolar_rms"]
    ]
    ctx.write_table(table.map(lambda v: f"{v:.4e}" if isinstance(v, float) else v))
    err = {m: med[med.method == m].set_index("err")["rel_error"] for m in METHODS}
    noisy = ERRS[1:]
    far = {e: abs(np.log(err["Bezout"].loc[e] / err["Svd"].loc[e])) for e in noisy}
    return {
        **printed_checks(),
        "exact_at_zero": bool(all(err[m].loc[0.0] <= 1e-8 for m in METHODS)),
        "rank_two": bool(frame.rank_ratio.max() <= 1e-12),
        "svd_close_to_optim": bool(
            all(abs(np.log(err["Optim"].loc[e] / err["Svd"].loc[e])) < far[e] for e in noisy)
        ),
        "bezout_worse": bool(all(err["Bezout"].loc[e] > err["Svd"].loc[e] for e in noisy)),
        "no_errors": bool((frame["error"].fillna("") == "").all()),
    }


if __name__ == "__main__":
    from symnum.cli import main

    raise SystemExit(main(["reproduce", "bondyfalat2000:table-2.2"]))
