"""The C core: its cffi extension stc_tmdi._core and, beside it, the plain shared library
stc_tmdi/lib/libstc_tmdi.so with stc_tmdi/lib/pkgconfig/stc_tmdi.pc for C and Fortran callers.
Everything else (the package, its data, the mapping of csrc/ and inputs/ into it) is in
pyproject.toml."""
import importlib.util
import os

from setuptools import setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))
LIB_NAME = "libstc_tmdi.so"

# ${pcfiledir} is the folder pkg-config found the file in, so the file works wherever pip put it.
PC_TEMPLATE = """\
# pkg-config file of the stc_tmdi C ABI (written by setup.py at build time)
libdir=${{pcfiledir}}/..
includedir=${{pcfiledir}}/{include_rel}

Name: stc_tmdi
Description: OpenFAST-compatible Structural Control (StC) with the tuned mass damper inerter
Version: {version}
Cflags: -I${{includedir}}
Libs: -L${{libdir}} -Wl,-rpath,${{libdir}} -lstc_tmdi
"""


def _load(relpath, name):
    """A module of the package by file: importing stc_tmdi itself needs the extension built here."""
    spec = importlib.util.spec_from_file_location(name, os.path.join(ROOT, relpath))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class build_ext_with_lib(build_ext):
    """build_ext, then the same C sources as a plain shared library exporting only the StC_* API
    (-fvisibility=hidden and the STC_API marks), written beside the extension: into the wheel, or
    into stc_tmdi/lib/ of the checkout with --inplace."""

    def run(self):
        super().run()                 # the base class restores self.inplace before returning
        pkg = os.path.dirname(self.get_ext_fullpath("stc_tmdi._core"))
        libdir = os.path.join(pkg, "lib")
        c = _load("stc_tmdi/_build_core.py", "_stc_build_core").C_BUILD
        objects = self.compiler.compile(c["sources"], output_dir=os.path.join(self.build_temp, "libstc_tmdi"),
                                        include_dirs=c["include_dirs"], extra_postargs=c["extra_compile_args"] + ["-fPIC"])
        self.compiler.link_shared_object(objects, LIB_NAME, output_dir=libdir, libraries=c["libraries"],
                                         extra_postargs=c["extra_link_args"] + [f"-Wl,-soname,{LIB_NAME}"])
        # the headers: stc_tmdi/include in a wheel (pyproject's package-dir), csrc/include in a checkout
        include = os.path.join(ROOT, "csrc", "include") if self.inplace else os.path.join(pkg, "include")
        pcdir = os.path.join(libdir, "pkgconfig")
        os.makedirs(pcdir, exist_ok=True)
        version = _load("stc_tmdi/_version.py", "_stc_version").__version__
        with open(os.path.join(pcdir, "stc_tmdi.pc"), "w") as fh:
            fh.write(PC_TEMPLATE.format(include_rel=os.path.relpath(include, pcdir), version=version))
        self._lib_outputs = [os.path.join(libdir, LIB_NAME), os.path.join(pcdir, "stc_tmdi.pc")]

    def get_outputs(self):
        return super().get_outputs() + getattr(self, "_lib_outputs", [])


setup(cffi_modules=["stc_tmdi/_build_core.py:ffibuilder"], cmdclass={"build_ext": build_ext_with_lib})
