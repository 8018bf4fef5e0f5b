"""Timing helper shared by the benchmark scripts (run as ``python benchmarks/<name>.py``)."""

import statistics
import time


def median_time(func, repeat, clock=time.perf_counter):
    """Median time in seconds of ``repeat`` calls of ``func()`` (medians resist a noisy machine): wall
    time, or CPU time with ``clock=time.process_time``."""
    runs = []
    for _ in range(repeat):
        start = clock()
        func()
        runs.append(clock() - start)
    return statistics.median(runs)
