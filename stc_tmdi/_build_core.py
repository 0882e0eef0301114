"""cffi (API mode) build of the C core into the extension stc_tmdi._core.

The cdef is derived here from the headers C and Fortran callers use, so there is one text, not
two: the registry's generated csrc/include/stc_types.h (from `make regen`) without its
preprocessor lines other than integer constants, plus the declarations between the STC_API
markers of csrc/include/stc_tmdi.h.  Python sees exactly the C ABI.

A build needs csrc/include/*.h, csrc/src/*.c and csrc/src/*.h (an sdist must carry them).
"""
import glob
import os
import re

from cffi import FFI

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INCLUDE = os.path.join(ROOT, "csrc", "include")
SRC = os.path.join(ROOT, "csrc", "src")

# cffi's cdef takes `#define NAME <integer>` and nothing else of the preprocessor
_INT_DEFINE = re.compile(r"#define\s+\w+\s+-?\d+\s*$")


def cdef_text():
    with open(os.path.join(INCLUDE, "stc_types.h")) as fh:
        types = [line for line in fh.read().splitlines()
                 if not line.startswith("#") or _INT_DEFINE.match(line)]
    with open(os.path.join(INCLUDE, "stc_tmdi.h")) as fh:
        api = fh.read().split("/* STC_API_BEGIN */")[1].split("/* STC_API_END */")[0]
    api = re.sub(r"^STC_API ", "", api, flags=re.M)  # the export macro is not C that cffi parses
    return "\n".join(types) + "\n" + api


# How the core compiles; setup.py builds the plain libstc_tmdi.so from the same settings.
C_BUILD = dict(
    sources=sorted(os.path.relpath(p, ROOT) for p in glob.glob(os.path.join(SRC, "*.c"))),
    include_dirs=[os.path.relpath(INCLUDE, ROOT), os.path.relpath(SRC, ROOT)],
    # -flto: the core's files optimised as one (the integrator inlines the mode's equations)
    extra_compile_args=["-O3", "-flto", "-std=c11", "-Wall", "-Wextra", "-fvisibility=hidden"],
    extra_link_args=["-O3", "-flto"],
    libraries=["m", "pthread"],  # pthread: StC_SimulateBatch's threads
)

ffibuilder = FFI()
ffibuilder.cdef(cdef_text())
ffibuilder.set_source("stc_tmdi._core", '#include "stc_tmdi.h"', **C_BUILD)

if __name__ == "__main__":
    ffibuilder.compile(verbose=True)
