"""Modes of an OpenFAST linear model: the eigenvalues of the full-system state matrix A of a ``.lin``
file (read with openfast_io's FASTLinearizationFile), their natural frequencies and damping ratios, and
what moves in each mode.

A pole lambda gives the undamped natural frequency f = |lambda| / (2 pi) and the damping ratio
zeta = -Re(lambda) / |lambda| (an identified free decay gives the same two numbers).  Each mode is named
after the structural DOF with the largest displacement in its eigenvector (ElastoDyn's tower DOFs: FA1, FA2,
SS1, SS2; other DOFs by their description), numbered by frequency when several share it, e.g. FA1-1 and FA1-2
for the two modes a tuned damper makes of the first fore-aft mode; ``device`` is the StC states' share of the
mode's displacements (|v_StC|^2 / |v|^2 over the displacement states, all in metres or radians).
"""
import math
import re

import numpy as np

from ..errors import StcError

# ElastoDyn's state descriptions of its tower DOFs
TOWER_DOFS = {"1st tower fore-aft": "FA1", "2nd tower fore-aft": "FA2",
              "1st tower side-to-side": "SS1", "2nd tower side-to-side": "SS2"}
DEVICE = re.compile(r"\bStC\b")
OSCILLATORY = 1e-9   # chosen: |Im(lambda)| / |lambda| below this is a real (non-oscillating) pole


class LinearModel:
    """The full-system A of one ``.lin`` file, with the state descriptions and the operating point."""

    def __init__(self, A, x_names, x_op=None, path=None, time=None):
        self.A = np.asarray(A, dtype=float)
        self.x_names = list(x_names)
        self.x_op = None if x_op is None else np.asarray(x_op, dtype=float)
        self.path = path
        self.time = time
        n = len(self.x_names)
        if self.A.shape != (n, n):
            raise StcError(f"{path or 'A'}: A is {self.A.shape[0]}x{self.A.shape[1]} for {n} states")


def read_lin(path):
    """The LinearModel of an OpenFAST ``.lin`` file (openfast_io's reader)."""
    try:
        from openfast_io.FAST_linearization_reader import FASTLinearizationFile
    except ImportError as exc:
        raise StcError("reading .lin files needs openfast_io (pip install openfast_io, or stc_tmdi[openfast])") from exc
    try:
        lin = FASTLinearizationFile(str(path))
    except OSError:
        raise
    except Exception as exc:   # the reader raises bare Exceptions on a malformed file
        raise StcError(f"{path}: not an OpenFAST linearization file ({exc})") from exc
    if "A" not in lin or "x_info" not in lin:
        raise StcError(f"{path}: no state matrix A (a model without continuous states?)")
    t = None
    for line in lin.get("header", []):
        m = re.search(r"Simulation time:\s*([-+0-9.eE]+)", line)
        if m:
            t = float(m.group(1))
    return LinearModel(lin["A"], lin["x_info"]["Description"], lin.get("x"), path=str(path), time=t)


def _is_rate(name):
    """True for a velocity state (a first time derivative), False for a displacement."""
    n = name.strip()
    return "First time derivative" in n or "/dt" in n or n.endswith("/s")


def _dof_label(name):
    for key, label in TOWER_DOFS.items():
        if key in name:
            return label
    if DEVICE.search(name):
        m = re.search(r"(.*StC \d+).*state ([XYZ])\b", name)
        return f"{m.group(1).strip()} {m.group(2)}" if m else name.strip()
    return re.sub(r"\s*\(internal DOF index.*", "", name).strip()


def modes(model):
    """The oscillating modes of a LinearModel, by frequency: a list of dicts with label, f (Hz), zeta,
    pole (complex, Im > 0), dof (the structural DOF that moves most), device (StC share, 0..1)."""
    lam, vec = np.linalg.eig(model.A)
    disp = [i for i, n in enumerate(model.x_names) if not _is_rate(n)]
    device = np.array([bool(DEVICE.search(model.x_names[i])) for i in disp])
    structure = ~device
    out = []
    for k in np.argsort(np.abs(lam)):
        p = lam[k]
        if abs(p) == 0.0 or p.imag <= OSCILLATORY * abs(p):
            continue
        v = np.abs(vec[disp, k]) ** 2
        total = v.sum()
        if structure.any():
            dof = disp[int(np.argmax(np.where(structure, v, -1.0)))]
        else:
            dof = disp[int(np.argmax(v))]
        out.append(dict(pole=complex(p), f=abs(p) / (2 * math.pi), zeta=-p.real / abs(p),
                        dof=_dof_label(model.x_names[dof]),
                        device=float(v[device].sum() / total) if total > 0 else 0.0))
    count = {}
    for m in out:
        count[m["dof"]] = count.get(m["dof"], 0) + 1
    seen = {}
    for m in out:
        seen[m["dof"]] = seen.get(m["dof"], 0) + 1
        m["label"] = m["dof"] if count[m["dof"]] == 1 else f"{m['dof']}-{seen[m['dof']]}"
    return out


def _order(label):
    base = label.split("-")[0]
    known = list(TOWER_DOFS.values())
    return (known.index(base) if base in known else len(known), label)


def mode_table(cases):
    """The modes of several models side by side (cases: {name: modes(...)}): one row per mode label,
    per case its frequency (Hz), damping ratio (%) and device share (%)."""
    labels = sorted({m["label"] for ms in cases.values() for m in ms}, key=_order)
    names = list(cases)
    width = max([10] + [len(n) for n in names])
    head1 = f"{'mode':<10}" + "".join(f" | {n:^{max(width, 26)}}" for n in names)
    cell = max(width, 26)
    head2 = f"{'':<10}" + "".join(f" | {'f (Hz)':>10} {'zeta (%)':>8} {'dev(%)':>6}".ljust(cell + 3) for _ in names)
    lines = [head1, head2, "-" * len(head1)]
    for lab in labels:
        row = f"{lab:<10}"
        for n in names:
            m = next((m for m in cases[n] if m["label"] == lab), None)
            if m is None:
                row += " | " + "-".center(cell)
            else:
                row += " | " + f"{m['f']:10.5f} {100 * m['zeta']:8.3f} {100 * m['device']:6.1f}".ljust(cell)
        lines.append(row.rstrip())
    return "\n".join(lines)


def plot_poles(cases, path, *, fmax=None, dpi=120, title=None):
    """The poles (Im > 0) of each case in the complex plane, into an image at ``path`` (headless)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    fig = Figure(figsize=(7, 5))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    markers = "os^Dv<>p*h"
    for i, (name, ms) in enumerate(cases.items()):
        ms = [m for m in ms if fmax is None or m["f"] <= fmax]
        ax.plot([m["pole"].real for m in ms], [m["pole"].imag / (2 * math.pi) for m in ms], markers[i % 10],
                mfc="none", ms=8, label=name)
        for m in ms:
            ax.annotate(m["label"], (m["pole"].real, m["pole"].imag / (2 * math.pi)), fontsize=7,
                        xytext=(4, 3), textcoords="offset points")
    ax.set_xlabel("Re($\\lambda$) (1/s)")
    ax.set_ylabel("Im($\\lambda$) / 2$\\pi$ (Hz)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title(title or "Poles of the linearized OpenFAST model")
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    return path
