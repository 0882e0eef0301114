"""The ``--motion`` generator text: ``harmonic:KEY=VALUE,...`` or ``spectrum:KEY=VALUE,...``.

``generate_motion`` reads the text into the keyword arguments of ``stc_tmdi.signals.generators``
and calls the generator; ``motion_help`` is the text of ``--help``.
"""
from ..errors import StcError
from .generators import HARMONIC_KEYS, SPECTRUM_KEYS, WORD_KEYS, harmonic, spectrum, unknown_key


def motion_help():
    """Text for ``--help``: the motion file columns and the ``--motion`` generators."""
    hk = "\n".join(f"    {k:7s}{v}" for k, v in HARMONIC_KEYS.items())
    sk = "\n".join(f"    {k:7s}{v}" for k, v in SPECTRUM_KEYS.items())
    return f"""\
Motion (global frame, SI).  --motion FILE reads a text table (.out-like: header lines, a names
line starting with Time, a units line in parentheses, rows) or a .csv with the same names.
Columns per mesh point k (1-based) and node N = P (attachment) or T (inerter terminal):
  Time (s); N{{k}}_TDx/y/z (m) displacement from the reference position; N{{k}}_TVx.. (m/s);
  N{{k}}_TAx.. (m/s^2, no gravity); orientation as N{{k}}_RDx/y/z (rad) or the DCM N{{k}}_R11..R33;
  N{{k}}_RVx.. (rad/s); N{{k}}_RAx.. (rad/s^2); optional Cmd{{k}}_Kx.. (N/m), Cmd{{k}}_Cx..,
  Cmd{{k}}_Bx.. (N/(m/s)), Cmd{{k}}_Fx.. (N), Cmd{{k}}_Mx.. (N-m).  deg, deg/s, deg/s^2 accepted.
  R maps global to local (v_L = R v_G); angles: R = Rz(rz) Ry(ry) Rx(rx) (OpenFAST EulerConstruct).
  P needs every group; T needs TD, TV, TA (its orientation and rates default to P's).  Missing
  columns are an error that lists them, unless --fill-zeros.  Time must be uniform and match --dt.
Generators (exact analytic velocity and acceleration; T has P's orientation and rates), sampled
at dt = 5e-4 s unless --dt is given:
  --motion harmonic:f=0.18,ax=1.0[,KEY=VALUE...]
    d_P(t) = a sin(2 pi f t + phase), a = (ax, ay, az); angles r sin(2 pi f t + phase), r = (rx, ry, rz);
    d_T = tr * d_P or (tx, ty, tz) sin(2 pi f t + phase).  Keys:
{hk}
  --motion spectrum:kind=jonswap,hs=1.79,tp=10[,KEY=VALUE...]
    d(t) = sum_i A_i cos(2 pi f_i t + phi_i) along each axis of dir: nf frequencies at the midpoints
    of [fmin, fmax], A_i = sqrt(2 S(f_i) df) with S the JONSWAP spectrum (paper Eqs. B.2-B.4, m^2/Hz)
    or the Kaimal shape (Eq. B.1), scaled to std when given; phases phi_i uniform, seeded.  Keys:
{sk}"""


def _parse_spec(spec, allowed, strings=()):
    kind, _, rest = spec.partition(":")
    values = {}
    for item in filter(None, (s.strip() for s in rest.split(","))):
        key, eq, val = item.partition("=")
        key = key.strip().lower()
        if key not in allowed:
            raise unknown_key(kind.strip().lower(), key, allowed)
        if not eq:
            raise StcError(f"--motion {kind}: key {key!r} has no value (write {key}=VALUE)", field=key)
        if key in values:
            raise StcError(f"--motion {kind}: key {key!r} given twice", field=key)
        val = val.strip()
        if key in strings:
            values[key] = val.lower()
            continue
        values[key] = val   # the generator checks it is a finite number
    return kind.strip().lower(), values


def generate_motion(spec, *, t, n_points=1):
    """Build a motion history from a generator spec (``--motion harmonic:...`` or ``spectrum:...``).

    Parameters
    ----------
    spec : str
        ``harmonic:f=0.18,ax=1.0[,KEY=VALUE...]`` or ``spectrum:kind=jonswap,hs=..,tp=..[,...]``;
        the keys are listed by ``motion_help()``.
    t : array (n,)
        Times (s), strictly increasing.
    n_points : int
        Mesh points; every point gets the motion (harmonic: phase + (k-1)*dphase).

    Returns an ``Inputs(n_points, n_times=len(t))`` with every motion field of P and T set.
    Raises StcError naming the key for a bad spec.
    """
    if not isinstance(spec, str) or ":" not in spec:
        raise StcError(f"--motion {spec!r}: expected a file, harmonic:KEY=VALUE,... or spectrum:KEY=VALUE,...")
    kind = spec.partition(":")[0].strip().lower()
    if kind == "harmonic":
        _, values = _parse_spec(spec, HARMONIC_KEYS)
        return harmonic(t, n_points, **values)
    if kind == "spectrum":
        _, values = _parse_spec(spec, SPECTRUM_KEYS, strings=WORD_KEYS)
        return spectrum(t, n_points, **values)
    raise StcError(f"--motion {spec!r}: unknown generator {kind!r}; generators: harmonic, spectrum")
