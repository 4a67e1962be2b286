"""Sweeps: whole and by shard, equal to the command line's CSVs; merged
as `circumnav merge` merges; split across a Dask cluster's workers."""

import pytest

import circumnav as cn

SWEEP = """
name = "py-sweep"
base = "seed-pulse"
metric = "steady_rms_error"

[[axes]]
param = "guidance.g"
values = [0.5, 1.0, 2.0]

[[axes]]
param = "guidance.h"
values = [0.5, 2.0]
"""


def same_csv(mine, theirs):
    """Byte for byte, the provenance line included (the build's commit: the
    binary and the package must come from one checkout, as scripts/test.sh
    builds them)."""
    commit = lambda text: text.split()[4] if text.startswith("# circumnav") else None
    assert commit(mine) == commit(theirs), (
        f"the package was built at {commit(mine)} and the binary at {commit(theirs)}: "
        "rebuild both from this checkout"
    )
    assert mine == theirs


@pytest.fixture
def sweep_file(tmp_path):
    p = tmp_path / "py-sweep.toml"
    p.write_text(SWEEP)
    return p


def test_whole_and_sharded_equal_the_command_line(cli, sweep_file, tmp_path):
    assert cn.sweep_points(sweep_file) == 6
    whole = cn.sweep_csv(sweep_file)
    cli("sweep", sweep_file, "--csv", tmp_path / "whole.csv")
    same_csv(whole, (tmp_path / "whole.csv").read_text())
    parts = []
    for i in range(3):
        part = cn.sweep_csv(sweep_file, shard=(i, 3), threads=1)
        cli("sweep", sweep_file, "--shard", f"{i}/3", "--csv", tmp_path / f"s{i}.csv")
        same_csv(part, (tmp_path / f"s{i}.csv").read_text())
        parts.append(part)
    merged = cn.merge_csv(parts[::-1])
    cli("merge", *[tmp_path / f"s{i}.csv" for i in range(3)], "-o", tmp_path / "merged.csv")
    same_csv(merged, (tmp_path / "merged.csv").read_text())
    assert merged == whole
    rows = cn.sweep_rows(merged)
    assert len(rows) == 6 * 3
    assert {r["law"] for r in rows} == {"gvf-sum", "gvf-normalized", "lyapunov"}
    assert all(isinstance(r["steady_rms_error"], float) for r in rows)


def test_bad_sweeps_and_shards(sweep_file, tmp_path):
    with pytest.raises(ValueError, match="shard"):
        cn.sweep_csv(sweep_file, shard=(3, 3))
    bad = tmp_path / "bad.toml"
    bad.write_text(SWEEP.replace("guidance.h", "guidance.q"))
    with pytest.raises(cn.ScenarioError, match="guidance.q"):
        cn.sweep_csv(bad)
    with pytest.raises(cn.ScenarioError, match="merge"):
        cn.merge_csv([cn.sweep_csv(sweep_file, shard=(0, 2))])


def test_dask_workers_give_the_command_lines_rows(cli, sweep_file, tmp_path):
    from dask.distributed import Client, LocalCluster

    n = 3
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        futures = [client.submit(cn.sweep_csv, str(sweep_file), shard=(i, n), threads=1)
                   for i in range(n)]
        parts = client.gather(futures)
    merged = cn.merge_csv(parts)
    cli("sweep", sweep_file, "--csv", tmp_path / "whole.csv")
    same_csv(merged, (tmp_path / "whole.csv").read_text())


def test_a_basin_sweep_has_its_share_column(cli, tmp_path):
    # One point of the basin-gain preset (G = 1): every start converges for
    # both laws, as the README's figures say.
    part = cn.sweep_csv("basin-gain", shard=(8, 13))
    cli("sweep", "basin-gain", "--shard", "8/13", "--csv", tmp_path / "p.csv")
    same_csv(part, (tmp_path / "p.csv").read_text())
    rows = cn.sweep_rows(part)
    assert [r["guidance.g"] for r in rows] == [1.0, 1.0]
    assert [r["basin_converged_fraction"] for r in rows] == [1.0, 1.0]
