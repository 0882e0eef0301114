"""A ``ModalStructure`` from OpenFAST files: the ElastoDyn tower and RNA, and a SubDyn monopile.

The tower's distributed mass and stiffness (ElastoDyn tower file) and, when a SubDyn file is
given, the monopile below it (its circular sections and the transition-piece mass) make one
clamped stick (``beam.Stick``): clamped at the mudline with a monopile, at TowerBsHt without.
The rotor-nacelle assembly is a lumped mass at the tower top whose centre sits above it (a
rigid offset: the nacelle's NacCMzn and the hub's Twr2Shft), as the paper's Section 4.1 model
does.  Heights are OpenFAST's global z (MSL 0 offshore).
"""
import numpy as np

from ..cases.iea15 import DATA as IEA15
from ..constants import G
from ..errors import StcError
from ..io.elastodyn import read_elastodyn, read_elastodyn_tower, read_rna, read_tower_properties, shape_polynomial
from ..io.subdyn import monopile_stick
from . import beam
from .modal import ModalStructure

# the IEA 15 MW blade mass (kg) of the Task 37 blade file (ElastoDyn's blade file is not in the
# ROSCO monopile folder; see stc_tmdi/data/iea15mw.json)
BLADE_MASS = IEA15["blade_mass"]


def _rna(rna, blade_mass, n_blades=3):
    """RNA mass (kg) and the height of its centre above the tower top (m)."""
    parts = [(rna["NacMass"], rna["NacCMzn"]), (rna["YawBrMass"], 0.0),
             (rna["HubMass"] + n_blades * blade_mass, rna["Twr2Shft"])]
    m = sum(p[0] for p in parts)
    return m, sum(p[0] * p[1] for p in parts) / m


def sticks(elastodyn, subdyn=None, *, tower_file=None, blade_mass=BLADE_MASS, max_len=2.0):
    """The FA and SS sticks {"FA": Stick, "SS": Stick} and the heights {"base", "interface", "top"}."""
    main = read_elastodyn(elastodyn)
    rna = read_rna(elastodyn)
    props = read_tower_properties(tower_file or main["TwrFile"])
    base, top = rna["TowerBsHt"], rna["TowerHt"]
    zt = base + props["HtFract"] * (top - base)
    keep = np.concatenate([[True], np.diff(zt) > 1e-2])   # property steps: stations 1 mm apart
    z_tower = beam.refine(zt[keep], max_len)
    mid = 0.5 * (z_tower[:-1] + z_tower[1:])
    m_rna, h_rna = _rna(rna, blade_mass)
    lumped = [(top, m_rna, 0.0, h_rna)]
    heights = {"base": base, "interface": base, "top": top}
    parts = {"FA": (mid, np.interp(mid, zt, props["TwFAStif"]), np.interp(mid, zt, props["TMassDen"])),
             "SS": (mid, np.interp(mid, zt, props["TwSSStif"]), np.interp(mid, zt, props["TMassDen"]))}
    z_all = z_tower
    if subdyn is not None:
        mp = monopile_stick(subdyn)
        if abs(mp["z"][-1] - base) > 1e-3:
            raise StcError(f"the SubDyn interface is at z = {mp['z'][-1]:g} m but TowerBsHt = {base:g} m",
                           field="TowerBsHt")
        zj = mp["z"]
        long = np.concatenate([[True], np.diff(zj) > 1e-2])
        z_pile = beam.refine(zj[long], max_len)
        mid_p = 0.5 * (z_pile[:-1] + z_pile[1:])
        el = np.clip(np.searchsorted(zj, mid_p) - 1, 0, len(mp["EI"]) - 1)
        for key, (m_t, ei_t, mu_t) in parts.items():
            parts[key] = (np.concatenate([mid_p, m_t]), np.concatenate([mp["EI"][el], ei_t]),
                          np.concatenate([mp["mass"][el], mu_t]))
        z_all = np.concatenate([z_pile, z_tower[1:]])
        lumped += [(z, m, jyy, 0.0) for z, (m, jxx, jyy) in mp["lumped"].items()]
        heights["base"] = zj[0]
    return {k: beam.Stick(z_all, ei, mu, lumped) for k, (_, ei, mu) in parts.items()}, heights


def from_openfast(elastodyn, subdyn=None, *, tower_file=None, points=None, n_modes=2, zeta=None,
                  blade_mass=BLADE_MASS, max_len=2.0, gravity=G):
    """The first ``n_modes`` fore-aft (global x) and side-side (global y) modes of the tower.

    elastodyn: ElastoDyn main file (its TwrFile is read unless ``tower_file`` is given);
    subdyn: a monopile's SubDyn file, or None for the tower alone clamped at TowerBsHt;
    points: {name: height (m, global z)}; "top" (TowerHt) is always there;
    zeta: damping ratios per mode, default the tower file's TwrFADmp/TwrSSDmp;
    blade_mass: mass of one blade (kg), part of the RNA; max_len: element length (m).
    Labels FA1, FA2, .., SS1, ..; shapes are 1 at the top; ``profile`` holds the shapes along the
    stick.  ``heights`` has base (the clamp), interface and top.
    """
    st, heights = sticks(elastodyn, subdyn, tower_file=tower_file, blade_mass=blade_mass, max_len=max_len)
    damp = read_tower_properties(tower_file or read_elastodyn(elastodyn)["TwrFile"])["damping"]
    freq, mass, direction, labels, disp, slope = [], [], [], [], [], []
    for key, axis in (("FA", "x"), ("SS", "y")):
        md = beam.modes(st[key], n_modes, gravity)
        freq += list(md.freq)
        mass += list(md.mass)
        disp.append(md.disp)
        slope.append(md.slope)
        direction += [axis] * n_modes
        labels += [f"{key}{j + 1}" for j in range(n_modes)]
    z = st["FA"].z
    disp, slope = np.vstack(disp), np.vstack(slope)
    pts = {"top": heights["top"], **(points or {})}
    shapes = {name: np.array([np.interp(h, z, d) for d in disp]) for name, h in pts.items()}
    for name, h in pts.items():
        if not z[0] - 1e-9 <= h <= z[-1] + 1e-9:
            raise StcError(f"point {name!r} at z = {h:g} m is outside the structure [{z[0]:g}, {z[-1]:g}]",
                           field="points")
    if zeta is None:
        zeta = [damp.get(lab, 0.01) for lab in labels]
    out = ModalStructure(freq, zeta, mass, direction, shapes, heights={**heights, **pts}, labels=labels,
                         profile={"z": z, "disp": disp, "slope": slope})
    out.sticks = st
    return out


def polynomial_frequencies(elastodyn, *, tower_file=None, blade_mass=BLADE_MASS, gravity=G, n=4001):
    """ElastoDyn's own estimate: Rayleigh quotients of its tower mode-shape polynomials (tower
    clamped at TowerBsHt, RNA as a top mass, gravity softening), {"FA1": Hz, ...}."""
    main = read_elastodyn(elastodyn)
    path = tower_file or main["TwrFile"]
    coeffs, props = read_elastodyn_tower(path), read_tower_properties(path)
    length = main["TowerHt"] - main["TowerBsHt"]
    m_rna, _ = _rna(read_rna(elastodyn), blade_mass)
    x = np.linspace(0, 1, n)
    mu = np.interp(x, props["HtFract"], props["TMassDen"])
    above = m_rna + np.concatenate([np.cumsum(((mu[1:] + mu[:-1]) / 2 * np.diff(x) * length)[::-1])[::-1], [0]])
    out = {}
    for mode, a in coeffs.items():
        ei = np.interp(x, props["HtFract"], props["TwFAStif" if mode.startswith("FA") else "TwSSStif"])
        d1 = shape_polynomial(a, x, 1) / length
        d2 = shape_polynomial(a, x, 2) / length ** 2
        k = np.trapezoid(ei * d2 ** 2, x * length) - gravity * np.trapezoid(above * d1 ** 2, x * length)
        m = np.trapezoid(mu * shape_polynomial(a, x) ** 2, x * length) + m_rna
        out[mode] = float(np.sqrt(k / m) / (2 * np.pi))
    return out


def is_subdyn_file(path):
    """True when the file's first line names SubDyn."""
    try:
        with open(path, encoding="utf-8", errors="replace") as fh:
            return "subdyn" in fh.readline().lower()
    except OSError:
        return False


def mode_shape_mass(paths, mode="FA1", *, blade_mass=BLADE_MASS):
    """The generalised mass (kg) of ``mode`` (tower-top normalised) from mode-shape files, and the
    files other than SubDyn's (for ``analysis.modeshape.load``).

    paths: an ElastoDyn main file (its tower file next to it or among the paths) and optionally a
    SubDyn file (the monopile: the mass is then the tower-plus-monopile mode's).  The mass is
    None when no ElastoDyn main file is among them (a table or a tower file alone).
    """
    from ..io.elastodyn import is_main_file, is_tower_file
    paths = [paths] if isinstance(paths, str) else list(paths)
    sub = [p for p in paths if is_subdyn_file(p)]
    rest = [p for p in paths if p not in sub]
    mains = [p for p in rest if is_main_file(p) and not is_tower_file(p)]
    if not mains or len(sub) > 1:
        return None, rest
    towers = [p for p in rest if is_tower_file(p)]
    s = from_openfast(mains[0], sub[0] if sub else None, tower_file=towers[0] if towers else None,
                      blade_mass=blade_mass)
    label = str(mode).upper()
    if label not in s.labels:
        raise StcError(f"mode {mode!r}: the structure has {', '.join(s.labels)}", field="mode")
    return float(s.mass[s.labels.index(label)]), rest


def check_mass(mass, modal, label="FA1", rtol=0.25):
    """The mass to tune with: ``modal`` when ``mass`` is None; else ``mass``, with a warning when it
    is more than rtol away from the modal mass (the paper's 3222 t total mass is 2.7 times the
    first mode's generalised mass: its devices are then detuned)."""
    import warnings
    from ..errors import StcWarning
    if modal is None:
        return mass
    if mass is None:
        return modal
    if abs(mass / modal - 1.0) > rtol:
        warnings.warn(f"--mass {mass:.4g} kg is {mass / modal:.2f} times the generalised mass "
                      f"{modal:.4g} kg of mode {label} from the mode shape: the tuning assumes the "
                      "mass of the tower-top-normalised mode", StcWarning, stacklevel=2)
    return mass
