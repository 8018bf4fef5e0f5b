"""The table of the exhaustive study (Richard 2011, App. E; sweep.exhaustive_sweep): one row per
(scheme, k), with the column ``beta`` = 2^k its Returns section names, beside the counts summed over the
radii."""

from symnum.digital import sweep


def test_exhaustive_sweep_rows_carry_beta_two_to_the_k():
    table = sweep.exhaustive_sweep(12, schemes=("euler", "heun"), max_k=4)
    assert list(zip(table["scheme"], table["k"], strict=True)) == [
        (s, k) for s in ("euler", "heun") for k in range(5)
    ]
    assert table["beta"].tolist() == [2 ** int(k) for k in table["k"]]
    # the same scale run alone: the row's counts are those of run_scale at beta = 2^k
    for row in table.itertuples():
        alone = sweep.run_scale(row.scheme, int(row.k), list(range(1, 13)))
        assert row.violations == int(alone["violations"].sum()) == 0
