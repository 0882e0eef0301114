"""Linearize an OpenFAST case without its StC, as it is, and with other StC decks in its place, and print
the modes (natural frequency, damping ratio, the StC's share of the motion) side by side, with a plot of
the poles.  OpenFAST must be one whose ServoDyn passes its inputs to the StCs when linearizing (`make
openfast` builds one: README, "OpenFAST linearization"); each variant runs in a copy of the case's folder
with Linearize = True at --lin-time (LinInputs = LinOutputs = 0: only the state matrix A is needed).
Examples:
  stc-tmdi openfast-modes TStC_case.fst TMDI-Twr-Table2-beta10.dat -o poles.png
  stc-tmdi openfast-modes --lin case.1.lin other.1.lin        # tables of existing .lin files

The modes are named after the structural DOF that moves most (FA1, SS1, ...; FA1-1 and FA1-2 when a
tuned damper splits a mode in two); "dev" is the StC's share of the mode's displacements.
"""
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from ..analysis.linear_modes import mode_table, modes, plot_poles, read_lin
from ..errors import StcError
from .figure import check_figure

HELP = "linearize an OpenFAST case without its StC / with it / with other decks; modes side by side, poles plot"

LOCATIONS = ("BStC", "NStC", "TStC", "SStC")
TIMEOUT = 3600    # s: chosen, far above the seconds a tower case takes, so a hung run still ends


def add_arguments(p):
    p.add_argument("fst", nargs="?", help="the OpenFAST case (.fst), its input files beside it")
    p.add_argument("decks", nargs="*", metavar="DECK", help="StC decks to put in place of the case's StC")
    p.add_argument("--lin", nargs="+", metavar="LIN",
                   help="tables of existing .lin files instead (no run); reading .lin files needs openfast_io "
                        "(pip install stc_tmdi[openfast])")
    p.add_argument("--openfast", help="the openfast executable (default: $STC_OPENFAST, else openfast on PATH)")
    p.add_argument("--location", choices=LOCATIONS,
                   help="where the decks go (default: the case's one StC location; TStC without one)")
    p.add_argument("--lin-time", type=float, default=0.0, help="time of the linearization (s, default 0)")
    p.add_argument("--no-bare", action="store_true", help="skip the case without StC")
    p.add_argument("--workdir", help="keep the runs in this folder (default: a temporary one, removed)")
    p.add_argument("--fmax", type=float, help="list and plot modes up to this frequency (Hz)")
    p.add_argument("-o", "--output", metavar="PNG", help="plot of the poles (default: none)")
    p.add_argument("--dpi", type=int, default=120, help="image resolution (default 120)")   # chosen: screen


def set_keys(path, values):
    """Rewrites `value  Key  - ...` lines of an OpenFAST input file (values: {Key: text}); each key must exist."""
    lines = Path(path).read_text().splitlines()
    left = dict(values)
    for i, line in enumerate(lines):
        words = line.split()
        if len(words) > 1 and words[1] in left:
            lines[i] = f"{left.pop(words[1])!s:<14} {' '.join(words[1:])}"
    if left:
        raise StcError(f"{path}: no line for {', '.join(left)}")
    Path(path).write_text("\n".join(lines) + "\n")


def get_key(path, key):
    for line in Path(path).read_text().splitlines():
        words = line.split()
        if len(words) > 1 and words[1] == key:
            return words[0].strip('"')
    raise StcError(f"{path}: no line for {key}")


def _openfast(option):
    exe = option or os.environ.get("STC_OPENFAST") or shutil.which("openfast")
    if not exe or not (Path(exe).is_file() or shutil.which(exe)):
        raise StcError("no openfast executable: give --openfast or set STC_OPENFAST (make openfast builds one)",
                       field="openfast")
    return str(Path(exe).resolve()) if Path(exe).is_file() else shutil.which(exe)


def _case_location(srvd):
    used = [loc for loc in LOCATIONS if int(get_key(srvd, f"Num{loc}")) > 0]
    if len(used) > 1:
        raise StcError(f"{srvd}: StCs at {', '.join(used)}; say which to replace with --location", field="location")
    return used[0] if used else "TStC"


def prepare(fst, folder, *, deck=None, location=None, bare=False, lin_time=0.0):
    """A copy of the case folder in `folder` set up to linearize at lin_time: without StC (bare), with `deck`
    at `location`, or as it is.  Returns the path of the copied .fst."""
    fst = Path(fst).resolve()
    shutil.copytree(fst.parent, folder)
    case = Path(folder) / fst.name
    dt = float(get_key(case, "DT"))
    set_keys(case, {"Linearize": "True", "CalcSteady": "False", "NLinTimes": "1", "LinTimes": f"{lin_time:g}",
                    "LinInputs": "0", "LinOutputs": "0", "LinOutJac": "False", "LinOutMod": "False",
                    "TMax": f"{lin_time + 2 * dt:g}", "WrVTK": "0"})
    srvd = Path(folder) / get_key(case, "ServoFile")
    if bare:
        set_keys(srvd, {f"Num{loc}": "0" for loc in LOCATIONS})
    elif deck is not None:
        loc = location or _case_location(srvd)
        shutil.copy(deck, Path(folder) / Path(deck).name)
        set_keys(srvd, {f"Num{loc}": "1", f"{loc}files": f'"{Path(deck).name}"'})
    return case


def linearize(exe, case):
    """Runs openfast on the prepared case; the path of its .lin file."""
    case = Path(case)
    proc = subprocess.run([exe, case.name], cwd=case.parent, capture_output=True, text=True, timeout=TIMEOUT)
    lins = sorted(case.parent.glob(f"{case.stem}.*.lin"))
    if proc.returncode != 0 or not lins:
        tail = (proc.stdout + proc.stderr).strip().splitlines()[-8:]
        raise StcError(f"openfast {case}: failed (status {proc.returncode}):\n  " + "\n  ".join(tail))
    return lins[0]


def _unique(names):
    out, seen = [], {}
    for n in names:
        seen[n] = seen.get(n, 0) + 1
        out.append(n if seen[n] == 1 else f"{n} ({seen[n]})")
    return out


def run(args):
    check_figure(args.output, args.dpi)
    if args.lin:
        if args.fst or args.decks:
            raise StcError("--lin reads existing files: give no case or decks with it", field="lin")
        names = [Path(p).name for p in args.lin]
        if len(set(names)) < len(names):   # the same file name in several folders: name them by folder too
            names = [f"{Path(p).parent.name}/{Path(p).name}" for p in args.lin]
        cases = {n: modes(read_lin(p)) for n, p in zip(_unique(names), args.lin)}
    else:
        if not args.fst:
            raise StcError("give the case (.fst), or --lin with .lin files", field="fst")
        if not Path(args.fst).is_file():
            raise StcError(f"{args.fst}: no such case file", field="fst")
        for d in args.decks:
            if not Path(d).is_file():
                raise StcError(f"{d}: no such deck", field="deck")
        exe = _openfast(args.openfast)
        variants = ([] if args.no_bare else [("no StC", dict(bare=True))]) + [("case", {})] + \
            [(Path(d).stem, dict(deck=Path(d).resolve(), location=args.location)) for d in args.decks]
        names = _unique([v[0] for v in variants])
        work = Path(args.workdir) if args.workdir else Path(tempfile.mkdtemp(prefix="stc_openfast_modes_"))
        work.mkdir(parents=True, exist_ok=True)
        try:
            cases = {}
            for i, (name, (_, kw)) in enumerate(zip(names, variants)):
                folder = work / f"{i}_{re.sub(r'[^A-Za-z0-9_.-]+', '_', name)}"
                if folder.exists():
                    shutil.rmtree(folder)
                case = prepare(args.fst, folder, lin_time=args.lin_time, **kw)
                cases[name] = modes(read_lin(linearize(exe, case)))
        finally:
            if not args.workdir:
                shutil.rmtree(work, ignore_errors=True)
    if args.fmax is not None:
        cases = {n: [m for m in ms if m["f"] <= args.fmax] for n, ms in cases.items()}
    print(mode_table(cases))
    if args.output:
        plot_poles(cases, args.output, dpi=args.dpi)
        print(f"poles: {args.output}")
    return 0
