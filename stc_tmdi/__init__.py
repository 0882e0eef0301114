"""stc_tmdi: OpenFAST-compatible Structural Control (StC) with the tuned mass damper inerter (TMDI)."""
from .errors import DeckError, StcError, StcWarning
from .inputs import FIELDS as INPUT_FIELDS, Inputs

__version__ = "0.1.0"
from .core import validate_fields
from .model import Model, Outputs, SimResult
