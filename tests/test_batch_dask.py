"""Batches on a Dask cluster give the same bytes as the process pool (skips without dask)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from surfmaps import batch

from test_batch import write_heights
from test_batch_tree import make_tree

distributed = pytest.importorskip("dask.distributed", reason="needs surfmaps[distributed]")


def read_all(folder: Path) -> dict[str, bytes]:
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in folder.rglob("*")
            if p.is_file() and not p.name.startswith(".")}


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None, silence_logs=40) as cluster:
        yield cluster


def test_dask_local_cluster_gives_byte_identical_outputs(tmp_path, cluster):
    tree = make_tree(tmp_path / "lib", locked=False)
    batch.run(batch.plan(tree.root, tmp_path / "pool"), jobs=2)
    with distributed.Client(cluster) as client:
        summary = batch.run(batch.plan(tree.root, tmp_path / "dask"),
                            executor=client.get_executor())
    assert summary.done == len(tree.good) and summary.failed == len(tree.bad)
    pool, dask = read_all(tmp_path / "pool"), read_all(tmp_path / "dask")
    assert pool.keys() == dask.keys() and len(pool) == len(tree.good)
    assert all(pool[key] == dask[key] for key in pool)


def test_cli_executor_url_runs_on_the_cluster(tmp_path, cluster):
    from click.testing import CliRunner

    from surfmaps.cli.main import cli

    write_heights(tmp_path / "lib", 4)
    address = cluster.scheduler_address.replace("tcp://", "dask://")
    command = ["batch", str(tmp_path / "lib"), "-o", str(tmp_path / "out"), "--executor", address,
               "--json"]

    def summary_of(result):
        # stdout only: under load, distributed may log warnings on stderr
        lines = [json.loads(line) for line in result.stdout.splitlines() if line.startswith("{")]
        return lines[-1]

    result = CliRunner().invoke(cli, command)
    assert result.exit_code == 0, result.output
    assert summary_of(result)["done"] == 4
    again = CliRunner().invoke(cli, command + ["-u"])
    assert summary_of(again)["up_to_date"] == 4
