"""The Python writers of tools/regen.py: stc_tmdi/_registry.py (the registry's field tables for deck
I/O and numpy views of the C structs) and stc_tmdi/_version.py (the package version)."""
import re

from regen_registry import BANNER


def version(params):
    try:
        return ".".join(str(params[f"STC_VERSION_{k}"]) for k in ("MAJOR", "MINOR", "PATCH"))
    except KeyError as e:
        raise SystemExit(f"registry: param {e.args[0]} is missing (the version has its source there)")


def py_version(params):
    return f"# {BANNER}\n__version__ = \"{version(params)}\"\n"


# Deck spellings the registry's description column cannot carry (registry field -> deck name first,
# then older spellings).  StC_Z_PreLdC is the registry's CHARACTER twin of the deck's StC_Z_PreLd;
# PrescribedForcesCoord is OpenFAST 3.5-4.2's name (docs/stc-notes.md).  "(NAME in older decks)" in a
# field's description adds NAME.
PY_DECK_NAMES = {"StC_Z_PreLdC": ("StC_Z_PreLd",),
                 "PrescribedForcesCoordSys": ("PrescribedForcesCoordSys", "PrescribedForcesCoord")}
# Python stems of StC_NodeMotionType's fields (the other Python names are the snake case of the C ones)
PY_MOTION_STEMS = {"TranslationDisp": "disp", "Orientation": "orient", "TranslationVel": "vel",
                   "RotationVel": "omega", "TranslationAcc": "acc", "RotationAcc": "alpha"}


def _snake(name):
    """ForcePLocal -> force_p_local, CmdStiff -> cmd_stiff."""
    out = ""
    for i, ch in enumerate(name):
        if ch.isupper() and i and (not name[i - 1].isupper() or (i + 1 < len(name) and name[i + 1].islower())):
            out += "_"
        out += ch.lower()
    return out


def _deck_names(types):
    names = {}
    for f in types["InputFile"]:
        spell = list(PY_DECK_NAMES.get(f.name, (f.name,)))
        spell += [m for m in re.findall(r"\((\w+) in older decks\)", f.desc) if m not in spell]
        names[f.name] = tuple(spell)
    return names


def py_tables(params, types, order):
    out = [f"# {BANNER}", '"""Field tables of the registry, for deck I/O and numpy views of the C structs."""', "",
           "PARAMS = {"]
    out += [f"    {k!r}: {v!r}," for k, v in params.items()]
    out += ["}", "", "# type name -> list of (field, type, dims, ctrl, description, units); dims [] is a scalar,",
            "# ':' a caller-owned array passed by pointer", "TYPES = {"]
    for tname in order:
        out.append(f"    {tname!r}: [")
        for f in types[tname]:
            out.append(f"        ({f.name!r}, {f.ftype!r}, {f.dims!r}, {f.ctrl!r}, {f.desc!r}, {f.units!r}),")
        out.append("    ],")
    out += ["}", ""]
    names = _deck_names(types)
    out += ["# InputFile field -> its name in a deck, then the older spellings OpenFAST also reads",
            "DECK_NAMES = {"]
    out += [f"    {k!r}: {v!r}," for k, v in names.items()]
    out += ["}", "",
            "# every accepted spelling, lower case (OpenFAST compares names case-insensitively) -> InputFile field",
            "ALIASES = {"]
    seen = {}
    for field, spell in names.items():
        for s in (field,) + spell:
            seen.setdefault(s.lower(), field)
    out += [f"    {k!r}: {v!r}," for k, v in seen.items()]
    out += ["}", "", "# InputFile fields with a default (the registry's init column): what a parameter dict may omit",
            "DEFAULTS = {"]
    for f in types["InputFile"]:
        if f.init != "-":
            value = f.init if f.char_len else int(f.init) if f.ftype in ("IntKi", "LOGICAL") else float(f.init)
            out.append(f"    {f.name!r}: {value!r},")
    out += ["}", "", "# Python name -> (node or None, field, shape per mesh point, units, description) of StC_InputType",
            "INPUT_FIELDS = {"]
    for f in types["InputType"]:
        if f.ftype == "NodeMotionType":
            for g in types["NodeMotionType"]:
                py = f"{PY_MOTION_STEMS[g.name]}_{f.name.lower()}"
                out.append(f"    {py!r}: ({f.name!r}, {g.name!r}, {tuple(g.dims)!r}, {g.units!r}, "
                           f"{(f.name + ': ' + g.desc)!r}),")
        else:
            out.append(f"    {_snake(f.name)!r}: (None, {f.name!r}, {tuple(f.dims)!r}, {f.units!r}, {f.desc!r}),")
    out += ["}", "", "# Python name -> field of StC_OutputType", "OUTPUT_FIELDS = {"]
    out += [f"    {_snake(f.name)!r}: {f.name!r}," for f in types["OutputType"]]
    out += ["}", ""]
    return "\n".join(out) + "\n"

