#!/usr/bin/env python3
"""Generate every shared data structure of stc_tmdi from the registry.

Reads registry/StrucCtrl_TMDI_Registry.txt (OpenFAST registry syntax) and writes

  csrc/include/stc_types.h      C structs and constants (the version among them)
  csrc/include/stc_fields.h     the field lists the C core needs, as X-macros
  csrc/fortran/stc_tmdi_c_types.f90  Fortran 2003 bind(C) types (stcc_*), constants, their sizes
  stc_tmdi/_registry.py         the same field tables for Python (deck I/O, numpy dtypes)
  stc_tmdi/_version.py          the package version
  csrc/src/stc_jac_names.h      the Jacobians' row and column names (sizes and offsets go
                                with the constants)

One module per job: regen_registry.py parses the registry, regen_c.py, regen_fortran.py,
regen_python.py and regen_jacobian.py write the files above; this script puts them together.
stc_tmdi/_build_core.py derives the cffi cdef from csrc/include/stc_types.h (its integer #defines
and structs) and the declarations of csrc/include/stc_tmdi.h: one generated text, not two.
`python tools/regen.py --check` exits 1 when a generated file differs from what this script writes.
"""
import os
import sys

from regen_c import c_fields, c_header
from regen_fortran import f_header
from regen_jacobian import c_jacobian_names, jacobian_tables
from regen_python import py_tables, py_version
from regen_registry import ROOT, parse


def outputs():
    params, types, order = parse()
    params = {**params, **jacobian_tables(types)[0]}  # derived sizes and offsets, with the registry's
    return {
        os.path.join(ROOT, "csrc", "src", "stc_jac_names.h"): c_jacobian_names(types),
        os.path.join(ROOT, "csrc", "include", "stc_types.h"): c_header(params, types, order),
        os.path.join(ROOT, "csrc", "include", "stc_fields.h"): c_fields(params, types, order),
        os.path.join(ROOT, "csrc", "fortran", "stc_tmdi_c_types.f90"): f_header(params, types, order),
        os.path.join(ROOT, "stc_tmdi", "_registry.py"): py_tables(params, types, order),
        os.path.join(ROOT, "stc_tmdi", "_version.py"): py_version(params),
    }


def main(argv):
    check = "--check" in argv
    stale = []
    for path, text in outputs().items():
        old = open(path).read() if os.path.exists(path) else None
        if old != text:
            stale.append(os.path.relpath(path, ROOT))
            if not check:
                with open(path, "w") as fh:
                    fh.write(text)
    if check and stale:
        print("out of date with the registry (run `make regen`): " + ", ".join(stale))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
