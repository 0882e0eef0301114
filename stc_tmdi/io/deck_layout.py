"""The layout table of an OpenFAST StC deck: its lines in order, the kind of every field, the
spellings the file may use, the mode-code lists, and the lines the writer adds for the TMDI.

Pure data, shared by the parser (stc_tmdi.io.deck_parse), the Deck model and the line edits.
"""
import re

from .._registry import ALIASES as _REGISTRY_ALIASES, DECK_NAMES, PARAMS

MAX_POINTS = PARAMS["STC_MAX_POINTS"]
PRELD_LEN = 63             # CHARACTER(64) in the registry, one byte for the C terminator
PATH_LEN = 1023            # CHARACTER(1024)
INT32 = (-2 ** 31, 2 ** 31 - 1)      # Fortran INTEGER(IntKi), what OpenFAST's reader accepts

# ---------------------------------------------------------------------------------------------
# Field table: deck name -> kind.  Kinds: bool, int, dof/cmode (mode codes), real, preld (the
# StC_Z_PreLd string or number), chan (StC_CChan, one integer per mesh point), file.
# ---------------------------------------------------------------------------------------------
T_FIELDS = ("StC_T_X", "StC_T_Y", "StC_T_Z")
B_FIELDS = ("StC_X_b", "StC_Y_b", "StC_Z_b")
TMDI_FIELDS = T_FIELDS + B_FIELDS

# The mainline deck: ("hdr", n) header lines, ("sep",) a section separator, ("T",)/("B",) where the
# inline TMDI lines go, ("table",) the spring-force table, (kind, name) a value line.
_R = "real"
LAYOUT = (
    [("hdr", 3), ("bool", "Echo"), ("sep",),
     ("dof", "StC_DOF_MODE"), ("bool", "StC_X_DOF"), ("bool", "StC_Y_DOF"), ("bool", "StC_Z_DOF"), ("sep",),
     (_R, "StC_P_X"), (_R, "StC_P_Y"), (_R, "StC_P_Z"), ("T",), ("sep",),
     (_R, "StC_X_DSP"), (_R, "StC_Y_DSP"), (_R, "StC_Z_DSP"), ("preld", "StC_Z_PreLd"), ("sep",)]
    + [(_R, n) for n in ("StC_X_PSP", "StC_X_NSP", "StC_Y_PSP", "StC_Y_NSP", "StC_Z_PSP", "StC_Z_NSP")]
    + [("sep",)]
    + [(_R, n) for n in ("StC_X_M", "StC_Y_M", "StC_Z_M", "StC_Omni_M", "StC_X_K", "StC_Y_K", "StC_Z_K",
                         "StC_X_C", "StC_Y_C", "StC_Z_C")]
    + [("B",)]
    + [(_R, n) for n in ("StC_X_KS", "StC_Y_KS", "StC_Z_KS", "StC_X_CS", "StC_Y_CS", "StC_Z_CS")]
    + [("sep",), ("bool", "Use_F_TBL"), ("int", "NKInpSt"), ("table",), ("sep",),
       ("cmode", "StC_CMODE"), ("chan", "StC_CChan"), ("int", "StC_SA_MODE")]
    + [(_R, n) for n in ("StC_X_C_HIGH", "StC_X_C_LOW", "StC_Y_C_HIGH", "StC_Y_C_LOW", "StC_Z_C_HIGH",
                         "StC_Z_C_LOW", "StC_X_C_BRAKE", "StC_Y_C_BRAKE", "StC_Z_C_BRAKE")]
    + [("sep",)]
    + [(_R, f"{q}_{a}") for a in "XY" for q in ("L", "B", "area", "area_ratio", "headLossCoeff", "rho")]
    + [("sep",), ("int", "PrescribedForcesCoordSys"), ("file", "PrescribedForcesFile")]
)

KINDS = {item[1]: item[0] for item in LAYOUT if len(item) == 2 and item[0] != "hdr"}
KINDS.update({n: _R for n in TMDI_FIELDS})
KINDS["F_TBL"] = "table"


def _deck_order():
    out = []
    for item in LAYOUT:
        if item[0] == "T":
            out.extend(T_FIELDS)
        elif item[0] == "B":
            out.extend(B_FIELDS)
        elif item[0] == "table":
            out.append("F_TBL")
        elif len(item) == 2 and item[0] != "hdr":
            out.append(item[1])
    return tuple(out)


DECK_ORDER = _deck_order()       # the fields in the order of an inline deck

# Spellings the file may use for each field (compared case-insensitively, as OpenFAST does),
# from the registry's tables: deck name -> the lower-case spellings.
MATCH = {sp[0]: {s.lower() for s in sp} for sp in DECK_NAMES.values()}

# Any accepted name (file spellings, the registry's field names), lower case -> deck name.
ALIASES = {s: DECK_NAMES[field][0] for s, field in _REGISTRY_ALIASES.items()}

# Registry InputFile name -> deck name (Deck.fields() uses the registry's names).
REGISTRY_TO_DECK = {field: sp[0] for field, sp in DECK_NAMES.items() if sp[0] != field}

# ---------------------------------------------------------------------------------------------
# Mode codes.  The API always uses the current (OpenFAST 5.0) codes; decks of OpenFAST 3.5-4.2
# (also the paper authors' TMDI branch, on 4.1.2) use the older DOF codes.
# ---------------------------------------------------------------------------------------------
DOF_MODES = {0: "none", 1: "independent", 2: "omni XY", 3: "omni XYZ", 5: "TLCD", 6: "prescribed force",
             7: "external force (DLL)"}
CMODES = {0: "none", 1: "semi-active", 3: "active (user subroutine)", 4: "active (Simulink, not available)",
          5: "active (DLL)"}
OLD_TO_CURRENT = {"StC_DOF_MODE": {0: 0, 1: 1, 2: 2, 3: 5, 4: 6, 5: 7},
                  "StC_CMODE": {0: 0, 1: 1, 4: 4, 5: 5}}
CURRENT_CODES = {"StC_DOF_MODE": set(DOF_MODES), "StC_CMODE": set(CMODES)}
EXPECTED_CODES = {
    ("StC_DOF_MODE", "current"): "0 none, 1 independent, 2 omni XY, 3 omni XYZ, 5 TLCD, 6 prescribed force, "
                                 "7 external force (current OpenFAST codes; 4 is reserved)",
    ("StC_DOF_MODE", "old"): "0 none, 1 independent, 2 omni, 3 TLCD, 4 prescribed force, 5 external force "
                             "(the older OpenFAST codes this deck uses)",
    ("StC_CMODE", "current"): "0 none, 1 semi-active, 3 active (user subroutine), 4 Simulink, 5 active (DLL)",
    ("StC_CMODE", "old"): "0 none, 1 semi-active, 4 Simulink, 5 active (DLL) (the older OpenFAST codes)",
}
# The code lists of OpenFAST's StC_DOF_MODE description, old (3.5-4.2) and current (5.0).
OLD_LIST = re.compile(r"\b3\s*:\s*tlcd|\b4\s*:\s*prescribed|\b5\s*:\s*force determined", re.I)
CURRENT_LIST = re.compile(r"\b5\s*:\s*tlcd|\b6\s*:\s*prescribed|\b3\s*:\s*stc_xyz|\b7\s*:", re.I)

# ---------------------------------------------------------------------------------------------
# Lines added by the writer, with the descriptions of docs/DESIGN.md.
# ---------------------------------------------------------------------------------------------
LAYOUTS = ("mainline", "inline", "trailing")
TMDI_DESC = {
    "StC_T_X": "- X position of inerter terminal T relative to P, local frame (m)",
    "StC_T_Y": "- Y position of inerter terminal T relative to P, local frame (m)",
    "StC_T_Z": "- Z position of inerter terminal T relative to P, local frame (m)",
    "StC_X_b": "- StC X inertance (kg) [used only when StC_DOF_MODE=1]",
    "StC_Y_b": "- StC Y inertance (kg) [used only when StC_DOF_MODE=1]",
    "StC_Z_b": "- StC Z inertance (kg) [used only when StC_DOF_MODE=1]",
}
TRAILING_HEADER = ("---------------------- StC INERTER (TMDI) ------------------------------------ "
                   "[used only when StC_DOF_MODE=1]")
EXTRA_FILE_DESC = "- Time series force and moment of mesh point {n} (7 columns of time, FX, FY, FZ, MX, MY, MZ)"
