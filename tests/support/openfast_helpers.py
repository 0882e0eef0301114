"""Shared pieces of the OpenFAST tests (tests/openfast/test_openfast*.py): where the builds are, ServoDyn input
files for one StC deck at one location, OpenFAST text outputs.

The builds come from `make openfast-servodyn` / `make test-openfast` under STC_OPENFAST_WORK: orig/ is
OpenFAST as it is, stc/ is the same tree with stc_tmdi's StrucCtrl (openfast/patch_openfast.sh).  Without
STC_OPENFAST_WORK the tests are deselected (tests/conftest.py), not skipped.
"""
import os
import re
import shutil
import subprocess
import warnings
from pathlib import Path

import numpy as np

import stc_tmdi as st

TESTS = Path(__file__).resolve().parents[1]
REF = TESTS / "openfast-ref"
WORK = Path(os.environ.get("STC_OPENFAST_WORK", "/nonexistent"))

LOCATIONS = {"NStC": "NumNStC", "TStC": "NumTStC", "BStC": "NumBStC", "SStC": "NumSStC"}
SUFFIXES = ["XQ", "XQD", "YQ", "YQD", "ZQ", "ZQD", "Fxi", "Fyi", "Fzi", "Mxi", "Myi", "Mzi",
            "Fxl", "Fyl", "Fzl", "Mxl", "Myl", "Mzl"]


def channels(location, n_blades=3):
    """Every ServoDyn output channel of instance 1 at `location`."""
    if location == "BStC":
        return [f"BStC1_B{b}_{s}" for b in range(1, n_blades + 1) for s in SUFFIXES]
    return [f"{location}1_{s}" for s in SUFFIXES]


def srvd_file(folder, location, deck_name, outlist):
    """A copy of the case's SrvD.dat with one StC (`deck_name`, beside it) at `location` and `outlist`."""
    lines = (REF / "SrvD.dat").read_text().splitlines()
    out = []
    skip_outlist = False
    for i, line in enumerate(lines):
        words = line.split()
        name = words[1] if len(words) > 1 else ""
        if name in LOCATIONS.values():
            loc = [k for k, v in LOCATIONS.items() if v == name][0]
            out.append(f"{1 if loc == location else 0:<22d} {name}")
            continue
        if name.endswith("files") and name[:4] in LOCATIONS:
            out.append(f'"{deck_name if name[:4] == location else "unused"}"  {name}')
            continue
        if words[:1] == ["OutList"]:
            out.append(line)
            out.extend(f'"{c}"' for c in outlist)
            skip_outlist = True
            continue
        if skip_outlist and not line.startswith("END"):
            continue
        skip_outlist = False
        out.append(line)
    path = Path(folder) / "SrvD.dat"
    path.write_text("\n".join(out) + "\n")
    return path


def read_table(path):
    """(names, values) of a whitespace table with one header line (the open-loop driver's output)."""
    with open(path) as f:
        names = f.readline().split()
    return names, np.atleast_2d(np.loadtxt(path, skiprows=1))


def read_out(path):
    """(names, values) of an OpenFAST text .out file (names line, units line, then numbers)."""
    lines = Path(path).read_text().splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.split()[:1] == ["Time"])
    names = lines[k].split()
    data = np.array([[float(v) for v in ln.split()] for ln in lines[k + 2:] if ln.strip()])
    return names, data


def run(exe, args, cwd, env=None):
    """Runs a program (env: variables to add); (returncode, combined output)."""
    proc = subprocess.run([str(exe)] + [str(a) for a in args], cwd=cwd, capture_output=True, text=True,
                          timeout=900, env=None if env is None else {**os.environ, **env})
    return proc.returncode, proc.stdout + proc.stderr


def location_of(path):
    """Where a deck of this project's folders belongs, from its name (blade, tower, substructure or nacelle)."""
    name = Path(path).name
    if re.search(r"Bld|BStC|[Bb]lade", name):
        return "BStC"
    if re.search(r"Twr|TStC|[Tt]ower", name):
        return "TStC"
    if re.search(r"Sub|SStC|Ptfm|[Pp]latform|Col\d", name):
        return "SStC"
    return "NStC"


def rewrite_current(deck_path, folder, n_points=1, **changes):
    """The deck rewritten with the current OpenFAST mode codes (stc_tmdi's reader translates older codes),
    its prescribed-force files copied beside it; the new path."""
    with warnings.catch_warnings():   # older mode codes are read as such, by design: that is the point here
        warnings.simplefilter("ignore", st.StcWarning)
        d = st.read_deck(deck_path, n_points=n_points)
    values = dict(d.items())
    values["Echo"] = False
    values.update(changes)
    folder = Path(folder)
    for src, name in zip(d.prescribed_paths, d.prescribed_files):
        if Path(src).is_file():
            (folder / Path(name).name).write_bytes(Path(src).read_bytes())
            values["PrescribedForcesFile"] = Path(name).name
    out = folder / Path(deck_path).name
    st.write_deck(st.new_deck(**values), out)
    return out


def copy_case(folder, names):
    """Copies files of the closed-loop case (tests/openfast-ref) into folder."""
    for n in names:
        shutil.copy(REF / n, Path(folder) / n)
