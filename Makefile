# stc_tmdi build, test and benchmark entry points.  `make` builds the shared library for C and
# Fortran callers and the Python extension (in place, through pip's editable install).
PYTHON ?= python3
CC ?= cc
FC = gfortran
CFLAGS ?= -O3 -flto -std=c11 -Wall -Wextra -pedantic -pthread
BUILD := build/c
# Public headers in csrc/include, the core and its internal headers in csrc/src.
CSRC := $(wildcard csrc/src/*.c)
CHDR := $(wildcard csrc/include/*.h csrc/src/*.h)
INC := -Icsrc/include -Icsrc/src
LIB := $(BUILD)/libstc_tmdi.so
# The C test program: its files in tests/c (test_core.c has main).
TEST_CORE := tests/c/test_core.c tests/c/test_core_modes.c

.PHONY: all lib python regen check-regen check-layout test test-c test-asan test-valgrind fortran coupled bench clean setup fuzz
.PHONY: openfast openfast-vendor openfast-servodyn orig-configure test-openfast-openloop test-openfast iea15

all: lib python

setup:
	$(PYTHON) -m pip install -e '.[test]'

lib: $(LIB)

$(LIB): $(CSRC) $(CHDR) | $(BUILD)
	$(CC) $(CFLAGS) -fPIC -shared -fvisibility=hidden $(INC) $(CSRC) -lm -o $@

$(BUILD):
	mkdir -p $(BUILD)

python:
	$(PYTHON) -m pip install -e . --no-deps -q  # build isolation brings setuptools, wheel and cffi

regen:
	$(PYTHON) tools/regen.py

check-regen:
	$(PYTHON) tools/regen.py --check

# The C core's layout rules (docs/c-layout.md): no include or call cycle, each header its own file's.
check-layout:
	$(PYTHON) tools/check_c_layout.py

# The C test program, plain and under AddressSanitizer + UBSan.
test-c: lib
	$(CC) $(CFLAGS) $(INC) $(TEST_CORE) $(CSRC) -lm -o $(BUILD)/test_core && $(BUILD)/test_core

test-asan: | $(BUILD)
	$(CC) -O1 -g -std=c11 -pthread -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all \
	    $(INC) $(TEST_CORE) $(CSRC) -lm -o $(BUILD)/test_core_asan && $(BUILD)/test_core_asan

# The C test program under valgrind's memcheck: uninitialised reads and leaks (ASan sees neither
# every uninitialised read nor a program built without it).
test-valgrind: | $(BUILD)
	$(CC) -O1 -g -std=c11 -pthread $(INC) $(TEST_CORE) $(CSRC) -lm -o $(BUILD)/test_core_vg && \
	    valgrind -q --error-exitcode=1 --leak-check=full \
	    $(BUILD)/test_core_vg

fortran: lib
	$(FC) -O2 -J $(BUILD) -c csrc/fortran/stc_tmdi_c_types.f90 -o $(BUILD)/stc_tmdi_c_types.o
	$(FC) -O2 -J $(BUILD) -c csrc/fortran/stc_tmdi_c.f90 -o $(BUILD)/stc_tmdi_c.o
	$(FC) -O2 -I$(BUILD) tests/c/test_fortran.f90 $(BUILD)/stc_tmdi_c.o $(BUILD)/stc_tmdi_c_types.o \
	    -L$(BUILD) -lstc_tmdi -Wl,-rpath,$(CURDIR)/$(BUILD) -o $(BUILD)/test_fortran && $(BUILD)/test_fortran

# Host programs coupling a modal structure to the library through the C ABI and the Fortran shim
# (tests/core/test_core_host_programs.py runs them and checks what they print).
coupled: lib
	$(CC) $(CFLAGS) -Icsrc/include tests/c/coupled_modal.c -L$(BUILD) -lstc_tmdi \
	    -Wl,-rpath,$(CURDIR)/$(BUILD) -lm -o $(BUILD)/coupled_modal
	$(FC) -O2 -J $(BUILD) -c csrc/fortran/stc_tmdi_c_types.f90 -o $(BUILD)/stc_tmdi_c_types.o
	$(FC) -O2 -J $(BUILD) -c csrc/fortran/stc_tmdi_c.f90 -o $(BUILD)/stc_tmdi_c.o
	$(FC) -O2 -J $(BUILD) -I$(BUILD) tests/c/coupled_modal.f90 $(BUILD)/stc_tmdi_c.o $(BUILD)/stc_tmdi_c_types.o \
	    -L$(BUILD) -lstc_tmdi -Wl,-rpath,$(CURDIR)/$(BUILD) -o $(BUILD)/coupled_modal_f

test:
	$(PYTHON) -m pytest -q

# The fuzz test of the suite (3000 cases) at length: FUZZ_CASES in all, FUZZ_SEED to vary them.
FUZZ_CASES ?= 100000
FUZZ_SEED ?= 13
fuzz:
	STC_FUZZ_CASES=$(FUZZ_CASES) STC_FUZZ_SEED=$(FUZZ_SEED) $(PYTHON) -m pytest -q tests/io/test_fuzz_readers_and_api.py

# Every benchmark prints its figures and records them as JSON in build/bench/ (tests/bench/bench_record.py);
# bench_openfast builds OpenFAST's ServoDyn from ../shared/vendor once (STC_OPENFAST_ROOT, default
# build/openfast) and times its StC beside ours.
bench: lib
	mkdir -p build/bench
	$(CC) $(CFLAGS) $(INC) tests/c/bench_core.c $(CSRC) -lm -o $(BUILD)/bench_core && $(BUILD)/bench_core build/bench/core.json
	$(PYTHON) tests/bench/bench_simulate.py
	$(PYTHON) tests/bench/bench_run.py
	$(PYTHON) tests/bench/bench_sweep.py
	$(PYTHON) tests/bench/bench_study.py
	$(PYTHON) tests/bench/bench_threads.py
	$(PYTHON) tests/bench/bench_batch.py
	$(PYTHON) tests/bench/bench_openfast.py

clean:
	rm -rf build dist stc_tmdi/lib stc_tmdi/_core*.so stc_tmdi/_core.c stc_tmdi/_core.o *.egg-info

# ---- OpenFAST drop-in (openfast/, README "OpenFAST") ---------------------------------------------------------
# make openfast OPENFAST_SRC=<your OpenFAST checkout> OPENFAST_BUILD=<dir>: a patched copy in <dir>/src, the
# CMake build in <dir>, the executable <dir>/glue-codes/openfast/openfast.  The tests use the vendored tarball
# (openfast-vendor) and keep their trees under OPENFAST_WORK: orig/ (OpenFAST as it is) and stc/ (ours).
OPENFAST_TARBALL ?= ../shared/vendor/openfast-2895884.tar.gz
OPENFAST_WORK ?= build/openfast
OPENFAST_VENDOR := $(OPENFAST_WORK)/src-orig/openfast-2895884
OPENFAST_SRC ?= $(OPENFAST_VENDOR)
OPENFAST_BUILD ?= $(OPENFAST_WORK)/stc
OPENFAST_TARGETS ?= openfast servodynlib
JOBS ?= 2
export JOBS
OF_DRIVER_FLAGS := -O2 -ffree-line-length-none -cpp
OF_LIBS = $(1)/modules/servodyn/libservodynlib.a $(1)/modules/nwtc-library/libnwtclibs.a \
          -L/usr/lib/x86_64-linux-gnu -l:liblapack.so.3 -l:libblas.so.3 -ldl -lm

openfast:
	openfast/build_openfast.sh $(OPENFAST_SRC) $(OPENFAST_BUILD) $(OPENFAST_TARGETS)

openfast-vendor: $(OPENFAST_VENDOR)/CMakeLists.txt

$(OPENFAST_VENDOR)/CMakeLists.txt: $(OPENFAST_TARBALL)
	mkdir -p $(OPENFAST_WORK)/src-orig && tar xzf $(OPENFAST_TARBALL) -C $(OPENFAST_WORK)/src-orig && touch $@

# Both ServoDyn libraries (OpenFAST's and ours) from the vendored tree, and the open-loop driver against each.
# orig/ is OpenFAST with its own StrucCtrl and only the ServoDyn linearization fix (patch_openfast.sh --fix-only;
# time-marching runs are unaffected by it), its sources in orig/src; a build directory configured from another
# source tree (its CMakeCache names another CMAKE_HOME_DIRECTORY) is reconfigured.
ORIG_SRC = $(abspath $(OPENFAST_WORK))/orig/src
orig-configure: openfast-vendor
	openfast/patch_openfast.sh --fix-only $(OPENFAST_VENDOR) $(ORIG_SRC)
	grep -qsx 'CMAKE_HOME_DIRECTORY:INTERNAL=$(ORIG_SRC)' $(OPENFAST_WORK)/orig/CMakeCache.txt || \
	    rm -rf $(OPENFAST_WORK)/orig/CMakeCache.txt $(OPENFAST_WORK)/orig/CMakeFiles
	cmake -S $(ORIG_SRC) -B $(OPENFAST_WORK)/orig -DCMAKE_BUILD_TYPE=Release \
	    $$(openfast/lapack_args.sh) > $(OPENFAST_WORK)/orig/cmake.log

openfast-servodyn: orig-configure
	$(MAKE) -C $(OPENFAST_WORK)/orig -j$(JOBS) servodynlib
	openfast/build_openfast.sh $(OPENFAST_VENDOR) $(OPENFAST_WORK)/stc servodynlib
	for b in orig stc; do \
	    gfortran $(OF_DRIVER_FLAGS) -I$(OPENFAST_WORK)/$$b/ftnmods -J$(OPENFAST_WORK)/$$b openfast/driver/srvd_openloop.f90 \
	        $(call OF_LIBS,$(OPENFAST_WORK)/$$b) -o $(OPENFAST_WORK)/$$b/srvd_openloop || exit 1; done

# Open-loop parity (fast: CI), then everything with the full `openfast` of ours (closed loop, TMDI).
test-openfast-openloop: openfast-servodyn
	STC_OPENFAST_WORK=$(abspath $(OPENFAST_WORK)) $(PYTHON) -m pytest -q tests/openfast/test_openfast_openloop.py \
	    tests/openfast/test_openfast_servodyn.py tests/openfast/test_openfast_data.py

# The original `openfast` too: the linearization tests compare ours with it (tests/openfast/test_openfast_linear.py).
test-openfast: openfast-servodyn
	openfast/build_openfast.sh $(OPENFAST_VENDOR) $(OPENFAST_WORK)/stc openfast turbsim servodynlib
	$(MAKE) -C $(OPENFAST_WORK)/orig -j$(JOBS) openfast
	STC_OPENFAST_WORK=$(abspath $(OPENFAST_WORK)) $(PYTHON) -m pytest -q tests/openfast/test_openfast*.py \
	    tests/openfast_study/test_openfast*.py

# ---- The IEA 15 MW campaign in OpenFAST (stc_tmdi/openfast_study, README "The OpenFAST campaign") -----------
# make iea15: our openfast and TurbSim from the vendored tarball, then `stc-tmdi openfast-study setup`: the
# executables pinned and ROSCO's IEA-15-240-RWT monopile model (rosco 2.10.6 wheel) brought to this OpenFAST's
# formats in IEA15_WORK/model.  Keep IEA15_WORK outside the checkout: the campaign writes gigabytes there.
IEA15_WORK ?= $(HOME)/stc-tmdi-iea15
iea15: openfast-vendor
	openfast/build_openfast.sh $(OPENFAST_SRC) $(OPENFAST_BUILD) openfast turbsim
	$(PYTHON) -m stc_tmdi.cli openfast-study setup --work $(IEA15_WORK) \
	    --openfast $(OPENFAST_BUILD)/glue-codes/openfast/openfast --turbsim $(OPENFAST_BUILD)/modules/turbsim/turbsim
