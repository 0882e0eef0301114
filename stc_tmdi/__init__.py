"""stc_tmdi: OpenFAST-compatible Structural Control (StC) with the tuned mass damper inerter (TMDI).

``import stc_tmdi as st`` gives the model (``st.Model``, ``st.Inputs``), deck I/O
(``st.read_deck``, ``st.write_deck``, ``st.new_deck``, ``st.deck_to_namelist``,
``st.deck_from_namelist``) and the errors; the tools load on first use: ``st.reference``,
``st.kinematics``, ``st.tuning``, ``st.modeshape``, ``st.motion``, ``st.channels``, ``st.outfile``,
``st.run``.
"""
import importlib

from .errors import DeckError, StcError, StcWarning
from .core.inputs import FIELDS as INPUT_FIELDS, Inputs
from .core.binding import validate_fields
from .core.model import Model, Outputs, SimResult
from .io.deck import Deck, new_deck, read_deck, write_deck
from .io.namelist import deck_from_namelist, deck_to_namelist

__version__ = "0.1.0"
__all__ = ["DeckError", "StcError", "StcWarning", "INPUT_FIELDS", "Inputs", "validate_fields", "Model",
           "Outputs", "SimResult", "Deck", "new_deck", "read_deck", "write_deck", "deck_from_namelist",
           "deck_to_namelist", "__version__"]

# The tools' names of the flat layout -> their modules (loaded on first use).
_LAZY = {
    "reference": ".analysis.reference", "kinematics": ".cases.kinematics", "tuning": ".analysis.tuning",
    "modeshape": ".analysis.modeshape", "motion": ".io.motion", "channels": ".driver.channels",
    "outfile": ".io.outfile", "run": ".driver.run", "verify": ".analysis.verify",
}


def __getattr__(name):
    if name in _LAZY:
        return importlib.import_module(_LAZY[name], __name__)
    raise AttributeError(f"module 'stc_tmdi' has no attribute {name!r}")
