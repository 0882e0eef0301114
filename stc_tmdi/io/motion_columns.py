"""Column names and units of the motion files (the format is documented in stc_tmdi.io.motion)."""
import math
import re

from ..errors import StcError

AXES = "xyz"
_NODE_FIELDS = {  # column group -> (Inputs field stem, canonical units)
    "TD": ("disp", "m"), "TV": ("vel", "m/s"), "TA": ("acc", "m/s^2"),
    "RD": ("orient", "rad"), "RV": ("omega", "rad/s"), "RA": ("alpha", "rad/s^2"),
}
_CMD_FIELDS = {"K": ("cmd_stiff", "N/m"), "C": ("cmd_damp", "N/(m/s)"),
               "B": ("cmd_brake", "N/(m/s)"), "F": ("cmd_force", "N"), "M": ("cmd_moment", "N-m")}
# canonical unit -> accepted spellings (lower case) and their factor to the canonical unit
_DEG = math.pi / 180.0
_UNITS = {
    "s": {"s": 1.0, "sec": 1.0},
    "m": {"m": 1.0},
    "m/s": {"m/s": 1.0},
    "m/s^2": {"m/s^2": 1.0, "m/s2": 1.0, "m/s/s": 1.0},
    "rad": {"rad": 1.0, "deg": _DEG},
    "rad/s": {"rad/s": 1.0, "deg/s": _DEG},
    "rad/s^2": {"rad/s^2": 1.0, "rad/s2": 1.0, "deg/s^2": _DEG, "deg/s2": _DEG},
    "-": {"-": 1.0, "": 1.0, "1": 1.0},
    "N/m": {"n/m": 1.0},
    "N/(m/s)": {"n/(m/s)": 1.0, "n-s/m": 1.0, "ns/m": 1.0},
    "N": {"n": 1.0},
    "N-m": {"n-m": 1.0, "nm": 1.0, "n.m": 1.0},
}
# Mesh point numbers of at most 6 digits (leading zeros aside): int() of a longer run is costly
# or refused (4,300 digits), and no mesh has that many points.
_RE_NODE = re.compile(r"^([PT])0*(\d{1,6})_(TD|TV|TA|RD|RV|RA)([XYZ])$", re.I)
_RE_DCM = re.compile(r"^([PT])0*(\d{1,6})_R([123])([123])$", re.I)
_RE_CMD = re.compile(r"^CMD0*(\d{1,6})_([KCBFM])([XYZ])$", re.I)
ORTHO_TOL = 1e-3      # max |R R^T - I| accepted for DCM entries read from a file
STEP_TOL = 1e-2       # max |dt_i - median dt| / median dt for a uniform time column
DT_TOL = 1e-4         # max relative difference between the file's step and the requested dt


def node_columns(node, k, orientation="dcm"):
    """Column names and canonical units of node ``node`` ("P"/"T") of mesh point k (1-based)."""
    cols = []
    for grp in ("TD", "TV", "TA"):
        cols += [(f"{node}{k}_{grp}{a}", _NODE_FIELDS[grp][1]) for a in AXES]
    if orientation == "angles":
        cols += [(f"{node}{k}_RD{a}", "rad") for a in AXES]
    else:
        cols += [(f"{node}{k}_R{i}{j}", "-") for i in "123" for j in "123"]
    for grp in ("RV", "RA"):
        cols += [(f"{node}{k}_{grp}{a}", _NODE_FIELDS[grp][1]) for a in AXES]
    return cols


def command_columns(field, k):
    """Column names and units of controller command ``field`` (e.g. "cmd_force") of point k."""
    for letter, (name, units) in _CMD_FIELDS.items():
        if name == field:
            return [(f"Cmd{k}_{letter}{a}", units) for a in AXES]
    raise StcError(f"command_columns: {field!r} is not a controller command field")


def _parse_name(name):
    """('node', node, k, group, axis) / ('dcm', node, k, i, j) / ('cmd', k, letter, axis) / ('time',)."""
    if name.lower() == "time":
        return ("time",)
    m = _RE_NODE.match(name)
    if m:
        return ("node", m.group(1).upper(), int(m.group(2)), m.group(3).upper(), "xyz".index(m.group(4).lower()))
    m = _RE_DCM.match(name)
    if m:
        return ("dcm", m.group(1).upper(), int(m.group(2)), int(m.group(3)) - 1, int(m.group(4)) - 1)
    m = _RE_CMD.match(name)
    if m:
        return ("cmd", int(m.group(1)), m.group(2).upper(), "xyz".index(m.group(3).lower()))
    return None


def _canonical_units(key):
    if key[0] == "time":
        return "s"
    if key[0] == "dcm":
        return "-"
    if key[0] == "cmd":
        return _CMD_FIELDS[key[2]][1]
    return _NODE_FIELDS[key[3]][1]


def _example_names():
    names = ["Time"] + [c for c, _ in node_columns("P", 1)] + [f"P1_RD{a}" for a in AXES]
    names += [c for f in _CMD_FIELDS.values() for c, _ in command_columns(f[0], 1)]
    return names
