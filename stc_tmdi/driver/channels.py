"""Output channels of a run: ServoDyn's StC channel names and units, plus the TMDI's own.

Per instance (prefix NStC nacelle, TStC tower, BStC blade, SStC platform; instance 1..4; blades
add the blade, i.e. the mesh point: ``BStC1_B2_XQ``), in ServoDyn's order:

====================================  =======  =================================================
channel                               units    meaning
====================================  =======  =================================================
``Time``                              s        first column
``{p}_XQ  _XQD  _YQ  _YQD  _ZQ  _ZQD``  m, m/s   mass displacement and velocity relative to P, local
``{p}_Fxi  _Fyi  _Fzi``               kN       load at P, global frame (ServoDyn scales N by 1e-3)
``{p}_Mxi  _Myi  _Mzi``               kN-m     moment at P, global frame
``{p}_Fxl .. _Mzl``                   kN, kN-m the same in the local frame
====================================  =======  =================================================

With a TMDI (``tmdi=True``), after those, in the same style:

====================================  =======  =================================================
``{p}_FxiT  _FyiT  _FziT``            kN       force at the inerter terminal T, global (Eq. 24)
``{p}_FxlT  _FylT  _FzlT``            kN       the same in the local frame
``{p}_XFIn  _YFIn  _ZFIn``            kN       inerter force per local axis
``{p}_XAIn  _YAIn  _ZAIn``         m/s^2    inerter terminal relative acceleration, local axis
====================================  =======  =================================================

The moment at T is zero by Eq. 24 (force only), so it has no channel.
"""
import numpy as np

from ..errors import StcError

PREFIX = {"nacelle": "NStC", "tower": "TStC", "blade": "BStC", "platform": "SStC"}
_STATE = [("XQ", "m", 0), ("XQD", "m/s", 1), ("YQ", "m", 2), ("YQD", "m/s", 3), ("ZQ", "m", 4), ("ZQD", "m/s", 5)]
# (suffixes, units, result attribute, factor to the channel's units)
_LOADS = [
    (("Fxi", "Fyi", "Fzi"), "kN", "force_p", 1e-3),
    (("Mxi", "Myi", "Mzi"), "kN-m", "moment_p", 1e-3),
    (("Fxl", "Fyl", "Fzl"), "kN", "force_p_local", 1e-3),
    (("Mxl", "Myl", "Mzl"), "kN-m", "moment_p_local", 1e-3),
]
_TMDI = [
    (("FxiT", "FyiT", "FziT"), "kN", "force_t", 1e-3),
    (("FxlT", "FylT", "FzlT"), "kN", "force_t_local", 1e-3),
    (("XFIn", "YFIn", "ZFIn"), "kN", "inerter_force", 1e-3),
    (("XAIn", "YAIn", "ZAIn"), "m/s^2", "inerter_rel_acc", 1.0),
]
MAX_INSTANCES = 4


def _prefixes(component, instance, n_points):
    if component not in PREFIX:
        raise StcError(f"channels: component must be one of {', '.join(PREFIX)}, got {component!r}")
    if isinstance(instance, bool) or not isinstance(instance, (int, np.integer)) \
            or not 1 <= instance <= MAX_INSTANCES:
        raise StcError(f"channels: instance must be an integer 1..{MAX_INSTANCES} (ServoDyn allows "
                       f"{MAX_INSTANCES} per location), got {instance!r}")
    n_points = int(n_points)
    if n_points < 1:
        raise StcError(f"channels: n_points must be >= 1, got {n_points}")
    base = f"{PREFIX[component]}{int(instance)}"
    if component == "blade":
        return [f"{base}_B{b}" for b in range(1, n_points + 1)]
    if n_points != 1:
        raise StcError(f"channels: a {component} StC has one mesh point, got n_points={n_points} "
                       "(only blade StCs have one point per blade)")
    return [base]


def channel_table(component, instance, n_points, tmdi):
    """Channel names and units, ``[("Time", "s"), ("TStC1_XQ", "m"), ...]``, in output order.

    component: "nacelle", "tower", "blade" or "platform"; instance: 1..4; n_points: mesh points
    (blades: one per blade, otherwise 1); tmdi: add the TMDI channels (loads at T, inerter).
    """
    table = [("Time", "s")]
    for p in _prefixes(component, instance, n_points):
        table += [(f"{p}_{s}", u) for s, u, _ in _STATE]
        groups = _LOADS + (_TMDI if tmdi else [])
        for suffixes, units, _attr, _f in groups:
            table += [(f"{p}_{s}", units) for s in suffixes]
    return table


def channel_data(result, component, instance, tmdi):
    """``(names, units, data)`` of a simulation result, ``data`` (nk, nchan) with Time first.

    ``result`` has ``t`` (nk,), ``x`` (nk, n, 6) states (x, xd, y, yd, z, zd; local, m and m/s)
    and the loads ``force_p, moment_p`` (global, N and N-m), ``force_p_local, moment_p_local``,
    ``force_t, force_t_local``, ``inerter_force`` (N) and ``inerter_rel_acc`` (m/s^2), each
    (nk, n, 3).  Loads are converted to kN and kN-m like ServoDyn's.
    """
    t = np.asarray(result.t, dtype=float).reshape(-1)
    x = np.asarray(result.x, dtype=float)
    if x.ndim != 3 or x.shape[0] != len(t) or x.shape[2] != 6:
        raise StcError(f"channel_data: result.x has shape {x.shape}, expected (nk={len(t)}, n_points, 6)")
    n = x.shape[1]
    table = channel_table(component, instance, n, tmdi)
    groups = _LOADS + (_TMDI if tmdi else [])
    arrays = {}
    for _s, _u, attr, _f in groups:
        a = getattr(result, attr, None)
        if a is None:
            raise StcError(f"channel_data: the result has no {attr!r}")
        a = np.asarray(a, dtype=float)
        if a.shape != (len(t), n, 3):
            raise StcError(f"channel_data: result.{attr} has shape {a.shape}, expected {(len(t), n, 3)}")
        arrays[attr] = a
    data = np.empty((len(t), len(table)))
    data[:, 0] = t
    c = 1
    for k in range(n):
        data[:, c:c + 6] = x[:, k, :]      # XQ XQD YQ YQD ZQ ZQD = state order
        c += 6
        for _s, _u, attr, factor in groups:
            data[:, c:c + 3] = arrays[attr][:, k, :] * factor
            c += 3
    names = [name for name, _ in table]
    units = [u for _, u in table]
    return names, units, data
