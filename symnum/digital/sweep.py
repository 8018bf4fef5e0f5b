"""Exhaustive connectivity and closure sweep over radii and ω-scales 2^k (Richard 2011, Part II).

**Which curves.** At the α-scale the drawn pixel of an ω-scale value X is X ÷ β (Scheme 2 / 5), and the
ω-scale recurrences (4.5) and (5.4) involve only β. A radius ρ means ρ pixels of that α-grid, i.e.
R = ρ/α and ⌊ωR⌋ = ρβ. So the drawn curve of radius ρ at (α, β) depends on (ρ, β) only: for ω = 2^K
every split (α, β) = (2^(K−k), 2^k), k = 0..K, draws the same curves as α = 1, β = 2^k, and Corollary 1
(αR = ρ < β), Corollary 2 of ch. 5 (ρ < β − 2) and the squares R_β, R_{β−2} (in α-pixels) do not involve α
either (``test_alpha_split_draws_the_same_curve`` checks the identity). Sweeping every radius at β = 2^k,
k = 0..K, therefore covers every radius at every split of every ω = 2^k' with k' ≤ K.

**What is recorded.** One turn, ⌊2πβ⌋ + 1 steps, per (scheme, k, ρ): the breaks (steps n → n+1 whose end
pixel is not 8-adjacent to the start), the first one, the theorem violations (a break whose start pixel
lies in R_β for Euler, Theorem 10, or R_{β−2} for Heun, Theorem 13), and the closure (one of the last
:data:`CLOSE_WINDOW` pixels is 8-adjacent to the start; the exact end of a turn falls between steps).
Every radius runs its whole turn: violations and closure need every step, so there is no early stop.

**How, exactly.** Integers only, int64 when :func:`symnum.digital.schemes.int_dtype` proves that no value
overflows (object ints otherwise), with β = 2^k so that ``v // β`` is the arithmetic shift ``v >> k``
(floor for negative v too). Two exact methods, checked against the reference schemes in the tests:

- ``"steps"``: every step, all radii of a batch at once (NumPy);
- ``"events"``: the increments of a step are functions of a few floors, ``X ÷ β``, ``(−Y) ÷ β`` and
  ``Y ÷ β`` (plus ``(−2Y − X ÷ β) ÷ 2β`` and ``(2X + (−Y) ÷ β) ÷ 2β`` for Heun). While none of them
  changes, the state moves on a straight line with constant increments and the pixel does not change, so
  the run jumps straight to the first step at which one of them changes (a division per floor). A turn then
  costs O(ρ) jumps instead of 2πβ steps: this is what makes β = 2^20 (6.6 M steps a turn) affordable.

``"auto"`` picks, per radius, the cheaper of the two (events when ρ is small against β).
"""

import math
import time

import numpy as np

from symnum.digital.schemes import int_dtype, one_turn

THEOREM_SHRINK = {"euler": 0, "heun": 2}  # R_β (Theorem 10, Cor. 1) and R_{β−2} (Theorem 13, Cor. 2 ch. 5)
CLOSE_WINDOW = 4
EVENT_COST = {"euler": 52, "heun": 75}  # measured: a turn by events costs about this × ρ plain steps
_COMPACT = 0.75  # the event loop drops finished radii when fewer than this fraction is still running


def _step(scheme, k, x, y, px, t):
    """One exact ω-scale step at β = 2^k, in place (`px` = X ÷ β, `t` a scratch array).

    Scheme 1 (4.5) for Euler, Scheme 4 (5.4) for Heun; ``v >> k`` is ``v ÷ 2^k`` (floor, also for v < 0).
    """
    np.negative(y, out=t)
    np.right_shift(t, k, out=t)  # (−Y) ÷ β
    if scheme == "euler":
        x += t  # F¹ = (−Y) ÷ β
        y += px  # F² = X ÷ β
        return
    # Heun: A¹ + C¹ = −2Y − X ÷ β and A² + C² = 2X + (−Y) ÷ β (spec §3, Theorem 13 (a)).
    f2 = np.right_shift(2 * x + t, k + 1)
    np.multiply(y, -2, out=t)
    t -= px
    np.right_shift(t, k + 1, out=t)
    x += t
    y += f2


class _Tally:
    """Per-radius counters of breaks, first break and violations; `half` is the half side of the square."""

    def __init__(self, size, half):
        self.breaks = np.zeros(size, dtype=np.int64)
        self.first = np.full(size, -1, dtype=np.int64)
        self.violations = np.zeros(size, dtype=np.int64)
        self.half = half

    def record(self, ids, step, px, py, qx, qy):
        """Record the steps ``step`` (array or int) of radii `ids` from pixel (px, py) to (qx, qy)."""
        broken = (np.abs(qx - px) > 1) | (np.abs(qy - py) > 1)
        if not broken.any():
            return
        where = np.flatnonzero(broken)
        idx = ids[where]
        self.breaks[idx] += 1
        n = step[where] if np.ndim(step) else np.full(where.size, step, dtype=np.int64)
        fresh = self.first[idx] < 0
        self.first[idx[fresh]] = n[fresh]
        h = self.half
        sx, sy = px[where], py[where]
        inside = ((-h <= sx) & (sx < h) & (-h <= sy) & (sy < h)).astype(bool)
        self.violations[idx[inside]] += 1


def _run_steps(scheme, k, x, y, ids, first_step, count, tally):
    """`count` plain steps from step index `first_step`, in place, recording every break."""
    px, py = x >> k, y >> k
    qx, qy, d, e, t = (np.empty_like(x) for _ in range(5))
    for n in range(first_step, first_step + count):
        _step(scheme, k, x, y, px, t)
        np.right_shift(x, k, out=qx)
        np.right_shift(y, k, out=qy)
        np.subtract(qx, px, out=d)
        np.abs(d, out=d)
        np.subtract(qy, py, out=e)
        np.abs(e, out=e)
        np.maximum(d, e, out=d)
        if d.max() > 1:  # some pixel jumped: record which (rare once the curves are connected)
            tally.record(ids, n, px, py, qx, qy)
        px, qx, py, qy = qx, px, qy, py


def _jump(m, v, dv, gf, mask):
    """Lower `m` (floats) to h / |dv|, whose floor is m' − 1 for the least m' ≥ 1 with
    ``(v + m'·dv) >> e != v >> e``.

    `mask` = 2^e − 1 and `gf` = |dv| as floats. The distance h to the edge of v's block of 2^e, in the
    direction of dv, is an integer below 2^53, so the correctly rounded float quotient h / |dv| has the
    exact floor ⌊h / |dv|⌋ (a quotient just below an integer q would need h ≥ 2^53 to round up to q).
    Where dv = 0 the quotient is inf or nan (0/0), and ``fmin`` ignores it: that floor never changes.
    """
    r = v & mask
    np.fmin(m, np.where(dv < 0, r, mask - r) / gf, out=m)


def _run_events(scheme, k, x, y, ids, target, tally):
    """Run every radius from step 0 to step `target` by jumps between floor changes, in place (exact).

    Between two changes of the floors that the increments (F¹, F²) depend on, every step adds the same
    (F¹, F²); the pixel (X ÷ β, Y ÷ β) is one of those floors, so only the last step of a jump can move it.
    The floors: X ÷ β; Y ÷ β and (−Y) ÷ β = −((Y − 1) ÷ β) − 1; for Heun also U ÷ 2β and W ÷ 2β with
    U = −2Y − X ÷ β and W = 2X + (−Y) ÷ β, linear in the state while the first ones are constant.
    """
    if k + 1 >= 53 or x.dtype == object:  # the float floor of _jump needs block sizes below 2^53
        _run_steps(scheme, k, x, y, ids, 0, target, tally)
        return
    mask, mask2 = (1 << k) - 1, (1 << (k + 1)) - 1
    live = np.arange(ids.size)
    lx, ly = x.copy(), y.copy()
    ln = np.zeros(ids.size, dtype=np.int64)
    a, py = lx >> k, ly >> k
    it = 0
    with np.errstate(divide="ignore", invalid="ignore"):
        while live.size:
            c = np.right_shift(-ly, k)  # (−Y) ÷ β
            if scheme == "euler":
                f1, f2 = c, a
            else:
                u, w = -2 * ly - a, 2 * lx + c
                f1, f2 = u >> (k + 1), w >> (k + 1)
            g1, g2 = np.abs(f1).astype(float), np.abs(f2).astype(float)
            m = (target - 1 - ln).astype(float)  # m − 1 ≤ the steps left − 1
            _jump(m, lx, f1, g1, mask)
            _jump(m, ly, f2, g2, mask)
            _jump(m, ly - 1, f2, g2, mask)
            if scheme == "heun":
                _jump(m, u, -f2, g2 * 2, mask2)  # U moves by −2F² a step, W by 2F¹
                _jump(m, w, f1, g1 * 2, mask2)
            step = m.astype(np.int64) + 1
            lx += step * f1
            ly += step * f2
            ln += step
            qx, qy = lx >> k, ly >> k
            tally.record(ids[live], ln - 1, a, py, qx, qy)
            a, py = qx, qy
            it += 1
            if it % 16 == 0 or live.size < 64:
                done = ln >= target
                if done.all() or (done.any() and (~done).sum() < _COMPACT * live.size):
                    x[live[done]], y[live[done]] = lx[done], ly[done]
                    keep = ~done
                    live, lx, ly, ln, a, py = (v[keep] for v in (live, lx, ly, ln, a, py))


def run_scale(scheme, k, radii, steps=None, method="auto"):
    """One turn of the `scheme` circle at α = 1, β = 2^k for all `radii` at once (exact integers).

    Parameters
    ----------
    scheme : {"euler", "heun"}
        Scheme 2 (Euler) or Scheme 5 (Heun) at the α-scale.
    k : int
        β = ω = 2^k (see the module docstring for why α = 1 stands for every split of ω).
    radii : sequence of int
        Radii ρ ≥ 1 in α-pixels; the start is (0, ρβ) at the ω-scale, pixel (0, ρ).
    steps : int, optional
        Default one turn and one step, ⌊2πβ⌋ + 1 (so ⌊2πβ⌋ + 2 points).
    method : {"auto", "steps", "events"}
        See the module docstring; all three give the same result.

    Returns
    -------
    dict of arrays (one entry per radius)
        ``radius``, ``breaks`` (count), ``first_break`` (−1 if none), ``violations`` (breaks starting in
        the theorem's square), ``closed`` (a final pixel 8-adjacent to the start), ``covered`` (the theorem's
        initial-arc condition holds), ``events`` (radius ran by jumps), ``mask`` (True where the radius is
        valid, ρ ≥ 1; the other rows hold no run), ``error`` (0: the integer arithmetic is exact, int64
        only where :func:`~symnum.digital.schemes.int_dtype` proves it cannot overflow) and ``reason``
        ("" where valid), plus ``k``, ``beta``, ``steps`` and ``dtype``.

    Examples
    --------
    >>> out = run_scale("euler", 5, [20, 31, 40])
    >>> out["breaks"].tolist(), out["violations"].tolist(), out["covered"].tolist()
    ([0, 1, 42], [0, 0, 0], [True, True, False])

    ρ = 31 < β = 32 starts inside R_β, yet the Euler spiral leaves the square and breaks once (outside).

    >>> ev = run_scale("euler", 5, [20, 31, 40], method="events")
    >>> ev["breaks"].tolist(), ev["first_break"].tolist() == out["first_break"].tolist()
    ([0, 1, 42], True)

    A radius that is not one is masked out with its reason, not run as a circle of radius 0:

    >>> bad = run_scale("euler", 5, [0, 20])
    >>> bad["mask"].tolist(), bad["closed"].tolist(), str(bad["reason"][0])
    ([False, True], [False, False], 'radius must be a positive integer (rho >= 1)')
    """
    if scheme not in THEOREM_SHRINK:
        raise ValueError(f"scheme must be 'euler' or 'heun', got {scheme!r}")
    if method not in ("auto", "steps", "events"):
        raise ValueError(f"method must be 'auto', 'steps' or 'events', got {method!r}")
    beta = 2**k
    given = np.asarray(radii)
    radii, mask, reason = _radii(radii)
    steps = one_turn(beta) + 1 if steps is None else int(steps)
    dtype = int_dtype(int(radii.max()) * beta, beta, steps)
    half = beta - THEOREM_SHRINK[scheme]
    tally = _Tally(radii.size, half)
    x = np.zeros(radii.size, dtype=dtype)
    y = radii.astype(dtype) * beta
    start = (x >> k, y >> k)
    body = max(steps - CLOSE_WINDOW, 0)  # steps before the closure window
    if method == "auto":
        by_events = EVENT_COST[scheme] * radii < body
    else:
        by_events = np.full(radii.size, method == "events")
    ids = np.arange(radii.size)
    if by_events.any():
        sel = ids[by_events]
        xs, ys = x[sel], y[sel]
        _run_events(scheme, k, xs, ys, sel, body, tally)
        x[sel], y[sel] = xs, ys
    if (~by_events).any():
        sel = ids[~by_events]
        xs, ys = x[sel], y[sel]
        _run_steps(scheme, k, xs, ys, sel, 0, body, tally)
        x[sel], y[sel] = xs, ys
    closed = np.zeros(radii.size, dtype=bool)
    for n in range(body, steps):
        _run_steps(scheme, k, x, y, ids, n, 1, tally)
        closed |= ((np.abs((x >> k) - start[0]) <= 1) & (np.abs((y >> k) - start[1]) <= 1)).astype(bool)
    bad = ~mask
    tally.breaks[bad], tally.first[bad], tally.violations[bad], closed[bad] = 0, -1, 0, False
    return {
        "radius": np.where(mask, radii, given) if bad.any() else radii,
        "breaks": tally.breaks,
        "first_break": tally.first,
        "violations": tally.violations,
        "closed": closed,
        "covered": (radii < half) & mask,
        "mask": mask,
        "error": np.zeros(radii.size, dtype=np.int64),
        "reason": reason,
        "events": by_events,
        "k": k,
        "beta": beta,
        "steps": steps,
        "dtype": "int64" if dtype is np.int64 else "object",
    }


def _radii(radii):
    """Radii as int64 (object ints beyond 2^62: NumPy would wrap 2^63 into a negative uint64 → int64),
    the mask of the valid ones (ρ ≥ 1) with the others run as ρ = 1, and the reasons."""
    values = [int(r) for r in np.ravel(radii)]
    if not values:
        raise ValueError("run_scale: radii is empty")
    big = max(abs(v) for v in values) >= 2**62
    arr = np.array(values, dtype=object if big else np.int64)
    mask = np.array([v >= 1 for v in values], dtype=bool)
    reason = np.where(mask, "", "radius must be a positive integer (rho >= 1)")
    arr[~mask] = 1
    return arr, mask, reason


def summarise(out):
    """Counts and first failing radii (−1: none) of one :func:`run_scale` result."""
    keep = out.get("mask", np.ones(len(out["radius"]), dtype=bool))
    out = {
        key: (v[keep] if isinstance(v, np.ndarray) and v.shape[:1] == keep.shape else v)
        for key, v in out.items()
    }
    radius, covered = out["radius"], out["covered"]
    order = np.argsort(radius, kind="stable")
    radius, covered = radius[order], covered[order]
    connected = out["breaks"][order] == 0
    closed = out["closed"][order]

    def first(mask):
        return int(radius[mask][0]) if mask.any() else -1

    return {
        "radii": int(radius.size),
        "dtype": out["dtype"],
        "pixel_steps": int(radius.size) * int(out["steps"]),
        "event_radii": int(out["events"].sum()),
        "covered": int(covered.sum()),
        "broken": int((~connected).sum()),
        "open": int((~closed).sum()),
        "violations": int(out["violations"].sum()),
        "covered_broken": int((covered & ~connected).sum()),
        "first_covered_broken": first(covered & ~connected),
        "first_broken": first(~connected),
        "first_open": first(~closed),
        "first_covered_open": first(covered & ~closed),
        "uncovered_connected": int((~covered & connected).sum()),
    }


def sweep_task(scheme, k, max_radius, part=0, parts=1, method="auto", rng=None):
    """One task of the exhaustive sweep (for :func:`symnum.experiments.sweep`): the radii
    ``part + 1, part + 1 + parts, …`` ≤ `max_radius` at β = 2^k, as a :func:`summarise` dict."""
    radii = np.arange(part + 1, max_radius + 1, parts)
    if radii.size == 0:
        return {"radii": 0}
    cpu = time.process_time()
    out = summarise(run_scale(scheme, k, radii, method=method))
    return out | {"cpu_seconds": time.process_time() - cpu}


_SUMS = ("radii", "pixel_steps", "event_radii", "covered", "broken", "open", "violations")
_SUMS += ("covered_broken", "uncovered_connected")
_FIRSTS = ("first_broken", "first_covered_broken", "first_open", "first_covered_open")


def _merge(rows):
    """One row per (scheme, k) from the rows of its parts: sums of counts, least positive first radii."""
    out = {key: int(rows[key].sum()) for key in _SUMS}
    out.update({key: min((int(v) for v in rows[key] if v > 0), default=-1) for key in _FIRSTS})
    out["dtype"] = "int64" if set(rows["dtype"]) == {"int64"} else "object"
    out["seconds"] = float(rows["seconds"].sum())
    out["cpu_seconds"] = float(rows["cpu_seconds"].sum())
    return out


def exhaustive_sweep(
    max_radius=10**4, schemes=("euler", "heun"), max_k=20, executor="local", workers=None, parts=None
):
    """Every radius ρ = 1..`max_radius` at every β = 2^k, k = 0..`max_k`, one turn each, for each scheme.

    The family swept (Richard 2011, Part II, §4.1.3 and §5.1.2): the α-scale circles of Scheme 2 (Euler)
    and Scheme 5 (Heun) of radius ρ α-pixels, ⌊ωR⌋ = ρβ, with β = 2^k. The drawn curve depends on (ρ, β)
    only, so for each ω = 2^K this is every split (α, β) = (2^(K−k), 2^k), k = 0..K (module docstring).
    Per curve: breaks, first break, violations of Theorem 10 (Euler, break starting in R_β) or Theorem 13
    (Heun, in R_{β−2}), closure after one turn (⌊2πβ⌋ + 1 steps), and whether Corollary 1 (ρ < β) or
    Corollary 2 of ch. 5 (ρ < β − 2) covers the initial arc. Exact integers (int64 with its overflow proof,
    object ints otherwise); computed for every radius and step, nothing is skipped by assumption.

    Parameters
    ----------
    max_radius : int
    schemes : tuple of {"euler", "heun"}
    max_k : int
        Largest k (β = 2^max_k).
    executor : {"local", "process", "dask"}
        Passed to :func:`symnum.experiments.sweep`; the tasks are (scheme, k, part of the radii).
    workers : int, optional
        Worker processes for ``"process"``.
    parts : int, optional
        Radii are dealt into `parts` interleaved parts per (scheme, k); default 1 locally, 2 otherwise.

    Returns
    -------
    pandas.DataFrame
        One row per (scheme, k), sorted, with ``beta`` and the counts of :func:`summarise` (summed over
        the parts), ``seconds`` (wall time of its tasks) and ``cpu_seconds`` (their CPU time).

    Examples
    --------
    >>> table = exhaustive_sweep(12, schemes=("euler",), max_k=5)
    >>> table["k"].tolist(), int(table["violations"].sum()), table["first_broken"].tolist()
    ([0, 1, 2, 3, 4, 5], 0, [1, 1, 2, 7, -1, -1])
    """
    import pandas as pd

    from symnum.experiments import sweep

    parts = (1 if executor == "local" else 2) if parts is None else parts
    # Largest k first, so that a process pool starts the longest tasks first.
    grid = {
        "k": list(range(max_k, -1, -1)),
        "scheme": list(schemes),
        "max_radius": [max_radius],
        "part": list(range(parts)),
        "parts": [parts],
    }
    table = sweep(sweep_task, grid, executor=executor, progress=False, workers=workers)
    errors = table[table["error"] != ""]
    if len(errors):
        raise RuntimeError(f"sweep task failed: {errors['error'].iloc[0]}")
    rows = [
        {"scheme": scheme, "k": int(k), "beta": 2 ** int(k), **_merge(group)}
        for (scheme, k), group in table[table["radii"] > 0].groupby(["scheme", "k"])
    ]
    return pd.DataFrame(rows).sort_values(["scheme", "k"]).reset_index(drop=True)


def first_failures(table):
    """Per scheme: the first radius that breaks / does not close, overall, per β = 2^k and per ω = 2^K.

    Returns
    -------
    dict
        ``{scheme: {"first_broken": ρ, "first_covered_broken": ρ, "first_open": ρ,
        "first_covered_open": ρ, "violations": n, "by_k": {k: {...}}, "by_omega": {K: {...}}}}``, −1
        meaning none. ``by_k[k]`` is the α = 1, β = 2^k row; ``by_omega[K]`` is the least over the splits
        of ω = 2^K, i.e. over k ≤ K (plus where that radius fails: ``"<key>_k"``).

    Examples
    --------
    >>> report = first_failures(exhaustive_sweep(12, schemes=("euler",), max_k=5))["euler"]
    >>> report["first_broken"], report["violations"], report["by_omega"][5]["first_broken_k"]
    (1, 0, 0)
    """
    report = {}
    for scheme, rows in table.groupby("scheme"):
        rows = rows.sort_values("k")
        by_k = {
            int(row.k): {key: int(getattr(row, key)) for key in (*_FIRSTS, "violations")}
            for row in rows.itertuples()
        }
        by_omega, best = {}, {key: (-1, -1) for key in _FIRSTS}
        for k, entry in by_k.items():
            for key in _FIRSTS:
                if entry[key] > 0 and (best[key][0] < 0 or entry[key] < best[key][0]):
                    best[key] = (entry[key], k)
            by_omega[k] = {key: best[key][0] for key in _FIRSTS} | {
                f"{key}_k": best[key][1] for key in _FIRSTS
            }
        report[scheme] = {key: best[key][0] for key in _FIRSTS}
        report[scheme]["violations"] = int(rows["violations"].sum())
        report[scheme]["by_k"] = by_k
        report[scheme]["by_omega"] = by_omega
    return report


def work_estimate(max_radius, max_k, scheme):
    """Rough cost of :func:`exhaustive_sweep` for one scheme, in plain pixel steps (``"auto"`` method)."""
    total = 0
    for k in range(max_k + 1):
        body = one_turn(2**k) + 1
        cut = min(max_radius, math.ceil(body / EVENT_COST[scheme]) - 1)
        total += EVENT_COST[scheme] * cut * (cut + 1) // 2 + (max_radius - max(cut, 0)) * body
    return total
