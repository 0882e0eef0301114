"""Copy the example decks and motion files (the paper's cases: tower FA+SS, blades,
semi-submersible columns, Table 2) into DIR, to run from anywhere, e.g.
  stc-tmdi examples ex
  stc-tmdi run ex/TMDI-Twr-FA-SS.dat --motion ex/Twr-DLC16-motion.out -o tower_run
An existing file is not replaced without --force."""
import os
import shutil

from .._paths import data_dir
from ..errors import StcError

HELP = "copy the example decks and motion files into a folder"


def add_arguments(p):
    p.add_argument("dir", metavar="DIR", help="folder to copy into (created when missing)")
    p.add_argument("-f", "--force", action="store_true", help="replace existing files")


def run(args):
    src = data_dir()
    names = sorted(n for n in os.listdir(src) if n.endswith((".dat", ".out")))
    clash = [n for n in names if os.path.exists(os.path.join(args.dir, n))]
    if clash and not args.force:
        raise StcError(f"{args.dir}: {', '.join(clash)} exist already; --force replaces them")
    os.makedirs(args.dir, exist_ok=True)
    for name in names:
        shutil.copyfile(os.path.join(src, name), os.path.join(args.dir, name))
    print(f"copied {len(names)} files from {src} into {args.dir}: {', '.join(names)}")
    return 0
