# The C core and its cffi extension are built here; everything else is in pyproject.toml.
from setuptools import setup

setup(cffi_modules=["stc_tmdi/_build_core.py:ffibuilder"])
