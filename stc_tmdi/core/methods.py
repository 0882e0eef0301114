"""The integration methods of the C core by name, for every entry point that takes ``method``."""
from .._core import lib
from ..errors import StcError, shown

METHODS = {"rk4": lib.STC_METHOD_RK4, "abm4": lib.STC_METHOD_ABM4}


def method_code(method):
    """The core's code of ``method`` ("rk4" or "abm4", any case); StcError for anything else."""
    try:
        return METHODS[method.lower()]
    except (KeyError, AttributeError):
        raise StcError(f"method {shown(method)}; expected 'rk4' or 'abm4'", field="method") from None
