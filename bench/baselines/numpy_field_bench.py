"""circumnav's numpy baseline for the guidance core's speed (examples/speed.rs).

The summed GVF (docs/maths.md section 2.5, clockwise, G = H = L = 1) as a
researcher would write it with numpy: float32 arrays, one vectorised
expression per component, on N points drawn uniformly from [-50, 50]^2.
The field is the one examples/speed.rs evaluates in Rust: standoff radius
20, target at (1, 2) moving with velocity (1, 0.5).

Usage (the project's venv, made by scripts/test.sh):

    .venv/bin/python bench/baselines/numpy_field_bench.py [N] [--f64]

``--f64`` evaluates in float64 instead (the Python package's benchmark,
python/bench/bench.py, gives both).

N defaults to 1 000 000. After one untimed call, ten calls are timed; the
script prints one line, which examples/speed.rs reads (the number after the
colon is millions of point evaluations per second):

    numpy gvf-sum: 64.2 M evaluations/s (n=1000000)
"""

import sys
import time

import numpy as np

TIMED_CALLS = 10


def gvf_sum(px, py):
    """G V_conv + H V_circ + L V_tv, horizontal part, at the points (px, py),
    in the points' dtype."""
    F = px.dtype.type
    CENTER = (F(1.0), F(2.0))
    TARGET_VELOCITY = (F(1.0), F(0.5))
    RADIUS = F(20.0)
    G, H, L = F(1.0), F(1.0), F(1.0)
    dx = px - CENTER[0]
    dy = py - CENTER[1]
    rho2 = dx * dx + dy * dy
    alpha1 = rho2 - RADIUS * RADIUS
    # V_tv = ((d . c_dot) / rho^2) d; the floor only matters at d = 0, where
    # the numerator is 0 as well.
    radial_tv = (dx * TARGET_VELOCITY[0] + dy * TARGET_VELOCITY[1]) / np.maximum(rho2, F(1e-12))
    # V_conv = -2 alpha1 d (horizontal), V_circ = (2 d_y, -2 d_x) clockwise;
    # the gains are folded into the scalar factors first, as one writes it.
    vx = (F(-2.0) * G) * alpha1 * dx + (F(2.0) * H) * dy + L * radial_tv * dx
    vy = (F(-2.0) * G) * alpha1 * dy - (F(2.0) * H) * dx + L * radial_tv * dy
    return vx, vy


def main():
    args = [a for a in sys.argv[1:] if a != "--f64"]
    F = np.float64 if "--f64" in sys.argv[1:] else np.float32
    n = int(args[0]) if args else 1_000_000
    if n < 1:
        sys.exit(f"numpy_field_bench.py: N must be at least 1, got {n}")
    rng = np.random.default_rng(1)
    px = rng.uniform(-50.0, 50.0, n).astype(F)
    py = rng.uniform(-50.0, 50.0, n).astype(F)
    vx, vy = gvf_sum(px, py)
    assert vx.dtype == F and vy.dtype == F, (vx.dtype, vy.dtype)
    start = time.perf_counter()
    for _ in range(TIMED_CALLS):
        gvf_sum(px, py)
    elapsed = time.perf_counter() - start
    rate = n * TIMED_CALLS / elapsed
    label = "" if F is np.float32 else " (float64)"
    print(f"numpy gvf-sum{label}: {rate / 1e6:.1f} M evaluations/s (n={n})")


if __name__ == "__main__":
    main()
