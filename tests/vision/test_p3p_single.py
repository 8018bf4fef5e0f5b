"""P3P on one instance (Bondyfalat 2000, §2.1; issue 18, item 6a): ``p3p.poses`` on world points and
bearings of shape (3, 3) takes the plain-float path of ``symnum.vision._p3p_single``; its results are the
batched ones — slot by slot to 1e-12, masks, NaN patterns and error codes equal — on seeded random
instances of every kind and on degenerate input."""

import numpy as np
import pytest

from symnum.vision import _p3p_single, p3p


def _instances(n, seed):
    """Generic, coplanar and right-angle instances, and generic ones in other units and far from their
    origin (the last beyond what float64 can verify to 1e-9)."""
    rng = np.random.default_rng(seed)
    worlds, ys = [], []
    for kind in ("generic", "coplanar", "right-angle"):
        world, y, _, _ = p3p.random_instances(n, rng, kind=kind)
        worlds.append(world)
        ys.append(y)
    world, y, _, _ = p3p.random_instances(n, rng)
    worlds += [world * rng.uniform(1e-3, 1e3, (n, 1, 1)), world + rng.uniform(1e6, 1e9, (n, 1, 1))]
    ys += [y * rng.uniform(0.1, 10, (n, 3, 1)), y]  # bearings need not be unit vectors
    return np.concatenate(worlds), np.concatenate(ys)


def _assert_same(single, batch, k, reasons=None):
    """The single result equals slot k of the batched one: masks, codes, NaN patterns exactly, values
    to 1e-12 relative to the instance's scale."""
    assert single.R.shape == (4, 3, 3) and single.t.shape == (4, 3) and single.mask.shape == (4,)
    assert single.code.shape == () and single.code.dtype == batch.code.dtype
    assert np.array_equal(single.mask, batch.mask[k]), k
    assert int(single.code) == int(batch.code[k]), k
    reasons = batch.reason if reasons is None else reasons  # the whole batch's: computed once by callers
    assert single.reason.tolist() == reasons[k].tolist()
    for ours, theirs in (
        (single.R, batch.R[k]),
        (single.t, batch.t[k]),
        (single.residual, batch.residual[k]),
    ):
        assert np.array_equal(np.isnan(ours), np.isnan(theirs)), k
        scale = 1 + np.abs(np.nan_to_num(theirs)).max()
        assert np.abs(np.nan_to_num(ours - theirs)).max() <= 1e-12 * scale, k


@pytest.mark.parametrize("seed", [0, 1])
def test_single_equals_batched_on_seeded_instances(seed):
    world, y = _instances(400, seed)
    batch = p3p.poses(world, y)
    scalar = np.zeros(len(world), dtype=bool)
    reasons = batch.reason
    for k in range(len(world)):
        _assert_same(p3p.poses(world[k], y[k]), batch, k, reasons)
        scalar[k] = _p3p_single.poses_single(world[k], y[k], 1e-9) is not None
    # the plain-float path decides (almost) every instance itself; far from the origin the quick check
    # cannot pass (float64 cannot verify those poses to 1e-9) and the batch's full polish decides
    assert scalar[:1600].mean() >= 0.99 and not scalar[1600:].any()
    assert batch.mask.any(axis=1).mean() > 0.75 and (batch.code == p3p.UNVERIFIABLE).sum() > 100


def _degenerate():
    """Each degenerate case of P3P, one instance each (label, world, bearings)."""
    world, y, _, _ = p3p.random_instances(1, 3)
    world, y = world[0], y[0]
    cases = []
    collinear = world.copy()
    collinear[2] = 2 * collinear[1] - collinear[0]
    cases.append(("collinear", collinear, y))
    for i, j in ((0, 1), (0, 2), (1, 2)):
        same = y.copy()
        same[j] = same[i]
        cases.append((f"parallel {i}{j}", world, same))
    unit_world = np.array([[0.0, 0, 5], [1, 0, 6], [0, 1, 4]])
    unit_y = unit_world / np.linalg.norm(unit_world, axis=1, keepdims=True)
    exact = unit_y.copy()
    exact[[0, 1]] = [0.0, 0.0, 1.0]
    cases.append(("exactly parallel unit bearings", unit_world, exact))
    cases.append(("identity pose", unit_world, unit_y))
    for value in (np.nan, np.inf, -np.inf):
        bad_w, bad_y = world.copy(), y.copy()
        bad_w[1, 2] = value
        bad_y[2, 0] = value
        cases += [(f"world {value}", bad_w, y), (f"bearing {value}", world, bad_y)]
    zero = y.copy()
    zero[1] = 0.0
    cases.append(("zero bearing", world, zero))
    repeated = world.copy()
    repeated[1] = repeated[0]
    cases.append(("side of length 0", repeated, y))
    cases.append(("all points equal", np.ones((3, 3)), y))
    for unit in (1e-3, 1e3):
        nearly = unit * np.array([[0.0, 0, 5], [1, 0, 5], [2, 1e-12, 5]])
        cases.append((f"nearly collinear ({unit})", nearly, unit_y))
    cases.append(("far from the origin", world + 1e12, y))
    cases.append(("huge coordinates", world * 1e200, y))
    cases.append(("tiny coordinates", world * 1e-200, y))
    cases.append(("integers", np.array([[0, 0, 5], [1, 0, 6], [0, 1, 4]]), unit_y))
    return cases


@pytest.mark.parametrize("tol", [1e-9, 1e-14, 2.0])
def test_single_equals_batched_on_degenerate_input(tol):
    cases = _degenerate()
    world = np.stack([np.asarray(w, dtype=float) for _, w, _ in cases])
    y = np.stack([np.asarray(v, dtype=float) for _, _, v in cases])
    batch = p3p.poses(world, y, tol=tol)
    for k, (label, w, v) in enumerate(cases):
        with np.errstate(all="raise"):  # the plain-float path must not warn (numpy's flags stay clean)
            single = p3p.poses(w, v, tol=tol)
        try:
            _assert_same(single, batch, k)
        except AssertionError as exc:
            raise AssertionError(label) from exc
    reasons = {label: set(r) for (label, _, _), r in zip(cases, batch.reason.tolist(), strict=True)}
    assert reasons["collinear"] == {p3p.REASONS[p3p.COLLINEAR]}
    assert reasons["parallel 12"] == {p3p.REASONS[p3p.ILL_POSED]}
    assert reasons["world nan"] == {p3p.REASONS[p3p.NOT_FINITE]}
    assert reasons["bearing inf"] == {p3p.REASONS[p3p.NOT_FINITE]}
    if tol == 1e-9:
        assert batch.mask[[label == "identity pose" for label, _, _ in cases]].any()
        assert p3p.REASONS[p3p.UNVERIFIABLE] in reasons["far from the origin"]


def test_single_keeps_the_errors_and_the_other_method():
    world, y, _, _ = p3p.random_instances(1, 0)
    with pytest.raises(ValueError, match="shape"):
        p3p.poses(world[0, :2], y[0, :2])
    with pytest.raises(ValueError, match="method"):
        p3p.poses(world[0], y[0], method="ransac")
    # macaulay on one instance goes through the batch: the same as slot 0 of a batch of one
    one = p3p.poses(world[0], y[0], method="macaulay")
    _assert_same(one, p3p.poses(world[:1], y[:1], method="macaulay"), 0)
    # a batch of one keeps its batch axis and equals the single call
    batch = p3p.poses(world[:1], y[:1])
    assert batch.R.shape == (1, 4, 3, 3)
    _assert_same(p3p.poses(world[0], y[0]), batch, 0)


def test_single_recovers_the_true_pose():
    world, y, R, t = p3p.random_instances(300, 11)
    found = 0
    for k in range(len(world)):
        Rs, ts, mask = p3p.poses(world[k], y[k])
        err = np.abs(Rs - R[k]).max(axis=(1, 2)) + np.abs(ts - t[k]).max(axis=1) / np.abs(t[k]).max()
        found += bool((mask & (err < 1e-6)).any())
        assert p3p.pose_residuals(Rs[mask], ts[mask], world[k], y[k]).max(initial=0.0) <= 1e-9
    assert found >= 299


def test_batched_results_do_not_depend_on_the_batch_size():
    """A batch of one gives its instance's slot of a large batch. Before the sums of three products were
    written out, einsum's order of summation depended on its operands' strides and alignment: a batch of
    one was seen 3.6e-11 from the large batch on a coplanar instance (not reproducible at will)."""
    world, y = _instances(400, 0)
    batch = p3p.poses(world, y)
    reasons = batch.reason
    for k in range(400, 800):  # the coplanar ones: where a last-bit change shows
        one = p3p.poses(world[k : k + 1], y[k : k + 1])
        single = type(one)((one.R[0], one.t[0], one.mask[0]), one.residual[0], one.code[0])
        _assert_same(single, batch, k, reasons)
