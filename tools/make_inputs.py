#!/usr/bin/env python3
"""Regenerate the motion files of inputs/ from the verification cases of stc_tmdi.cases (seeded, so
reproducible).

  inputs/Twr-DLC16-motion.out   tower top P and T 28.9 m below, IEA 15 MW DLC 1.6, 60 s at 0.02 s
  inputs/Bld-Rated-motion.out   three blade roots and T 28.9 m out, rated rotor speed, 30 s at 0.02 s
  inputs/Sub-Heave-motion.out   a semi-submersible column in heave (T at P), 120 s at 0.02 s
(The verification, stc-tmdi verify, evaluates the same kinematics analytically at every step.)
"""
import os

from stc_tmdi import cases

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DT = 0.02
FILES = (("Twr-DLC16-motion.out", cases.tower_case, 60.0, {}),
         ("Bld-Rated-motion.out", cases.blade_case, 30.0, {}),
         ("Sub-Heave-motion.out", cases.semisub_case, 120.0, {"columns": (1,)}))


def main():
    for name, make, duration, extra in FILES:
        kin = make(seed=0, duration=duration, **extra)
        path = os.path.join(ROOT, "inputs", name)
        kin.write_motion(path, kin.time_grid(DT), orientation="angles")
        print(f"wrote {path} ({os.path.getsize(path) / 1e6:.1f} MB): {kin.description.splitlines()[0]}")


if __name__ == "__main__":
    main()
