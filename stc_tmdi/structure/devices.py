"""Tower-top devices of the paper's Table 2 and their decks, and retuning to a modal mass.

Table 2 gives mass and inertance ratios to the turbine's total mass M = 3222 t (Eq. 28) and the
optimal k, c of the two-DOF model; the devices are bi-directional (the same values fore-aft and
side-side, as the first FA and SS modes are practically the same).  The inerter terminal T is at
chi = 0.8 H, H the tower top's height above the sea: 28.9 m below the top, the paper's inerter
span.  The paper's M is the total mass, not the first mode's generalised mass (about 1200 t
here), so its devices act as if heavier and are detuned; ``retune`` keeps each device's m and b
and retunes k and c with the modal mass, frequency and phi(chi) of the structure
(``analysis.tuning``).
"""
from dataclasses import dataclass, replace

import numpy as np

from ..errors import StcError
from ..io.deck import new_deck

PAPER_MASS = 3222.0e3           # M of Eq. 28 (kg), the IEA 15 MW's total mass
CHI_FRACTION = 0.8              # chi = 0.8 H
TABLE2 = {                      # name: (mu, beta, k (N/m), c (N s/m))
    "tmd": (0.01, 0.0, 40.1e3, 3.59e3),
    "tmdi:0.05": (1e-4, 0.05, 201.86e3, 15.09e3),
    "tmdi:0.1": (1e-4, 0.10, 399.04e3, 42.33e3),
    "tmdi:0.2": (1e-4, 0.20, 781.63e3, 117.84e3),
    "tmdi:0.3": (1e-4, 0.30, 1148.44e3, 212.86e3),
    "tmdi:0.4": (1e-4, 0.40, 1499.68e3, 322.58e3),
}
RETUNED = "+modal"              # suffix of a Table 2 device retuned to the modal mass


@dataclass(frozen=True)
class Device:
    """A bi-directional tower-top device: name, mu and beta (ratios to ``mass_ref``), m, b (kg),
    k (N/m), c (N s/m), chi: height of T above the sea as a fraction of the top's (None: a TMD)."""
    name: str
    mu: float
    beta: float
    m: float
    b: float
    k: float
    c: float
    chi: float = None
    mass_ref: float = PAPER_MASS


def table2(name):
    """A device of Table 2 by name ("tmd", "tmdi:0.05" .. "tmdi:0.4")."""
    if name not in TABLE2:
        raise StcError(f"device {name!r}; Table 2 has {', '.join(TABLE2)}", field="devices")
    mu, beta, k, c = TABLE2[name]
    return Device(name, mu, beta, mu * PAPER_MASS, beta * PAPER_MASS, k, c,
                  CHI_FRACTION if beta > 0 else None)


def from_ratios(*, mu, beta=0.0, chi=CHI_FRACTION, nu, xi, mass, f1, name=None):
    """A device from the ratios of Eq. 28 to a structure's ``mass`` (kg) and ``f1`` (Hz)."""
    from ..analysis.tuning import dimensional
    d = dimensional(nu, xi, mu=mu, beta=beta, mass=mass, f1=f1)
    label = name or f"mu={mu:g},beta={beta:g},chi={chi:g},nu={nu:g},xi={xi:g}"
    return Device(label, mu, beta, d["m"], d["b"], d["k"], d["c"], chi if beta > 0 else None, mass)


def terminal_height(structure, chi):
    """Height (m, global z) of T at the fraction chi of the top's height above z = 0 (the sea level
    offshore, the ground on land: OpenFAST's origin).  For the IEA 15 MW, chi = 0.8 puts T 28.88 m
    below the 144.386 m top: the paper's inerter span h = 28.9 m and the campaign decks' StC_T_Z.
    (Measured from the mudline instead, T sat 34.9 m below the top, and the surrogate's TMDIs were
    up to 7 points more effective than OpenFAST's: docs/surrogate-vs-openfast.md.)"""
    return chi * structure.heights["top"]


def modal_phi(structure, chi, mode=0):
    """phi1(chi) / phi1(top) of mode ``mode`` (the tuning's phi), from the structure's profile."""
    prof = structure.profile
    return float(np.interp(terminal_height(structure, chi), prof["z"], prof["disp"][mode])
                 / structure.shapes["top"][mode])


def retune(device, structure, mode=0):
    """The device with its m and b kept and k, c optimal (H2, Eq. 29) for mode ``mode`` of the
    structure (its generalised mass, frequency, damping ratio and phi(chi))."""
    from ..analysis.tuning import tune
    mass, f1, z1 = structure.mass[mode], structure.freq[mode], structure.zeta[mode]
    mu, beta = device.m / mass, device.b / mass
    phi = modal_phi(structure, device.chi, mode) if device.b > 0 else 1.0
    res = tune(mu=mu, beta=beta, phi=phi, zeta1=z1, mass=mass, f1=f1)
    return replace(device, name=device.name + RETUNED, k=res.k, c=res.c)


def parse(names, structure=None):
    """Devices from names: "none", Table 2's, and Table 2's with "+modal" (needs ``structure``)."""
    out = []
    for name in names:
        name = name.strip().lower()
        if name == "none":
            out.append(None)
        elif name.endswith(RETUNED):
            if structure is None:
                raise StcError(f"{name}: retuning needs the structure", field="devices")
            out.append(retune(table2(name[:-len(RETUNED)]), structure))
        else:
            out.append(table2(name))
    return out


def with_reference(names, structure=None):
    """``parse`` of no device followed by ``names`` (any "none" among them dropped): the reference
    every reduction of a study is paired against comes first, once."""
    return parse(["none"] + [n for n in names if n.strip().lower() != "none"], structure)


def fields(device, structure):
    """The deck fields of a device at the tower top (P at "top", local axes = global at rest):
    a dict for ``st.Model`` (no deck text to parse: a study builds thousands)."""
    values = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_Z_DOF=False,
                  StC_X_M=device.m, StC_Y_M=device.m, StC_X_K=device.k, StC_Y_K=device.k,
                  StC_X_C=device.c, StC_Y_C=device.c,
                  # no stoppers, as the paper's runs that report the TMD's 3.54 m stroke
                  StC_X_PSP=1e3, StC_X_NSP=-1e3, StC_Y_PSP=1e3, StC_Y_NSP=-1e3)
    if device.b > 0:
        span = terminal_height(structure, device.chi) - structure.heights["top"]
        values.update(StC_X_b=device.b, StC_Y_b=device.b, StC_T_Z=span)
    return values


def deck(device, structure):
    """The device's StC deck (an ``st.Deck``, to write with ``st.write_deck``)."""
    return new_deck(title=f"stc_tmdi study device {device.name}", **fields(device, structure))
