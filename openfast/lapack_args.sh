#!/usr/bin/env bash
# CMake arguments for BLAS/LAPACK on machines with the runtime libraries but not their -dev symlinks (OpenFAST's
# find_package needs a libblas.so); nothing where the symlinks exist.
lib=/usr/lib/x86_64-linux-gnu
if [ ! -e "$lib/libblas.so" ] && [ -e "$lib/libblas.so.3" ] && [ -e "$lib/liblapack.so.3" ]; then
    echo "-DBLAS_LIBRARIES=$lib/libblas.so.3 -DLAPACK_LIBRARIES=$lib/liblapack.so.3"
fi
