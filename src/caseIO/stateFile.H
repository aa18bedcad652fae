// Particle state files (HDF5). One file holds one time of a case:
//   /fields/<name>   one dataset per field, shape (N) for scalars or
//                    (N, components) row-major for vectors/tensors, stored in
//                    the native HDF5 type of its FieldType, so a read gives
//                    back the written bytes exactly (restart is bit-exact)
//   attributes of /  particleCount (int64), time, deltaT (double),
//                    timeIndex (int64) and the free string attributes
// ParticleFields keeps vectors component-major ([k*N + i]); the file is
// particle-major ([i*components + k]) so that ParaView (via the XDMF index of
// xdmfSeries.H) and h5py see one row per particle.
// Writing is atomic: the file is written to "<path>.tmp", synced and then
// renamed over <path>; on any failure the temporary is removed and a
// FatalError is thrown, so <path> is either the old or the complete new file.
#pragma once
#include "sphCore/particleFields.H"
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace sph
{
struct StateMetadata
{
    double time = 0;
    long timeIndex = 0;
    double deltaT = 0;
    // free attributes, e.g. "precision" -> "single", "backend" -> "gpu", "case" -> "dambreak".
    // Names must not be the reserved particleCount, time, timeIndex, deltaT.
    std::map<std::string, std::string> attributes;
};

struct FieldInfo
{
    std::string name;
    FieldType type = FieldType::float64;
    int components = 1;
};

// What a state file holds, without reading the particle data.
struct StateInfo
{
    std::size_t count = 0;
    std::vector<FieldInfo> fields;  // in the order they were written
    StateMetadata meta;
};

void writeState(const std::string& path, const ParticleFields& fields, const StateMetadata& meta);

// Reads every field (in written order). Missing/unreadable/corrupt file, a
// dataset of unsupported type or shape, or a field of `required` that the file
// lacks: FatalError naming the file (and the field).
ParticleFields readState(const std::string& path, StateMetadata* meta = nullptr,
                         const std::vector<std::string>& required = {});

StateInfo readStateInfo(const std::string& path);
}
