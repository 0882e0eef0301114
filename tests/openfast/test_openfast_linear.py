"""OpenFAST linearization with StCs (`make test-openfast`): the linear model of the closed-loop tower case
(tests/support/openfast_linear.py: gravity off, linearized at rest at t = 0) with a TMD or a TMDI, against

(a) the TMD of mass m + b, for a TMDI whose terminal T is on the fixed tower base (the same structure);
(b) the modes identified from the nonlinear OpenFAST run, a small fore-aft free decay;
(c) the paper's two-degree-of-freedom model (Eq. 27 / Fig. 12) of the first fore-aft mode;
(d) the original OpenFAST (its own StrucCtrl, the same ServoDyn fix) for every kind of StC without inertance;

and that the damper and the structure are coupled both ways in A at every StC location (before the ServoDyn
fix, servodyn-linearization.patch, the StC rows of A had no structural entries).
"""
import math
from pathlib import Path

import numpy as np
import pytest

import stc_tmdi as st
from tests.support.openfast_cases import CASES, _ed, build_case
from tests.support.openfast_helpers import REF, read_out, rewrite_current, run
from tests.support.openfast_linear import ORIG, OURS, case, era, free_decay, lin_setup, linearize
from stc_tmdi.analysis import tuning_frf
from stc_tmdi.analysis.linear_modes import DEVICE, _is_rate, modes, read_lin
from stc_tmdi.analysis.modeshape import from_elastodyn
from stc_tmdi.cli.openfast_modes import set_keys

pytestmark = pytest.mark.openfast

ROOT = Path(__file__).resolve().parents[2]
TOP = 129.386             # m: P, the tower top, above the tower base (the decks' StC_P_Z)
HEAVY_M, HEAVY_B = 322.2, 322200.0   # kg: the TMDI of inputs/TMDI-Twr-FA-SS.dat (m + b = 322.5 t)


def _deck(folder, source, **changes):
    values = dict(st.read_deck(source).items())
    values.update(changes)
    Path(folder).mkdir(parents=True, exist_ok=True)
    path = Path(folder) / f"{Path(source).stem}_lin.dat"
    st.write_deck(st.new_deck(**values), path)
    return path


def _poles(ms):
    return np.array(sorted((m["pole"] for m in ms), key=lambda p: (round(abs(p), 6), p.imag)))


def _coupling(model):
    """The largest |A| entries of the device rows in the structural columns and the reverse, over max |A|."""
    dev = np.array([bool(DEVICE.search(n)) for n in model.x_names])
    scale = np.abs(model.A).max()
    return (np.abs(model.A[np.ix_(dev, ~dev)]).max() / scale, np.abs(model.A[np.ix_(~dev, dev)]).max() / scale)


def test_tmdi_with_a_fixed_terminal_linearizes_as_the_tmd_of_mass_m_plus_b(tmp_path):
    """(a) T on the fixed tower base: the inerter force is b times the mass's absolute acceleration, so the TMDI
    is a TMD of mass m + b along its axis (gravity off; tests/openfast/test_openfast_closed.py shows it in the time
    domain).  Fore-aft devices on a tower without its side-to-side DOFs: a TMD's mass is also carried rigidly
    along the other axes, the inerter is not.  The eigenvalues agree to 1e-4 relative (the issue's tolerance;
    measured 5.5e-5), and differ from the bare tower's and from the damper's own uncoupled frequency
    sqrt(k / (m + b)) by far more: the damper feels the tower (before ServoDyn's fix, its modes sat at exactly
    that frequency)."""
    ed = {"TwSSDOF1": "False", "TwSSDOF2": "False"}
    fa = dict(StC_Y_DOF=False, StC_Y_b=0.0)
    src = ROOT / "inputs" / "TMDI-Twr-FA-SS.dat"
    tmdi = _deck(tmp_path / "tmdi", src, StC_T_Z=-TOP, **fa)
    tmd = _deck(tmp_path / "tmd", src, StC_X_b=0.0, StC_X_M=HEAVY_M + HEAVY_B, StC_T_Z=0.0, **fa)
    m_tmdi, _ = linearize(OURS, tmp_path / "tmdi", tmdi, ed=ed)
    m_tmd, _ = linearize(OURS, tmp_path / "tmd", tmd, ed=ed)
    m_bare, _ = linearize(OURS, tmp_path / "bare", bare=True, ed=ed)
    a, b = _poles(m_tmdi), _poles(m_tmd)
    assert len(a) == len(b) == 3   # FA1 and FA2 of the tower, the damper
    err = np.abs(a - b) / np.abs(b)
    assert err.max() <= 1e-4, f"TMDI {a} against TMD {b}: {err.max():.2e}"
    k = st.read_deck(src)["StC_X_K"]
    f_own = math.sqrt(k / (HEAVY_M + HEAVY_B)) / (2 * math.pi)
    assert min(abs(m["f"] / f_own - 1) for m in m_tmd) > 0.01
    fa1 = next(m["f"] for m in m_bare if m["label"] == "FA1")
    assert min(abs(m["f"] / fa1 - 1) for m in m_tmdi) > 0.01
    print(f"\n(a) max relative eigenvalue difference {err.max():.2e}")
    for m1, m2 in zip(sorted(m_tmdi, key=lambda m: m["f"]), sorted(m_tmd, key=lambda m: m["f"])):
        print(f"  TMDI {m1['f']:.6f} Hz {m1['zeta']:.6f} | TMD {m2['f']:.6f} Hz {m2['zeta']:.6f}")


# the omni-directional TMD of tower_omni as DOF mode 3 (XYZ), with a vertical spring and dashpot
OMNI_XYZ = {"StC_DOF_MODE": 3, "StC_Z_K": 40100.0, "StC_Z_C": 3590.0}


@pytest.mark.parametrize("name,changes", [("tower_tmd", None), ("nacelle_tmd", None), ("tower_omni", None),
                                          ("tower_omni", OMNI_XYZ), ("sub_zdof", None), ("blade_tmd", None)],
                         ids=["tower", "nacelle", "omni_xy", "omni_xyz", "sub_zdof", "blade"])
def test_b0_linearization_equals_the_original_openfast(name, changes, tmp_path):
    """(d) Without inertance our StrucCtrl gives OpenFAST's A, state for state, to 1e-9 of its largest entry
    (both builds with the ServoDyn fix), for the StCs of tests/support/openfast_cases.py: tower, nacelle, omni-
    directional (DOF modes 2 and 3), substructure with a Z DOF (on a platform free in surge, sway and heave),
    blades (on flexible blades); and in both the StC rows have structural entries and the structure's rows StC
    entries (coupled both ways).  Measured: the two A matrices are identical."""
    location, source, base_changes, ed = CASES[name]
    deck = None
    if changes:
        (tmp_path / "deck").mkdir()
        deck = rewrite_current(source, tmp_path / "deck", **{**base_changes, **changes})
    if location == "SStC":   # the platform must move for its StC to couple: free surge, sway and heave
        ed = {**ed, "PtfmSgDOF": "True", "PtfmSwDOF": "True", "PtfmHvDOF": "True"}
    res = {}
    for build, exe in (("ours", OURS), ("orig", ORIG)):
        folder = tmp_path / build
        fst = build_case(name, folder, deck=deck, tmax=0.02, gravity=0.0)
        _ed(folder, ed)
        lin_setup(fst)
        rc, log = run(exe, [fst.name], folder)
        assert rc == 0, log[-3000:]
        res[build] = read_lin(folder / f"{name}.1.lin")
    ours, orig = res["ours"], res["orig"]
    assert ours.x_names == orig.x_names
    assert any(location[0] in n and "StC" in n for n in ours.x_names)
    scale = np.abs(orig.A).max()
    err = np.abs(ours.A - orig.A).max() / scale
    assert err <= 1e-9, err
    for model in (ours, orig):
        to_dev, to_struct = _coupling(model)
        assert to_dev > 1e-6 and to_struct > 1e-6, (to_dev, to_struct)
    print(f"\n(d) {name}: |A_ours - A_orig| / max|A| = {err:.2e}")


@pytest.mark.parametrize("name,deck", [("tower_tmd", "TMDI-Twr-Table2-beta10.dat"),
                                       ("blade_tmd", "TMDI-Bld-Flap-Edge.dat")], ids=["tower", "blade"])
def test_tmdi_reaches_the_linear_model(name, deck, tmp_path):
    """A TMDI linearized (node T on the tower, on each blade): the StC and the structure are coupled both ways in
    A, and the inertance reaches the modes: without it (b = 0) the decks' light mass m on their spring and
    dashpot is overdamped (c / (2 sqrt(k m)) > 1) and adds no oscillating mode; with it the device is tuned
    (to m + b) and each of its two axes adds one."""
    src = ROOT / "inputs" / deck
    res = {}
    for key, changes in (("tmdi", {}), ("b0", dict(StC_X_b=0.0, StC_Y_b=0.0, StC_Z_b=0.0))):
        d = _deck(tmp_path / key, src, Echo=False, **changes)
        fst = build_case(name, tmp_path / key, deck=d, tmax=0.02, gravity=0.0)
        lin_setup(fst)
        rc, log = run(OURS, [fst.name], tmp_path / key)
        assert rc == 0, log[-3000:]
        res[key] = read_lin(tmp_path / key / f"{name}.1.lin")
    to_dev, to_struct = _coupling(res["tmdi"])
    assert to_dev > 1e-6 and to_struct > 1e-6, (to_dev, to_struct)
    d = st.read_deck(src)
    assert min(d[f"StC_{a}_C"] / (2 * math.sqrt(d[f"StC_{a}_K"] * d[f"StC_{a}_M"])) for a in "XY") > 1.0
    n_blades = 3 if name == "blade_tmd" else 1
    n_tmdi, n_b0 = len(modes(res["tmdi"])), len(modes(res["b0"]))
    assert n_tmdi == n_b0 + 2 * n_blades, (n_tmdi, n_b0)
    print(f"\nTMDI {name}: {n_tmdi} oscillating modes, {n_b0} with b = 0")


TABLE2 = {"TMD": ROOT / "inputs" / "TMD-Twr-Table2-mu1.dat", "TMDI": ROOT / "inputs" / "TMDI-Twr-Table2-beta10.dat"}
FREE_DECAY_TOP = 0.05     # m: chosen small (4e-4 of the tower height) so the nonlinear run stays linear
DECAY_CHANNELS = ["TTDspFA", "TStC1_XQ", "YawBrTAxp"]


def _fa_modes(ms):
    return [m for m in ms if m["label"].startswith("FA")]


@pytest.mark.parametrize("device", list(TABLE2))
def test_linear_modes_match_the_nonlinear_free_decay(device, tmp_path):
    """(b) The linearized fore-aft modes (the two the tuned damper makes of FA1, and FA2) against those the
    eigensystem realisation algorithm identifies from a small fore-aft free decay of the nonlinear run
    (tower-top displacement, damper stroke, tower-top acceleration; 60 s at OpenFAST's 0.01 s):
    within 0.5 % in frequency and 5 % in damping ratio (the issue's tolerances; measured 2.6e-7 and 1.5e-4 at
    worst, FA2's damping ratio)."""
    deck = _deck(tmp_path, TABLE2[device])
    lin, _ = linearize(OURS, tmp_path / "lin", deck)
    names, y = free_decay(OURS, tmp_path / "decay", deck, FREE_DECAY_TOP)
    t = y[:, 0]
    cols = [names.index(c) for c in DECAY_CHANNELS]
    data = y[:, cols] / np.abs(y[:, cols]).max(axis=0)
    poles = era(data, t[1] - t[0], order=8)
    ident = [p for p in poles if p.imag > 0 and p.real < 0]
    lin_fa = _fa_modes(lin)
    assert len(lin_fa) == 3
    print(f"\n(b) {device}: mode, linearized f (Hz) zeta, identified f zeta, errors")
    for m in lin_fa:
        p = min(ident, key=lambda q: abs(q - m["pole"]))
        f, zeta = abs(p) / (2 * math.pi), -p.real / abs(p)
        ef, ez = f / m["f"] - 1, zeta / m["zeta"] - 1
        print(f"  {m['label']:<6} {m['f']:.5f} {m['zeta']:.5f} | {f:.5f} {zeta:.5f} | {ef:+.2e} {ez:+.2e}")
        assert abs(ef) <= 0.005 and abs(ez) <= 0.05, (m["label"], ef, ez)


def test_two_dof_model_of_eq27(tmp_path):
    """(c) The paper's 2-DOF model (Eq. 27, Fig. 12: the first mode as a mass M1 on a spring, the device at the
    top, the inerter's terminal T at phi1(chi) of the mode) built from the OpenFAST model: f1 and zeta1 of the
    linearized bare tower's FA1; M1 from the shift of f1 that a small rigid mass dm at the tower top causes,
    M1 = dm / ((f1 / f1')^2 - 1) (a TMD with a stiff spring); its two modes against the two FA1 modes of the
    linearized OpenFAST model with the device.

    Two differences between the models are the StC's and ElastoDyn's, not the paper's, and are put into the
    2-DOF model: (1) OpenFAST's StC carries each axis's mass rigidly along the other axes, so the fore-aft
    motion also drives the side-to-side mass StC_Y_M, a rigid mass at the top (for the Table 2 TMD 32 t, which
    moves its upper FA1 mode by 1.1 %); (2) ElastoDyn's FA1 mode is its two assumed fore-aft shapes combined
    (FA2's amplitude is -3.6 % of FA1's), so phi1(chi) is the linearized mode's shape at T, not the first
    shape polynomial's (0.585 against 0.604: 4.5 % in the TMDI's damping ratio).  What remains is the second
    tower mode, which the inerter's reaction at T excites (a one-mode model has none): measured 7e-5 (TMD)
    and 1.3e-3 (TMDI) in frequency, 2e-4 and 9e-3 in damping ratio; asserted within 0.5 % and 2 %, and the
    uncorrected model must be the worse of the two."""
    bare_modes, bare = linearize(OURS, tmp_path / "bare", bare=True)
    fa1 = next(m for m in bare_modes if m["label"] == "FA1")
    f1, zeta1 = fa1["f"], fa1["zeta"]
    dm = 3222.0   # kg: 2e-3 of the modal mass, so the shift is of first order
    stiff = _deck(tmp_path / "stiff", TABLE2["TMD"], StC_Y_DOF=False, StC_Y_M=0.0, StC_X_M=dm,
                  StC_X_K=dm * (2 * math.pi * 20.0) ** 2, StC_X_C=0.0)
    shifted, _ = linearize(OURS, tmp_path / "stiff", stiff)
    f1s = next(m["f"] for m in shifted if m["label"].startswith("FA1") and m["f"] < 1.0)
    mass = dm / ((f1 / f1s) ** 2 - 1)
    # the FA1 mode's shape: its two assumed-mode amplitudes (linearized eigenvector) on ElastoDyn's polynomials
    lam, vec = np.linalg.eig(bare.A)
    v = vec[:, int(np.argmin(np.abs(lam - fa1["pole"])))]
    i1, i2 = (next(i for i, n in enumerate(bare.x_names) if key in n and not _is_rate(n))
              for key in ("1st tower fore-aft", "2nd tower fore-aft"))
    q1, q2 = 1.0, (v[i2] / v[i1]).real
    shapes = [from_elastodyn(str(REF / "ED.dat"), tower_file=str(REF / "ED_tower.dat"), mode=m)
              for m in ("FA1", "FA2")]
    print(f"\n(c) f1 {f1:.5f} Hz, zeta1 {zeta1:.5f}, M1 {mass / 1e3:.1f} t, FA2/FA1 amplitude {q2:+.4f}")
    for device, src in TABLE2.items():
        d = st.read_deck(src)
        chi = shapes[0].base + TOP + d["StC_T_Z"]   # T's height (ElastoDyn's: the tower base at TowerBsHt)
        phi_poly = float(shapes[0](chi))
        phi_mode = float((q1 * shapes[0](chi) + q2 * shapes[1](chi)) / (q1 + q2))
        r = tuning_frf.ratios(m=d["StC_X_M"], b=d["StC_X_b"], k=d["StC_X_K"], c=d["StC_X_C"], mass=mass, f1=f1)
        lin, _ = linearize(OURS, tmp_path / device, _deck(tmp_path / device, src))
        of = sorted([m["pole"] for m in lin if m["label"].startswith("FA1")], key=abs)
        assert len(of) == 2
        worst = {}
        for model, phi, rigid in (("paper", phi_poly, 0.0), ("corrected", phi_mode, d["StC_Y_M"])):
            if d["StC_X_b"] == 0:
                phi = 1.0   # no inerter: phi does not enter
            mn, kn, cn = tuning_frf.matrices(r["nu"], r["xi_d"], r["mu"], r["beta"], phi, zeta1)
            mn = mn.copy()
            mn[0, 0] += rigid / mass
            a = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(mn, kn), -np.linalg.solve(mn, cn)]])
            two = sorted([p for p in np.linalg.eigvals(a) * 2 * math.pi * f1 if p.imag > 0], key=abs)
            errs = []
            for p2, po in zip(two, of):
                ef = abs(p2) / abs(po) - 1
                ez = (p2.real / abs(p2)) / (po.real / abs(po)) - 1
                errs.append((abs(ef), abs(ez)))
                print(f"  {device} {model:<9} (phi {phi:.4f}): 2-DOF {abs(p2) / (2 * math.pi):.5f} Hz "
                      f"{-p2.real / abs(p2):.5f} | OpenFAST {abs(po) / (2 * math.pi):.5f} Hz "
                      f"{-po.real / abs(po):.5f} | {ef:+.2e} {ez:+.2e}")
            worst[model] = np.max(errs, axis=0)
        assert worst["corrected"][0] <= 0.005 and worst["corrected"][1] <= 0.02, worst
        assert max(worst["paper"]) > max(worst["corrected"]), worst


def test_restart_from_a_checkpoint_equals_the_uninterrupted_run(tmp_path):
    """Checkpoint/restart with a TMDI on the tower (node T on the tower, its state in the checkpoint through
    the registry types): the restarted run's outputs equal the uninterrupted run's bit for bit (the text
    outputs, every channel, from the checkpoint at 10 s to the end at 20 s)."""
    deck = _deck(tmp_path, TABLE2["TMDI"])
    fst = build_case("tower_tmd", tmp_path, deck=deck, tmax=20.0)
    set_keys(fst, {"ChkptTime": "10"})
    rc, log = run(OURS, [fst.name], tmp_path)
    assert rc == 0, log[-3000:]
    names, full = read_out(tmp_path / "tower_tmd.out")
    (tmp_path / "tower_tmd.out").rename(tmp_path / "full.out")
    chkp = sorted(tmp_path.glob("tower_tmd.*.chkp"))
    assert chkp, "no checkpoint file written"
    rc, log = run(OURS, ["-restart", chkp[0].name[:-len(".chkp")]], tmp_path)
    assert rc == 0, log[-3000:]
    # the restart appends to the run's output: rows only, from the first step after the checkpoint
    rest = np.array([[float(v) for v in ln.split()] for ln in (tmp_path / "tower_tmd.out").read_text().splitlines()
                     if ln.strip()])
    assert rest.shape[1] == len(names)
    t0 = rest[0, 0]
    assert 10.0 < t0 <= 10.1 and rest[-1, 0] == full[-1, 0]
    k = int(np.flatnonzero(full[:, 0] == t0)[0])
    assert np.array_equal(rest, full[k:]), np.abs(rest - full[k:]).max()


def test_echo_file_is_openfasts(tmp_path):
    """Echo = true in the StC deck writes <RootName>.ech (RootName: <case>.SrvD.TStC1) line for line as
    OpenFAST's StrucCtrl writes it, for the stored Table 2 TMD deck; a TMDI deck's inerter lines are echoed
    where they are read (the inline layout: T after StC_P_Z, b after StC_Z_C)."""
    deck = _deck(tmp_path / "deck", REF / "TStC_TMD.dat", Echo=True)
    text = {}
    for build, exe in (("ours", OURS), ("orig", ORIG)):
        folder = tmp_path / build
        fst = build_case("tower_tmd", folder, deck=deck, tmax=0.1)
        rc, log = run(exe, [fst.name], folder)
        assert rc == 0, log[-3000:]
        text[build] = (folder / "tower_tmd.SrvD.TStC1.ech").read_text()
    assert text["ours"] == text["orig"]
    assert "StC_X_M" in text["ours"] and "#TABLE:" in text["ours"]
    # a TMDI deck (OpenFAST cannot read one): its inerter lines are echoed too, where they are read
    deck = _deck(tmp_path / "tmdi_deck", TABLE2["TMDI"], Echo=True)
    fst = build_case("tower_tmd", tmp_path / "tmdi", deck=deck, tmax=0.1)
    rc, log = run(OURS, [fst.name], tmp_path / "tmdi")
    assert rc == 0, log[-3000:]
    lines = [ln.split() for ln in (tmp_path / "tmdi" / "tower_tmd.SrvD.TStC1.ech").read_text().splitlines()]
    echoed = [w[2] for w in lines if len(w) >= 3 and w[1] == "="]
    assert echoed.index("StC_P_Z") < echoed.index("StC_T_Z") < echoed.index("StC_X_DSP")
    assert echoed.index("StC_Z_C") < echoed.index("StC_X_b") < echoed.index("StC_X_KS")


def test_blade_tmdi_channels(tmp_path):
    """A blade TMDI (inputs/TMDI-Bld-Flap-Edge.dat) in openfast: the blade channels BStC1_B<b>_FxiT ... and
    _XFIn ... exist, and per blade the inerter force is nonzero and the load at T is nonzero."""
    deck = ROOT / "inputs" / "TMDI-Bld-Flap-Edge.dat"
    extra = [f"BStC1_B{b}_{s}" for b in (1, 2, 3) for s in ("FxiT", "FyiT", "FziT", "FxlT", "FylT", "FzlT",
                                                            "XFIn", "YFIn", "ZFIn")]
    fst = build_case("blade_tmd", tmp_path, deck=deck, tmax=5.0, extra_channels=extra)
    rc, log = run(OURS, [fst.name], tmp_path)
    assert rc == 0, log[-3000:]
    names, y = read_out(tmp_path / "blade_tmd.out")
    assert all(c in names for c in extra)
    for b in (1, 2, 3):
        fin = np.abs(y[:, [names.index(f"BStC1_B{b}_{s}") for s in ("XFIn", "YFIn")]]).max()
        ft = np.abs(y[:, [names.index(f"BStC1_B{b}_{s}") for s in ("FxiT", "FyiT", "FziT")]]).max()
        assert fin > 0 and ft > 0, (b, fin, ft)


def test_openfast_modes_command(tmp_path, capsys):
    """`stc-tmdi openfast-modes CASE DECK` runs openfast on the case without StC, as it is (the Table 2 TMD) and
    with the Table 2 TMDI: the three columns, the modes the TMDI splits, and the poles' plot."""
    from stc_tmdi.cli import main
    fst = case(tmp_path / "case", lin=False)   # the case folder as a user has it (Linearize false) ...
    set_keys(tmp_path / "case" / "SrvD.dat", {"VSContrl": "0"})   # ... with no torque control (lin_setup)
    png = tmp_path / "poles.png"
    rc = main(["openfast-modes", str(fst), str(TABLE2["TMDI"]), "--openfast", str(OURS), "-o", str(png),
               "--workdir", str(tmp_path / "runs"), "--fmax", "2"])
    out, err = capsys.readouterr()
    assert rc == 0, err
    head = out.splitlines()[0]
    assert "no StC" in head and "case" in head and TABLE2["TMDI"].stem in head
    rows = {ln.split()[0]: ln for ln in out.splitlines()[3:] if ln.strip() and not ln.startswith("poles")}
    assert {"FA1", "FA1-1", "FA1-2", "FA2", "SS1", "SS2"} <= set(rows)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    print("\n" + out)
