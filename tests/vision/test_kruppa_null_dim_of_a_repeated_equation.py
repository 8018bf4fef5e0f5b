"""solve_macaulay's null_dim (Bondyfalat 2000, §1.4, Prop. 9; spec §9.2 check 9) counts the zero singular
values of the Macaulay matrix, also when they are exact zeros: one quadric given k times at ν = 2 (the
matrix is then the k coefficient columns, of rank 1) has k − 1 of them, and its roots (every y with
y1 = 0 for y1² = 0) are not isolated: the solver must not read null_dim = 1, 'a unique root', which is what
calibrate's callers rely on (tests/vision/test_kruppa_null_dim_counts_the_roots.py)."""

import warnings

import numpy as np
import pytest

from symnum.vision import kruppa


@pytest.mark.parametrize("factors", [(1, 1, 1), (1, 2, -3), (1, 1, 1, 1)])
def test_a_repeated_equation_has_corank_copies_minus_one(factors):
    Q = np.zeros((len(factors), 6, 6))
    Q[:, 0, 0] = factors  # c · y1² = 0, k times (K11 is k's position 0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # the null vector is not an evaluation vector
        sol = kruppa.solve_macaulay(kruppa.KruppaSystem(Q), nu=2)
    assert sol.size == (21, len(factors))
    assert sol.null_dim == len(factors) - 1
    assert np.array_equal(sol.singular_values[: len(factors) - 1], np.zeros(len(factors) - 1))
