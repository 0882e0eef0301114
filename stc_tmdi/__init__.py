"""stc_tmdi: OpenFAST-compatible Structural Control (StC) with the tuned mass damper inerter (TMDI).

``import stc_tmdi as st`` gives the model (``st.Model``, ``st.Inputs``), deck I/O
(``st.read_deck``, ``st.write_deck``, ``st.new_deck``, ``st.deck_to_namelist``,
``st.deck_from_namelist``) and the errors; the tools load on first use: ``st.reference``,
``st.kinematics``, ``st.tuning``, ``st.modeshape``, ``st.motion``, ``st.channels``, ``st.outfile``,
``st.run``.
"""
import importlib

from .errors import DeckError, StcError, StcWarning
from .inputs import FIELDS as INPUT_FIELDS, Inputs
from .core import validate_fields
from .model import Model, Outputs, SimResult
from .deck import Deck, new_deck, read_deck, write_deck
from .namelist import deck_from_namelist, deck_to_namelist

from ._version import __version__
__all__ = ["DeckError", "StcError", "StcWarning", "INPUT_FIELDS", "Inputs", "validate_fields", "Model",
           "Outputs", "SimResult", "Deck", "new_deck", "read_deck", "write_deck", "deck_from_namelist",
           "deck_to_namelist", "__version__"]

_LAZY = ("reference", "kinematics", "tuning", "modeshape", "motion", "channels", "outfile", "run",
         "verify")


def __getattr__(name):
    if name in _LAZY:
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'stc_tmdi' has no attribute {name!r}")
