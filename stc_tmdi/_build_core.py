"""cffi (API mode) build of the C core into the extension stc_tmdi._core.

The cdef is the registry's generated cdef (stc_tmdi/_cdef_types.h, from `make regen`) plus the
declarations between the STC_API markers of the public header, so Python sees exactly the C ABI
that C and Fortran callers see.
"""
import glob
import os

from cffi import FFI

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CSRC = os.path.join(ROOT, "csrc")


def cdef_text():
    types = open(os.path.join(ROOT, "stc_tmdi", "_cdef_types.h")).read()
    api = open(os.path.join(CSRC, "stc_tmdi.h")).read()
    api = api.split("/* STC_API_BEGIN */")[1].split("/* STC_API_END */")[0]
    return types + "\n" + api


ffibuilder = FFI()
ffibuilder.cdef(cdef_text())
ffibuilder.set_source(
    "stc_tmdi._core",
    '#include "stc_tmdi.h"',
    sources=sorted(os.path.relpath(p, ROOT) for p in glob.glob(os.path.join(CSRC, "*.c"))),
    include_dirs=[os.path.relpath(CSRC, ROOT)],
    extra_compile_args=["-O3", "-std=c11", "-Wall", "-Wextra"],
    libraries=["m"],
)

if __name__ == "__main__":
    ffibuilder.compile(verbose=True)
