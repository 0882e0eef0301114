"""The standalone StC driver: a deck on a prescribed motion of its attachment points.

``run_deck`` reads the deck and the motion (a file, or a built-in generator), runs the C core in
chunks (so a progress bar can move and Ctrl-C can stop between chunks), streams OpenFAST output
channels to a ``.out`` or ``.outb`` file, and writes a summary (``<root>.sum``) and, when the deck
asks for it, an echo (``<root>.ech``).
"""
import os
import sys
import time

import numpy as np

from .channels import PREFIX, channel_data, channel_table
from ..constants import GRAVITY
from ..io.deck import read_deck
from ..errors import StcError
from ..core.inputs import Inputs
from ..core.model import Model, SimResult
from ..core.stability import stability_note
from ..io.motion import read_motion
from ..signals.spec import generate_motion
from ..io.outfile import OutWriter
from ..io.outfile_target import is_special
from .summary import write_echo, write_summary

CHUNK_STEPS = 20000  # about 20 ms of C per chunk: the granularity of progress and Ctrl-C
GENERATORS = ("harmonic:", "spectrum:")
DEFAULT_DT = 5e-4          # a generator's step without --dt (s)
MAX_SAMPLES = 20_000_000   # a generated history of P and T takes 144 bytes a sample


class RunResult:
    """What a run did: paths, counts, timing, and peak stroke and inerter force per mesh point."""

    def __init__(self, **kw):
        self.__dict__.update(kw)


def output_path(out, deck_path, fmt):
    """(file, root, format) of the output: ``out`` as given (root or file; a folder takes the
    deck's name), else the deck's root; extension by format.  A device or FIFO (``/dev/null``) is
    the file itself, with no root (the summary and echo go to it too)."""
    deck_root = os.path.splitext(os.path.basename(deck_path))[0]
    if out and is_special(out):
        return out, None, fmt or "outb"
    if not out:
        root = os.path.splitext(deck_path)[0]
    elif out.endswith(os.sep) or os.path.isdir(out):
        root = os.path.join(out, deck_root)
    else:
        root = out
    base, ext = os.path.splitext(root)
    if ext.lower() in (".out", ".outb"):
        ext_fmt = ext.lower()[1:]
        if fmt and fmt != ext_fmt:
            raise StcError(f"-o {out}: the extension says {ext_fmt} but --format says {fmt}")
        return root, base, ext_fmt
    fmt = fmt or "outb"
    return f"{root}.{fmt}", root, fmt


def _positive_time(value, option):
    if value is None:
        return None
    if not (np.isfinite(value) and value > 0):
        raise StcError(f"{option} {value}: expected a finite time > 0 (s)")
    return float(value)


def _whole_steps(tmax, dt, option="--tmax"):
    n = tmax / dt
    if abs(n - round(n)) > 1e-6 * max(1.0, n):
        raise StcError(f"{option} {tmax:g} s is not a whole number of steps of {dt:g} s")
    return int(round(n))


def load_motion(motion, *, n_points, dt, tmax, fill_zeros, tmdi):
    """(t, Inputs) from a motion file or a generator spec."""
    dt, tmax = _positive_time(dt, "--dt"), _positive_time(tmax, "--tmax")
    if motion.lower().startswith(GENERATORS):
        if tmax is None:
            raise StcError(f"--motion {motion}: a generator needs --tmax (s)")
        dt = DEFAULT_DT if dt is None else dt
        n = _whole_steps(tmax, dt) + 1
        if n < 2:
            raise StcError(f"--tmax {tmax:g} s with --dt {dt:g} s: a run needs at least one step")
        if n > MAX_SAMPLES:
            raise StcError(f"--tmax {tmax:g} s at --dt {dt:g} s is {n:,} samples of generated motion "
                           f"({n * 144 / 1e9:.0f} GB); at most {MAX_SAMPLES:,}: use a larger --dt")
        t = np.arange(n) * dt
        return t, generate_motion(motion, t=t, n_points=n_points)
    if not os.path.isfile(motion):
        raise StcError(f"--motion {motion}: no such file, and not a generator "
                       f"({' or '.join(g + '...' for g in GENERATORS)})")
    t, u = read_motion(motion, n_points=n_points, fill_zeros=fill_zeros, nodes="PT" if tmdi else "P")
    step = t[1] - t[0] if len(t) > 1 else None
    if dt is not None and step is not None and abs(step - dt) > 1e-4 * dt:
        raise StcError(f"--dt {dt:g} s: the motion file {motion} steps by {step:.9g} s; the file's step "
                       "is the run's step (leave --dt out, or resample the file)")
    if tmax is not None:
        if tmax > t[-1] + 1e-9 * max(1.0, abs(t[-1])):
            raise StcError(f"--tmax {tmax} s: the motion file {motion} ends at {t[-1]:.9g} s")
        n = _whole_steps(tmax - t[0], t[1] - t[0]) + 1 if tmax > t[0] else 1
        t, u = t[:n], _head(u, n)
    return t, u


def check_not_inputs(outputs, inputs):
    """Refuse to write over the deck or the motion file."""
    for out in outputs:
        for given in inputs:
            if given and os.path.exists(given) and os.path.exists(out) and os.path.samefile(out, given):
                raise StcError(f"{out}: the output would overwrite the input {given}; choose another -o")
            if given and os.path.abspath(out) == os.path.abspath(given):
                raise StcError(f"{out}: the output would overwrite the input {given}; choose another -o")


def _head(u, n, start=0):
    part = Inputs(u.n_points, n_times=n)
    for name, arr in u.series_arrays().items():
        setattr(part, name, arr[start:start + n])  # C-contiguous slices: no copy
    return part


class Progress:
    """A one-line progress bar on stderr, shown only on a terminal for runs longer than a second."""

    def __init__(self, total, enabled):
        self.total, self.enabled, self.t0, self.shown = total, enabled, time.perf_counter(), False

    def update(self, done, t_sim):
        if not self.enabled:
            return
        elapsed = time.perf_counter() - self.t0
        if elapsed < 1.0 and not self.shown:
            return
        frac = done / self.total if self.total else 1.0
        eta = elapsed / frac - elapsed if frac > 0 else 0.0
        bar = "#" * int(30 * frac)
        sys.stderr.write(f"\r  [{bar:<30}] {100 * frac:5.1f}%  t = {t_sim:9.3f} s  ETA {eta:5.1f} s ")
        sys.stderr.flush()
        self.shown = True

    def close(self):
        if self.shown:
            sys.stderr.write("\n")
            sys.stderr.flush()


def run_deck(deck_path, motion, *, out=None, fmt=None, dt=None, tmax=None, method="rk4", interp=1,
             every=1, component="tower", instance=1, gravity=GRAVITY, fill_zeros=False,
             n_points=None, quiet=False, dof_codes="auto"):
    """Run an StC deck on a prescribed motion; returns a RunResult.

    Parameters
    ----------
    deck_path : str
        The StC deck.
    motion : str
        A motion file (see ``stc_tmdi.motion``) or a generator spec ``harmonic:...``/``spectrum:...``.
    out : str, optional
        Output file or root (default: the deck's root); ``.out`` text or ``.outb`` binary.
    fmt : "out" or "outb", optional
        Output format (default from ``out``'s extension, else "outb").
    dt, tmax : float, optional
        Time step and end time (s); a motion file's step must equal dt when given.
    method : "rk4" or "abm4"; interp : 1 or 2 (input interpolation order inside a step)
    every : int
        Write every ``every``-th step.
    component : "nacelle", "tower", "blade" or "platform"; instance : 1..4
        Where the StC sits: names the ServoDyn channels (``TStC1_...``, ``BStC1_B2_...``).
    gravity : 3 floats (m/s^2, global)
    n_points : int, optional
        Mesh points; default from the motion file, or 3 blades / 1 point for a generator.
    """
    _check_placement(component, instance, every, n_points)
    if not os.path.isfile(deck_path):
        raise StcError(f"{deck_path}: no such deck file")
    deck = read_deck(deck_path, dof_codes=dof_codes)
    path, root, fmt = output_path(out, deck_path, fmt)
    sum_path, echo_path = (root + ".sum", root + ".ech") if root else (path, path)
    check_not_inputs([path, sum_path, echo_path],
                     [deck_path] + ([] if motion.lower().startswith(GENERATORS) else [motion]))
    if n_points is None and motion.lower().startswith(GENERATORS):
        n_points = 3 if component == "blade" else 1
    t, u = load_motion(motion, n_points=n_points, dt=dt, tmax=tmax, fill_zeros=fill_zeros,
                       tmdi=deck.is_tmdi)
    n_points = u.n_points
    if component != "blade" and n_points != 1:
        raise StcError(f"--motion {motion}: {n_points} mesh points, but a {component} StC has one "
                       "(only blade StCs have one mesh point per blade)")
    model = Model(deck, n_points=n_points, gravity=gravity)
    if len(t) < 2:
        raise StcError(f"--motion {motion}: {len(t)} sample(s); a run needs at least two")

    names, units = zip(*channel_table(component, instance, n_points, model.is_tmdi))
    desc = (f"stc-tmdi run of {os.path.basename(deck_path)} on {os.path.basename(motion)} "
            f"({method.upper()}, dt = {t[1] - t[0]:.6g} s)")
    progress = Progress(len(t) - 1, enabled=not quiet and sys.stderr.isatty())
    chunks = _Chunks(model, t, u, method, interp, every, component, instance)
    status = "complete"
    wall0 = time.perf_counter()
    writer = OutWriter(path, list(names), list(units), fmt=fmt, description=desc, n_rows=chunks.n_rows)
    try:
        chunks.stream(writer, progress)
        writer.close()
    except KeyboardInterrupt:
        status = f"interrupted at t = {t[chunks.done]:.6g} s"
        writer.abort(status)  # keeps what was written, header marked INCOMPLETE; no rows: no file
        raise
    except BaseException as exc:
        status = f"failed: {exc}"
        writer.abort(str(exc))
        raise
    finally:
        progress.close()
        wall = time.perf_counter() - wall0
        result = RunResult(deck=deck, model=model, out_path=path, root=root, fmt=fmt, t0=t[0],
                           t_end=t[chunks.done], dt=t[1] - t[0], n_steps=chunks.done, rows=chunks.rows,
                           wall=wall, method=method, interp=interp, every=every,
                           component=component, instance=instance, motion=motion, status=status,
                           peak_stroke=chunks.peak_stroke, peak_inerter=chunks.peak_inerter,
                           n_points=n_points, channels=len(names))
        result.sum_path = write_summary(sum_path, result)
        result.echo_path = write_echo(echo_path, deck) if deck["Echo"] else None
    return result


def _check_placement(component, instance, every, n_points):
    """StcError for a component, instance, --every or --n-points the run cannot take."""
    if component not in PREFIX:
        raise StcError(f"--component {component}: expected one of {', '.join(PREFIX)}")
    if not 1 <= int(instance) <= 4:
        raise StcError(f"--instance {instance}: expected 1 to 4 (ServoDyn's instances per location)")
    if int(every) < 1:
        raise StcError(f"--every {every}: expected a whole number >= 1")
    if n_points is not None and int(n_points) < 1:
        raise StcError(f"--n-points {n_points}: expected a whole number >= 1")


class _Chunks:
    """The run in chunks of about CHUNK_STEPS steps, each continuing the last (resume=True): every
    step computed and its peaks taken, every ``every``-th written.  ``done`` (steps), ``rows``
    (written), ``peak_stroke`` and ``peak_inerter`` say how far it got when it stops."""

    def __init__(self, model, t, u, method, interp, every, component, instance):
        self.model, self.t, self.u, self.method, self.interp, self.every = model, t, u, method, interp, every
        self.component, self.instance = component, instance
        self.n_steps = len(t) - 1
        self.n_rows = self.n_steps // every + 1
        self.chunk = max(every, (CHUNK_STEPS // every) * every)
        # simulate warns on the first chunk (RK4 and ABM4); the note also explains a failure
        self.unstable = stability_note(model, t[1] - t[0], method)
        self.peak_stroke = np.zeros((model.n_points, 3))
        self.peak_inerter = np.zeros((model.n_points, 3))
        self.done, self.rows = 0, 0

    def stream(self, writer, progress):
        model, t, every = self.model, self.t, self.every
        x0, resume = None, False
        while self.done < self.n_steps:
            done = self.done
            steps = min(self.chunk, self.n_steps - done)
            try:
                res = model.simulate(t[done:done + steps + 1], _head(self.u, steps + 1, done), x0=x0,
                                     method=self.method, interp_order=self.interp, resume=resume)
            except StcError as exc:
                raise StcError(f"{exc}" + (f" ({self.unstable})" if self.unstable else "")) from None
            np.maximum(self.peak_stroke, np.abs(res.x[:, :, 0::2]).max(axis=0), out=self.peak_stroke)
            np.maximum(self.peak_inerter, np.abs(res.inerter_force).max(axis=0), out=self.peak_inerter)
            start = 0 if done == 0 else every  # a chunk starts on a written row, the last one's end
            kept = SimResult(res.records[start::every], t=res.t[start::every], x=res.x[start::every])
            _, _, data = channel_data(kept, self.component, self.instance, model.is_tmdi)
            writer.write(data)
            self.rows += len(data)
            x0, resume = res.x_last, True
            self.done += steps
            progress.update(self.done, t[self.done])
