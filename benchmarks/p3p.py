"""P3P: OpenCV's ``cv2.solveP3P`` (SOLVEPNP_P3P and SOLVEPNP_AP3P) and PoseLib's ``poselib.p3p`` (when
installed) called per instance, against
``symnum.vision.p3p.poses`` batched (``fast``: Lambda Twist in closed form; ``macaulay``: the thesis's
35×35 Macaulay matrix → 8×8 multiplication matrix) and called per instance (``symnum fast (per call)``:
world points and bearings of shape (3, 3), the plain-float path), on the SAME random instances.

Per-instance time and ratios, and the success rate (the true pose among the returned ones: rotation error <
1e-6 rad, relative translation error < 1e-6). The methods are timed in turns, ``--repeat`` rounds of one run
each, and the median per method is reported, so that every method sees the same load on a shared machine
(OpenCV and PoseLib on ``--cv-n`` instances, reported per call). Wall time decides the targets; the CPU time
of the process (``time.process_time``, everything here is single-threaded) is printed beside it, steadier
when other jobs share the cores. Targets: ``fast`` ≤ 1 µs per instance and ≥ 10× faster than OpenCV's
per-call cost; ``macaulay`` ≤ 12 µs; one call ≤ PoseLib's per-call time from Python (issue 18, item 6a).
The per-call rows come with their ratio to PoseLib's ``p3p`` (> 1: slower than PoseLib) and the floor of a
Python call that makes the Poses tuple from (3, 3) inputs without solving anything (``floor``).

    OPENBLAS_NUM_THREADS=1 python benchmarks/p3p.py --n 100000
"""

import argparse
import statistics
import time

import numpy as np

from symnum.vision import p3p


def success(R, t, mask, R0, t0):
    err_r = np.linalg.norm(R - R0[:, None], axis=(-2, -1)) / np.sqrt(2)
    err_t = np.linalg.norm(t - t0[:, None], axis=-1) / np.linalg.norm(t0, axis=-1)[:, None]
    return float((mask & (err_r < 1e-6) & (err_t < 1e-6)).any(axis=1).mean())


def opencv_runner(world, y, flag, n):
    """A function solving the first `n` instances with cv2.solveP3P, one call each."""
    import cv2

    img = np.ascontiguousarray(y[:n, :, :2] / y[:n, :, 2:3])
    obj = np.ascontiguousarray(world[:n])
    cam = np.eye(3)
    return lambda: [cv2.solveP3P(obj[k], img[k], cam, None, flags=flag) for k in range(n)]


def opencv_success(results, R0, t0):
    import cv2

    found = 0
    for k, (count, rvecs, tvecs) in enumerate(results):
        ok = False
        for rv, tv in zip(rvecs[:count], tvecs[:count], strict=True):
            R = cv2.Rodrigues(rv)[0]
            ok |= bool(
                np.linalg.norm(R - R0[k]) / np.sqrt(2) < 1e-6
                and np.linalg.norm(tv.ravel() - t0[k]) < 1e-6 * np.linalg.norm(t0[k])
            )
        found += ok
    return found / len(results)


def poselib_runner(world, y, n):
    """A function solving the first `n` instances with PoseLib's P3P (``poselib.p3p``), one call each."""
    import poselib

    bearings = [np.ascontiguousarray(y[k] / np.linalg.norm(y[k], axis=1, keepdims=True)) for k in range(n)]
    points = [np.ascontiguousarray(world[k]) for k in range(n)]
    return lambda: [poselib.p3p(bearings[k], points[k]) for k in range(n)]


def poselib_success(results, R0, t0):
    found = 0
    for k, poses in enumerate(results):
        found += any(
            np.linalg.norm(p.R - R0[k]) / np.sqrt(2) < 1e-6
            and np.linalg.norm(p.t - t0[k]) < 1e-6 * np.linalg.norm(t0[k])
            for p in poses
        )
    return found / len(results)


def single_runner(world, y, n):
    """A function solving the first `n` instances with symnum's ``p3p.poses``, one call each."""
    points = [np.ascontiguousarray(world[k]) for k in range(n)]
    bearings = [np.ascontiguousarray(y[k]) for k in range(n)]
    return lambda: [p3p.poses(points[k], bearings[k]) for k in range(n)]


def floor_runner(world, y, n):
    """The floor of a per-call symnum P3P in Python: the input conversion and checks of ``poses`` and the
    result tuple of an instance with no solution, nothing solved (collinear points take that exit)."""
    points = [np.array(world[k]) for k in range(n)]  # copies: the instances stay for the other rows
    for w in points:
        w[2] = 2 * w[1] - w[0]
    bearings = [np.ascontiguousarray(y[k]) for k in range(n)]
    return lambda: [p3p.poses(points[k], bearings[k]) for k in range(n)]


def single_success(results, R0, t0):
    R = np.stack([r.R for r in results])
    t = np.stack([r.t for r in results])
    mask = np.stack([r.mask for r in results])
    return success(R, t, mask, R0[: len(results)], t0[: len(results)])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=100_000)
    parser.add_argument("--cv-n", type=int, default=20_000, help="instances timed with OpenCV")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    world, y, R0, t0 = p3p.random_instances(args.n, args.seed)
    cv_n = min(args.cv_n, args.n)
    runners = {}  # name -> (function, instances per run)
    try:
        import cv2

        for name, flag in (
            ("opencv SOLVEPNP_P3P", cv2.SOLVEPNP_P3P),
            ("opencv SOLVEPNP_AP3P", cv2.SOLVEPNP_AP3P),
        ):
            runners[name] = (opencv_runner(world, y, flag, cv_n), cv_n)
    except ImportError:
        print("cv2 not importable: OpenCV rows skipped")
    try:
        import poselib  # noqa: F401

        runners["poselib p3p"] = (poselib_runner(world, y, cv_n), cv_n)
    except ImportError:
        print("poselib not importable: PoseLib row skipped (pip install poselib, or the bench extra)")
    runners["symnum fast (per call)"] = (single_runner(world, y, cv_n), cv_n)
    runners["floor (per call, no solve)"] = (floor_runner(world, y, cv_n), cv_n)
    for method in ("fast", "macaulay"):
        p3p.poses(world[:100], y[:100], method=method)  # compile the kernels once
        runners[f"symnum {method} (batched)"] = (lambda m=method: p3p.poses(world, y, method=m), args.n)
    times = {name: [] for name in runners}
    cpu = {name: [] for name in runners}
    outputs = {}
    for _ in range(args.repeat):  # in turns: each method sees the same load
        for name, (run, count) in runners.items():
            start, start_cpu = time.perf_counter(), time.process_time()
            outputs[name] = run()
            times[name].append((time.perf_counter() - start) / count)
            cpu[name].append((time.process_time() - start_cpu) / count)
    rows = []
    for name, out in outputs.items():
        if name.startswith("opencv"):
            rate = opencv_success(out, R0, t0)
        elif name.startswith("poselib"):
            rate = poselib_success(out, R0, t0)
        elif name.startswith("floor"):
            rate = float("nan")
        elif "per call" in name:
            rate = single_success(out, R0, t0)
        else:
            rate = success(*out, R0, t0)
        rows.append((name, statistics.median(times[name]), statistics.median(cpu[name]), rate))
    best_cv = min((r[1] for r in rows if r[0].startswith("opencv")), default=float("nan"))
    best_cv_cpu = min((r[2] for r in rows if r[0].startswith("opencv")), default=float("nan"))
    pl = next((r[1:3] for r in rows if r[0].startswith("poselib")), (float("nan"), float("nan")))
    print(f"{args.n} random instances (Lambda Twist's protocol), {args.repeat} rounds in turns, medians")
    print(
        f"{'method':28s} {'µs/instance':>12s} {'vs best OpenCV':>15s} {'CPU µs':>8s} {'CPU ratio':>10s}"
        f" {'/ PoseLib CPU':>14s} {'success':>10s}"
    )
    for name, per, per_cpu, rate in rows:
        print(
            f"{name:28s} {per * 1e6:12.3f} {best_cv / per:14.1f}x {per_cpu * 1e6:8.3f}"
            f" {best_cv_cpu / per_cpu:9.1f}x {per_cpu / pl[1]:13.2f}x {rate:10.6f}"
        )
    fast = next(r[1] for r in rows if r[0] == "symnum fast (batched)")
    mac = next(r[1] for r in rows if r[0] == "symnum macaulay (batched)")
    print(f"target fast <= 1 µs: {'met' if fast <= 1e-6 else 'NOT met'} ({fast * 1e6:.2f} µs)")
    ratio = best_cv / fast
    print(f"target fast >= 10x OpenCV per call: {'met' if ratio >= 10 else 'NOT met'} ({ratio:.1f}x)")
    print(f"target macaulay <= 12 µs: {'met' if mac <= 12e-6 else 'NOT met'} ({mac * 1e6:.2f} µs)")
    one = next(r for r in rows if "fast (per call)" in r[0])
    floor = next(r for r in rows if r[0].startswith("floor"))
    print(
        f"target one call <= PoseLib's: {'met' if one[2] <= pl[1] else 'NOT met'} (CPU {one[2] * 1e6:.2f} µs"
        f" vs {pl[1] * 1e6:.2f} µs, {one[2] / pl[1]:.1f}x; floor of a Python call {floor[2] * 1e6:.2f} µs)"
    )


if __name__ == "__main__":
    main()
