"""The paper's Section 4.3 study on the reduced-order model: devices x DLCs x seeds.

Each run: ``loads.dlc_loads`` on the structure (its aerodynamic damping added), or the loads and
first modes identified from the OpenFAST campaign (``identified``), the device's
deck coupled by ``couple(method="linear")``, 700 s at 20 Hz of which the first 100 s are dropped
(Section 4.3).  Per run: std and peak (largest absolute value) of the tower-top fore-aft (global x)
and side-side (y) displacement and acceleration, the device's peak strokes (mass relative to P)
and peak inerter forces.  ``summarise`` averages over seeds (with the seed scatter) and adds the
percentage reductions against no device, per seed, averaged.
"""
import numpy as np

from .._blas import one_thread
from .._paths import data_file
from ..core.model import Model
from ..errors import StcError
from . import devices as dev
from .couple import couple, foh
from .loads import dlc_loads
from .openfast_model import from_openfast

DURATION, DT, TRANSIENT = 700.0, 0.05, 100.0
METRICS = ("std_fa", "std_ss", "peak_fa", "peak_ss", "std_acc_fa", "std_acc_ss", "peak_acc_fa",
           "peak_acc_ss", "stroke_fa", "stroke_ss", "inerter_force_fa", "inerter_force_ss")
REDUCED = METRICS[:8]           # the tower-top responses: reported as reductions too


IEA15_FILES = ("iea15/IEA-15-240-RWT-Monopile_ElastoDyn.dat", "iea15/IEA-15-240-RWT-Monopile_SubDyn.dat")


def iea15(elastodyn=None, subdyn=None, **kw):
    """The reduced-order IEA 15 MW: 2 FA and 2 SS modes from the ElastoDyn (and SubDyn) files;
    without ``elastodyn``, the IEA 15 MW monopile files the package ships (ROSCO 2.10.6's model)."""
    if elastodyn is None:
        if subdyn is not None:
            raise StcError("a SubDyn file needs its ElastoDyn file (elastodyn)", field="elastodyn")
        elastodyn, subdyn = (data_file(name) for name in IEA15_FILES)
    return from_openfast(elastodyn, subdyn, n_modes=2, **kw)


def _free(structure, t, f):
    """The structure alone: modal coordinates, velocities, accelerations."""
    n = structure.n_modes
    M, C, K = structure.matrices()
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ K, -Mi @ C]])
    z = foh(A, np.hstack([np.zeros_like(f), f @ Mi.T]), t[1] - t[0], np.zeros(2 * n))
    q, qd = z[:, :n], z[:, n:]
    return q, qd, (f - qd @ C.T - q @ K.T) @ Mi.T


@one_thread
def case_loads(structure, dlc, seed, *, duration=DURATION, dt=DT, **load_kw):
    """(t, modal forces, extra damping ratios) of one DLC and seed, for ``run_case``."""
    t = np.arange(0.0, duration + 0.5 * dt, dt)
    return (t,) + dlc_loads(structure, dlc, t, seed=seed, **load_kw)


@one_thread
def run_case(structure, device, dlc, seed, *, loads=None, transient=TRANSIENT, keep_series=False, **kw):
    """One run: a dict of METRICS (m, m/s^2, N) plus device, dlc, seed, mu, beta.  ``loads``:
    the ``case_loads`` of (dlc, seed) when already computed; ``kw`` go to ``case_loads``."""
    t, f, extra = case_loads(structure, dlc, seed, **kw) if loads is None else loads
    s = structure.with_damping(extra)
    row = {"device": "none" if device is None else device.name, "dlc": str(dlc), "seed": int(seed),
           "mu": 0.0 if device is None else device.mu, "beta": 0.0 if device is None else device.beta}
    if device is None:
        q, _, qdd = _free(s, t, f)
        stroke = inerter = np.zeros((len(t), 3))
    else:
        terminal = None
        if device.b > 0:
            terminal = "T"
            s = s.with_point("T", dev.terminal_height(s, device.chi))
        res = couple(s, Model(dev.fields(device, s)), t, loads=f, terminal=terminal, method="linear")
        q, qdd = res.q, res.qdd
        stroke, inerter = res.x[:, [0, 2, 4]], res.inerter_force
    top = s.point("top")
    keep = t >= transient
    disp, acc = (q @ top.T)[keep], (qdd @ top.T)[keep]
    for axis, k in (("fa", 0), ("ss", 1)):
        d, a = disp[:, k] - disp[:, k].mean(), acc[:, k]
        row[f"std_{axis}"], row[f"peak_{axis}"] = float(d.std()), float(np.abs(disp[:, k]).max())
        row[f"std_acc_{axis}"], row[f"peak_acc_{axis}"] = float(a.std()), float(np.abs(a).max())
        row[f"stroke_{axis}"] = float(np.abs(stroke[keep, k]).max())
        row[f"inerter_force_{axis}"] = float(np.abs(inerter[keep, k]).max())
    if keep_series:
        row["series"] = {"t": t[keep], "disp": disp}
    return row


@one_thread
def run(structure, devices, dlcs=("1.2", "6.1"), seeds=range(6), *, identified=None, series_seed=None, **kw):
    """Every (device, DLC, seed) run, "none" included once per (DLC, seed): a list of rows (the
    runs of ``series_seed`` keep their tower-top series under "series", for the PSD figure).

    ``identified``: None for the synthetic loads of Appendix B (``loads.dlc_loads``, any seed), or
    the ``identified.Identified`` data of the OpenFAST campaign: each DLC then runs on
    ``identified.structure_for(structure, dlc)`` (FA1, SS1 as identified) under the first-mode
    loads of the campaign's no-device runs of the same seeds."""
    if not devices:
        raise StcError("no devices", field="devices")
    names = {("none" if d is None else d.name) for d in devices}
    todo = ([None] if "none" not in names else []) + list(devices)
    transient = kw.get("transient", TRANSIENT)
    load_kw = {k: v for k, v in kw.items() if k != "transient"}
    rows = []
    for dl in dlcs:
        s = structure if identified is None else identified.structure_for(structure, dl)
        for sd in seeds:
            if identified is None:
                case = case_loads(s, dl, sd, **load_kw)
            else:
                case = identified.case_loads(s, dl, sd, duration=load_kw.get("duration", DURATION))
            rows += [run_case(s, d, dl, sd, loads=case, transient=transient, keep_series=sd == series_seed)
                     for d in todo]
    return rows


def summarise(rows):
    """Rows per (device, dlc): METRICS averaged over seeds, their seed scatter ``<metric>_sd``,
    the reductions ``red_<metric>`` (%, per seed against no device, averaged) with their seed
    scatter ``red_<metric>_sd`` (0 for one seed), and n_seeds."""
    base = {(r["dlc"], r["seed"]): r for r in rows if r["device"] == "none"}
    groups = {}
    for r in rows:
        groups.setdefault((r["device"], r["dlc"]), []).append(r)
    out = []
    for (name, dl), rs in groups.items():
        row = {"device": name, "dlc": dl, "mu": rs[0]["mu"], "beta": rs[0]["beta"], "n_seeds": len(rs)}
        for m in METRICS:
            vals = np.array([r[m] for r in rs])
            row[m], row[m + "_sd"] = float(vals.mean()), float(vals.std(ddof=1) if len(vals) > 1 else 0.0)
        for m in REDUCED:
            red = [100.0 * (1.0 - r[m] / base[(dl, r["seed"])][m]) for r in rs if (dl, r["seed"]) in base]
            row["red_" + m] = float(np.mean(red)) if red else None
            row["red_" + m + "_sd"] = (float(np.std(red, ddof=1)) if len(red) > 1 else 0.0) if red else None
        out.append(row)
    return out
