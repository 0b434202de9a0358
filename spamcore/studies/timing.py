"""Wall-clock timing of short calls (the cost axes of the figures and the benchmarks)."""

import time

import numpy as np


def best_time(fn, min_seconds=1.0, repeats=15):
    """Best over `repeats` of the mean time of fn() over enough calls to last
    min_seconds / repeats (the first call, which may compile, is not timed)."""
    fn()
    calls = 1
    while True:
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        if time.perf_counter() - start >= min_seconds / repeats:
            break
        calls *= 2
    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - start) / calls)
    return best
