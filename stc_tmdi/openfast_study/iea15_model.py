"""The IEA-15-240-RWT monopile OpenFAST model of ROSCO 2.10.6, brought to the input formats of the
OpenFAST this project builds (main at 2895884), in one flat folder.

Source: the wheel of the ``rosco`` package 2.10.6 from the package registry (its
``Examples/Test_Cases/IEA-15-240-RWT`` folders and the compiled controller
``rosco/lib/libdiscon.so`` with the libraries it links, ``rosco.libs/``).  Nothing is edited
by hand: ``EDITS`` lists every line this module changes or adds, with its reason, and
``README.md`` beside this file is generated from it (``python3 -m stc_tmdi.openfast_study.iea15_model
--readme``; a test checks that it is up to date).

The folder it writes (``build_model(work)`` -> ``work/model``):

    IEA15.fst  ElastoDyn.dat  ElastoDyn_tower.dat  ElastoDyn_blade.dat  AeroDyn.dat
    AeroDyn_blade.dat  Airfoils/  InflowWind.dat  ServoDyn.dat  DISCON.IN  Cp_Ct_Cq.IEA15MW.txt
    SeaState.dat  HydroDyn.dat  SubDyn.dat  controller/lib/libdiscon.so  rosco.libs/

``controller/lib`` and ``rosco.libs`` keep the wheel's relative layout, so the controller's
RPATH ``$ORIGIN/../../rosco.libs`` finds its libraries wherever the folder is copied.
"""
import os
import shutil
import subprocess
import sys
import zipfile

from ..errors import StcError
from . import deck_lines as dl

ROSCO_VERSION = "2.10.6"
TEST_CASES = "Examples/Test_Cases/IEA-15-240-RWT"
SRC = {  # flat name: path in the wheel
    "IEA15.fst": "IEA-15-240-RWT-Monopile/IEA-15-240-RWT-Monopile.fst",
    "ElastoDyn.dat": "IEA-15-240-RWT-Monopile/IEA-15-240-RWT-Monopile_ElastoDyn.dat",
    "ElastoDyn_tower.dat": "IEA-15-240-RWT-Monopile/IEA-15-240-RWT-Monopile_ElastoDyn_tower.dat",
    "ElastoDyn_blade.dat": "IEA-15-240-RWT/IEA-15-240-RWT_ElastoDyn_blade.dat",
    "AeroDyn.dat": "IEA-15-240-RWT-Monopile/IEA-15-240-RWT-Monopile_AeroDyn15.dat",
    "AeroDyn_blade.dat": "IEA-15-240-RWT/IEA-15-240-RWT_AeroDyn15_blade.dat",
    "InflowWind.dat": "IEA-15-240-RWT/IEA-15-240-RWT_InflowFile.dat",
    "ServoDyn.dat": "IEA-15-240-RWT-Monopile/IEA-15-240-RWT-Monopile_ServoDyn.dat",
    "DISCON.IN": "IEA-15-240-RWT-Monopile/IEA-15-240-RWT-Monopile_DISCON.IN",
    "Cp_Ct_Cq.IEA15MW.txt": "IEA-15-240-RWT/Cp_Ct_Cq.IEA15MW.txt",
    "SeaState.dat": "IEA-15-240-RWT-Monopile/IEA-15-240-RWT-Monopile_SeaState.dat",
    "HydroDyn.dat": "IEA-15-240-RWT-Monopile/IEA-15-240-RWT-Monopile_HydroDyn.dat",
    "SubDyn.dat": "IEA-15-240-RWT-Monopile/IEA-15-240-RWT-Monopile_SubDyn.dat",
}
AIRFOILS = "IEA-15-240-RWT/Airfoils"
FLAT = "paths flattened: every file of the model sits in one folder"

# (file, kind, label, value or line, reason).  kind "set": the line labelled `label` gets `value`;
# "insert": the line `value` is added after the line labelled `label`; "paths": every quoted path
# of the file loses its folder (the flat layout), and AeroDyn's polars point into Airfoils/.
EDITS = [
    ("IEA15.fst", "set", "EDFile", "ElastoDyn.dat", FLAT),
    ("IEA15.fst", "set", "InflowFile", "InflowWind.dat", FLAT),
    ("IEA15.fst", "set", "AeroFile", "AeroDyn.dat", FLAT),
    ("IEA15.fst", "set", "ServoFile", "ServoDyn.dat", FLAT),
    ("IEA15.fst", "set", "SeaStFile", "SeaState.dat", FLAT),
    ("IEA15.fst", "set", "HydroFile", "HydroDyn.dat", FLAT),
    ("IEA15.fst", "set", "SubFile", "SubDyn.dat", FLAT),
    ("IEA15.fst", "set", "BDBldFile(1)", "unused", "BeamDyn is not used (CompElast = 1): no path to a file not shipped"),
    ("IEA15.fst", "set", "BDBldFile(2)", "unused", "as BDBldFile(1)"),
    ("IEA15.fst", "set", "BDBldFile(3)", "unused", "as BDBldFile(1)"),
    ("ElastoDyn.dat", "set", "BldFile1", "ElastoDyn_blade.dat", FLAT),
    ("ElastoDyn.dat", "set", "BldFile2", "ElastoDyn_blade.dat", FLAT),
    ("ElastoDyn.dat", "set", "BldFile3", "ElastoDyn_blade.dat", FLAT),
    ("ElastoDyn.dat", "set", "TwrFile", "ElastoDyn_tower.dat", FLAT),
    ("AeroDyn.dat", "paths", "AFNames", "Airfoils/", FLAT + " (the polars in Airfoils/)"),
    ("AeroDyn.dat", "set", "ADBlFile(1)", "AeroDyn_blade.dat", FLAT),
    ("AeroDyn.dat", "set", "ADBlFile(2)", "AeroDyn_blade.dat", FLAT),
    ("AeroDyn.dat", "set", "ADBlFile(3)", "AeroDyn_blade.dat", FLAT),
    ("ServoDyn.dat", "set", "DLL_FileName", "controller/lib/libdiscon.so",
     "ROSCO's compiled controller from the same wheel (the deck has the placeholder DISCON_LIB_PATH)"),
    ("ServoDyn.dat", "set", "DLL_InFile", "DISCON.IN", FLAT),
    ("DISCON.IN", "set", "PerfFileName", "Cp_Ct_Cq.IEA15MW.txt", FLAT),
    ("SeaState.dat", "insert", "WaveStMod",
     "             0   WvCrntMod      - Wave-current modelling {0: simple superposition, 1: Doppler effect, "
     "2: Doppler effect and amplitude/spectrum scaling} (switch)",
     "SeaState at 2895884 reads WvCrntMod after WaveStMod; 0 is the superposition the older SeaState did"),
    ("HydroDyn.dat", "insert", "PtfmCOByt",
     "             0   NAddDOF        - Number of additional generalised DOFs per WAMIT body (-) [1 to NBody]",
     "HydroDyn at 2895884 reads NAddDOF after PtfmCOByt; 0: no generalised body modes, as before"),
    ("HydroDyn.dat", "insert", "AMMod",
     "             0   HstMod         - Strip-theory hydrostatics {0: up to the still water level, "
     "1: up to the instantaneous free surface} (switch)",
     "HydroDyn at 2895884 reads HstMod after AMMod; 0 is what the older HydroDyn computed"),
]


def _wheel(work, wheel=None):
    """The rosco wheel: ``wheel`` if given, else one in work/rosco, else `pip download`ed there."""
    if wheel:
        if not os.path.isfile(wheel):
            raise StcError(f"the rosco wheel {wheel} does not exist", field="rosco_wheel")
        return wheel
    folder = os.path.join(work, "rosco")
    os.makedirs(folder, exist_ok=True)
    found = [f for f in os.listdir(folder) if f.startswith(f"rosco-{ROSCO_VERSION}-") and f.endswith(".whl")]
    if not found:
        cmd = [sys.executable, "-m", "pip", "download", "--no-deps", "-q", f"rosco=={ROSCO_VERSION}", "-d", folder]
        res = subprocess.run(cmd, capture_output=True, text=True)
        found = [f for f in os.listdir(folder) if f.startswith(f"rosco-{ROSCO_VERSION}-") and f.endswith(".whl")]
        if res.returncode != 0 or not found:
            raise StcError(f"could not download rosco {ROSCO_VERSION} ({' '.join(cmd)}): "
                           f"{res.stderr.strip()[-400:]}", field="rosco_wheel")
    return os.path.join(folder, sorted(found)[0])


def _apply(path, edits):
    lines = dl.read(path)
    for _, kind, label, val, _ in edits:
        if kind == "set":
            dl.set_value(lines, label, val, path)
        elif kind == "insert":
            dl.insert_after(lines, label, val, path)
        elif kind == "paths":
            first = dl.find(lines, label, path)
            for i in range(first, len(lines)):
                words = lines[i].split()
                if not words or not words[0].startswith('"'):
                    break
                name = os.path.basename(words[0].strip('"'))
                lines[i] = lines[i].replace(words[0], f'"{val}{name}"', 1)
    dl.write(path, lines)


def build_model(work, *, wheel=None):
    """Write work/model (see the module docstring) from the rosco wheel; returns its path.
    Rebuilt from scratch each time (a few MB), so it never mixes two versions."""
    whl = _wheel(work, wheel)
    model = os.path.join(work, "model")
    tmp = model + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(os.path.join(tmp, "Airfoils"))
    os.makedirs(os.path.join(tmp, "controller", "lib"))
    os.makedirs(os.path.join(tmp, "rosco.libs"))
    with zipfile.ZipFile(whl) as z:
        names = set(z.namelist())
        want = {f"{TEST_CASES}/{src}": flat for flat, src in SRC.items()}
        missing = [n for n in want if n not in names]
        if missing:
            raise StcError(f"{whl} lacks {', '.join(missing)}: not the rosco {ROSCO_VERSION} wheel?",
                           field="rosco_wheel")
        for name in sorted(names):
            if name in want:
                dest = os.path.join(tmp, want[name])
            elif name.startswith(f"{TEST_CASES}/{AIRFOILS}/") and not name.endswith("/"):
                dest = os.path.join(tmp, "Airfoils", os.path.basename(name))
            elif name == "rosco/lib/libdiscon.so":
                dest = os.path.join(tmp, "controller", "lib", "libdiscon.so")
            elif name.startswith("rosco.libs/") and not name.endswith("/"):
                dest = os.path.join(tmp, "rosco.libs", os.path.basename(name))
            else:
                continue
            with z.open(name) as src, open(dest, "wb") as out:
                shutil.copyfileobj(src, out)
    os.chmod(os.path.join(tmp, "controller", "lib", "libdiscon.so"), 0o755)
    for flat in SRC:
        _apply(os.path.join(tmp, flat), [e for e in EDITS if e[0] == flat])
    shutil.rmtree(model, ignore_errors=True)
    os.rename(tmp, model)
    return model


def readme():
    """README.md of this folder: what build_model changes, line by line, and why."""
    out = ["# The IEA 15 MW monopile model for the OpenFAST study",
           "",
           "Generated by `python3 -m stc_tmdi.openfast_study.iea15_model --readme` from `EDITS` in",
           "`iea15_model.py`; do not edit by hand.",
           "",
           f"`build_model` (run by `make iea15` and `stc-tmdi openfast-study setup`) takes the IEA-15-240-RWT",
           f"monopile model and the compiled ROSCO controller from the `rosco` {ROSCO_VERSION} wheel of the package",
           "registry, copies them into one flat folder and changes the lines below, nothing else. The",
           "case builder (`cases.py`) then sets each case's simulation, wind, wave, controller and StC",
           "lines; those are listed in `docs/openfast-study.md`.",
           "",
           "| file | line | change | why |",
           "|---|---|---|---|"]
    for path, kind, label, val, why in EDITS:
        what = {"set": f"value `{val}`", "insert": f"new line after it: `{' '.join(val.split()[:2])}`",
                "paths": f"each polar path -> `{val}<name>`"}[kind]
        out.append(f"| {path} | `{label}` | {what} | {why} |")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    if sys.argv[1:] == ["--readme"]:
        with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "README.md"), "w") as fh:
            fh.write(readme())
    elif len(sys.argv) == 2:
        print(build_model(sys.argv[1]))
    else:
        sys.exit("usage: python3 -m stc_tmdi.openfast_study.iea15_model (--readme | WORK_DIR)")
