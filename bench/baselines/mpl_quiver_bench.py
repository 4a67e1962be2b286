"""circumnav's matplotlib baseline for the renderer's speed (benches/render.rs).

The usual way a field figure is made: a matplotlib quiver of an N x N grid
over [-50, 50]^2, unit arrows coloured by the field's magnitude, drawn into
matplotlib's own 800 x 800 pixel buffer (Agg backend, no PNG encoding). The
field is the one benches/render.rs draws: the summed GVF's convergence and
circulation parts (docs/maths.md section 2, clockwise, G = H = 1) around a
still target at the origin, standoff radius 20.

Usage (the project's venv, made by scripts/test.sh):

    .venv/bin/python bench/baselines/mpl_quiver_bench.py [N] [FRAMES]

N defaults to 64, FRAMES to 5. The arrows are computed once; each frame
clears the axes, draws the quiver and reads the pixels back. After one
untimed frame, FRAMES frames are timed and one line is printed:

    matplotlib quiver 64x64: 97 ms/frame
"""

import sys
import time

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)
import numpy as np  # noqa: E402

RADIUS = 20.0
EXTENT = 50.0


def arrows(n):
    """Grid points, unit arrow components and magnitudes of the field."""
    axis = np.linspace(-EXTENT, EXTENT, n)
    gx, gy = np.meshgrid(axis, axis)
    alpha1 = gx * gx + gy * gy - RADIUS * RADIUS
    # V_conv = -2 alpha1 d, V_circ = (2 d_y, -2 d_x): clockwise.
    u = -2.0 * alpha1 * gx + 2.0 * gy
    v = -2.0 * alpha1 * gy - 2.0 * gx
    magnitude = np.hypot(u, v)
    # The field vanishes only at the target (a grid point when N is odd):
    # leave a zero arrow there instead of dividing by zero.
    scale = np.divide(1.0, magnitude, out=np.zeros_like(magnitude), where=magnitude > 0)
    return gx, gy, u * scale, v * scale, magnitude


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 64
    frames = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    if n < 1 or frames < 1:
        sys.exit(f"mpl_quiver_bench.py: need N >= 1 and FRAMES >= 1, got {n} and {frames}")
    gx, gy, u, v, magnitude = arrows(n)
    fig, ax = plt.subplots(figsize=(8, 8), dpi=100)

    def frame():
        ax.clear()
        ax.quiver(gx, gy, u, v, magnitude)
        fig.canvas.draw()
        return fig.canvas.buffer_rgba()

    pixels = frame()
    assert np.asarray(pixels).shape[:2] == (800, 800), np.asarray(pixels).shape
    start = time.perf_counter()
    for _ in range(frames):
        frame()
    per_frame = (time.perf_counter() - start) / frames
    print(f"matplotlib quiver {n}x{n}: {per_frame * 1000:.0f} ms/frame")


if __name__ == "__main__":
    main()
