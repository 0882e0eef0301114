"""Independent reference model of the TMDI: the two-terminal mechanical network of Eq. 25.

The paper (Section 3) checks its OpenFAST implementation against an independent MATLAB model:
a mass m tied to terminal 1 (node P) by a spring k and a dashpot c, and to terminal 2 (node T)
by an inerter b, both terminals moving as prescribed,

    m u_m'' + c (u_m' - u_1') + k (u_m - u_1) - b (u_2'' - u_m'') = 0,          # Eq. 25

written here in absolute coordinates along the damper axis, with the weight of the mass added
for a vertical damper (g is the gravity component along the axis) and an optional constant
force f_ext on the mass (e.g. a pre-load), and integrated by the classical fixed-step RK4:

    u_m'' = (b u_2'' + m g + f_ext - c (u_m' - u_1') - k (u_m - u_1)) / (m + b).

This module is written from that equation alone (numpy only) and shares no code with the C
core; ``tmdi_reference.m`` next to it is the same model for MATLAB and GNU Octave, with the
same arithmetic in the same order.  The inerter force reported is the force the inerter exerts
on terminal T, F_T = b (u_m'' - u_2'') (Eq. 24: F_T = b (x_rel'' + x_P'' - x_T'')).

RK4 needs the terminals at t, t + dt/2 and t + dt of every step: ``simulate_network`` calls the
terminal functions at those times; ``simulate_network_sampled`` takes them as arrays sampled at
half steps (length 2 n - 1 for n grid times), e.g. from a motion file.
"""
import numpy as np

from ..errors import StcError
from .._checks import real

UNIFORM_TOL = 1e-9   # max |dt_i - dt| / dt accepted for a "uniform" time grid (chosen: round-off of t)


def _grid(t):
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or len(t) < 2:
        raise StcError("reference: t must be a 1-D time grid with at least two times (s)")
    if not np.all(np.isfinite(t)):
        raise StcError("reference: t contains non-finite times")
    h = np.diff(t)
    if (h <= 0).any():
        raise StcError("reference: t must be strictly increasing")
    dt = (t[-1] - t[0]) / (len(t) - 1)
    if np.max(np.abs(h - dt)) > UNIFORM_TOL * dt:
        raise StcError(f"reference: t must be uniform (fixed-step RK4); steps range over "
                       f"[{h.min():.6g}, {h.max():.6g}] s")
    return t


def half_step_times(t):
    """The RK4 stage times of grid ``t``: t0, t0 + dt/2, t1, t1 + dt/2, ..., t_{n-1} (2n - 1 values)."""
    t = _grid(t)
    th = np.empty(2 * len(t) - 1)
    th[0::2] = t
    th[1::2] = t[:-1] + 0.5 * np.diff(t)
    return th


def _param(name, value, minimum=0.0):
    return real(name, value, lo=minimum, where="reference: ")


def _samples(name, value, n_half):
    """A half-step sample array: a scalar is broadcast; an array must have 2n - 1 finite values."""
    a = np.asarray(value, dtype=float)
    if a.ndim == 0:
        return np.full(n_half, float(a))
    a = a.reshape(-1) if a.ndim == 2 and 1 in a.shape else a
    if a.shape != (n_half,):
        raise StcError(f"reference: {name} must hold {n_half} half-step samples (2*len(t)-1), "
                       f"got shape {np.shape(value)}")
    if not np.all(np.isfinite(a)):
        raise StcError(f"reference: {name} contains non-finite values")
    return a


def simulate_network_sampled(t, *, m, b, k, c, u1, v1, a2, g=0.0, f_ext=0.0, um0=None, vm0=None):
    """Integrate Eq. 25 by fixed-step RK4 from terminal samples at half steps.

    Parameters
    ----------
    t : array (n,)
        Uniform time grid (s).
    m, b, k, c : float
        Mass (kg), inertance (kg), stiffness (N/m), damping (N s/m); m + b > 0.
    u1, v1 : array (2n - 1,)
        Displacement (m) and velocity (m/s) of terminal 1 (P) along the damper axis at the RK4
        stage times ``half_step_times(t)``: t0, t0 + dt/2, t1, ...
    a2 : array (2n - 1,)
        Acceleration (m/s^2) of terminal 2 (T) along the axis at the same times.
    g : float or array (2n - 1,)
        Gravity component along the axis (m/s^2): -9.80665 for a vertical damper with the axis
        up, 0 for a horizontal one.
    f_ext : float or array (2n - 1,)
        Other force on the mass along the axis (N), e.g. a pre-load (default 0).
    um0, vm0 : float, optional
        Initial absolute displacement (m) and velocity (m/s) of the mass; default at rest relative
        to terminal 1: u_m(0) = u1(0), v_m(0) = v1(0).

    Returns
    -------
    dict of arrays (n,): ``t``; ``u_m``, ``v_m``, ``a_m`` absolute displacement, velocity and
    acceleration of the mass; ``stroke`` = u_m - u_1 (the state x of the StC); ``rel_vel`` =
    v_m - v_1; ``inerter_force`` = b (a_m - a_2), the inerter's force on T (N, Eq. 24);
    ``u_1``, ``v_1``, ``a_2`` the terminal samples on the grid.
    """
    t = _grid(t)
    n = len(t)
    nh = 2 * n - 1
    m = _param("m", m)
    b = _param("b", b)
    k = _param("k", k)
    c = _param("c", c)
    if m + b <= 0.0:
        raise StcError(f"reference: m + b must be > 0, got m={m:g}, b={b:g}")
    u1 = _samples("u1", u1, nh)
    v1 = _samples("v1", v1, nh)
    a2 = _samples("a2", a2, nh)
    g = _samples("g", g, nh)
    f_ext = _samples("f_ext", f_ext, nh)
    x = float(u1[0]) if um0 is None else _param("um0", um0, -np.inf)
    v = float(v1[0]) if vm0 is None else _param("vm0", vm0, -np.inf)

    mb = m + b
    # the prescribed part of the acceleration at every stage time, (b u2'' + m g + f) / (m + b)
    drive = ((b * a2 + m * g + f_ext) / mb).tolist()
    cm = c / mb
    km = k / mb
    um, vm = _rk4(t.tolist(), u1.tolist(), v1.tolist(), drive, cm, km, x, v)
    u1g, v1g, a2g = u1[0::2], v1[0::2], a2[0::2]
    am = np.asarray(drive[0::2]) - cm * (vm - v1g) - km * (um - u1g)   # Eq. 25 at the grid times
    return {
        "t": t, "u_m": um, "v_m": vm, "a_m": am,
        "stroke": um - u1g, "rel_vel": vm - v1g,
        "inerter_force": b * (am - a2g),                                   # Eq. 24
        "u_1": u1g.copy(), "v_1": v1g.copy(), "a_2": a2g.copy(),
    }


def _rk4(T, U, V, drive, cm, km, x, v):
    """(u_m, v_m) arrays on the grid T of the classical RK4 of Eq. 25 from (x, v), with terminal 1's
    samples U, V and the prescribed acceleration ``drive`` at the half-step stage times."""
    n = len(T)
    xs = [0.0] * n
    vs = [0.0] * n
    xs[0] = x
    vs[0] = v
    # Classical RK4 on y = (u_m, v_m), y' = (v_m, drive - cm (v_m - v1) - km (u_m - u1)); plain
    # Python floats: the same operations in the same order as tmdi_reference.m.
    for i in range(n - 1):
        h = T[i + 1] - T[i]
        j = 2 * i
        k1x = v
        k1v = drive[j] - cm * (v - V[j]) - km * (x - U[j])
        xa = x + 0.5 * h * k1x
        va = v + 0.5 * h * k1v
        k2x = va
        k2v = drive[j + 1] - cm * (va - V[j + 1]) - km * (xa - U[j + 1])
        xa = x + 0.5 * h * k2x
        va = v + 0.5 * h * k2v
        k3x = va
        k3v = drive[j + 1] - cm * (va - V[j + 1]) - km * (xa - U[j + 1])
        xa = x + h * k3x
        va = v + h * k3v
        k4x = va
        k4v = drive[j + 2] - cm * (va - V[j + 2]) - km * (xa - U[j + 2])
        x = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x)
        v = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
        xs[i + 1] = x
        vs[i + 1] = v
    return np.array(xs), np.array(vs)


def _terminal(name, fun, times):
    try:
        out = fun(times)
        u, v, a = (np.asarray(x, dtype=float).reshape(-1) for x in out)
    except StcError:
        raise
    except Exception as exc:  # a user callable that fails: say which terminal
        raise StcError(f"reference: {name}(times) must return (u, v, a) arrays: {exc}") from exc
    for label, x in (("u", u), ("v", v), ("a", a)):
        if x.shape != times.shape:
            raise StcError(f"reference: {name}(times) returned {label} of shape {x.shape}, "
                           f"expected {times.shape}")
    return u, v, a


def simulate_network(t, *, m, b, k, c, terminal1, terminal2, g=0.0, f_ext=0.0, um0=None, vm0=None):
    """Integrate Eq. 25 by fixed-step RK4 with terminal motions given as functions of time.

    Parameters
    ----------
    t, m, b, k, c
        Time grid and device, as in `simulate_network_sampled`.
    terminal1, terminal2 : callable
        ``terminal(times) -> (u, v, a)``: displacement (m), velocity (m/s) and acceleration
        (m/s^2) of terminal 1 (P) / terminal 2 (T) along the damper axis.  They are evaluated
        once, vectorised, at every RK4 stage time t, t + dt/2, t + dt.
    g : float or callable
        Gravity component along the axis (m/s^2), or ``g(times) -> array`` when it varies.
    f_ext : float or callable
        Other force on the mass along the axis (N), default 0.
    um0, vm0 : float, optional
        Initial absolute displacement and velocity of the mass (default u1(0), v1(0)).

    Returns the dict of ``simulate_network_sampled``.
    """
    th = half_step_times(t)
    u1, v1, _ = _terminal("terminal1", terminal1, th)
    _, _, a2 = _terminal("terminal2", terminal2, th)
    gs = np.asarray(g(th), dtype=float) if callable(g) else g
    fs = np.asarray(f_ext(th), dtype=float) if callable(f_ext) else f_ext
    return simulate_network_sampled(t, m=m, b=b, k=k, c=c, u1=u1, v1=v1, a2=a2, g=gs, f_ext=fs,
                                    um0=um0, vm0=vm0)


def steady_state_harmonic(t, *, m, b, k, c, omega, U1, U2, g=0.0):
    """Closed-form steady state of Eq. 25 for harmonic terminals u_j = Re(U_j e^{i omega t}).

    U1, U2 are complex amplitudes (m) of terminals 1 and 2; with u_m = Re(X e^{i omega t}) + m g / k,
    (k - (m + b) omega^2 + i omega c) X = (k + i omega c) U1 - b omega^2 U2.
    Returns dict with ``u_m``, ``v_m``, ``a_m``, ``inerter_force`` at times t (for tests and checks).
    """
    t = np.asarray(t, dtype=float)
    x = ((k + 1j * omega * c) * U1 - b * omega ** 2 * U2) / (k - (m + b) * omega ** 2 + 1j * omega * c)
    e = np.exp(1j * omega * t)
    um = (x * e).real + (m * g / k if k > 0 else 0.0)
    vm = (1j * omega * x * e).real
    am = (-omega ** 2 * x * e).real
    a2 = (-omega ** 2 * U2 * e).real
    return {"u_m": um, "v_m": vm, "a_m": am, "inerter_force": b * (am - a2), "X": x}


# -- files shared with tmdi_reference.m --------------------------------------------------------
CSV_PARAMS = ("m", "b", "k", "c", "um0", "vm0")
CSV_SAMPLES = ("t", "u1", "v1", "a2", "g", "f_ext")
CSV_RESULTS = ("t", "u_m", "v_m", "a_m", "stroke", "inerter_force")


def write_reference_input(path, t, *, m, b, k, c, u1, v1, a2, g=0.0, f_ext=0.0, um0=None, vm0=None):
    """Write the input file of ``tmdi_reference.m`` (CSV, values round-trip exactly).

    Layout: line 1 the parameter names ``m,b,k,c,um0,vm0``, line 2 their values; line 3 the
    sample names ``t,u1,v1,a2,g,f_ext``; then one row per half-step time (2n - 1 rows).
    """
    th = half_step_times(t)
    nh = len(th)
    cols = [th] + [_samples(nm, val, nh) for nm, val in
                   (("u1", u1), ("v1", v1), ("a2", a2), ("g", g), ("f_ext", f_ext))]
    um0 = cols[1][0] if um0 is None else float(um0)
    vm0 = cols[2][0] if vm0 is None else float(vm0)
    fmt = lambda x: repr(float(x))  # noqa: E731  (shortest string that round-trips)
    with open(path, "w", encoding="ascii", newline="\n") as f:
        f.write(",".join(CSV_PARAMS) + "\n")
        f.write(",".join(fmt(x) for x in (m, b, k, c, um0, vm0)) + "\n")
        f.write(",".join(CSV_SAMPLES) + "\n")
        for row in np.column_stack(cols).tolist():
            f.write(",".join(map(fmt, row)) + "\n")


def read_reference_output(path):
    """Read the result file written by ``tmdi_reference.m`` into a dict of arrays."""
    with open(path, "r", encoding="ascii") as f:
        names = f.readline().strip().split(",")
        data = np.loadtxt(f, delimiter=",", ndmin=2)
    if tuple(names) != CSV_RESULTS:
        raise StcError(f"{path}: expected columns {','.join(CSV_RESULTS)}, got {','.join(names)}")
    return {nm: data[:, i] for i, nm in enumerate(names)}
