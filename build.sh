#!/bin/sh
# Builds /tmp/fastest/fastest against the single-precision sphFsiFoam build in /work/main/build.
set -e
cd "$(dirname "$0")"
B=/work/main/build/src
g++ -O2 -std=c++17 -DSPH_REAL=float -I/work/main/src -I/usr/include/hdf5/serial \
    fastest.cpp -o fastest \
    $B/caseIO/libsphCaseIO.a $B/sphCore/libsphCore.a \
    -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5 -fopenmp
echo "built $(pwd)/fastest"
