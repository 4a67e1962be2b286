"""The Python package's speed, side by side in one sitting.

    .venv/bin/python python/bench/bench.py [--points N] [--rust PATH]

Prints, for one million points (``--points``):
- gvf-sum's field from Python (f32 and f64) against the numpy baseline
  (``bench/baselines/numpy_field_bench.py``: the same maths in numpy, in the
  same dtype), as a ratio;
- every law and dtype from Python against the same evaluator called from
  Rust in-process (``examples/python_compare.rs``, ``--rust`` is its
  binary; by default ``$CARGO_TARGET_DIR/release/examples/python_compare``),
  as a ratio;
- ``run("seed-pulse")`` from Python against the Rust call's in-process time;
- a law written in Python flying seed-pulse: its cost per step.

Each figure is the best of several calls after a warm-up (the Rust side
does the same). Targets (issue 20): gvf-sum f32 >= 18x numpy; every
Python/Rust ratio <= 1.5.
"""

import argparse
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

import circumnav as cn

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "bench" / "baselines"))
import numpy_field_bench  # noqa: E402


def best(calls, f):
    f()
    out = float("inf")
    for _ in range(calls):
        t = time.perf_counter()
        f()
        out = min(out, time.perf_counter() - t)
    return out


def bench_scenario():
    """seed-pulse with the baseline's numbers: r = 20, the target at (1, 2)
    moving (1, 0.5) at t = 0."""
    s = cn.Scenario.preset("seed-pulse")
    s["guidance.standoff_radius"] = 20.0
    s["target.start[0]"] = 1.0
    s["target.start[1]"] = 2.0
    s["target.legs[0].heading_deg"] = float(np.degrees(np.arctan2(0.5, 1.0)))
    s["target.legs[0].speed"] = float(np.hypot(1.0, 0.5))
    return s


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=1_000_000)
    target = os.environ.get("CARGO_TARGET_DIR", str(pathlib.Path.home() / ".cache/circumnav-target"))
    ap.add_argument("--rust", default=str(pathlib.Path(target) / "release/examples/python_compare"))
    args = ap.parse_args()
    n = args.points

    s = bench_scenario()
    with tempfile.TemporaryDirectory() as d:
        path = pathlib.Path(d) / "bench.toml"
        s.save(path)
        rust = subprocess.run(
            [args.rust, str(path), "--points", str(n)], check=True, capture_output=True, text=True
        ).stdout
    rust_field = {}
    rust_run = None
    for line in rust.splitlines():
        parts = line.split()
        if parts[0] == "field":
            rust_field[(parts[1], parts[2])] = float(parts[3])
        elif parts[0] == "run":
            rust_run = float(parts[2])

    rng = np.random.default_rng(1)
    x64 = rng.uniform(-50.0, 50.0, n)
    y64 = rng.uniform(-50.0, 50.0, n)
    points = {"f32": (x64.astype(np.float32), y64.astype(np.float32)), "f64": (x64, y64)}

    print(f"field at {n} points, best of 10 calls (threads: {os.cpu_count()} cores)")
    for dtype in ("f32", "f64"):
        px, py = points[dtype]
        t_numpy = best(10, lambda: numpy_field_bench.gvf_sum(px, py))
        out = (np.empty_like(px), np.empty_like(py))
        t_cn = best(10, lambda: cn.field(s, "gvf-sum", px, py, part="law", out=out))
        print(
            f"  gvf-sum {dtype} (law): numpy {t_numpy * 1e3:8.2f} ms, circumnav {t_cn * 1e3:7.2f} ms"
            f" ({t_numpy / t_cn:5.1f}x numpy)"
        )
    print("  from Python against the same evaluator from Rust (part total; Rust writes into")
    print("  buffers it reuses, as Python's out=(u, v) does; new arrays cost the first touch")
    print("  of fresh pages on top):")
    worst = worst_new = 0.0
    for law in cn.names()["law"]:
        for dtype in ("f32", "f64"):
            if (law, dtype) not in rust_field:
                continue
            px, py = points[dtype]
            out = (np.empty_like(px), np.empty_like(py))
            t_out = best(10, lambda: cn.field(s, law, px, py, out=out))
            t_new = best(10, lambda: cn.field(s, law, px, py))
            t_rs = rust_field[(law, dtype)]
            worst = max(worst, t_out / t_rs)
            worst_new = max(worst_new, t_new / t_rs)
            print(
                f"    {law:15} {dtype}: Rust {t_rs * 1e3:8.2f} ms; Python out= {t_out * 1e3:8.2f} ms"
                f" (ratio {t_out / t_rs:4.2f}), new arrays {t_new * 1e3:8.2f} ms (ratio {t_new / t_rs:4.2f})"
            )
    print(f"  worst Python/Rust ratio: {worst:.2f} with out=, {worst_new:.2f} with new arrays (target <= 1.5)")

    t_run = best(20, lambda: cn.run("seed-pulse"))
    print(
        f"run('seed-pulse'): Python {t_run * 1e3:.2f} ms, Rust {rust_run * 1e3:.2f} ms,"
        f" ratio {t_run / rust_run:.2f} (target <= 1.5)"
    )

    pulse = cn.Scenario.preset("seed-pulse")
    steps = pulse.steps

    def circle(p, c, cv, t):
        # The circle's gvf-sum law vector, written in Python.
        dx, dy = p[0] - c[0], p[1] - c[1]
        a = dx * dx + dy * dy - 4.285714285714286**2
        return (-2 * a * dx + 2 * dy, -2 * a * dy - 2 * dx)

    t_builtin = best(5, lambda: cn.run(pulse, laws=["gvf-sum"], threads=1))
    t_python = best(5, lambda: cn.run(pulse, laws=[circle], threads=1))
    per_step = (t_python - t_builtin) / steps
    print(
        f"a Python law on seed-pulse ({steps} steps): {t_python * 1e3:.1f} ms against the built-in"
        f" gvf-sum's {t_builtin * 1e3:.2f} ms: {per_step * 1e6:.2f} us per step for the Python call"
    )


if __name__ == "__main__":
    main()
