"""A tuned device written into an StC deck: StC_DOF_MODE 1 (independent DOFs), the tuned mass,
stiffness, damping and inertance on the chosen axes, the inerter terminal T at the span below P.

The deck fields are the TMDI extension of docs/DESIGN.md (StC_X_b..., StC_T_X/Y/Z); the tuning's m, b,
k, c come from Eq. 28 (stc_tmdi.analysis.tuning.dimensional).
"""
from ..errors import StcError
from ..io.deck import new_deck

_AXES = ("X", "Y", "Z")


def _axes(axes):
    """The axes as upper-case letters, each once: 'x,y' or ('x', 'y') -> ['X', 'Y']."""
    items = axes.split(",") if isinstance(axes, str) else list(axes)
    out = [str(a).strip().upper() for a in items if str(a).strip()]
    if not out or any(a not in _AXES for a in out) or len(set(out)) != len(out):
        raise StcError(f"axes: expected a list of x, y, z, got {axes!r}", field="axes")
    return out


def deck_values(result, *, axes=("x", "y"), span=None):
    """The deck fields (deck names -> values) of a tuned device.

    Parameters
    ----------
    result : TuningResult
        A tuning with m, b (kg), k (N/m) and c (N s/m): tuned with ``mass`` and ``f1``.
    axes : str or sequence of str
        Axes of the device: any of x, y, z ("x,y" or ("x", "y"); default x and y).  Each gets the
        same m, k, c, b; the other axes are switched off.
    span : float, optional
        Inerter span h (m): T at StC_T_Z = -h, below P.  Default the tuning's ``span`` (top - chi,
        from a mode shape); a TMD (b = 0) needs none.
    """
    if result.k is None:
        raise StcError("the tuning has no k, c, m and b: tune with mass= and f1= (--mass and --f1)",
                       field="mass")
    if result.m <= 0:
        raise StcError(f"mu = {result.mu:g} gives a massless device; the deck needs StC_X_M > 0",
                       field="mu")
    axes = _axes(axes)
    if span is None and result.b > 0:
        if result.span is None or result.chi is None:
            raise StcError("a TMDI deck needs the inerter span: give span= H (m) (--span), or a mode "
                           "shape and chi (--chi)", field="span")
        span = result.span
    if span is not None and span < 0:
        raise StcError(f"span must be >= 0 m, got {span:g}", field="span")
    span = 0.0 if result.b == 0 and span is None else span
    values = dict(StC_DOF_MODE=1, StC_T_X=0.0, StC_T_Y=0.0, StC_T_Z=-span if span else 0.0)
    for a in _AXES:
        on = a in axes
        values[f"StC_{a}_DOF"] = on
        if on:
            values.update({f"StC_{a}_M": result.m, f"StC_{a}_K": result.k, f"StC_{a}_C": result.c,
                           f"StC_{a}_b": result.b})
    return values


def deck_from_tuning(result, *, axes=("x", "y"), span=None, template=None):
    """A Deck holding the tuned device (see `deck_values` for the arguments).

    template: a deck (path or Deck) whose other fields are kept; default the built-in mainline
    deck (stc_tmdi.new_deck).  The deck is inline when the device has inertance, mainline otherwise.
    """
    return new_deck(template=template, **deck_values(result, axes=axes, span=span))
