"""The paper's tower-top TMDI (m = 322.2 kg, b = 322.2 Mg, k = 399.04 kN/m, c = 42.225 kNs/m, T 28.9 m
below P, x and y) under 60 s of harmonic tower-top motion at 0.18 Hz; prints peak stroke and peak
inerter force.  Run: python -m stc_tmdi.example
"""
import numpy as np

from .core.inputs import Inputs
from .core.model import Model

TOWER_TMDI = dict(StC_DOF_MODE=1, StC_X_DOF=True, StC_Y_DOF=True, StC_X_M=322.2, StC_Y_M=322.2,
                  StC_X_K=399.04e3, StC_Y_K=399.04e3, StC_X_C=42.225e3, StC_Y_C=42.225e3,
                  StC_X_b=322.2e3, StC_Y_b=322.2e3, StC_T_Z=-28.9)


def tower_example(duration=60.0, dt=5e-4, f=0.18, amp=(0.5, 0.25), t_ratio=0.68):
    """Run the example: P moves amp (m) along global x and y at f (Hz), T by t_ratio of that."""
    t = np.arange(0.0, duration + dt / 2, dt)
    w = 2 * np.pi * f
    shape = np.array([amp[0], amp[1], 0.0])
    u = Inputs(1, n_times=len(t))
    s, c = np.sin(w * t)[:, None, None], np.cos(w * t)[:, None, None]
    u.disp_p, u.vel_p, u.acc_p = s * shape, w * c * shape, -w * w * s * shape
    u.disp_t, u.vel_t, u.acc_t = t_ratio * u.disp_p, t_ratio * u.vel_p, t_ratio * u.acc_p
    return Model(TOWER_TMDI).simulate(t, u, every=10)


def main():
    res = tower_example()
    stroke = np.abs(res.x[:, 0, [0, 2]]).max(axis=0)
    force = np.abs(res.inerter_force[:, 0, :2]).max(axis=0)
    print("tower-top TMDI, 60 s of harmonic tower-top motion at 0.18 Hz (RK4, dt = 5e-4 s)")
    print(f"  peak stroke        x {stroke[0]:.4f} m    y {stroke[1]:.4f} m")
    print(f"  peak inerter force x {force[0] / 1e3:.2f} kN   y {force[1] / 1e3:.2f} kN")


if __name__ == "__main__":
    main()
