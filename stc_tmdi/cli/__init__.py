"""The `stc-tmdi` command: one subcommand per module stc_tmdi/cli/<name>.py (a dash in the name is an
underscore in the module's).

Each subcommand module defines HELP (one line), ``add_arguments(parser)`` and ``run(args) -> int``
(the exit status).  Errors of stc_tmdi (StcError, DeckError) print as one clear line, exit 2.
"""
import argparse
import importlib
import sys
import warnings

from ..errors import StcError

SUBCOMMANDS = ["validate", "run", "verify", "tune", "convert", "plot", "study", "sweep", "openfast-study",
               "examples", "config", "openfast-modes"]


def _load(name):
    module = f"stc_tmdi.cli.{name.replace('-', '_')}"   # openfast-modes: stc_tmdi/cli/openfast_modes.py
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as exc:
        if exc.name == module:
            return None
        raise


def build_parser():
    parser = argparse.ArgumentParser(
        prog="stc-tmdi",
        description="OpenFAST-compatible Structural Control (StC) with the tuned mass damper inerter.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in SUBCOMMANDS:
        mod = _load(name)
        if mod is None:
            continue
        p = sub.add_parser(name, help=mod.HELP, description=(mod.__doc__ or mod.HELP).strip(),
                           formatter_class=argparse.RawDescriptionHelpFormatter)
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2                        # argparse's status of a usage error, used for every error
    show = warnings.showwarning

    def one_line(message, category, filename, lineno, file=None, line=None):
        print(f"stc-tmdi {args.command}: warning: {message}", file=sys.stderr)

    warnings.showwarning = one_line  # a user reads "warning: ...", not our source line
    try:
        return int(args._run(args) or 0)
    except StcError as exc:
        print(f"stc-tmdi {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # an unwritable output, a missing folder, a full disk
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"stc-tmdi {args.command}: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"stc-tmdi {args.command}: interrupted", file=sys.stderr)
        return 130                      # 128 + SIGINT (2): the shell's status of an interrupted command
    finally:
        warnings.showwarning = show

