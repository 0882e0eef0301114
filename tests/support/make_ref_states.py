"""Records the states (and outputs) of the shared decks on fixed motions into
tests/ref/ref_states.npz, for tests/core/test_core_ref_states.py.

The recorded file comes from a core without the fast paths (its general path alone, commit 226686f),
so the test holds every fast path to the general one (1e-12 relative).  Re-run it only
to record a deliberate change of results:

    python3 tests/support/make_ref_states.py        (from the worktree root, after building the core)

Cases: every StC deck of tests/data and inputs/, on a synthetic motion with node rotations (large
and small), rotation rates and accelerations and every command field, for RK4 and ABM4, linear and
quadratic interpolation and two samples per step; and the project's three motion files on the
decks they were made for.
"""
import sys
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
import stc_tmdi as st  # noqa: E402

OUT = ROOT / "tests" / "ref" / "ref_states.npz"
DATA = ROOT / "tests" / "data"
INPUTS = ROOT / "inputs"
N, DT = 401, 0.01
RUNS = [("rk4", 1, 1), ("rk4", 2, 1), ("abm4", 1, 1), ("rk4", 2, 2)]  # method, interp, samples/step
MOTION_FILES = [("TMDI-Twr-FA-SS.dat", "Twr-DLC16-motion.out"),
                ("TMDI-Bld-Flap-Edge.dat", "Bld-Rated-motion.out"),
                ("TMDI-Sub-Heave-Col1.dat", "Sub-Heave-motion.out")]


def decks():
    """The StC decks of the shared data, by name."""
    found = sorted(p for p in list(DATA.rglob("*.dat")) + list(INPUTS.glob("*.dat"))
                   if "STRUCTURAL CONTROL" in p.read_text(errors="replace").splitlines()[0].upper())
    return {str(p.relative_to(ROOT)): p for p in found}


def rotation(v):
    """Rodrigues: the rotation matrix of rotation vector v (..., 3)."""
    th = np.linalg.norm(v, axis=-1)[..., None, None]
    k = np.zeros(v.shape[:-1] + (3, 3))
    k[..., 0, 1], k[..., 0, 2], k[..., 1, 2] = -v[..., 2], v[..., 1], -v[..., 0]
    k = k - np.swapaxes(k, -1, -2)
    th = np.where(th == 0, 1e-300, th)
    return np.eye(3) + np.sin(th) / th * k + (1 - np.cos(th)) / th ** 2 * (k @ k)


def synthetic(amp_rot):
    """A 4 s motion of every input field; rotations of amplitude amp_rot (rad)."""
    t = np.arange(N) * DT
    u = st.Inputs(1, n_times=N)
    w = np.array([1.1, 2.3, 3.7])
    ph = np.array([0.0, 0.7, 1.9])
    s = np.sin(np.outer(t, w) + ph)[:, None, :]
    c = np.cos(np.outer(t, w) + ph)[:, None, :]
    u.acc_p = 0.8 * s
    u.acc_t = 0.5 * c
    u.omega_p = 0.05 * c
    u.alpha_p = 0.03 * s
    u.vel_p, u.disp_p = 0.2 * c, 0.1 * s
    u.orient_p = rotation(amp_rot * s)
    u.orient_t = rotation(0.5 * amp_rot * c)
    u.cmd_stiff = 2e3 + 1e3 * s ** 2
    u.cmd_damp = 1e2 + 50 * c ** 2
    u.cmd_brake = 10 * s ** 2
    u.cmd_force = 200 * s
    u.cmd_moment = 30 * c
    return t, u


def cases():
    """(name, model, t, u, method, interp, samples_per_step) of every recorded run."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for name, path in decks().items():
            model = st.Model(st.read_deck(path))
            for amp in (0.02, 0.6):
                t, u = synthetic(amp)
                for method, interp, sps in RUNS:
                    yield f"{name}|rot{amp}|{method}|i{interp}|s{sps}", model, t, u, method, interp, sps
            # semi-active and active control on the passive mode-1 decks
            deck = st.read_deck(path)
            if int(deck["StC_DOF_MODE"]) == 1:
                for cmode in (1, 3):
                    try:
                        deck["StC_CMODE"] = cmode
                    except st.DeckError:  # an older-code deck has no code for active control
                        continue
                    model = st.Model(deck)
                    t, u = synthetic(0.3)
                    yield f"{name}|cmode{cmode}|rk4", model, t, u, "rk4", 1, 1
        for deck, motion in MOTION_FILES:
            t, u = st.motion.read_motion(str(INPUTS / motion), nodes="PT")
            model = st.Model(st.read_deck(INPUTS / deck), n_points=u.n_points)
            for method in ("rk4", "abm4"):
                yield f"{deck}+{motion}|{method}", model, t, u, method, 1, 1


def run(model, t, u, method, interp, sps):
    """The records of every 20th step (the file stays small; errors only grow along a run)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return model.simulate(t, u, method=method, interp_order=interp, samples_per_step=sps,
                              every=20)


def main():
    out = {}
    for name, model, t, u, method, interp, sps in cases():
        res = run(model, t, u, method, interp, sps)
        out[name + "|x"] = res.x
        out[name + "|y"] = np.stack([getattr(res, f) for f in ("force_p", "moment_p", "force_t", "inerter_force")],
                                    axis=1)
    OUT.parent.mkdir(exist_ok=True)
    np.savez_compressed(OUT, **out)
    print(f"{OUT}: {len(out) // 2} runs")


if __name__ == "__main__":
    main()
