"""SubDyn input files: the joints, members, circular cross-sections and concentrated masses of a
support structure, and the vertical stick (a monopile) they make.

SubDyn's tables are ``N  NAME - description`` count lines followed by two header lines (names,
units) and N rows; the reader finds each table by its count name, as SubDyn does positionally.
"""
import numpy as np

from ..errors import DeckError
from .elastodyn import _lines, fortran_number

TABLES = {"NJoints": 9, "NReact": 7, "NInterf": 7, "NMembers": 7, "NPropSets": 6, "NCmass": 11}


def _table(path, lines, name, n_cols):
    at = next((i for i, line in enumerate(lines) if len(line.split()) > 1 and line.split()[1] == name), None)
    if at is None:
        raise DeckError(path, None, name, "missing", expected="a SubDyn input file")
    try:
        n = int(lines[at].split()[0])
    except ValueError:
        raise DeckError(path, at + 1, name, f"not a count: {lines[at].split()[0]!r}") from None
    rows = []
    for k in range(n):
        i = at + 3 + k
        words = lines[i].split()[:n_cols] if i < len(lines) else []
        try:
            rows.append([w.strip('"') for w in words] if len(words) == n_cols else None)
        except IndexError:
            rows.append(None)
        if rows[-1] is None:
            raise DeckError(path, i + 1, name, f"row {k + 1} of {n} has fewer than {n_cols} values")
    return rows, at


def _num(path, line, name, text):
    try:
        return fortran_number(text)
    except ValueError:
        raise DeckError(path, line, name, f"not a number: {text!r}") from None


def read_subdyn(path):
    """The tables of a SubDyn file as numpy arrays and dicts.

    Returns {"joints": {id: (x, y, z)}, "members": [(id, joint1, joint2, prop1, prop2, type)],
    "props": {id: (E, G, rho, D, t)} (circular sections), "cmass": {joint: (mass, Jxx, Jyy, Jzz)},
    "react": [joint ids], "interf": [joint ids]}.
    """
    lines = _lines(path)
    out = {}
    rows, at = _table(path, lines, "NJoints", 9)
    out["joints"] = {int(r[0]): tuple(_num(path, at + 4 + k, "JointZss", s) for s in r[1:4])
                     for k, r in enumerate(rows)}
    rows, at = _table(path, lines, "NMembers", 7)
    out["members"] = [tuple(int(s) for s in r[:5]) + (r[5],) for r in rows]
    rows, at = _table(path, lines, "NPropSets", 6)   # the first NPropSets table: circular sections
    out["props"] = {int(r[0]): tuple(_num(path, at + 4 + k, "XsecD", s) for s in r[1:6])
                    for k, r in enumerate(rows)}
    rows, at = _table(path, lines, "NCmass", 11)
    out["cmass"] = {int(r[0]): tuple(_num(path, at + 4 + k, "JMass", s) for s in r[1:5])
                    for k, r in enumerate(rows)}
    out["react"] = [int(r[0]) for r in _table(path, lines, "NReact", 7)[0]]
    out["interf"] = [int(r[0]) for r in _table(path, lines, "NInterf", 7)[0]]
    return out


def monopile_stick(path):
    """A vertical monopile of a SubDyn file as a stick from the reaction joint up to the interface.

    Returns {"z": (n+1,) joint heights (m, SubDyn's frame: MSL at 0), "EI": (n,) N m^2, "mass": (n,)
    kg/m per element (each element's mean of its two sections, as SubDyn's tapered members
    are meant), "lumped": {z: (mass, Jxx, Jyy)} from the concentrated masses, "E", "G"}.
    DeckError when the members do not make one vertical chain of circular beams.
    """
    sd = read_subdyn(path)
    joints, props = sd["joints"], sd["props"]
    elements = []
    for mid, j1, j2, p1, p2, mtype in sd["members"]:
        if mtype.lower() not in ("1", "1c"):
            raise DeckError(path, None, "MType", f"member {mid} is of type {mtype}",
                            expected="circular beams (1c) only for a monopile stick")
        (x1, y1, z1), (x2, y2, z2) = joints[j1], joints[j2]
        if abs(x1 - x2) + abs(y1 - y2) > 1e-6 * max(1.0, abs(z2 - z1)):
            raise DeckError(path, None, "JointXss", f"member {mid} is not vertical",
                            expected="a monopile (all members on one vertical line)")
        lo, hi = sorted([(z1, p1), (z2, p2)])
        elements.append((lo[0], hi[0], lo[1], hi[1]))
    elements.sort()
    z = [elements[0][0]] + [e[1] for e in elements]
    if any(abs(a[1] - b[0]) > 1e-9 for a, b in zip(elements, elements[1:])):
        raise DeckError(path, None, "MJointID1", "members do not form one continuous chain")

    def section(pid):
        E, G, rho, D, t = props[pid]
        area = np.pi / 4 * (D ** 2 - (D - 2 * t) ** 2)
        inertia = np.pi / 64 * (D ** 4 - (D - 2 * t) ** 4)
        return E * inertia, rho * area
    ei, mass = [], []
    for _, _, pa, pb in elements:
        (ea, ma), (eb, mb) = section(pa), section(pb)
        ei.append(0.5 * (ea + eb))
        mass.append(0.5 * (ma + mb))
    lumped = {joints[j][2]: (m, jxx, jyy) for j, (m, jxx, jyy, _) in sd["cmass"].items()}
    E, G = props[elements[0][2]][:2]
    return {"z": np.array(z), "EI": np.array(ei), "mass": np.array(mass), "lumped": lumped,
            "E": E, "G": G, "base_joint": sd["react"], "interface": sd["interf"]}
