"""The campaign's model in our OpenFAST (`make test-openfast`): 30 s of DLC 1.2 through the fully
coupled IEA 15 MW monopile (ElastoDyn, AeroDyn, InflowWind with a TurbSim field, ServoDyn with ROSCO,
SeaState, HydroDyn, SubDyn) with no device, the TMD and a TMDI; each run ends normally, with no
format error, and the TMDI's channels are in the output, finite and moving.  And 30 s of DLC 6.1:
the parked rotor stays feathered and idles (a pitch left at 0 deg ran it away into a tower strike
at 27 s)."""
import os
import shutil
import subprocess

import numpy as np
import pytest

from stc_tmdi.io.outfile import read_out
from stc_tmdi.openfast_study import campaign, cases, deck_lines

from tests.support.openfast_helpers import WORK

pytestmark = pytest.mark.openfast
OPENFAST = WORK / "stc" / "glue-codes" / "openfast" / "openfast"
TURBSIM = WORK / "stc" / "modules" / "turbsim" / "turbsim"
TMAX = 30.0


@pytest.fixture(scope="module")
def work(tmp_path_factory, rosco_wheel):
    w = str(tmp_path_factory.mktemp("iea15"))
    campaign.setup(w, openfast=str(OPENFAST), turbsim_exe=str(TURBSIM), wheel=rosco_wheel)
    for dlc in ("1.2", "6.1"):
        campaign.wind_task(w, dlc, 0, analysis_time=60.0)   # more than the 30 s run and the grid's passage
    return w


@pytest.mark.parametrize("device", ["none", "tmd", "tmdi:0.4"])
def test_dlc12_runs_30s_fully_coupled(work, device):
    folder = cases.build_case(work, "1.2", device, 0, tmax=TMAX)
    res = subprocess.run([os.path.join(work, "bin", "openfast"), "IEA15.fst"], cwd=folder,
                         capture_output=True, text=True)
    log = res.stdout + res.stderr
    assert res.returncode == 0, log[-2000:]
    assert "OpenFAST terminated normally" in log
    names, _, data = read_out(os.path.join(folder, "IEA15.outb"))
    assert data[-1, 0] == pytest.approx(TMAX)
    col = {n: i for i, n in enumerate(names)}
    assert np.all(np.isfinite(data))
    assert np.ptp(data[:, col["TwrTpTDxi"]]) > 1e-3       # the tower moves under the turbulent wind
    stc = [n for n in names if n.startswith("TStC1_")]
    if device == "none":
        assert stc == []
    else:
        assert set(cases.STC_CHANNELS) <= set(stc)
        assert np.ptp(data[:, col["TStC1_XQ"]]) > 1e-4    # the damper mass moves
        inerter = np.abs(data[:, col["TStC1_XFIn"]]).max()
        assert (inerter > 0) if device.startswith("tmdi") else (inerter == 0)


def test_dlc61_parked_rotor_stays_feathered(work):
    folder = cases.build_case(work, "6.1", "tmdi:0.4", 0, tmax=TMAX)
    res = subprocess.run([os.path.join(work, "bin", "openfast"), "IEA15.fst"], cwd=folder,
                         capture_output=True, text=True)
    log = res.stdout + res.stderr
    assert res.returncode == 0, log[-2000:]
    names, _, data = read_out(os.path.join(folder, "IEA15.outb"))
    col = {n: i for i, n in enumerate(names)}
    assert data[-1, 0] == pytest.approx(TMAX) and np.all(np.isfinite(data))
    assert np.allclose(data[:, col["BldPitch1"]], 90.0)
    # feathered in 40 m/s the rotor idles: a runaway reached 7 rpm within 25 s
    assert np.abs(data[:, col["RotSpeed"]]).max() < 2.0
    assert np.abs(data[:, col["GenTq"]]).max() == 0.0


def _run_variant(work, name, *, stc, tower_aero, tmax=10.0):
    """The DLC 6.1 no-device case, tmax long, with its null StC on the tower (as built), on the
    nacelle or left out ("tower", "nacelle", "none"), AeroDyn's tower loads on or off: its tower-top
    FA displacement."""
    folder = cases.build_case(work, "6.1", "none", 0, tmax=tmax)
    target = os.path.join(work, "variants", name)
    shutil.rmtree(target, ignore_errors=True)
    shutil.copytree(folder, target)
    servodyn = os.path.join(target, "ServoDyn.dat")
    lines = deck_lines.read(servodyn)
    stc_file = deck_lines.value(lines, "TStCfiles", servodyn)
    deck_lines.set_value(lines, "NumTStC", 1 if stc == "tower" else 0, servodyn)
    if stc == "nacelle":
        deck_lines.set_value(lines, "NumNStC", 1, servodyn)
        deck_lines.set_value(lines, "NStCfiles", stc_file, servodyn)
    deck_lines.write(servodyn, lines)
    aerodyn = os.path.join(target, "AeroDyn.dat")
    lines = deck_lines.read(aerodyn)
    deck_lines.set_value(lines, "TwrAero", tower_aero, aerodyn)
    deck_lines.write(aerodyn, lines)
    res = subprocess.run([os.path.join(work, "bin", "openfast"), "IEA15.fst"], cwd=target,
                         capture_output=True, text=True)
    assert res.returncode == 0, (res.stdout + res.stderr)[-2000:]
    names, _, data = read_out(os.path.join(target, "IEA15.outb"))
    return data[:, names.index("TwrTpTDxi")]


def test_a_tower_stc_changes_openfast_only_through_aerodyns_tower_loads(work):
    # Why every no-device case carries a null tower StC (dlcs.NULL_STC_DECK): at OpenFAST 2895884 a
    # tower StC that applies no load changes the response, and only when AeroDyn's tower loads are on.
    # If the second assertion fails, OpenFAST no longer drops them: the null StC can go.
    off = [_run_variant(work, f"aero-off-stc-{s}", stc=s, tower_aero=False) for s in ("none", "tower")]
    assert np.array_equal(off[0], off[1])
    on = [_run_variant(work, f"aero-on-stc-{s}", stc=s, tower_aero=True) for s in ("none", "tower", "nacelle")]
    assert np.abs(on[0] - on[1]).max() > 1e-3          # 40 s of seed 0: up to 0.12 m
    # the same null StC on the nacelle also puts ServoDyn into the tight-coupling solve, but its loads
    # go to the nacelle, not to the tower mesh that AeroDyn's tower loads share: no effect, bit for bit
    assert np.array_equal(on[0], on[2])
