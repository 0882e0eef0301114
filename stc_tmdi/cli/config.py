"""Where the installed C and Fortran files are, for building against the library:
  cc prog.c $(PKG_CONFIG_PATH=$(stc-tmdi config --pkgconfig-dir) pkg-config --cflags --libs stc_tmdi)
  gfortran $(stc-tmdi config --fortran-sources) prog.f90 -L$(stc-tmdi config --libdir) -lstc_tmdi
Without an option it prints every item, one "name: value" line each."""
import os

from .. import _paths

HELP = "print the folders of the installed headers, library, pkg-config file and Fortran sources"

ITEMS = {   # option -> what it prints
    "include": _paths.get_include, "library": _paths.get_library,
    "libdir": lambda: os.path.dirname(_paths.get_library()), "pkgconfig-dir": _paths.get_pkgconfig_dir,
    "fortran-sources": lambda: " ".join(_paths.get_fortran_sources()), "data-dir": _paths.data_dir,
}


def add_arguments(p):
    group = p.add_mutually_exclusive_group()
    for name in ITEMS:
        group.add_argument(f"--{name}", dest="item", action="store_const", const=name,
                           help=f"print only the {name.replace('-', ' ')}")


def run(args):
    if args.item:
        print(ITEMS[args.item]())
    else:
        for name, value in ITEMS.items():
            print(f"{name}: {value()}")
    return 0
