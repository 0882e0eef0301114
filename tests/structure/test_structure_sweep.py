"""Sweeps: the same rows in this process, on a process pool and on a Dask LocalCluster; the table
files and the command."""
import csv
import os

import pytest

import stc_tmdi as st
from stc_tmdi.cli import main
from stc_tmdi.structure import study, sweep

DATA = os.path.join(os.path.dirname(os.path.dirname(__file__)), "data", "rosco-iea15")
ED = os.path.join(DATA, "IEA-15-240-RWT-Monopile_ElastoDyn.dat")
SD = os.path.join(DATA, "IEA-15-240-RWT-Monopile_SubDyn.dat")
DEVICES = sweep.grid(mu=[1e-4], beta=[0.05, 0.2], nu=[1.0], xi=[0.1, 0.2])
KW = dict(elastodyn=ED, subdyn=SD, dlcs=["6.1"], seeds=[0], duration=150.0, progress=False)


def _same(a, b):
    """The same runs with the same results, bit for bit: every run computes with one BLAS thread
    (stc_tmdi._blas), in this process and in the workers alike."""
    def by_run(rows):
        return {(r["device"], r["dlc"], r["seed"]): [r[m] for m in study.METRICS] for r in rows}
    assert len(a) == len(b) and by_run(a) == by_run(b)


@pytest.fixture(scope="module")
def serial():
    return st.sweep(DEVICES, workers=0, **KW)


def test_grid():
    assert len(DEVICES) == 4 and DEVICES[0] == dict(beta=0.05, chi=0.8, mu=1e-4, nu=1.0, xi=0.1)
    with pytest.raises(st.StcError, match="unknown device keys"):
        sweep.grid(mu=[1e-4], nu=[1], xi=[0.1], zeta=[1])


def test_pool_equals_serial(serial):
    assert len(serial) == 5                      # four devices and no device
    _same(st.sweep(DEVICES, workers=2, chunk=1, **KW), serial)


def test_dask_local_cluster(serial):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        rows = st.sweep(DEVICES, scheduler=cluster.scheduler_address, **KW)
    _same(rows, serial)


def test_summary_and_tables(serial, tmp_path):
    table = sweep.summary(serial)
    dev = [r for r in table if r["device"] != "none"]
    assert all(r["beta"] in (0.05, 0.2) and r["red_std_fa"] is not None for r in dev)
    path = sweep.write_table(table, str(tmp_path / "t.csv"))
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 5 and float(rows[0]["std_fa"]) == pytest.approx(table[0]["std_fa"])


def test_sweep_command(tmp_path, capsys):
    out, png = tmp_path / "s.csv", tmp_path / "s.png"
    assert main(["sweep", "--elastodyn", ED, "--subdyn", SD, "--mu", "1e-4", "--beta", "0.1", "--nu", "1",
                 "--xi", "0.1,0.2", "--dlc", "1.2", "--seeds", "1", "--duration", "120", "--workers", "0",
                 "-o", str(out), "--plot", str(png), "--no-progress"]) == 0
    assert out.exists() and png.exists()
    assert "3 runs" in capsys.readouterr().out
    assert main(["sweep", "--elastodyn", ED, "--nu", "1", "--xi", "0.1"]) == 2       # no --mu
