"""Subdivision benchmarks: time and peak memory of ~10^6 curve points, and Catmull–Clark.

Targets (issue 4):
- Chaikin producing ~10^6 points within 1.5x of a minimal vectorised numpy version of
  the same masks (written below);
- Chaikin and cubic subdivision printed beside evaluating the B-spline at the same
  number of points (time and peak memory, measured with tracemalloc);
- Catmull–Clark on a cube to level 6 (24 576 quads) well under a second (target 0.5 s).

Exits non-zero when a target is missed. Times are the best of several runs.
"""

from __future__ import annotations

import sys
import time
import tracemalloc

import numpy as np

from advgraphics.bspline import periodic
from advgraphics.subdivision import catmull_clark, chaikin, lane_riesenfeld
from advgraphics.subdivision.meshes import cube

N0, LEVELS = 1000, 10  # 1000 * 2^10 = 1 024 000 points
REPEAT = 5


def chaikin_minimal(P: np.ndarray, levels: int) -> np.ndarray:
    """The least code that applies Chaikin's masks to a closed polygon, vectorised."""
    for _ in range(levels):
        Q = np.roll(P, -1, axis=0)
        out = np.empty((2 * len(P), P.shape[1]))
        out[0::2] = 0.75 * P + 0.25 * Q
        out[1::2] = 0.25 * P + 0.75 * Q
        P = out
    return P


def best_time(fn) -> float:
    times = []
    for _ in range(REPEAT):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def peak_bytes(fn) -> tuple[int, int]:
    """Peak traced memory during fn() and the size of its result, in bytes."""
    tracemalloc.start()
    result = fn()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return peak, result.nbytes


def bspline_evaluator(P: np.ndarray, degree: int, m: int):
    """Evaluate the closed uniform B-spline of P (advgraphics.bspline.periodic) at m parameters."""
    curve = periodic(P, degree)
    u = np.linspace(0, len(P), m, endpoint=False)
    return "advgraphics.bspline", lambda: curve(u)


def main() -> int:
    ok = True
    P = np.random.default_rng(1).uniform(-1, 1, size=(N0, 2))
    m = N0 * 2**LEVELS

    rows = []
    for label, fn in [
        ("chaikin (library)", lambda: chaikin(P, LEVELS, closed=True)),
        ("chaikin (minimal numpy)", lambda: chaikin_minimal(P, LEVELS)),
        ("cubic lane_riesenfeld", lambda: lane_riesenfeld(P, 3, LEVELS, closed=True)),
    ]:
        rows.append((label, best_time(fn), *peak_bytes(fn)))
    for degree in (2, 3):
        name, fn = bspline_evaluator(P, degree, m)
        rows.append((f"{name}, degree {degree}", best_time(fn), *peak_bytes(fn)))

    print(f"closed polygon of {N0} points, {LEVELS} levels -> {m} points of dimension 2")
    print(f"{'method':38s} {'time':>9s} {'peak memory':>12s} {'result':>9s}")
    for label, t, peak, size in rows:
        print(f"{label:38s} {t * 1e3:7.1f} ms {peak / 2**20:9.1f} MiB {size / 2**20:6.1f} MiB")

    ratio = rows[0][1] / rows[1][1]
    passed = ratio <= 1.5
    ok &= passed
    print(f"chaikin / minimal numpy: {ratio:.2f}x (target <= 1.5x) {'ok' if passed else 'MISSED'}")

    V, F = cube()
    t_cc = best_time(lambda: catmull_clark(V, F, 6))
    nf = len(catmull_clark(V, F, 6)[1])
    passed = t_cc < 0.5
    ok &= passed
    print(
        f"catmull_clark cube, level 6 ({nf} quads): {t_cc * 1e3:.0f} ms "
        f"(target < 500 ms, ratio {t_cc / 0.5:.2f}) {'ok' if passed else 'MISSED'}"
    )
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
