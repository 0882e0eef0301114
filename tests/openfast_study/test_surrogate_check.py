"""The surrogate-against-OpenFAST table and its accuracy summary, on hand-made summaries whose
differences and orders are known, and `stc-tmdi study` on the shipped model and identified loads."""
import io
import json
from contextlib import redirect_stdout

import pytest

from stc_tmdi.cli import main
from stc_tmdi.openfast_study import surrogate_check as sc


def _summary(values):
    rows = [{"dlc": "1.2", "device": "none", "beta": 0.0, "n_seeds": 1}]
    for device, (fa, ss) in values.items():
        rows.append({"dlc": "1.2", "device": device, "beta": 0.1 if device.startswith("tmdi") else 0.0,
                     "n_seeds": 1, "red_std_fa": fa, "red_std_ss": ss})
    return rows


OPENFAST = _summary({"tmd": (0.2, 75.0), "tmdi:0.1": (0.3, 75.4), "tmdi:0.4": (0.1, 78.0)})


def test_same_order_ignores_ties_and_catches_a_swap():
    close = _summary({"tmd": (0.3, 74.0), "tmdi:0.1": (0.1, 74.2), "tmdi:0.4": (0.2, 77.5)})
    assert sc.same_order(OPENFAST, close, "1.2", "red_std_ss") == (True, 2)    # tmd-0.1 is a tie
    assert sc.same_order(OPENFAST, close, "1.2", "red_std_fa") == (True, 0)    # all tie: nothing to rank
    swapped = _summary({"tmd": (0.2, 78.0), "tmdi:0.1": (0.3, 75.4), "tmdi:0.4": (0.1, 75.0)})
    assert sc.same_order(OPENFAST, swapped, "1.2", "red_std_ss") == (False, 2)


def test_table_and_accuracy_give_the_differences():
    sur = {"openfast": _summary({"tmd": (0.3, 74.0), "tmdi:0.1": (0.1, 74.2), "tmdi:0.4": (0.2, 77.5)}),
           "appendix-b": _summary({"tmd": (0.0, 33.0), "tmdi:0.1": (0.0, 37.0), "tmdi:0.4": (0.0, 45.0)})}
    rows = sc.table(OPENFAST, sur)
    ss = {r["device"]: r for r in rows if r["metric"] == "red_std_ss"}
    assert ss["tmd"]["surrogate_openfast_loads_diff"] == pytest.approx(-1.0)
    assert ss["tmdi:0.4"]["surrogate_appendix_b_diff"] == pytest.approx(-33.0)
    acc = sc.accuracy(rows, OPENFAST, sur)
    assert acc["openfast"]["1.2"]["metrics"]["red_std_ss"]["max_abs_diff"] == pytest.approx(1.2)
    assert acc["appendix-b"]["1.2"]["metrics"]["red_std_ss"]["max_abs_diff"] == pytest.approx(42.0)
    assert acc["openfast"]["1.2"]["devices"] == 3
    text = sc.markdown(rows, acc, {"openfast": 0.2, "appendix-b": 1.0}, 3600.0 * 4)
    assert "| 1.2 | tmd | red_std_ss | 75.0 (1) | 74.0 | -1.0 pt | 33.0 | -42.0 pt |" in text


def _study(*argv):
    out = io.StringIO()
    with redirect_stdout(out):
        assert main(["study", *argv]) == 0
    return out.getvalue()


def test_study_runs_the_shipped_model_on_openfast_loads_and_says_so():
    text = _study("--dlc", "1.2", "--devices", "tmd,tmdi:0.1")
    assert "structure: FE stick of the IEA 15 MW monopile shipped" in text
    from stc_tmdi.structure import identified
    seeds = identified.load().seeds("1.2")
    assert f"loads: DLC 1.2: first-mode loads identified from OpenFAST's no-device runs, seeds {seeds}" in text
    assert "accuracy against OpenFAST (docs/surrogate-vs-openfast.md" in text
    rows = json.loads(_study("--dlc", "1.2", "--devices", "tmd", "--json"))
    assert {r["device"] for r in rows} == {"none", "tmd"}


def test_study_on_appendix_b_loads_any_seed():
    text = _study("--dlc", "6.1", "--devices", "tmd", "--loads", "appendix-b", "--seeds", "1", "--duration", "200")
    assert "loads: DLC 6.1: Appendix B (synthetic wind and waves), seeds [0]" in text


def test_study_falls_back_to_appendix_b_where_openfast_has_no_runs(monkeypatch):
    from stc_tmdi.structure import identified as ident
    data = ident.load()
    only_12 = ident.Identified(modes={"1.2": data.modes["1.2"]}, loads={k: v for k, v in data.loads.items()
                                                                         if k[0] == "1.2"},
                               dt=data.dt, structure=data.structure, source=data.source)
    monkeypatch.setattr(ident, "load", lambda path=None: only_12)
    text = _study("--dlc", "1.2,6.1", "--devices", "tmd", "--duration", "300")
    assert "loads: DLC 1.2: first-mode loads identified" in text
    assert "loads: DLC 6.1: Appendix B" in text
    assert main(["study", "--dlc", "6.1", "--loads", "openfast"]) != 0


def test_study_refuses_seeds_openfast_has_not_run():
    assert main(["study", "--dlc", "1.2", "--seeds", "99"]) != 0


def test_each_device_is_compared_on_the_seeds_openfast_ran_it_on():
    # the campaign runs none / TMD on more seeds than most TMDIs: the surrogate's mean of a device
    # must be over that device's OpenFAST seeds, not over every seed with a no-device run
    from stc_tmdi.structure import identified
    ident = identified.load()
    rows = [{"dlc": "1.2", "device": d, "seed": s} for d, s in
            (("none", 0), ("none", 1), ("tmd", 0), ("tmd", 1), ("tmdi:0.1", 0))]
    assert {0, 1} <= set(ident.seeds("1.2"))
    out = sc.run_surrogates(rows, identified=ident, appendix_seeds=1)
    n = {r["device"]: r["n_seeds"] for r in out["openfast"]}
    assert (n["none"], n["tmd"], n["tmdi:0.1"]) == (2, 2, 1)


def test_accuracy_names_the_measured_cause_only_where_the_target_is_missed(monkeypatch):
    monkeypatch.setitem(sc.KNOWN_CAUSES, ("appendix-b", "1.2", "red_std_ss"), "a measured cause")
    monkeypatch.setitem(sc.KNOWN_CAUSES, ("openfast", "1.2", "red_std_ss"), "the other surrogate's cause")
    near = {"openfast": _summary({"tmd": (0.3, 74.0), "tmdi:0.1": (0.1, 74.2), "tmdi:0.4": (0.2, 77.5)}),
            "appendix-b": _summary({"tmd": (0.0, 33.0), "tmdi:0.1": (0.0, 37.0), "tmdi:0.4": (0.0, 45.0)})}
    acc = sc.accuracy(sc.table(OPENFAST, near), OPENFAST, near)
    assert acc["openfast"]["1.2"]["why"] == []                       # within 1.2 pt, same order
    assert acc["appendix-b"]["1.2"]["why"] == ["a measured cause"]   # 42 pt off
