#!/usr/bin/env bash
# CMake arguments for BLAS/LAPACK on machines with the runtime libraries but not their -dev symlinks (OpenFAST's
# find_package needs a libblas.so); nothing where the symlinks exist.  LAPACK_LIBRARIES names BLAS too: OpenFAST
# links LAPACK_LIBRARIES only, and the linker wants libblas named for the BLAS routines the NWTC library calls.
lib=/usr/lib/x86_64-linux-gnu
if [ ! -e "$lib/libblas.so" ] && [ -e "$lib/libblas.so.3" ] && [ -e "$lib/liblapack.so.3" ]; then
    echo "-DBLAS_LIBRARIES=$lib/libblas.so.3 -DLAPACK_LIBRARIES=$lib/liblapack.so.3;$lib/libblas.so.3"
fi
