"""The one place that finds the files the package reads: case decks, the .m reference, data.

Contract of ``data_file(name)``: ``name`` is a file name relative to a data folder (e.g.
``"TMDI-Twr-FA-SS.dat"`` or ``"iea15mw.json"``).  The folders are searched in this order:

1. ``stc_tmdi/data/`` inside the installed package (what a wheel ships);
2. ``inputs/`` of the source checkout the package is imported from (the paper's decks and
   motion files, kept there for the C and Fortran tests and the README's commands);
3. ``stc_tmdi/analysis/`` for ``tmdi_reference.m`` (the MATLAB/Octave twin of the reference
   model sits next to its Python original).

It returns the absolute path of the first match and raises StcError (field ``name``) naming
every folder it looked in when there is none.  Packaging puts the decks of ``inputs/`` into
``stc_tmdi/data/`` so that (1) finds them outside a checkout.
"""
import os

from .errors import StcError

_HERE = os.path.dirname(os.path.abspath(__file__))
FOLDERS = (os.path.join(_HERE, "data"), os.path.join(os.path.dirname(_HERE), "inputs"),
           os.path.join(_HERE, "analysis"))


def data_file(name):
    """Absolute path of the packaged data file ``name`` (see the module docstring)."""
    for folder in FOLDERS:
        path = os.path.join(folder, name)
        if os.path.isfile(path):
            return path
    raise StcError(f"the data file {name} is not in {', '.join(FOLDERS)}", field=name)
