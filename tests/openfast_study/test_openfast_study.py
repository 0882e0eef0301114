"""The OpenFAST campaign's builder and runner (stc_tmdi.openfast_study), without OpenFAST: the model
built from the rosco 2.10.6 wheel, the case decks (read back with openfast-io and our deck reader),
the DLC parameters against the paper's Appendix B, the metrics against closed forms, and the
runner's resume and failure handling with stand-in executables.  `make test-openfast` runs the
real thing (tests/openfast_study/test_openfast_iea15.py)."""
import json
import math
import os
import stat
import subprocess
import sys

import numpy as np
import pytest

from stc_tmdi._paths import data_file
from stc_tmdi.io.deck import read_deck
from stc_tmdi.io.outfile import OutWriter
from stc_tmdi.openfast_study import campaign, cases, deck_lines, dlcs, iea15_model, results, turbsim
from stc_tmdi.structure.devices import PAPER_MASS, TABLE2
from stc_tmdi.structure.study import METRICS

openfast_io = pytest.importorskip("openfast_io.FAST_reader")


@pytest.fixture(scope="session")
def work(tmp_path_factory, rosco_wheel):
    w = str(tmp_path_factory.mktemp("campaign"))
    iea15_model.build_model(w, wheel=rosco_wheel)
    os.makedirs(os.path.join(w, "wind"))
    for d in dlcs.DLCS:
        for s in range(2):
            with open(cases.wind_path(w, d, s) + ".bts", "wb") as fh:
                fh.write(f"wind {d} {s}".encode())
    return w


def _read(folder):
    r = openfast_io.InputReader_OpenFAST()
    r.FAST_InputFile, r.FAST_directory = "IEA15.fst", folder
    r.execute()
    return r.fst_vt


def test_readme_beside_the_generator_lists_its_edits():
    path = os.path.join(os.path.dirname(iea15_model.__file__), "README.md")
    with open(path) as fh:
        assert fh.read() == iea15_model.readme(), "regenerate: python3 -m stc_tmdi.openfast_study.iea15_model --readme"


def test_model_reads_in_the_new_formats_and_every_file_it_names_exists(work):
    model = os.path.join(work, "model")
    vt = _read(model)
    assert vt["SeaState"]["WvCrntMod"] == 0
    assert list(vt["HydroDyn"]["NAddDOF"]) == [0]
    assert vt["HydroDyn"]["HstMod"] == 0
    for flat, kind, label, val, _ in iea15_model.EDITS:
        lines = deck_lines.read(os.path.join(model, flat))
        if kind == "set":
            assert deck_lines.value(lines, label, flat) == val
        elif kind == "insert":
            assert sum(line.split()[1:2] == val.split()[1:2] for line in lines) == 1
    named = [vt["Fst"][k] for k in ("EDFile", "InflowFile", "AeroFile", "ServoFile", "SeaStFile", "HydroFile",
                                    "SubFile")]
    named += [vt["ElastoDyn"][k] for k in ("BldFile1", "TwrFile")] + list(vt["AeroDyn"]["AFNames"])
    named += [vt["ServoDyn"]["DLL_FileName"], vt["ServoDyn"]["DLL_InFile"]]
    for name in named:
        assert os.path.isfile(os.path.join(model, name.strip('"'))), name
    assert len(vt["AeroDyn"]["AFNames"]) == 50


@pytest.mark.parametrize("dlc", ["1.2", "6.1"])
def test_case_decks_carry_the_dlc_and_the_device(work, dlc):
    d = dlcs.DLCS[dlc]
    folder = cases.build_case(work, dlc, "tmdi:0.1", 1)
    vt = _read(folder)
    assert (vt["Fst"]["TMax"], vt["Fst"]["DT"]) == (700.0, 0.005)
    sea = vt["SeaState"]
    assert (sea["WaveMod"], sea["WaveHs"], sea["WaveTp"], float(sea["WavePkShp"]), sea["WaveDir"]) == \
        (2, d.hs, d.tp, d.gamma, 0.0)
    assert vt["InflowWind"]["WindType"] == 3
    assert os.path.samefile(os.path.join(folder, "wind.bts"), cases.wind_path(work, dlc, 1) + ".bts")
    srvd = vt["ServoDyn"]
    assert srvd["NumTStC"] == 1
    if dlc == "6.1":      # parked, idling: feathered, no controller, generator never on
        assert [vt["ElastoDyn"][f"BlPitch{k}"] for k in (1, 2, 3)] == [90.0] * 3
        assert (srvd["PCMode"], srvd["VSContrl"], vt["ElastoDyn"]["RotSpeed"]) == (0, 0, 0.0)
        # with PCMode 0 ServoDyn commands PitNeut, whatever ElastoDyn's initial pitch
        assert [srvd[f"PitNeut({k})"] for k in (1, 2, 3)] == [90.0] * 3
        assert srvd["TimGenOn"] > 700.0
    else:                 # ROSCO: pitch and torque from the DLL
        assert (srvd["PCMode"], srvd["VSContrl"]) == (5, 5)
    deck = read_deck(os.path.join(folder, "TStC.dat"))
    mu, beta, k, c = TABLE2["tmdi:0.1"]
    assert deck["StC_X_M"] == pytest.approx(mu * PAPER_MASS, rel=1e-3)     # Table 2 to its printed digits
    assert deck["StC_X_b"] == pytest.approx(beta * PAPER_MASS, rel=1e-3)
    assert (deck["StC_X_K"], deck["StC_X_C"]) == (k, c)
    assert deck["StC_T_Z"] == -28.9
    with open(os.path.join(folder, "case.json")) as fh:
        assert json.load(fh)["wave_seed"] == sea["WaveSeed1"]


def test_no_device_case_has_a_null_stc_and_no_stc_channels(work):
    # a tower StC that applies no load: the baseline goes through OpenFAST's glue code as the
    # device runs do (dlcs.NULL_STC_DECK says why)
    folder = cases.build_case(work, "1.2", "none", 0)
    vt = _read(folder)
    assert (vt["ServoDyn"]["NumTStC"], [f.strip('"') for f in vt["ServoDyn"]["TStCfiles"]]) == (1, ["TStC.dat"])
    deck = read_deck(os.path.join(folder, "TStC.dat"))
    assert deck["StC_DOF_MODE"] == 0
    with open(os.path.join(folder, "TStC.dat")) as a, open(data_file("TMD-Twr-Table2-mu1.dat")) as b:
        changed = [(x, y) for x, y in zip(a, b) if x != y]
    assert len(changed) == 1 and changed[0][0].split()[1] == "StC_DOF_MODE"    # nothing else differs
    text = open(os.path.join(folder, "ServoDyn.dat")).read()
    assert "TStC1_" not in text


def test_decay_case_has_the_null_stc(work):
    folder = cases.build_decay_case(work, "6.1")
    assert read_deck(os.path.join(folder, "TStC.dat"))["StC_DOF_MODE"] == 0
    assert _read(folder)["ServoDyn"]["NumTStC"] == 1


def test_a_finished_case_of_an_older_builder_is_not_finished(work):
    folder = cases.build_case(work, "6.1", "none", 0)
    with open(os.path.join(folder, "metrics.json"), "w") as fh:
        json.dump({"device": "none"}, fh)
    assert campaign.case_finished(work, "6.1", "none", 0)
    meta = cases.read_meta(folder)
    del meta["null_stc"]          # what the builder wrote before the null StC
    with open(os.path.join(folder, "case.json"), "w") as fh:
        json.dump(meta, fh)
    assert not campaign.case_finished(work, "6.1", "none", 0)
    assert campaign.collect(work, [("6.1", "none", 0)]) == []


def test_seeds_are_paired_across_devices_and_differ_across_seeds_and_dlcs():
    all_seeds = {(d, s): dlcs.seeds(d, s) for d in dlcs.DLCS for s in range(6)}
    assert len(set(all_seeds.values())) == len(all_seeds)
    assert len({w for w, _ in all_seeds.values()}) == len(all_seeds)   # wind seeds differ too
    plan = dlcs.plan()
    assert len(plan) == 2 * (4 * 3 + 3 * 1) == 30
    for d in dlcs.DLCS:      # every device that runs seed s runs with no device on seed s
        for dev in dlcs.DEVICE_DECKS:
            for s in {ss for dd, de, ss in plan if (dd, de) == (d, dev)}:
                assert (d, "none", s) in plan
    assert plan[:7] == [("1.2", dev, 0) for dev in dlcs.DEVICE_DECKS]   # seed 0 of every device first


def test_dlc_parameters_are_appendix_b():
    d12, d61 = dlcs.DLCS["1.2"], dlcs.DLCS["6.1"]
    assert (d12.wind_speed, d12.hs, d12.tp, d12.gamma, d12.parked) == (10.59, 0.75, 10.5, 1.0, False)
    assert (d61.wind_speed, d61.hs, d61.tp, d61.gamma, d61.parked) == (40.55, 9.25, 15.79, 1.708, True)
    assert d12.sigma_u == pytest.approx(0.096 * (0.75 * 10.59 + 5.6))    # NTM of Eq. B.1
    assert d61.sigma_u == pytest.approx(0.11 * 40.55)                     # ETM of Eq. B.1
    assert (dlcs.TMAX, dlcs.TRANSIENT) == (700.0, 100.0)


@pytest.mark.parametrize("dlc", ["1.2", "6.1"])
def test_turbsim_input_has_the_dlc_wind(dlc):
    d = dlcs.DLCS[dlc]
    lines = turbsim.input_file(d, 12345).splitlines()
    get = lambda label: deck_lines.value(lines, label, "turbsim")   # noqa: E731
    assert float(get("URef")) == d.wind_speed and float(get("RefHt")) == 150.0
    assert float(get("IECturbc")) / 100 * d.wind_speed == pytest.approx(d.sigma_u, rel=1e-6)
    assert get("TurbModel") == "IECKAI" and get("IEC_WindType") == "NTM" and int(get("RandSeed1")) == 12345
    assert float(get("AnalysisTime")) >= dlcs.TMAX and float(get("GridWidth")) >= 240.0
    bottom = float(get("HubHt")) - float(get("GridHeight")) / 2
    assert 0 < bottom < 15.0      # above the sea, below the tower base (15 m: ElastoDyn's TowerBsHt)


def _write_outb(path, t, disp, acc, stroke=None, inerter_kn=None):
    names, units, cols = ["Time"], ["(s)"], [t]
    for k, ax in enumerate("xy"):
        names += [f"TwrTpTD{ax}i"]
        units += ["(m)"]
        cols += [disp[k]]
    for k, ax in enumerate("xy"):
        names += [f"YawBrTA{ax}p"]
        units += ["(m/s^2)"]
        cols += [acc[k]]
    if stroke is not None:
        names += ["TStC1_XQ", "TStC1_YQ", "TStC1_XFIn", "TStC1_YFIn"]
        units += ["(m)", "(m)", "(kN)", "(kN)"]
        cols += list(stroke) + list(inerter_kn)
    with OutWriter(path, names, units) as w:
        w.write(np.column_stack(cols))


def test_metrics_are_the_closed_forms_of_sinusoids(tmp_path):
    t = np.arange(0.0, 700.0 - 1e-9, 0.025)
    f1 = 0.18                       # 108 whole periods in the 600 s kept (700 s itself left out)
    s = np.sin(2 * math.pi * f1 * t)
    disp = (0.5 + 0.2 * s, -0.1 + 0.05 * s)
    acc = (0.3 * s, 0.04 * s)
    _write_outb(str(tmp_path / "a.outb"), t, disp, acc, (1.5 * s, -2.0 * s), (100.0 * s, 250.0 * s))
    row = results.metrics(str(tmp_path / "a.outb"), dlc="6.1", device="tmdi:0.4", seed=2)
    # OpenFAST's binary output keeps each channel as 16-bit integers over its range: a value is
    # exact to range / 65535, i.e. 3e-5 of an amplitude; 1e-4 relative holds with a margin
    tol = 1e-4
    assert row["std_fa"] == pytest.approx(0.2 / math.sqrt(2), rel=tol)
    assert row["std_ss"] == pytest.approx(0.05 / math.sqrt(2), rel=tol)
    assert row["peak_fa"] == pytest.approx(0.7, rel=tol) and row["peak_ss"] == pytest.approx(0.15, rel=tol)
    assert row["mean_fa"] == pytest.approx(0.5, rel=tol)
    assert row["std_acc_fa"] == pytest.approx(0.3 / math.sqrt(2), rel=tol)
    assert (row["stroke_fa"], row["stroke_ss"]) == (pytest.approx(1.5, rel=tol), pytest.approx(2.0, rel=tol))
    assert row["inerter_force_ss"] == pytest.approx(250e3, rel=tol)
    assert (row["mu"], row["beta"]) == (TABLE2["tmdi:0.4"][0], 0.4)
    f, p = np.array(row["psd_f"]), np.array(row["psd_fa"])
    assert abs(f[np.argmax(p)] - f1) <= 0.005
    # Welch's mean square equals the variance (Parseval), within one bin of leakage
    assert np.sum(p) * (f[1] - f[0]) == pytest.approx(0.02, rel=0.05)
    assert set(METRICS) <= set(row)


FAKE_TURBSIM = """#!/usr/bin/env python3
import os, sys
root = sys.argv[1].rsplit(".", 1)[0]
open(root + ".bts", "wb").write(b"field")
if os.environ.get("STC_TEST_ORDER_LOG"):
    open(os.environ["STC_TEST_ORDER_LOG"], "a").write("wind " + root + "\\n")
"""

FAKE_OPENFAST = """#!/usr/bin/env python3
import json, math, os, sys
sys.path.insert(0, {root!r})
import numpy as np
from stc_tmdi.io.outfile import OutWriter
with open("calls.log", "a") as fh:
    fh.write("run\\n")
if os.environ.get("STC_TEST_ORDER_LOG"):
    open(os.environ["STC_TEST_ORDER_LOG"], "a").write("case\\n")
meta = json.load(open("case.json"))
if meta["device"] == "tmdi:0.2":
    print("FAST_InitializeAll:SrvD_Init:StC_Init: something the test made up")
    sys.exit(1)
t = np.arange(0.0, 700.0 + 1e-9, 0.05)
amp = {{"none": 1.0, "tmd": 0.5}}.get(meta["device"], 0.25) * (1 + meta["seed"])
s = np.sin(2 * math.pi * 0.18 * t)
cols = [t, amp * s, amp * s, s, s] + ([0.1 * s] * 4 if meta["deck"] else [])
names = ["Time", "TwrTpTDxi", "TwrTpTDyi", "YawBrTAxp", "YawBrTAyp"] + (
    ["TStC1_XQ", "TStC1_YQ", "TStC1_XFIn", "TStC1_YFIn"] if meta["deck"] else [])
with OutWriter("IEA15.outb", names, ["(-)"] * len(names)) as w:
    w.write(np.column_stack(cols))
"""


def _fakes(tmp_path):
    """(turbsim, openfast) stand-ins in tmp_path; the openfast one imports stc_tmdi from this checkout."""
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(campaign.__file__))))
    return (_exe(str(tmp_path / "turbsim"), FAKE_TURBSIM),
            _exe(str(tmp_path / "openfast"), FAKE_OPENFAST.format(root=root)))


def _exe(path, text):
    with open(path, "w") as fh:
        fh.write(text)
    os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)
    return path


def test_runner_resumes_and_reports_a_failed_case_without_stopping(tmp_path, rosco_wheel):
    w = str(tmp_path / "w")
    ts, of = _fakes(tmp_path)
    versions = campaign.setup(w, openfast=of, turbsim_exe=ts, wheel=rosco_wheel)
    assert set(versions) == {"openfast", "turbsim"}
    plan = [("6.1", "none", 0), ("6.1", "tmd", 0), ("6.1", "tmdi:0.2", 0), ("6.1", "none", 1), ("6.1", "tmd", 1)]
    seen = []
    res = campaign.run(w, plan, workers=2, progress=False, on_result=seen.append)
    failed = [r for r in res if "failed" in r]
    assert len(res) == 5 and len(seen) == 5 and len(failed) == 1
    assert "something the test made up" in failed[0]["failed"]

    def calls():
        n = 0
        for d, dev, s in plan:
            log = os.path.join(w, "cases", cases.case_name(d, dev, s), "calls.log")
            n += len(open(log).read().split()) if os.path.isfile(log) else 0
        return n
    assert calls() == 5
    # finished cases are not run again; the failed one is
    again = campaign.run(w, plan, workers=1, progress=False)
    # four kept folders with one call each, the failed case's folder rebuilt with one new call
    assert calls() == 5
    assert len([r for r in again if "failed" in r]) == 1
    ok = {(r["device"], r["seed"]): r for r in again if "failed" not in r}
    assert set(ok) == {("none", 0), ("tmd", 0), ("none", 1), ("tmd", 1)}
    # an interrupted case (its output there, no metrics.json) is rerun from scratch
    interrupted = os.path.join(w, "cases", cases.case_name("6.1", "tmd", 1))
    os.remove(os.path.join(interrupted, "metrics.json"))
    campaign.run(w, [("6.1", "tmd", 1)], workers=1, progress=False)
    assert len(open(os.path.join(interrupted, "calls.log")).read().split()) == 1   # a new folder: one call
    assert os.path.isfile(os.path.join(interrupted, "metrics.json"))
    # the report: paired reductions (amplitude 0.5 against 1.0 on both seeds: 50 %), study's keys
    rows_file = str(tmp_path / "rows.json")
    from stc_tmdi.cli.openfast_study import write_rows
    write_rows(rows_file, again)
    out = subprocess.run([sys.executable, "-m", "stc_tmdi.cli", "openfast-study", "report", "--rows", rows_file,
                          "--dlc", "6.1", "--json"], capture_output=True, text=True, check=True).stdout
    summ = json.loads(out)
    tmd = next(r for r in summ if r["device"] == "tmd")
    assert list(tmd)[:12] == ["device", "dlc", "mu", "beta", "std_fa", "std_ss", "peak_fa", "peak_ss",
                              "stroke_fa", "stroke_ss", "inerter_force_fa", "inerter_force_ss"]
    assert tmd["n_seeds"] == 2 and tmd["red_std_fa"] == pytest.approx(50.0, abs=1e-4)
    # beside the reduced-order study on the same model files and the paper's stated values
    out = subprocess.run([sys.executable, "-m", "stc_tmdi.cli", "openfast-study", "compare", "--rows", rows_file,
                          "--work", w, "--dlc", "6.1", "--json"], capture_output=True, text=True, check=True).stdout
    comp = {(r["device"], r["metric"]): r for r in json.loads(out)}
    std_fa = comp[("tmd", "red_std_fa")]
    assert std_fa["openfast"] == pytest.approx(50.0, abs=1e-4) and std_fa["paper"] == 52.8
    assert std_fa["paper_minus_openfast"] == pytest.approx(2.8, abs=1e-4)
    assert 0 < std_fa["reduced"] < 100      # the reduced-order TMD does reduce the idling FA response
    assert std_fa["reduced_minus_openfast"] == pytest.approx(std_fa["reduced"] - 50.0, abs=1e-4)
    assert ("tmd", "inerter_force_fa") not in comp and comp[("tmd", "stroke_ss")]["paper"] == 3.54


def test_a_campaign_carried_to_a_new_work_folder_by_its_rows_runs_only_what_they_lack(tmp_path, rosco_wheel):
    ts, of = _fakes(tmp_path)
    rows_file = str(tmp_path / "rows.json")
    cli = [sys.executable, "-m", "stc_tmdi.cli", "openfast-study", "run", "--dlc", "6.1", "--devices", "none,tmd",
           "--seeds-others", "0", "--rows", rows_file, "--no-progress"]
    first = str(tmp_path / "first")
    campaign.setup(first, openfast=of, turbsim_exe=ts, wheel=rosco_wheel)
    subprocess.run(cli + ["--work", first, "--seeds", "1"], check=True, capture_output=True, text=True)
    # a new machine: a new work folder, the rows kept; seed 1 is what is left to run
    second = str(tmp_path / "second")
    campaign.setup(second, openfast=of, turbsim_exe=ts, wheel=rosco_wheel)
    out = subprocess.run(cli + ["--work", second, "--seeds", "2", "--trust-rows"], check=True,
                         capture_output=True, text=True).stdout
    assert "2 of the plan's cases taken from the rows" in out and "2 to run" in out
    ran = sorted(os.path.relpath(os.path.dirname(p), os.path.join(second, "cases"))
                 for p in _files(second, "calls.log"))
    assert ran == [cases.case_name("6.1", "none", 1), cases.case_name("6.1", "tmd", 1)]
    kept = json.load(open(rows_file))["runs"]
    assert sorted((r["device"], r["seed"]) for r in kept) == [("none", 0), ("none", 1), ("tmd", 0), ("tmd", 1)]
    # a smoke run's row (30 s) does not stand for a campaign case
    for r in kept:
        r["t_end"] = 30.0
    with open(rows_file, "w") as fh:
        json.dump({"runs": kept}, fh)
    bad = subprocess.run(cli + ["--work", second, "--seeds", "2", "--trust-rows"], capture_output=True, text=True)
    assert bad.returncode != 0 and "ends at 30.0 s, not the campaign's 700 s" in bad.stderr


def _files(root, name):
    return [os.path.join(d, name) for d, _, files in os.walk(root) if name in files]


def test_runner_on_a_dask_cluster_gives_the_local_rows(tmp_path, rosco_wheel):
    distributed = pytest.importorskip("distributed")
    ts, of = _fakes(tmp_path)
    plan = [("1.2", "none", 0), ("1.2", "tmdi:0.4", 0)]
    rows = {}
    for how in ("local", "dask"):
        w = str(tmp_path / how)
        campaign.setup(w, openfast=of, turbsim_exe=ts, wheel=rosco_wheel)
        if how == "local":
            rows[how] = campaign.run(w, plan, workers=1, progress=False)
        else:
            with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                          dashboard_address=None) as cluster:
                rows[how] = campaign.run(w, plan, scheduler=cluster.scheduler_address, progress=False)
    strip = lambda rs: [{k: v for k, v in r.items() if k != "wall_s"} for r in rs]   # noqa: E731
    assert len(rows["dask"]) == 2 and strip(rows["dask"]) == strip(rows["local"])


def test_runner_starts_a_case_as_soon_as_its_wind_field_is_there(tmp_path, rosco_wheel, monkeypatch):
    ts, of = _fakes(tmp_path)
    w = str(tmp_path / "w")
    campaign.setup(w, openfast=of, turbsim_exe=ts, wheel=rosco_wheel)
    log = tmp_path / "order.log"
    monkeypatch.setenv("STC_TEST_ORDER_LOG", str(log))
    plan = [("1.2", "none", 0), ("6.1", "none", 0), ("1.2", "none", 1)]
    campaign.run(w, plan, workers=1, progress=False)
    order = [line.split()[0] for line in log.read_text().splitlines()]
    assert order == ["wind", "case", "wind", "case", "wind", "case"]


def test_eta_counts_the_cases_running_side_by_side():
    # two slots, two cases of 20 min done, ten left: five more rounds of 20 min, 1 h 40 min (elapsed
    # time over cases finished would say 3 h 20 min after the first case of the first round)
    import io
    out = io.StringIO()
    campaign._eta(2, [1200.0, 1200.0], 12, 0.0, 2, out, "cases")
    assert "cases 2/12" in out.getvalue() and "ETA 1h40m" in out.getvalue()
    out = io.StringIO()
    campaign._eta(0, [], 12, 0.0, 2, out, "cases")
    assert "ETA ?" in out.getvalue()
