# Case directory I/O: HDF5 particle state files, OpenFOAM time folders and
# the XDMF index that ParaView opens.
add_library(sphCaseIO STATIC atomicFile.cpp stateFile.cpp timeDirectories.cpp xdmfSeries.cpp)
target_link_libraries(sphCaseIO PUBLIC sphCore hdf5::hdf5)
