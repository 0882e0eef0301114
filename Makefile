# stc_tmdi build, test and benchmark entry points.  `make` builds the shared library for C and
# Fortran callers and the Python extension (in place, through pip's editable install).
PYTHON ?= python3
CC ?= cc
FC = gfortran
CFLAGS ?= -O3 -std=c11 -Wall -Wextra -pedantic
BUILD := build/c
# Public headers in csrc/include, the core and its internal headers in csrc/src.
CSRC := $(wildcard csrc/src/*.c)
CHDR := $(wildcard csrc/include/*.h csrc/src/*.h)
INC := -Icsrc/include -Icsrc/src
LIB := $(BUILD)/libstc_tmdi.so

.PHONY: all lib python regen check-regen test test-c test-asan test-valgrind fortran bench clean setup

all: lib python

setup:
	$(PYTHON) -m pip install -e '.[test]'

lib: $(LIB)

$(LIB): $(CSRC) $(CHDR) | $(BUILD)
	$(CC) $(CFLAGS) -fPIC -shared -fvisibility=hidden $(INC) $(CSRC) -lm -o $@

$(BUILD):
	mkdir -p $(BUILD)

python:
	$(PYTHON) -m pip install -e . --no-deps --no-build-isolation -q

regen:
	$(PYTHON) tools/regen.py

check-regen:
	$(PYTHON) tools/regen.py --check

# The C test program, plain and under AddressSanitizer + UBSan.
test-c: lib
	$(CC) $(CFLAGS) $(INC) tests/c/test_core.c $(CSRC) -lm -o $(BUILD)/test_core && $(BUILD)/test_core

test-asan: | $(BUILD)
	$(CC) -O1 -g -std=c11 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all \
	    $(INC) tests/c/test_core.c $(CSRC) -lm -o $(BUILD)/test_core_asan && $(BUILD)/test_core_asan

# The C test program under valgrind's memcheck: uninitialised reads and leaks (ASan sees neither
# every uninitialised read nor a program built without it).
test-valgrind: | $(BUILD)
	$(CC) -O1 -g -std=c11 $(INC) tests/c/test_core.c $(CSRC) -lm -o $(BUILD)/test_core_vg && \
	    valgrind -q --error-exitcode=1 --leak-check=full \
	    $(BUILD)/test_core_vg

fortran: lib
	$(FC) -O2 -J $(BUILD) -c csrc/fortran/stc_types.f90 -o $(BUILD)/stc_types.o
	$(FC) -O2 -J $(BUILD) -c csrc/fortran/stc_tmdi_shim.f90 -o $(BUILD)/stc_tmdi_shim.o
	$(FC) -O2 -I$(BUILD) tests/c/test_fortran.f90 $(BUILD)/stc_tmdi_shim.o $(BUILD)/stc_types.o \
	    -L$(BUILD) -lstc_tmdi -Wl,-rpath,$(CURDIR)/$(BUILD) -o $(BUILD)/test_fortran && $(BUILD)/test_fortran

test:
	$(PYTHON) -m pytest -q

bench: lib
	$(CC) -O2 -std=c11 $(INC) tests/c/bench_core.c $(CSRC) -lm -o $(BUILD)/bench_core && $(BUILD)/bench_core
	$(PYTHON) tests/bench_simulate.py
	$(PYTHON) tests/bench_run.py
	$(PYTHON) tests/bench_threads.py

clean:
	rm -rf build stc_tmdi/_core*.so stc_tmdi/_core.c stc_tmdi/_core.o *.egg-info
