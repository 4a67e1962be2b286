"""Fields on arrays: every law, part, path shape and dtype; broadcasting;
an independent numpy evaluation; errors; the GIL released."""

import sys
import threading
import time

import numpy as np
import pytest

import circumnav as cn

SHAPES = ["seed-pulse", "ellipse-convoy", "figure8", "trefoil", "racetrack", "seed-text"]


def test_every_law_part_shape_and_dtype_is_finite_and_f32_follows_f64():
    rng = np.random.default_rng(7)
    x = rng.uniform(-12, 12, 2000)
    y = rng.uniform(-12, 12, 2000)
    seen = 0
    for preset in SHAPES:
        s = cn.Scenario.preset(preset)
        for law in cn.names()["law"]:
            for part in cn.names()["part"]:
                try:
                    u, v = cn.field(s, law, x, y, t=3.0, part=part)
                except ValueError as e:
                    # A law that does not fly the path, or a part the law has not.
                    assert "does not fly" in str(e) or "part" in str(e), e
                    continue
                seen += 1
                assert u.dtype == np.float64 and u.shape == x.shape
                assert np.isfinite(u).all() and np.isfinite(v).all()
                u32, v32 = cn.field(s, law, x.astype(np.float32), y.astype(np.float32), 3.0, part)
                assert u32.dtype == np.float32
                assert np.isfinite(u32).all() and np.isfinite(v32).all()
                big = np.hypot(u, v) > 1e-3 * max(1.0, float(np.hypot(u, v).max()))
                if part in ("total", "law"):
                    da = np.angle((u32 + 1j * v32)[big]) - np.angle((u + 1j * v)[big])
                    da = np.abs((da + np.pi) % (2 * np.pi) - np.pi)
                    assert np.quantile(da, 0.99) < 1e-2, (preset, law, part)
    assert seen > 60


def test_gvf_sum_equals_an_independent_numpy_evaluation(root):
    """The circle's summed GVF (maths §2.5), written here from the formulas."""
    s = cn.Scenario.preset("seed-pulse")
    s["guidance.standoff_radius"] = 3.0
    s["guidance.g"], s["guidance.h"], s["guidance.l"] = 0.7, 1.3, 0.9
    t = 20.0  # on the first leg: the target at (4, 0) moving (0.2, 0)
    cx, cy, vx, vy, r = 4.0, 0.0, 0.2, 0.0, 3.0
    x, y = np.meshgrid(np.linspace(-5, 9, 41), np.linspace(-6, 6, 37))
    dx, dy = x - cx, y - cy
    rho2 = dx * dx + dy * dy
    a = rho2 - r * r
    tv = (dx * vx + dy * vy) / rho2
    ex = 0.7 * (-2 * a * dx) + 1.3 * (2 * dy) + 0.9 * tv * dx
    ey = 0.7 * (-2 * a * dy) + 1.3 * (-2 * dx) + 0.9 * tv * dy
    u, v = cn.field(s, "gvf-sum", x, y, t=t, part="law")
    assert u.shape == x.shape
    np.testing.assert_allclose(u, ex, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(v, ey, rtol=1e-12, atol=1e-12)
    # The total is the unit law vector without obstacles.
    tu, tv_ = cn.field(s, "gvf-sum", x, y, t=t)
    n = np.hypot(ex, ey)
    np.testing.assert_allclose(tu, ex / n, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(tv_, ey / n, rtol=1e-12, atol=1e-12)
    # Its parts add up to the law.
    parts = [cn.field(s, "gvf-sum", x, y, t, p) for p in ("convergence", "circulation", "time-varying")]
    np.testing.assert_allclose(sum(p[0] for p in parts), u, rtol=1e-12, atol=1e-12)


def test_broadcasting_views_and_scalars():
    s = cn.Scenario.preset("seed-pulse")
    xs = np.linspace(-6, 6, 7)
    ys = np.linspace(-5, 5, 4)
    u, v = cn.field(s, "gvf-normalized", xs[None, :], ys[:, None])
    assert u.shape == (4, 7)
    X, Y = np.meshgrid(xs, ys)
    u2, v2 = cn.field(s, "gvf-normalized", X, Y)
    assert np.array_equal(u, u2) and np.array_equal(v, v2)
    # A strided view gives what its copy gives.
    big = np.linspace(-6, 6, 200)
    u3, _ = cn.field(s, "lyapunov", big[::3], big[::-3][: len(big[::3])])
    u4, _ = cn.field(s, "lyapunov", big[::3].copy(), big[::-3][: len(big[::3])].copy())
    assert np.array_equal(u3, u4)
    # Python numbers and lists are float64.
    u5, v5 = cn.field(s, "gvf-sum", 1.0, [0.0, 2.0])
    assert u5.dtype == np.float64 and u5.shape == (2,)


def test_wrong_inputs_raise_clear_errors():
    s = cn.Scenario.preset("seed-pulse")
    x = np.zeros(4)
    with pytest.raises(TypeError, match="int64"):
        cn.field(s, "gvf-sum", np.zeros(4, dtype=np.int64), x)
    with pytest.raises(TypeError, match="float32 and y is float64|x is float32"):
        cn.field(s, "gvf-sum", x.astype(np.float32), x)
    with pytest.raises(ValueError, match="do not broadcast"):
        cn.field(s, "gvf-sum", np.zeros(3), np.zeros(4))
    with pytest.raises(ValueError, match="unknown law"):
        cn.field(s, "gvf-fast", x, x)
    with pytest.raises(ValueError, match="unknown part"):
        cn.field(s, "gvf-sum", x, x, part="curl")
    with pytest.raises(ValueError, match="lyapunov"):
        cn.field(s, "lyapunov", x, x, part="convergence")
    with pytest.raises(ValueError, match="does not fly"):
        cn.field("figure8", "lyapunov", x, x)
    with pytest.raises(ValueError, match="finite"):
        cn.field(s, "gvf-sum", x, x, t=float("nan"))
    with pytest.raises(TypeError, match="Scenario"):
        cn.field(42, "gvf-sum", x, x)
    with pytest.raises(TypeError):
        cn._core._field(s, "gvf-sum", "total", np.zeros(3, dtype=np.complex128), np.zeros(3))


def test_nan_points_give_no_nan():
    s = cn.Scenario.preset("seed-obstacles")
    x = np.array([np.nan, np.inf, 0.0, 1e300])
    u, v = cn.field(s, "gvf-sum", x, np.zeros(4))
    assert np.isfinite(u).all() and np.isfinite(v).all()


def test_the_gil_is_released_while_it_computes():
    s = cn.Scenario.preset("seed-pulse")
    n = 4_000_000
    x = np.random.default_rng(1).uniform(-50, 50, n)
    y = x[::-1].copy()
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    old = sys.getswitchinterval()
    sys.setswitchinterval(1e-4)
    try:
        counter.start()
        time.sleep(0.01)
        t0 = time.perf_counter()
        for _ in range(3):
            cn.field(s, "lyapunov", x, y)
        t1 = time.perf_counter()
    finally:
        done.set()
        counter.join()
        sys.setswitchinterval(old)
    during = [t for t in ticks if t0 <= t <= t1]
    # With the GIL held the counter could not run at all during the calls.
    assert t1 - t0 > 0.02
    assert len(during) >= 0.3 * (t1 - t0) / 0.0012, (len(during), t1 - t0)


def test_out_writes_in_place_and_is_checked():
    s = cn.Scenario.preset("seed-pulse")
    x = np.linspace(-5, 5, 101)
    y = x[::-1].copy()
    u, v = np.empty_like(x), np.empty_like(y)
    ru, rv = cn.field(s, "gvf-sum", x, y, out=(u, v))
    assert ru is u and rv is v
    eu, ev = cn.field(s, "gvf-sum", x, y)
    assert np.array_equal(u, eu) and np.array_equal(v, ev)
    with pytest.raises(TypeError, match="out"):
        cn.field(s, "gvf-sum", x, y, out=(u.astype(np.float32), v))
    with pytest.raises(TypeError, match="out"):
        cn.field(s, "gvf-sum", x, y, out=(u[:50], v[:50]))
    with pytest.raises(TypeError, match="out"):
        cn.field(s, "gvf-sum", x, y, out=(u, u))
    with pytest.raises(TypeError, match="out"):
        cn.field(s, "gvf-sum", x, y, out=(x, v))
