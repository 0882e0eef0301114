"""The one place that finds the files the package reads or ships: case decks, the .m reference,
data, and the C headers, shared library and Fortran sources for C and Fortran callers.

Each lookup tries the installed layout first (what a wheel ships inside ``stc_tmdi/``), then the
source checkout the package is imported from.  In a wheel, pyproject.toml's ``package-dir``
maps ``inputs/`` to ``stc_tmdi/data/inputs``, ``csrc/include`` to ``stc_tmdi/include`` and
``csrc/fortran`` to ``stc_tmdi/fortran``, so git holds one copy; setup.py builds
``stc_tmdi/lib/libstc_tmdi.so`` and ``stc_tmdi/lib/pkgconfig/stc_tmdi.pc``.

Contract of ``data_file(name)``: ``name`` is a file name relative to a data folder (e.g.
``"TMDI-Twr-FA-SS.dat"`` or ``"iea15mw.json"``).  The folders are searched in this order:

1. ``stc_tmdi/data/`` (package data kept in git: the IEA 15 MW data);
2. ``stc_tmdi/data/inputs/`` (a wheel's copy of ``inputs/``);
3. ``inputs/`` of the source checkout (the paper's decks and motion files, kept there for the C
   and Fortran tests and the README's commands);
4. ``stc_tmdi/analysis/`` for ``tmdi_reference.m`` (the MATLAB/Octave twin of the reference
   model sits next to its Python original).

It returns the absolute path of the first match and raises StcError (field ``name``) naming
every folder it looked in when there is none.  The ``get_*`` functions and ``data_dir`` raise
StcError naming what to build when neither layout has the file.
"""
import os
import re

from .errors import StcError

_HERE = os.path.dirname(os.path.abspath(__file__))
_ROOT = os.path.dirname(_HERE)          # the checkout root, when imported from one
FOLDERS = (os.path.join(_HERE, "data"), os.path.join(_HERE, "data", "inputs"),
           os.path.join(_ROOT, "inputs"), os.path.join(_HERE, "analysis"))
LIB_NAME = "libstc_tmdi.so"
_BUILD_HINT = "build it: `pip install .`, or in a checkout `python3 setup.py build_ext --inplace`"


def data_file(name):
    """Absolute path of the packaged data file ``name`` (see the module docstring)."""
    for folder in FOLDERS:
        path = os.path.join(folder, name)
        if os.path.isfile(path):
            return path
    raise StcError(f"the data file {name} is not in {', '.join(FOLDERS)}", field=name)


def _first(paths, what, hint):
    for path in paths:
        if os.path.exists(path):
            return path
    raise StcError(f"{what} is not in {', '.join(paths)}; {hint}")


def data_dir():
    """Folder of the example decks and motion files (the paper's cases of ``inputs/``)."""
    return _first([os.path.join(_HERE, "data", "inputs"), os.path.join(_ROOT, "inputs")],
                  "the example folder", "reinstall stc_tmdi from a wheel or an sdist")


def get_include():
    """Folder of the C headers (``stc_tmdi.h`` and the generated ``stc_types.h``): ``-I`` it."""
    return _first([os.path.join(_HERE, "include"), os.path.join(_ROOT, "csrc", "include")],
                  "stc_tmdi.h's folder", "reinstall stc_tmdi from a wheel or an sdist")


def get_library():
    """Path of the shared library ``libstc_tmdi.so`` (exports only the ``StC_*`` API)."""
    return _first([os.path.join(_HERE, "lib", LIB_NAME), os.path.join(_ROOT, "build", "c", LIB_NAME)],
                  LIB_NAME, _BUILD_HINT + " (or `make lib`)")


def get_pkgconfig_dir():
    """Folder of ``stc_tmdi.pc``: ``PKG_CONFIG_PATH=<it> pkg-config --cflags --libs stc_tmdi``."""
    return _first([os.path.join(_HERE, "lib", "pkgconfig")], "stc_tmdi.pc", _BUILD_HINT)


def get_fortran_sources():
    """Paths of the Fortran shim's sources (``bind(C)`` types, interfaces), in compile order:
    a file defining a module comes before the files that ``use`` it."""
    folder = _first([os.path.join(_HERE, "fortran"), os.path.join(_ROOT, "csrc", "fortran")],
                    "the Fortran shim's folder", "reinstall stc_tmdi from a wheel or an sdist")
    defines, uses = {}, {}
    for name in sorted(os.listdir(folder)):
        if name.endswith(".f90"):
            with open(os.path.join(folder, name)) as fh:
                text = fh.read().lower()
            defines[name] = set(re.findall(r"^\s*module\s+(?!procedure\b)(\w+)", text, re.M))
            uses[name] = set(re.findall(r"^\s*use\s*(?:,\s*\w+\s*::)?\s*(\w+)", text, re.M))
    order = []
    while len(order) < len(defines):
        ready = [n for n in defines if n not in order
                 and not any(uses[n] & defines[m] for m in defines if m not in order and m != n)]
        if not ready:
            raise StcError(f"the Fortran sources of {folder} use each other's modules in a cycle")
        order += ready
    return [os.path.join(folder, n) for n in order]
