"""Closed-loop OpenFAST cases built from the shared turbine files (tests/openfast-ref: the copies of
shared/vendor/openfast-cases): ElastoDyn + ServoDyn, IEA 15 MW monopile-like tower on a fixed base, rotor
parked, free decay from a tower-top offset, 60 s at 0.01 s, outputs every 0.05 s (OpenFAST writes its
channels in single precision, and the case's OutFmt ES15.8E2 keeps all their digits).

Each case puts one StC at one place.  The original OpenFAST's outputs of the TMD cases are stored as
tests/openfast-ref/<case>.out (see the README there for the commit and compiler); regenerate them with
    python3 tests/support/openfast_cases.py <original openfast executable>
"""
import shutil
import sys
from pathlib import Path

TESTS = Path(__file__).resolve().parents[1]
ROOT = TESTS.parent
sys.path.insert(0, str(ROOT))       # as a script: tests.support importable

from tests.support.openfast_helpers import REF, channels, copy_case, rewrite_current, run, srvd_file  # noqa: E402

TMD = REF / "TStC_TMD.dat"
DATA = TESTS / "data"

# name: (location, source deck, field changes, ElastoDyn changes)
CASES = {
    "tower_tmd": ("TStC", TMD, {}, {}),
    "nacelle_tmd": ("NStC", TMD, {"StC_P_Z": 2.0, "StC_X_DSP": 0.5}, {}),
    "tower_omni": ("TStC", TMD, {"StC_DOF_MODE": 2, "StC_Omni_M": 32220.0, "StC_X_DSP": 0.3}, {}),
    "tower_table": ("TStC", TMD, {"Use_F_TBL": True, "StC_X_DSP": 3.0, "StC_Y_DSP": -2.2}, {}),
    "sub_zdof": ("SStC", TMD, {"StC_Z_DOF": True, "StC_P_Z": 10.0, "StC_Z_M": 20000.0, "StC_Z_K": 2.0e5,
                               "StC_Z_C": 4000.0, "StC_Z_PreLd": "gravity", "StC_X_DSP": 0.3,
                               "StC_Y_DSP": -0.2, "StC_Z_DSP": 0.1}, {}),
    "blade_tmd": ("BStC", TMD, {"StC_P_Z": 50.0, "StC_X_M": 500.0, "StC_Y_M": 500.0, "StC_X_K": 4935.0,
                                "StC_Y_K": 4935.0, "StC_X_C": 200.0, "StC_Y_C": 200.0, "StC_X_DSP": 0.2,
                                "StC_Y_DSP": 0.1}, {"FlapDOF1": "True", "EdgeDOF": "True"}),
    "blade_prescribed": ("BStC", DATA / "r-test" / "StC-Bld-PrescribedForce.dat", {}, {}),
}


def _ed(folder, changes):
    lines = (REF / "ED.dat").read_text().splitlines()
    for i, line in enumerate(lines):
        words = line.split()
        if len(words) > 1 and words[1] in changes:
            lines[i] = f"{changes[words[1]]:<22} {words[1]}"
    (Path(folder) / "ED.dat").write_text("\n".join(lines) + "\n")


def fst(folder, name, tmax=60.0, gravity=None):
    """The case's .fst: TStC_case.fst with outputs every 0.05 s, `tmax` and, if given, `gravity` (m/s^2)."""
    lines = (REF / "TStC_case.fst").read_text().splitlines()
    for i, line in enumerate(lines):
        words = line.split()
        if len(words) > 1 and words[1] == "DT_Out":
            lines[i] = "0.05   DT_Out"
        if len(words) > 1 and words[1] == "Gravity" and gravity is not None:
            lines[i] = f"{gravity:g}   Gravity"
        if len(words) > 1 and words[1] == "TMax":
            lines[i] = f"{tmax:g}   TMax"
    path = Path(folder) / f"{name}.fst"
    path.write_text("\n".join(lines) + "\n")
    return path


def build_case(name, folder, deck=None, tmax=60.0, extra_channels=(), gravity=None):
    """Writes case `name` into folder (deck: another deck file to use instead; extra_channels: more ServoDyn
    output channels); the .fst path."""
    location, source, changes, ed = CASES[name]
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    copy_case(folder, ["ED_tower.dat", "ED_blade.dat"])
    _ed(folder, ed)
    if deck is None:
        deck = rewrite_current(source, folder, n_points=3 if location == "BStC" else 1, **changes)
    elif Path(deck).resolve() != (folder / Path(deck).name).resolve():
        shutil.copy(deck, folder / Path(deck).name)
    srvd_file(folder, location, Path(deck).name, channels(location) + list(extra_channels))
    return fst(folder, name, tmax, gravity)


def main(openfast):
    out = REF
    for name in CASES:
        folder = Path(f"/tmp/stc_openfast_ref/{name}")
        shutil.rmtree(folder, ignore_errors=True)
        path = build_case(name, folder)
        rc, log = run(openfast, [path.name], folder)
        if rc != 0:
            sys.exit(f"{name}: openfast failed\n{log[-3000:]}")
        shutil.copy(folder / f"{name}.out", out / f"{name}.out")
        print(f"{name}: {out / (name + '.out')}")


if __name__ == "__main__":
    main(Path(sys.argv[1]).resolve())
