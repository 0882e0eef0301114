#!/usr/bin/env bash
# Patches a copy of an OpenFAST tree (patch_openfast.sh), configures it and builds `openfast` and servodynlib:
#   openfast/build_openfast.sh OPENFAST_SRC OPENFAST_BUILD [targets...]
# The patched sources go to OPENFAST_BUILD/src, the CMake build to OPENFAST_BUILD itself, so the executable is
# OPENFAST_BUILD/glue-codes/openfast/openfast.  Extra CMake arguments: OPENFAST_CMAKE_ARGS; jobs: JOBS (2).
# BLAS/LAPACK: lapack_args.sh.
set -euo pipefail
src=$1
build=$2
shift 2
targets=${*:-openfast servodynlib}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$build"
build=$(cd "$build" && pwd)
"$here/patch_openfast.sh" "$src" "$build/src"
# shellcheck disable=SC2206
args=(-DCMAKE_BUILD_TYPE=Release $("$here/lapack_args.sh") ${OPENFAST_CMAKE_ARGS:-})
cmake -S "$build/src" -B "$build" "${args[@]}" > "$build/cmake.log"
# shellcheck disable=SC2086
make -C "$build" -j"${JOBS:-2}" $targets
