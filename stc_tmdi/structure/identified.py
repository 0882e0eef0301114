"""The reduced-order IEA 15 MW's first modes and loads as identified from the OpenFAST campaign.

``stc-tmdi openfast-study identify`` (``openfast_study.identify``) writes one .npz: per DLC, the
first fore-aft and side-side modes' frequency and damping ratio from a free decay of the coupled
OpenFAST model (aerodynamic, hydrodynamic and controller damping included), and per no-device
run of the campaign the first-mode loads F1(t) that make the FE stick's FA1 and SS1 reproduce
that run's tower-top displacement.  On those loads and modes the reduced-order model sees what
OpenFAST saw, the same wind and waves of the same seeds; what a device does to it is then the
surrogate's own prediction (``docs/surrogate-vs-openfast.md`` gives its accuracy).

The package ships the data of the campaign in docs/openfast-study.json as
stc_tmdi/data/``PACKAGED``.  It belongs to the structure it was identified on (the FE stick of
the shipped IEA 15 MW files): ``check_structure`` refuses another.
"""
import json
from dataclasses import dataclass

import numpy as np

from .._paths import data_file
from ..errors import StcError

PACKAGED = "iea15_openfast_identified.npz"
AXES = {"fa": "FA1", "ss": "SS1"}


def array_key(dlc, seed, axis):
    """The name of a run's load array in the data: dlc1.2_seed0_fa."""
    return f"dlc{dlc}_seed{seed}_{axis}"


@dataclass(frozen=True)
class Identified:
    """modes: {dlc: {axis: {"freq" (Hz), "zeta", "cycles"}}}; loads: {(dlc, seed): {axis: F1 (N)}}
    sampled every ``dt`` (s) from t = 0; structure: {label: {"freq", "mass", "phi_top"}} of the
    structure the loads belong to; source: the file, the OpenFAST executables' sha256 and the
    runs' records ("runs": {(dlc, seed): record}, a record naming its own executables where it
    was kept from an earlier file)."""
    modes: dict
    loads: dict
    dt: float
    structure: dict
    source: dict

    def seeds(self, dlc):
        """The seeds of ``dlc`` that have identified loads."""
        return sorted(s for d, s in self.loads if d == str(dlc))

    def check_structure(self, structure, rtol=1e-6):
        """Refuse a structure other than the one the loads were identified on."""
        for axis, label in AXES.items():
            if label not in structure.labels:
                raise StcError(f"the identified loads need mode {label}; the structure has "
                               f"{', '.join(structure.labels)}", field="structure")
            j = structure.labels.index(label)
            ref = self.structure[label]
            got = {"freq": structure.freq[j], "mass": structure.mass[j], "phi_top": structure.shapes["top"][j]}
            for key, value in got.items():
                if abs(value - ref[key]) > rtol * abs(ref[key]):
                    raise StcError(f"the identified loads belong to a structure with {label} {key} {ref[key]:.6g}, "
                                   f"not {value:.6g}: use the IEA 15 MW files they came from, or --loads appendix-b",
                                   field="structure")

    def structure_for(self, structure, dlc):
        """``structure`` with FA1 and SS1 at the frequency and damping identified for ``dlc``."""
        self.check_structure(structure)
        modes = self._modes(dlc)
        out = structure
        for axis, label in AXES.items():
            out = out.with_mode(label, freq=modes[axis]["freq"], zeta=modes[axis]["zeta"])
        return out

    def case_loads(self, structure, dlc, seed, *, duration):
        """(t, modal forces (n_t, n_modes), extra damping zeros) of run (dlc, seed) on ``structure``
        (from ``structure_for``), ``duration`` (s) long: the other modes unloaded."""
        key = (str(dlc), int(seed))
        if key not in self.loads:
            raise StcError(f"no identified loads of DLC {dlc} seed {seed}; there are seeds "
                           f"{self.seeds(dlc) or 'none'} of DLC {dlc} ({self.source.get('file')})", field="seeds")
        n = int(round(duration / self.dt)) + 1
        have = min(len(v) for v in self.loads[key].values())
        if n > have:
            raise StcError(f"identified loads of DLC {dlc} seed {seed} last {(have - 1) * self.dt:g} s, "
                           f"not {duration:g} s", field="duration")
        forces = np.zeros((n, structure.n_modes))
        for axis, label in AXES.items():
            forces[:, structure.labels.index(label)] = self.loads[key][axis][:n]
        return np.arange(n) * self.dt, forces, np.zeros(structure.n_modes)

    def _modes(self, dlc):
        if str(dlc) not in self.modes:
            raise StcError(f"no identified modes of DLC {dlc}; there are {', '.join(self.modes)}", field="dlc")
        return self.modes[str(dlc)]


def load(path=None):
    """The identified data of ``path`` (.npz), or the packaged one."""
    path = path or data_file(PACKAGED)
    try:
        with np.load(path, allow_pickle=False) as z:
            meta = json.loads(str(z["meta"]))
            loads = {}
            for run in meta["runs"]:
                dlc, seed = str(run["dlc"]), int(run["seed"])
                loads[(dlc, seed)] = {axis: z[array_key(dlc, seed, axis)].astype(float) for axis in AXES}
    except (OSError, KeyError, ValueError) as exc:
        raise StcError(f"{path}: not identified data of `stc-tmdi openfast-study identify` ({exc})",
                       field="loads") from exc
    for (dlc, seed), arrays in loads.items():
        if not all(np.all(np.isfinite(a)) for a in arrays.values()):
            raise StcError(f"{path}: non-finite loads in DLC {dlc} seed {seed}", field="loads")
    return Identified(modes=meta["modes"], loads=loads, dt=float(meta["dt"]), structure=meta["structure"],
                      source={"file": str(path), "openfast": meta.get("openfast", {}),
                              "runs": {(str(r["dlc"]), int(r["seed"])): r for r in meta["runs"]}})
