"""Is a step stable for the integrator on the deck's own modes?  Warnings for ``Model.simulate``
and the driver.

Each enabled axis with a spring is the linear oscillator (m + b) q'' + c q' + k q = 0 (Eqs. 7, 12,
17 without forcing, rotation or stops), with poles lam = omega (-zeta +- i sqrt(1 - zeta^2)),
omega = sqrt(k / (m + b)), zeta = c / (2 sqrt(k (m + b))); semi-active control damps with C_LOW
at the least.  A method is stable at step dt when z = lam dt lies in its stability region.

RK4: |1 + z + z^2/2 + z^3/6 + z^4/24| <= 1; on the imaginary axis up to omega dt = 2 sqrt(2)
= 2.83; the warning comes at 2.5, near the limit (damping moves it little).

ABM4 (stc_integrate.c: AB4 predictor, AM4 corrector, the derivative evaluated again at the
corrected state, PECE).  On y' = lam y, with y_n = r^n:
    predictor  p       = y_n + z/24 (55 y_n - 59 y_n-1 + 37 y_n-2 - 9 y_n-3)
    corrector  y_n+1   = y_n + z/24 (9 p + 19 y_n - 5 y_n-1 + y_n-2)
so r is a root of the characteristic polynomial
    r^4 - (1 + 28 z/24 + 495 z^2/576) r^3 + (5 z/24 + 531 z^2/576) r^2
        - (z/24 + 333 z^2/576) r + 81 z^2/576
and the step is stable when every root has |r| <= 1.  On the imaginary axis (an undamped axis)
the principal root grows, |r| = 1 + 0.159 (omega dt)^6 + ..., at every step size: the region
touches the axis only at 0, and near it its edge is Re z = -0.159 (Im z)^6.  A lightly damped
pole (Re z = -zeta omega dt) is therefore stable only up to omega dt ~ (zeta / 0.159)^(1/5)
(0.38 at zeta = 0.001, 0.76 at 0.01 from the roots; 0.9 to 1.3 for zeta 0.05 to 1, and 1.285 on
the negative real axis).  Along a ray the region can come back (zeta = 0.01: stable again for
omega dt 0.81 to 0.91), so the warning tests the run's own step, and the step it suggests is the
first edge (abm4_limit).  The warning comes when a root exceeds 1 + 1e-12: below that the growth
is rounding (under 1e-6 over a million steps); an undamped axis reaches it at omega dt = 0.0137.
"""
import numpy as np

RK4_LIMIT = 2.5        # omega dt beyond which RK4 is near its stability limit (2.83)
ABM4_GROWTH = 1e-12    # growth per step of ABM4 taken as unstable (module docstring)
AXES = "XYZ"


def axis_modes(model):
    """(axis letters, omega (rad/s), zeta) of the enabled axes with a spring and a mass."""
    me = model.mass + model.inertance
    k = np.where(model.dof, model.stiffness, 0.0)
    c = model.damping
    if int(model.p[0]["StC_CMODE"]) == 1:  # semi-active: switches between C_HIGH and C_LOW
        c = np.minimum(model.p[0]["C_Low"], model.p[0]["C_High"])
    keep = (me > 0) & (k > 0)
    omega = np.sqrt(k[keep] / me[keep])
    zeta = np.abs(c[keep]) / (2.0 * np.sqrt(k[keep] * me[keep]))
    return [a for a, on in zip(AXES, keep) if on], omega, zeta


def abm4_growth(z):
    """Largest |root| of the ABM4 (PECE) characteristic polynomial at z = lam dt (docstring)."""
    z = complex(z)
    coeffs = [1.0, -1.0 - 28 * z / 24 - 495 * z * z / 576, 5 * z / 24 + 531 * z * z / 576,
              -z / 24 - 333 * z * z / 576, 81 * z * z / 576]
    return float(np.max(np.abs(np.roots(coeffs))))


def _unit_pole(zeta):
    """lam / omega: the upper pole, or the faster one of an overdamped axis."""
    if zeta < 1.0:
        return complex(-zeta, np.sqrt(1.0 - zeta * zeta))
    return complex(-zeta - np.sqrt(zeta * zeta - 1.0), 0.0)


def _abm4_unstable(s, direction):
    return abm4_growth(s * direction) > 1.0 + ABM4_GROWTH


def abm4_limit(zeta, upto):
    """The largest omega dt (<= upto) below which ABM4 is stable for damping ratio zeta: a scan
    for the first unstable omega dt, then bisection."""
    direction = _unit_pole(zeta)
    grid = np.linspace(0.0, upto, 201)[1:]
    first = next((s for s in grid if _abm4_unstable(s, direction)), None)
    if first is None:
        return upto
    lo, hi = first - grid[0], first
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if _abm4_unstable(mid, direction) else (mid, hi)
    return lo


def rk4_note(axes, omega, zeta, dt):
    wdt = float(omega.max() * dt) if omega.size else 0.0
    if wdt > RK4_LIMIT:
        return (f"dt = {dt:g} s is large for this deck: omega dt = {wdt:.2f} on its stiffest axis "
                f"(f = {omega.max() / 2 / np.pi:.4g} Hz), beyond {RK4_LIMIT} RK4 is unstable; use "
                f"dt < {RK4_LIMIT / omega.max():.3g} s")
    return ""


def abm4_note(axes, omega, zeta, dt):
    worst = None
    for axis, w, z in zip(axes, omega, zeta):
        growth = abm4_growth(_unit_pole(z) * w * dt)
        if growth > 1.0 + ABM4_GROWTH and (worst is None or growth > worst[0]):
            worst = (growth, axis, w, z)
    if worst is None:
        return ""
    growth, axis, w, z = worst
    limit = abm4_limit(z, w * dt) / w
    return (f"dt = {dt:g} s is past ABM4's stability limit for this deck: on axis {axis} "
            f"(f = {w / 2 / np.pi:.4g} Hz, damping ratio {z:.3g}) the predictor-corrector gains "
            f"{growth - 1:.2e} of amplitude per step, energy the deck does not have; ABM4 is "
            f"stable there for dt < {limit:.3g} s (or use RK4)")


def stability_note(model, dt, method="rk4"):
    """A warning text when ``method`` at step dt (s) is unstable on the deck's modes, else ''."""
    axes, omega, zeta = axis_modes(model)
    note = abm4_note if str(method).lower() == "abm4" else rk4_note
    return note(axes, omega, zeta, float(dt))
