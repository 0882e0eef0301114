"""ElastoDyn input files: the polynomial mode shapes and the tower values the tools need.

ElastoDyn (OpenFAST) writes a tower or blade mode shape as phi(x) = sum_{i=2..6} a_i x^i in the
fraction x of the flexible length (ElastoDyn's SHP function), with sum a_i = 1 so phi(1) = 1.
"""
import os
import re

import numpy as np

from ..errors import DeckError

MODES = {"FA1": "TwFAM1Sh", "FA2": "TwFAM2Sh", "SS1": "TwSSM1Sh", "SS2": "TwSSM2Sh"}


def shape_polynomial(coeffs, x, derivative=0):
    """phi(x) = sum_{i=2..} a_i x^i of the coefficients a_2, a_3, ... (or its 1st/2nd derivative in x).

    The one implementation of ElastoDyn's SHP: the tower (TwFAM1Sh ..) and blade (BldFl1Sh ..)
    shapes of the verification cases and the tuning's ModeShape use it.
    """
    if derivative not in (0, 1, 2):
        raise ValueError(f"derivative must be 0, 1 or 2, got {derivative!r}")
    x = np.asarray(x, dtype=float)
    out = np.zeros_like(x)
    for i, a in enumerate(np.asarray(coeffs, dtype=float).ravel(), start=2):
        # d^k/dx^k x^i = i (i-1) .. (i-k+1) x^(i-k)
        factor = {0: 1, 1: i, 2: i * (i - 1)}[derivative]
        out = out + a * factor * x ** (i - derivative)
    return out


def fortran_number(text):
    """A Fortran real: 1.5D3 as well as 1.5E3."""
    return float(text.replace("D", "E").replace("d", "e"))


def _scan(path, names):
    """Values of ``VALUE NAME - description`` lines for the given names: {name: (text, line)}."""
    try:
        with open(path, encoding="utf-8", errors="replace") as fh:
            lines = fh.read().splitlines()
    except OSError as exc:
        raise DeckError(path, None, "", f"cannot read: {exc.strerror or exc}") from None
    found = {}
    for i, line in enumerate(lines, 1):
        m = re.match(r'\s*("[^"]*"|\'[^\']*\'|\S+)\s+(\S+)', line)
        if m and m.group(2) in names and m.group(2) not in found:
            found[m.group(2)] = (m.group(1).strip("\"'"), i)
    return found


def read_elastodyn_tower(path):
    """The mode-shape coefficients of an ElastoDyn tower file.

    Returns {"FA1": array of 5 (x^2..x^6), "FA2": ..., "SS1": ..., "SS2": ...} for the modes present;
    DeckError when a mode is incomplete or a value is not a number, or no mode is found.
    """
    want = {f"{stem}({i})": (mode, i) for mode, stem in MODES.items() for i in range(2, 7)}
    found = _scan(path, set(want))
    out = {}
    for mode, stem in MODES.items():
        names = [f"{stem}({i})" for i in range(2, 7)]
        have = [n for n in names if n in found]
        if not have:
            continue
        if len(have) != len(names):
            missing = [n for n in names if n not in found]
            raise DeckError(path, None, missing[0], "missing mode-shape coefficient",
                            expected=f"all of {names[0]} .. {names[-1]}")
        vals = []
        for n in names:
            text, line = found[n]
            try:
                vals.append(fortran_number(text))
            except ValueError:
                raise DeckError(path, line, n, f"not a number: {text!r}", expected="a real") from None
        out[mode] = np.array(vals)
    if not out:
        raise DeckError(path, None, "TwFAM1Sh(2)", "no tower mode-shape coefficients found",
                        expected="an ElastoDyn tower file")
    return out


def read_elastodyn(path):
    """TowerHt, TowerBsHt (m) and the tower file (path resolved, or None) of an ElastoDyn main file.

    The tower file is taken relative to the main file's folder, as ElastoDyn does; when it is
    not there, a file of the same name next to the main file is used (decks copied flat).
    """
    found = _scan(path, {"TowerHt", "TowerBsHt", "TwrFile"})
    out = {}
    for name in ("TowerHt", "TowerBsHt"):
        if name not in found:
            raise DeckError(path, None, name, "missing", expected="an ElastoDyn main input file")
        text, line = found[name]
        try:
            out[name] = fortran_number(text)
        except ValueError:
            raise DeckError(path, line, name, f"not a number: {text!r}", expected="a real (m)") from None
    if out["TowerHt"] <= out["TowerBsHt"]:
        raise DeckError(path, found["TowerHt"][1], "TowerHt",
                        f"{out['TowerHt']:g} is not above TowerBsHt = {out['TowerBsHt']:g}")
    out["TwrFile"] = None
    if "TwrFile" in found:
        here = os.path.dirname(os.path.abspath(path))
        rel = found["TwrFile"][0].replace("\\", "/")
        for cand in (os.path.join(here, rel), os.path.join(here, os.path.basename(rel))):
            if os.path.isfile(cand):
                out["TwrFile"] = os.path.normpath(cand)
                break
    return out


def is_tower_file(path):
    """True when the file has tower mode-shape coefficients (an ElastoDyn tower file)."""
    return bool(_scan(path, {"TwFAM1Sh(2)", "TwSSM1Sh(2)"}))


def is_main_file(path):
    """True when the file gives TowerHt (an ElastoDyn main input file)."""
    return bool(_scan(path, {"TowerHt"}))


def read_elastodyn_values(path):
    """The ``VALUE NAME - description`` lines of an ElastoDyn file as {NAME: VALUE string}."""
    values = {}
    with open(path, "r", encoding="utf-8", errors="replace") as f:
        for line in f:
            parts = line.split()
            if len(parts) >= 2 and not line.lstrip().startswith(("---", "!", "#")):
                values.setdefault(parts[1], parts[0])
    return values


def _lines(path):
    try:
        with open(path, encoding="utf-8", errors="replace") as fh:
            return fh.read().splitlines()
    except OSError as exc:
        raise DeckError(path, None, "", f"cannot read: {exc.strerror or exc}") from None


def _numbers(path, names):
    """{name: float} of ``VALUE NAME`` lines; DeckError naming the first missing or bad one."""
    found = _scan(path, set(names))
    out = {}
    for name in names:
        if name not in found:
            raise DeckError(path, None, name, "missing", expected="an ElastoDyn input file")
        text, line = found[name]
        try:
            out[name] = fortran_number(text)
        except ValueError:
            raise DeckError(path, line, name, f"not a number: {text!r}", expected="a real") from None
    return out


def read_tower_properties(path):
    """The distributed tower properties of an ElastoDyn tower file, adjustment factors applied.

    Returns {"HtFract": (n,), "TMassDen": (n,) kg/m, "TwFAStif": (n,), "TwSSStif": (n,) N m^2,
    "damping": {"FA1": .., "FA2": .., "SS1": .., "SS2": ..} (ratios, not %)}.  TMassDen is scaled
    by AdjTwMa and the stiffnesses by AdjFASt / AdjSSSt, as ElastoDyn does.
    """
    scalars = ["NTwInpSt", "TwrFADmp(1)", "TwrFADmp(2)", "TwrSSDmp(1)", "TwrSSDmp(2)",
               "AdjTwMa", "AdjFASt", "AdjSSSt"]
    v = _numbers(path, scalars)
    n = int(v["NTwInpSt"])
    lines = _lines(path)
    start = next((i for i, line in enumerate(lines) if "DISTRIBUTED TOWER PROPERTIES" in line.upper()), None)
    if start is None:
        raise DeckError(path, None, "DISTRIBUTED TOWER PROPERTIES", "section not found",
                        expected="an ElastoDyn tower file")
    rows = []
    for k in range(n):   # two header lines (names, units) follow the section line
        i = start + 3 + k
        try:
            rows.append([fortran_number(s) for s in lines[i].split()[:4]])
        except (IndexError, ValueError):
            raise DeckError(path, i + 1, "TMassDen", f"tower station {k + 1} of {n} is not 4 numbers",
                            expected="HtFract TMassDen TwFAStif TwSSStif") from None
    t = np.array(rows)
    if t.shape != (n, 4) or np.any(np.diff(t[:, 0]) < 0) or np.any(t[:, 1:] <= 0):
        raise DeckError(path, start + 4, "HtFract",
                        "stations must have increasing HtFract and positive properties")
    return {"HtFract": t[:, 0], "TMassDen": t[:, 1] * v["AdjTwMa"], "TwFAStif": t[:, 2] * v["AdjFASt"],
            "TwSSStif": t[:, 3] * v["AdjSSSt"],
            "damping": {"FA1": v["TwrFADmp(1)"] / 100, "FA2": v["TwrFADmp(2)"] / 100,
                        "SS1": v["TwrSSDmp(1)"] / 100, "SS2": v["TwrSSDmp(2)"] / 100}}


RNA_FIELDS = ("HubMass", "NacMass", "YawBrMass", "NacCMxn", "NacCMzn", "NacYIner", "Twr2Shft",
              "OverHang", "HubCM", "TipRad", "ShftTilt", "PtfmRefzt")


def read_rna(path):
    """The tower-top masses and geometry of an ElastoDyn main file: {field: float} of RNA_FIELDS
    (kg, m, kg m^2, degrees) plus TowerHt and TowerBsHt.  Blade masses are in the blade files,
    which the caller supplies (they are not always next to the main file)."""
    out = _numbers(path, RNA_FIELDS)
    out.update({k: v for k, v in read_elastodyn(path).items() if k != "TwrFile"})
    return out
