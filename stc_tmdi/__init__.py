"""stc_tmdi: OpenFAST-compatible Structural Control (StC) with the tuned mass damper inerter (TMDI).

``import stc_tmdi as st`` gives the model (``st.Model``, ``st.Inputs``, ``st.simulate_many`` for
many devices on one history), deck I/O
(``st.read_deck``, ``st.write_deck``, ``st.new_deck``, ``st.deck_to_namelist``,
``st.deck_from_namelist``) and the errors; the tools load on first use: ``st.reference``,
``st.cases`` (the verification cases, the module stc_tmdi.cases), ``st.tuning``, ``st.modeshape``,
``st.motion``, ``st.channels``, ``st.outfile``, ``st.run``; the coupled structure: ``st.ModalStructure``, ``st.couple``, ``st.sweep`` (and the
layer ``st.structure``).  For C and Fortran callers: ``st.get_include()``, ``st.get_library()``,
``st.get_pkgconfig_dir()``, ``st.get_fortran_sources()``; the example decks: ``st.data_dir()``.
``st.kinematics`` is one namespace of the names of stc_tmdi.cases, the signals they use and the
ElastoDyn shapes (a compatibility name; new code names the module that holds a thing).
"""
import importlib
import types

from .errors import DeckError, StcError, StcWarning
try:
    importlib.import_module("._core", __name__)   # the compiled C core every model uses
except ImportError as exc:   # a checkout without a build, e.g. `python -m pytest` after `pip install .`
    raise ImportError(f"stc_tmdi: the compiled C core stc_tmdi._core does not load ({exc}); build it "
                      "in the source checkout with `pip install -e .` or `make setup`") from exc
from ._paths import data_dir, get_fortran_sources, get_include, get_library, get_pkgconfig_dir
from .core.inputs import FIELDS as INPUT_FIELDS, Inputs
from .core.binding import validate_fields
from .core.model import Model, Outputs, SimResult
from .core.batch import BatchResult, simulate_many
from .io.deck import Deck, new_deck, read_deck, write_deck
from .io.namelist import deck_from_namelist, deck_to_namelist

from ._version import __version__
__all__ = ["DeckError", "StcError", "StcWarning", "INPUT_FIELDS", "Inputs", "validate_fields", "Model",
           "Outputs", "SimResult", "BatchResult", "simulate_many", "Deck", "new_deck", "read_deck", "write_deck", "deck_from_namelist",
           "deck_to_namelist", "data_dir", "get_include", "get_library", "get_pkgconfig_dir",
           "get_fortran_sources", "__version__"]

# Short names of the tools -> the modules that hold them (loaded on first use, so that
# `import stc_tmdi` loads only the model and the deck I/O).  A name with several modules is a namespace of their public names (st.motion:
# the motion files and the generators; st.kinematics: the cases and the signals and ElastoDyn
# shapes they use); a name with one module is that module (st.cases is stc_tmdi.cases).
_LAZY = {
    "reference": (".analysis.reference",), "tuning": (".analysis.tuning",),
    "modeshape": (".analysis.modeshape",), "verify": (".analysis.verify",),
    "channels": (".driver.channels",), "run": (".driver.run",), "outfile": (".io.outfile",),
    "cases": (".cases",),
    "motion": (".io.motion", ".signals.rotations", ".signals.spectra", ".signals.generators",
               ".signals.spec"),
    "kinematics": (".cases", ".signals.harmonic", ".signals.rotations", ".signals.spectra",
                   ".io.elastodyn"),
}


def _namespace(name, paths):
    mods = [importlib.import_module(p, __name__) for p in paths]
    if len(mods) == 1:
        return mods[0]
    ns = types.ModuleType(f"{__name__}.{name}", f"stc_tmdi.{name}: the public names of " + ", ".join(
        m.__name__ for m in mods))
    for m in reversed(mods):      # the first module wins a name both define
        ns.__dict__.update({k: v for k, v in vars(m).items() if not k.startswith("_")})
    return ns


# public functions and classes of the structure layer (loaded on first use: scipy, FE)
_LAZY_NAMES = {"ModalStructure": ".structure.modal", "couple": ".structure.couple",
               "sweep": ".structure.sweep"}


def __getattr__(name):
    if name in _LAZY_NAMES:
        value = getattr(importlib.import_module(_LAZY_NAMES[name], __name__), name)
        globals()[name] = value
        return value
    if name == "structure":
        return importlib.import_module(".structure", __name__)
    if name in _LAZY:
        value = _namespace(name, _LAZY[name])
        globals()[name] = value   # built once
        return value
    raise AttributeError(f"module 'stc_tmdi' has no attribute {name!r}")
