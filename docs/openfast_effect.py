"""The TMDI's effect inside OpenFAST: the closed-loop case (tests/openfast-ref: IEA 15 MW monopile-like tower
on a fixed base, rotor parked, free decay from a tower-top offset, 60 s) without StC, with the TMD of Table 2
(mu = 1 %) and with the TMDI of Table 2 (beta = 10 %, T 28.9 m below P), run by `openfast` built with
stc_tmdi's StrucCtrl.  Writes docs/openfast-tmdi.png and prints the table of docs/openfast-tmdi.md.
    python3 docs/openfast_effect.py <openfast executable of `make openfast`>
"""
import shutil
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

from tests.support.openfast_cases import build_case, fst  # noqa: E402
from tests.support.openfast_helpers import copy_case, read_out, run  # noqa: E402

CASES = {"no StC": None, "TMD, mu = 1 %": ROOT / "inputs" / "TMD-Twr-Table2-mu1.dat",
         "TMDI, beta = 10 %": ROOT / "inputs" / "TMDI-Twr-Table2-beta10.dat"}


def run_all(openfast, work):
    out = {}
    for label, deck in CASES.items():
        folder = Path(work) / label.split(",")[0].replace(" ", "_")
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir(parents=True)
        if deck is None:
            copy_case(folder, ["ED.dat", "ED_tower.dat", "ED_blade.dat", "SrvD_noStC.dat"])
            path = fst(folder, "case")
            path.write_text(path.read_text().replace('"SrvD.dat"', '"SrvD_noStC.dat"'))
        else:
            path = build_case("tower_tmd", folder, deck=deck)
        rc, log = run(openfast, [path.name], folder)
        if rc != 0:
            sys.exit(f"{label}: openfast failed\n{log[-3000:]}")
        names, y = read_out(folder / path.with_suffix(".out").name)
        out[label] = (y[:, 0], y[:, names.index("TTDspFA")], y[:, names.index("TTDspSS")])
    return out


def main(openfast, work="/tmp/stc_openfast_effect"):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    res = run_all(openfast, work)
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    rows = []
    for label, (t, fa, ss) in res.items():
        axes[0].plot(t, fa, label=label, lw=1)
        axes[1].plot(t, ss, label=label, lw=1)
        late = t >= 30.0   # the decay after the first half: the initial offset no longer dominates
        amp = [np.abs(v[late] - v.mean()).max() for v in (fa, ss)]
        rows.append(f"| {label} | {fa.std():.3f} | {np.abs(fa).max():.3f} | {amp[0]:.3f} | "
                    f"{ss.std():.3f} | {np.abs(ss).max():.3f} | {amp[1]:.3f} |")
    axes[0].set_ylabel("tower-top FA (m)")
    axes[1].set_ylabel("tower-top SS (m)")
    axes[1].set_xlabel("time (s)")
    axes[0].legend(loc="upper right")
    fig.suptitle("OpenFAST with stc_tmdi's StrucCtrl: free decay of the IEA 15 MW tower")
    fig.tight_layout()
    fig.savefig(HERE / "openfast-tmdi.png", dpi=110)
    print("| case | FA std (m) | FA peak (m) | FA peak 30-60 s (m) | SS std (m) | SS peak (m) | SS peak 30-60 s (m) |")
    print("|---|---|---|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main(Path(sys.argv[1]).resolve())
