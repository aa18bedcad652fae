// Stream compaction of DeviceFields, written once for any backend: included
// by the CPU test (tests/applications/stabilityTest.cpp, HostExec) and the GPU
// test (tests/gpu/gpuCompactionTest.cu, CudaExec).
#pragma once
#include "sphCore/deviceFields.H"
#include <gtest/gtest.h>
#include <cstring>
#include <random>
#include <vector>

namespace sph::test
{
// every field type, scalars and vectors; value of (particle i, component k)
// is unique, so a wrong gather shows
inline ParticleFields randomFields(std::size_t n, std::mt19937& rng)
{
    ParticleFields f(n);
    std::uniform_real_distribution<double> u(-1, 1);
    real* p = f.add<real>(fieldName::position, 3);
    double* d6 = f.add<double>("stress", 6);
    std::int8_t* kind = f.add<std::int8_t>(fieldName::kind);
    std::int32_t* tag = f.add<std::int32_t>("tagPair", 2);
    std::int64_t* id = f.add<std::int64_t>(fieldName::id);
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int k = 0; k < 3; ++k) p[k * n + i] = real(u(rng));
        for (int k = 0; k < 6; ++k) d6[k * n + i] = double(i) + 0.1 * k + 1e-3 * u(rng);
        kind[i] = std::int8_t(i % 3);
        for (int k = 0; k < 2; ++k) tag[k * n + i] = std::int32_t(10 * i + k);
        id[i] = std::int64_t(1000 + i);
    }
    return f;
}

// compacts on the device and checks against the particles kept, in order
template <class Exec>
void expectCompaction(const ParticleFields& host, const std::vector<std::uint32_t>& keep)
{
    DeviceFields<Exec> dev;
    dev.upload(host);
    DeviceArray<std::uint32_t, Exec> flags;
    flags.upload(keep);
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < keep.size(); ++i)
        if (keep[i]) kept.push_back(i);
    ASSERT_EQ(dev.compact(flags.data()), kept.size());
    EXPECT_EQ(dev.count(), kept.size());
    ParticleFields out;
    dev.download(out);
    ASSERT_EQ(out.count(), kept.size());
    ASSERT_EQ(out.fields().size(), host.fields().size());
    for (const FieldArray& f : host.fields())
    {
        const FieldArray& o = out.field(f.name);
        ASSERT_EQ(o.type, f.type);
        ASSERT_EQ(o.components, f.components);
        const std::size_t es = fieldTypeSize(f.type), n = host.count(), m = kept.size();
        std::size_t wrong = 0;
        for (int c = 0; c < f.components; ++c)
            for (std::size_t k = 0; k < m; ++k)
                wrong += std::memcmp(&o.bytes[(c * m + k) * es], &f.bytes[(c * n + kept[k]) * es], es) != 0;
        EXPECT_EQ(wrong, 0u) << f.name;
    }
    // the same as the host-side compaction
    ParticleFields reference = host;
    reference.compact(std::vector<char>(keep.begin(), keep.end()));
    EXPECT_TRUE(out.identical(reference));
    // the compacted fields sort and compact again (buffers of the new size)
    if (!kept.empty())
    {
        DeviceArray<std::uint32_t, Exec> order;
        std::vector<std::uint32_t> reversed(kept.size());
        for (std::size_t k = 0; k < kept.size(); ++k) reversed[k] = std::uint32_t(kept.size() - 1 - k);
        order.upload(reversed);
        dev.reorder(order.data());
        ParticleFields again;
        dev.download(again);
        EXPECT_EQ(again.get<std::int64_t>(fieldName::id)[0], std::int64_t(1000 + kept.back()));
    }
}
}
