"""Flights: metrics equal the command line's, float for float; series;
formations; laws written in Python; batch flights, basins and singular
points equal the command line's."""

import csv
import io
import math

import numpy as np
import pytest

import circumnav as cn


def same_as_cli(report, cli_report):
    assert report["scenario"] == cli_report["scenario"]
    assert report["warnings"] == cli_report["warnings"]
    # Float for float: json parses both the same way, so == is bit equality
    # (None for null included).
    assert report["laws"] == cli_report["laws"]
    assert report["provenance"]["scenario_sha256"] == cli_report["provenance"]["scenario_sha256"]


@pytest.mark.parametrize(
    "preset", ["seed-pulse", "seed-obstacles", "figure8", "ellipse-convoy", "formation-3"]
)
def test_metrics_equal_run_json(cli, preset):
    report = cn.run(preset)
    same_as_cli(report, cli.json("run", preset, "--json"))
    if preset == "formation-3":
        f = report["laws"][0]["formation"]
        assert {"formation_time_s", "vehicles"} <= set(f)
    # Any thread count, the same numbers.
    assert cn.run(preset, threads=1)["laws"] == report["laws"]


def test_null_metrics_are_none():
    report = cn.run("seed-pulse")
    assert report["laws"][0]["exact_fallback_fraction"] is None


def test_series_match_the_csv(cli, tmp_path):
    out = tmp_path / "s.csv"
    cli("run", "seed-obstacles", "--csv", out)
    rows = [r for r in csv.DictReader(io.StringIO(
        "\n".join(l for l in out.read_text().splitlines() if not l.startswith("#"))))]
    report = cn.run("seed-obstacles", series=True)
    for i, law in enumerate(report["laws"]):
        s = law["series"]
        mine = [r for r in rows if r["law"] == law["law"]]
        assert s["t"].shape == (len(mine),)
        assert np.array_equal(s["t"], [float(r["t"]) for r in mine])
        assert np.array_equal(s["x"], [float(r["x"]) for r in mine])
        assert np.array_equal(s["heading"], [float(r["heading"]) for r in mine])
        assert np.array_equal(s["turn_rate"], [float(r["turn_rate"]) for r in mine])
        assert s["saturated"].dtype == bool
    assert "series" not in cn.run("seed-pulse")["laws"][0]


def test_formation_series_are_per_vehicle():
    s = cn.Scenario.preset("formation-3")
    s["duration_s"] = 30.0
    report = cn.run(s, series=True, laws=["gvf-sum"])
    t = report["laws"][0]["series"]["t"]
    assert t.shape == (3, s.steps)


def test_blend_weight_is_in_the_series():
    s = cn.Scenario.preset("seed-pulse")
    s.laws = ["gvf-blend"]
    w = cn.run(s, series=True)["laws"][0]["series"]["blend_weight"]
    assert np.isfinite(w).all() and (w >= 0).all() and (w <= 1).all() and w.max() > w.min()


def python_gvf_sum(r, g=1.0, h=1.0, l=1.0):
    """The circle's summed GVF (clockwise), written in Python."""

    def law(p, c, cv, t):
        dx, dy = p[0] - c[0], p[1] - c[1]
        rho2 = dx * dx + dy * dy
        a = rho2 - r * r
        tv = (dx * cv[0] + dy * cv[1]) / rho2 if rho2 > 0 else 0.0
        return (
            g * (-2 * a * dx) + h * (2 * dy) + l * tv * dx,
            g * (-2 * a * dy) + h * (-2 * dx) + l * tv * dy,
        )

    law.name = "python-gvf-sum"
    return law


def test_a_python_law_flies_beside_the_built_in_ones():
    s = cn.Scenario.preset("seed-pulse")
    r = s["guidance.standoff_radius"]
    times = []

    def watched(p, c, cv, t):
        times.append(t)
        return python_gvf_sum(r)(p, c, cv, t)

    watched.name = "watched"
    report = cn.run(s, laws=["gvf-sum", python_gvf_sum(r), watched])
    names = [law["law"] for law in report["laws"]]
    assert names == ["gvf-sum", "python-gvf-sum", "watched"]
    builtin, mine = report["laws"][0], report["laws"][1]
    # The same law in other arithmetic: the same convergence, to the step.
    assert mine["convergence_time_s"] == pytest.approx(builtin["convergence_time_s"], abs=0.2)
    assert mine["steady_rms_error"] == pytest.approx(builtin["steady_rms_error"], rel=0.2)
    # It is asked once per step, at t_k = k dt.
    assert len(times) == s.steps
    assert times[:3] == [0.0, 0.1, 0.2] or np.allclose(times[:3], [0.0, 0.1, 0.2])
    # A law that points somewhere else is flown as written.
    away = cn.run(s, laws=[lambda p, c, cv, t: (1.0, 0.0)])["laws"][0]
    assert away["convergence_time_s"] is None


def test_an_exception_in_a_python_law_stops_the_run():
    calls = []

    def broken(p, c, cv, t):
        calls.append(t)
        if t >= 5.0:
            raise ZeroDivisionError(f"broken at {t}")
        return (1.0, 0.0)

    with pytest.raises(ZeroDivisionError, match="broken at 5"):
        cn.run("seed-pulse", laws=["gvf-sum", broken])
    assert max(calls) < 5.1 and len(calls) == 51
    with pytest.raises(ValueError, match="finite"):
        cn.run("seed-pulse", laws=[lambda p, c, cv, t: (math.nan, 0.0)])
    with pytest.raises(TypeError, match="pair of numbers"):
        cn.run("seed-pulse", laws=[lambda p, c, cv, t: "north"])
    with pytest.raises(TypeError, match="callable"):
        cn.run("seed-pulse", laws=[42])
    with pytest.raises(ValueError, match="unknown law"):
        cn.run("seed-pulse", laws=["gvf-fast"])
    with pytest.raises(cn.ScenarioError, match="twice"):
        cn.run("seed-pulse", laws=["gvf-sum", "gvf-sum"])
    with pytest.raises(cn.ScenarioError, match="`lyapunov` flies circles only"):
        cn.run("figure8", laws=["lyapunov"])


def test_basin_equals_the_command_line(cli, tmp_path):
    # 40 s: the far starts have not converged yet, the near ones have (a
    # map of two verdicts, so that the codes are told apart).
    s = cn.Scenario.preset("seed-pulse")
    s["duration_s"] = 40.0
    s.save(tmp_path / "short.toml")
    out = tmp_path / "b.csv"
    cli("basin", tmp_path / "short.toml", "--law", "gvf-normalized", "--grid", "8",
        "--headings", "4", "--csv", out)
    text = "\n".join(l for l in out.read_text().splitlines() if not l.startswith("#"))
    rows = list(csv.DictReader(io.StringIO(text)))
    b = cn.basin(s, "gvf-normalized", grid=8, headings=4)
    assert b["verdict"].shape == (8, 8, 4)
    names = b["verdicts"]
    got = {}
    for iy, y in enumerate(b["y"]):
        for ix, x in enumerate(b["x"]):
            for j, h in enumerate(b["heading_deg"]):
                got[(round(x, 9), round(y, 9), round(h, 6))] = (
                    names[b["verdict"][iy, ix, j]], b["convergence_time_s"][iy, ix, j])
    assert len(rows) == 8 * 8 * 4
    kinds = set()
    for r in rows:
        key = (round(float(r["x"]), 9), round(float(r["y"]), 9), round(float(r["heading_deg"]), 6))
        verdict, t = got[key]
        assert verdict == r["verdict"]
        kinds.add(verdict)
        if r["convergence_time_s"]:
            assert t == float(r["convergence_time_s"])
        else:
            assert np.isnan(t)
    assert len(kinds) >= 2, "a map with one verdict cannot tell the codes apart"
    fraction = np.mean(b["verdict"] == names.index("converged"))
    assert b["converged_fraction"] == pytest.approx(fraction)


def test_batch_flies_given_starts():
    x = np.array([-10.0, 0.0, 6.0])
    y = np.array([0.0, 8.0, -6.0])
    h = np.array([0.0, 90.0, 180.0])
    for precision in ("f32", "f64"):
        b = cn.batch("seed-pulse", "gvf-sum", x, y, h, precision=precision)
        assert [b["verdicts"][v] for v in b["verdict"]] == ["converged"] * 3
        assert np.isfinite(b["convergence_time_s"]).all()
    b64 = cn.batch("seed-pulse", "gvf-sum", x[:1], y[:1], h[:1], precision="f64", stop_when_final=False)
    # The world's own arithmetic: the run's convergence time.
    run = cn.run("seed-pulse", laws=["gvf-sum"])["laws"][0]
    assert b64["convergence_time_s"][0] == pytest.approx(run["convergence_time_s"], abs=1e-9)
    with pytest.raises(ValueError, match="lengths"):
        cn.batch("seed-pulse", "gvf-sum", x, y[:2], h)
    with pytest.raises(ValueError, match="finite"):
        cn.batch("seed-pulse", "gvf-sum", np.array([np.nan]), y[:1], h[:1])
    with pytest.raises(ValueError, match="precision"):
        cn.batch("seed-pulse", "gvf-sum", x, y, h, precision="f16")


def test_singular_points_equal_the_command_line(cli):
    for law, part in [("gvf-sum", "law"), ("gvf-normalized", "total"), ("lyapunov", "law")]:
        mine = cn.singular_points("seed-obstacles", law, part=part)
        theirs = cli.json("singular", "seed-obstacles", "--law", law, "--part", part, "--json")
        theirs = theirs["points"]
        assert len(mine) == len(theirs) and len(mine) > 0
        for a, b in zip(mine, theirs):
            assert (a["x"], a["y"], a["index"], a["kind"]) == (b["x"], b["y"], b["index"], b["kind"])
            assert a["eigenvalues"] is None or len(a["eigenvalues"]) == 2
    with pytest.raises(ValueError, match="law` or `total"):
        cn.singular_points("seed-pulse", "gvf-sum", part="convergence")
    with pytest.raises(ValueError, match="extent"):
        cn.singular_points("seed-pulse", "gvf-sum", extent=[1, 0, 0, 1])
