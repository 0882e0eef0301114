"""ServoDyn with stc_tmdi's StrucCtrl, open loop (openfast/driver/srvd_openloop.f90, the stc/ build): the TMDI
runs where OpenFAST's own StrucCtrl refuses it, its loads at P and T equal the C core's (through the Python
binding) fed with the node motions ServoDyn saw, a zero inertance in the TMDI layout equals the plain TMD
exactly, and bad decks stop with OpenFAST's fatal error naming the file, the line and the field.
"""
import shutil
from pathlib import Path

import numpy as np
import pytest

import stc_tmdi as st
from tests.support.openfast_helpers import REF, WORK, channels, read_table, rewrite_current, run, srvd_file

pytestmark = pytest.mark.openfast

ROOT = Path(__file__).resolve().parents[2]
TMDI = ROOT / "inputs" / "TMDI-Twr-FA-SS.dat"
TMDI_CHANNELS = [f"TStC1_{s}" for s in ("FxiT", "FyiT", "FziT", "XFIn", "YFIn", "ZFIn")]
DT, NSTEPS = 0.01, 1000


def _run(folder, build, deck_name, extra=(), motion=False, env=None):
    srvd_file(folder, "TStC", deck_name, channels("TStC") + list(extra))
    args = ["SrvD.dat", f"{build}.txt", DT, NSTEPS] + (["motion.txt"] if motion else [])
    rc, log = run(WORK / build / "srvd_openloop", args, folder, env=env)
    return rc, log, Path(folder) / f"{build}.txt"


def _inputs(row, node):
    """One-level Inputs of the tower StC from a motion-file row (node 0 is P, node 1 is T)."""
    u = st.Inputs(1)
    for name, k in (("p", 0), ("t", 1)):
        v = row[1 + 24 * k: 1 + 24 * (k + 1)] if k < node else None
        if v is None:
            continue
        setattr(u, f"disp_{name}", v[0:3][None])
        setattr(u, f"orient_{name}", v[3:12].reshape(3, 3).T[None])   # written column by column
        setattr(u, f"vel_{name}", v[12:15][None])
        setattr(u, f"omega_{name}", v[15:18][None])
        setattr(u, f"acc_{name}", v[18:21][None])
        setattr(u, f"alpha_{name}", v[21:24][None])
    return u


def test_tmdi_runs_and_equals_the_core(tmp_path):
    """The paper's tower FA+SS TMDI (T 28.9 m below P): OpenFAST's own StrucCtrl refuses its deck; ours runs it,
    and every load (P global, T global, inerter force) equals the C core's recomputed from the recorded motion
    of nodes P and T, to 1e-9 of each channel's largest value."""
    shutil.copy(TMDI, tmp_path / TMDI.name)
    rc, log, _ = _run(tmp_path, "orig", TMDI.name)
    assert rc != 0 and "StC_X_DSP" in log, log[-1500:]   # OpenFAST reads StC_T_X's line as StC_X_DSP
    rc, log, out = _run(tmp_path, "stc", TMDI.name, TMDI_CHANNELS, motion=True)
    assert rc == 0, log[-2000:]
    names, y = read_table(out)
    motion = np.loadtxt(tmp_path / "motion.txt")
    assert motion.shape[1] == 1 + 2 * 24, "node T was not on the tower StC mesh"

    model = st.Model(st.read_deck(TMDI))
    x = np.zeros((1, 6))
    rec = {k: [] for k in ("fp", "mp", "ft", "fi")}
    for n in range(NSTEPS + 1):
        if n > 0:   # step n - 1, levels at t + dt, t, t - dt as the glue code passes them
            t = (n - 1) * DT
            levels = [_inputs(motion[n + 1], 2), _inputs(motion[n], 2), _inputs(motion[n - 1], 2)]
            model.update_states(t, DT, x, levels, [t + DT, t, t - DT], interp_order=2, n=n - 1)
        out_n = model.output(x, _inputs(motion[n + 1], 2), t=n * DT)
        rec["fp"].append(out_n.force_p[0])
        rec["mp"].append(out_n.moment_p[0])
        rec["ft"].append(out_n.force_t[0])
        rec["fi"].append(out_n.inerter_force[0])
    col = {nm: y[:, i] for i, nm in enumerate(names)}
    pairs = [("TStC1_Fxi", rec["fp"], 0), ("TStC1_Fyi", rec["fp"], 1), ("TStC1_Fzi", rec["fp"], 2),
             ("TStC1_Mxi", rec["mp"], 0), ("TStC1_Myi", rec["mp"], 1), ("TStC1_Mzi", rec["mp"], 2),
             ("TStC1_FxiT", rec["ft"], 0), ("TStC1_FyiT", rec["ft"], 1), ("TStC1_FziT", rec["ft"], 2),
             ("TStC1_XFIn", rec["fi"], 0), ("TStC1_YFIn", rec["fi"], 1)]
    for name, series, k in pairs:
        ref = 0.001 * np.array(series)[:, k]   # ServoDyn writes kN
        scale = max(np.abs(ref).max(), 1e-300)
        assert np.abs(col[name] - ref).max() <= 1e-9 * scale, name
    # the inerter carries load: the T channels are not trivially zero
    assert np.abs(col["TStC1_FxiT"]).max() > 1.0 and np.abs(col["TStC1_XFIn"]).max() > 1.0


def test_zero_inertance_tmdi_layout_equals_tmd(tmp_path):
    """The closed-loop case's TMD written in the inline TMDI layout with zero inertance (and T offset set) runs
    with one node and gives exactly the plain deck's channels."""
    plain = tmp_path / "plain"
    inline = tmp_path / "inline"
    plain.mkdir()
    inline.mkdir()
    shutil.copy(REF / "TStC_TMD.dat", plain / "TStC_TMD.dat")
    d = st.read_deck(REF / "TStC_TMD.dat")
    values = dict(d.items())
    values.update(StC_T_Z=-28.9, StC_X_b=0.0, StC_Y_b=0.0, StC_Z_b=0.0)
    st.write_deck(st.new_deck(layout="inline", **values), inline / "TStC_TMD.dat")
    assert "StC_X_b" in (inline / "TStC_TMD.dat").read_text()
    rc1, log1, out1 = _run(plain, "stc", "TStC_TMD.dat", TMDI_CHANNELS)
    rc2, log2, out2 = _run(inline, "stc", "TStC_TMD.dat", TMDI_CHANNELS)
    assert rc1 == 0 and rc2 == 0, log1[-1000:] + log2[-1000:]
    n1, y1 = read_table(out1)
    n2, y2 = read_table(out2)
    assert n1 == n2
    assert np.array_equal(y1, y2)
    assert not np.any(y1[:, [n1.index(c) for c in TMDI_CHANNELS[:3]]])   # no node T, no load at T


@pytest.mark.parametrize("change, field", [({"StC_X_M": -5.0}, "StC_X_M"), ({"StC_X_b": -1.0}, "StC_X_b")])
def test_bad_deck_is_openfast_fatal_error(tmp_path, change, field):
    """A rule broken: ServoDyn stops at init with OpenFAST's fatal error, and the message names the deck file,
    the line of the field and the field; no crash."""
    values = dict(st.read_deck(TMDI).items())
    values.update(change)
    path = tmp_path / "bad.dat"
    st.write_deck(st.new_deck(layout="inline", **values), path, validate=False)
    line = 1 + next(i for i, ln in enumerate(path.read_text().splitlines()) if ln.split()[1:2] == [field])
    rc, log, _ = _run(tmp_path, "stc", "bad.dat")
    assert rc == 1, log[-1500:]   # ProgAbort's exit status, not a signal
    assert "bad.dat" in log and f"line {line}" in log and field in log, log[-1500:]


def test_unreadable_value_names_file_and_line(tmp_path):
    """A value OpenFAST's parser cannot read: the NWTC library's fatal error, naming the file and line."""
    new = rewrite_current(REF / "TStC_TMD.dat", tmp_path)
    lines = new.read_text().splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.split()[1:2] == ["StC_X_K"])
    lines[k] = "forty   StC_X_K   - broken on purpose"
    new.write_text("\n".join(lines) + "\n")
    rc, log, _ = _run(tmp_path, "stc", new.name)
    assert rc == 1 and "StC_X_K" in log and str(k + 1) in log, log[-1500:]


def test_trailing_layout_equals_inline(tmp_path):
    """The TMDI deck with its six lines as the trailing StC INERTER (TMDI) section runs exactly as inline."""
    values = dict(st.read_deck(TMDI).items())
    out = {}
    for layout in ("inline", "trailing"):
        folder = tmp_path / layout
        folder.mkdir()
        st.write_deck(st.new_deck(layout=layout, **values), folder / "TMDI.dat")
        rc, log, path = _run(folder, "stc", "TMDI.dat", TMDI_CHANNELS)
        assert rc == 0, log[-1500:]
        out[layout] = read_table(path)
    assert "INERTER" in (tmp_path / "trailing" / "TMDI.dat").read_text()
    assert out["inline"][0] == out["trailing"][0] and np.array_equal(out["inline"][1], out["trailing"][1])


def test_spring_table_follows_openfast_unless_corrected(tmp_path):
    """With the spring-force table, the drop-in's loads add k q to the table force as OpenFAST's do (the run
    equals OpenFAST's); STC_TMDI_TABLE=corrected drops it: the local force then differs from OpenFAST's by
    exactly k x (and the states not at all, the derivative never had it)."""
    deck = rewrite_current(REF / "TStC_TMD.dat", tmp_path, Use_F_TBL=True, StC_X_DSP=3.0, StC_Y_DSP=-2.2)
    k_x = st.read_deck(deck)["StC_X_K"]
    rc_o, log_o, out_o = _run(tmp_path, "orig", deck.name)
    rc_c, log_c, out_c = _run(tmp_path, "stc", deck.name, env={"STC_TMDI_TABLE": "corrected"})
    assert rc_o == 0 and rc_c == 0, log_o[-1000:] + log_c[-1000:]
    names, orig = read_table(out_o)
    _, corr = read_table(out_c)
    c = {n: i for i, n in enumerate(names)}
    for q in ("TStC1_XQ", "TStC1_XQD", "TStC1_YQ", "TStC1_YQD"):
        assert np.abs(corr[:, c[q]] - orig[:, c[q]]).max() <= 1e-12 * np.abs(orig[:, c[q]]).max()
    diff = orig[:, c["TStC1_Fxl"]] - corr[:, c["TStC1_Fxl"]]
    expected = 0.001 * k_x * orig[:, c["TStC1_XQ"]]   # kN
    assert np.abs(diff - expected).max() <= 1e-9 * np.abs(expected).max()
    assert np.abs(expected).max() > 10.0
