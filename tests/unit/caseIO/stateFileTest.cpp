#include "caseIO/stateFile.H"
#include "scratchDirectory.H"
#include <gtest/gtest.h>
#include <hdf5.h>
#include <algorithm>
#include <cmath>
#include <functional>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

namespace fs = std::filesystem;
using namespace sph;

namespace
{
// random bit patterns, floats re-drawn while NaN (keeps inf, -0, denormals)
template <class T> void fillRandom(FieldArray& f, std::mt19937_64& rng)
{
    T* v = f.data<T>();
    for (std::size_t i = 0; i < f.bytes.size() / sizeof(T); ++i)
    {
        do
        {
            const std::uint64_t bits = rng();
            std::memcpy(&v[i], &bits, sizeof(T));
        } while (v[i] != v[i]);
    }
}

void fillRandom(FieldArray& f, std::mt19937_64& rng)
{
    switch (f.type)
    {
        case FieldType::int8: fillRandom<std::int8_t>(f, rng); break;
        case FieldType::int32: fillRandom<std::int32_t>(f, rng); break;
        case FieldType::int64: fillRandom<std::int64_t>(f, rng); break;
        case FieldType::float32: fillRandom<float>(f, rng); break;
        case FieldType::float64: fillRandom<double>(f, rng); break;
    }
}

const FieldType allTypes[] = {FieldType::int8, FieldType::int32, FieldType::int64, FieldType::float32,
                              FieldType::float64};

// every type with 1, 3 and 6 components, random contents
ParticleFields randomState(std::size_t n)
{
    ParticleFields p(n);
    std::mt19937_64 rng(20240611);
    for (FieldType t : allTypes)
        for (int c : {1, 3, 6})
            fillRandom(p.addRaw(std::string(fieldTypeName(t)) + "x" + std::to_string(c), t, c), rng);
    return p;
}

StateMetadata someMetadata()
{
    StateMetadata m;
    m.time = 0.1 + 0.2;
    m.timeIndex = 1234567890123L;
    m.deltaT = 1.0 / 3.0 * 1e-5;
    m.attributes = {{"precision", "single"}, {"backend", "cpu"}, {"case", "dam break"}, {"note", ""}};
    return m;
}

void expectErrorNaming(const std::function<void()>& f, const std::string& file, const std::string& also = "")
{
    try
    {
        f();
        FAIL() << "no FatalError";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(also), std::string::npos) << e.what();
    }
}

std::vector<std::string> filesIn(const fs::path& dir)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}
}

TEST(StateFile, roundTripIsBitExactForEveryTypeAndComponentCount)
{
    test::ScratchDirectory dir("roundTrip");
    const ParticleFields written = randomState(37);
    const StateMetadata meta = someMetadata();
    writeState(dir / "particles.h5", written, meta);

    StateMetadata readMeta;
    const ParticleFields read = readState(dir / "particles.h5", &readMeta);
    EXPECT_TRUE(read.identical(written));
    ASSERT_EQ(read.fields().size(), written.fields().size());
    for (std::size_t k = 0; k < read.fields().size(); ++k)
        EXPECT_EQ(read.fields()[k].name, written.fields()[k].name) << "field order is kept";
    EXPECT_EQ(readMeta.time, meta.time);
    EXPECT_EQ(readMeta.timeIndex, meta.timeIndex);
    EXPECT_EQ(readMeta.deltaT, meta.deltaT);
    EXPECT_EQ(readMeta.attributes, meta.attributes);
}

TEST(StateFile, roundTripOfAnEmptyState)
{
    test::ScratchDirectory dir("empty");
    ParticleFields written(0);
    written.add<float>("position", 3);
    written.add<std::int8_t>("kind");
    writeState(dir / "particles.h5", written, StateMetadata{});
    const ParticleFields read = readState(dir / "particles.h5", nullptr);
    EXPECT_EQ(read.count(), 0u);
    EXPECT_TRUE(read.identical(written));
}

TEST(StateFile, datasetsAreParticleMajorWithTheNativeType)
{
    test::ScratchDirectory dir("layout");
    ParticleFields p(4);
    float* x = p.add<float>("position", 3);
    std::int8_t* kind = p.add<std::int8_t>("kind");
    for (int i = 0; i < 4; ++i)
    {
        for (int k = 0; k < 3; ++k) x[k * 4 + i] = float(10 * i + k);
        kind[i] = std::int8_t(-i);
    }
    writeState(dir / "particles.h5", p, StateMetadata{});

    const hid_t file = H5Fopen((dir / "particles.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const hid_t ds = H5Dopen2(file, "/fields/position", H5P_DEFAULT);
    const hid_t space = H5Dget_space(ds);
    hsize_t dims[2] = {0, 0};
    ASSERT_EQ(H5Sget_simple_extent_ndims(space), 2);
    H5Sget_simple_extent_dims(space, dims, nullptr);
    EXPECT_EQ(dims[0], 4u);
    EXPECT_EQ(dims[1], 3u);
    const hid_t type = H5Dget_type(ds);
    EXPECT_GT(H5Tequal(type, H5T_IEEE_F32LE), 0);
    float rows[12];
    H5Dread(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows);
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(rows[i * 3 + k], float(10 * i + k)) << i << "," << k;
    const hid_t kds = H5Dopen2(file, "/fields/kind", H5P_DEFAULT);
    const hid_t ktype = H5Dget_type(kds);
    EXPECT_GT(H5Tequal(ktype, H5T_STD_I8LE), 0);
    H5Tclose(ktype);
    H5Dclose(kds);
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(ds);
    H5Fclose(file);
}

TEST(StateFile, infoListsFieldsWithoutReadingThem)
{
    test::ScratchDirectory dir("info");
    writeState(dir / "particles.h5", randomState(5), someMetadata());
    const StateInfo info = readStateInfo(dir / "particles.h5");
    EXPECT_EQ(info.count, 5u);
    ASSERT_EQ(info.fields.size(), 15u);
    EXPECT_EQ(info.fields[0].name, "int8x1");
    EXPECT_EQ(info.fields[0].type, FieldType::int8);
    EXPECT_EQ(info.fields[14].name, "float64x6");
    EXPECT_EQ(info.fields[14].type, FieldType::float64);
    EXPECT_EQ(info.fields[14].components, 6);
    EXPECT_EQ(info.meta.attributes.at("case"), "dam break");
}

TEST(StateFile, failedWriteKeepsTheOldFileAndLeavesNoTemporary)
{
    test::ScratchDirectory dir("failedWrite");
    const std::string path = dir / "particles.h5";
    const ParticleFields good = randomState(11);
    writeState(path, good, someMetadata());

    ParticleFields bad = randomState(11);
    bad.fields().push_back(bad.fields().front());  // same dataset twice: HDF5 fails mid-file
    expectErrorNaming([&] { writeState(path, bad, StateMetadata{}); }, path, "int8x1");

    EXPECT_EQ(filesIn(dir.path()), std::vector<std::string>{"particles.h5"});
    StateMetadata meta;
    EXPECT_TRUE(readState(path, &meta).identical(good));
    EXPECT_EQ(meta.timeIndex, someMetadata().timeIndex);
}

TEST(StateFile, writeIntoMissingDirectoryFailsCleanly)
{
    test::ScratchDirectory dir("missingDir");
    const std::string path = dir / "0.5/particles.h5";
    expectErrorNaming([&] { writeState(path, randomState(3), StateMetadata{}); }, path);
    EXPECT_TRUE(filesIn(dir.path()).empty());
}

TEST(StateFile, renameOntoADirectoryFailsAndRemovesTheTemporary)
{
    test::ScratchDirectory dir("renameFails");
    fs::create_directories(dir.path() / "particles.h5" / "blocker");
    expectErrorNaming([&] { writeState(dir / "particles.h5", randomState(3), StateMetadata{}); },
                      dir / "particles.h5");
    EXPECT_EQ(filesIn(dir.path()), std::vector<std::string>{"particles.h5"});
    EXPECT_TRUE(fs::is_directory(dir.path() / "particles.h5"));
}

TEST(StateFile, leftoverTemporaryOfAKilledRunIsReplaced)
{
    test::ScratchDirectory dir("leftover");
    std::ofstream(dir / "particles.h5.tmp") << "half a file";
    writeState(dir / "particles.h5", randomState(3), StateMetadata{});
    EXPECT_EQ(filesIn(dir.path()), std::vector<std::string>{"particles.h5"});
}

TEST(StateFile, inconsistentFieldOrReservedAttributeIsRejected)
{
    test::ScratchDirectory dir("reject");
    const std::string path = dir / "particles.h5";
    ParticleFields p = randomState(4);
    p.fields()[3].bytes.pop_back();
    expectErrorNaming([&] { writeState(path, p, StateMetadata{}); }, path, "int32x1");

    StateMetadata meta;
    meta.attributes["time"] = "noon";
    expectErrorNaming([&] { writeState(path, randomState(4), meta); }, path, "time");

    ParticleFields slash(2);
    slash.add<float>("a/b");
    expectErrorNaming([&] { writeState(path, slash, StateMetadata{}); }, path, "a/b");
    EXPECT_TRUE(filesIn(dir.path()).empty());
}

TEST(StateFile, readingAMissingFileNamesIt)
{
    test::ScratchDirectory dir("missing");
    const std::string path = dir / "0.1/particles.h5";
    expectErrorNaming([&] { readState(path, nullptr); }, path, "does not exist");
    expectErrorNaming([&] { readStateInfo(path); }, path, "does not exist");
}

TEST(StateFile, readingACorruptOrTruncatedFileNamesIt)
{
    test::ScratchDirectory dir("corrupt");
    const std::string text = dir / "text.h5";
    std::ofstream(text) << "this is not HDF5\n";
    expectErrorNaming([&] { readState(text, nullptr); }, text);

    const std::string cut = dir / "cut.h5";
    writeState(cut, randomState(1000), someMetadata());
    fs::resize_file(cut, fs::file_size(cut) / 2);
    expectErrorNaming([&] { readState(cut, nullptr); }, cut);
}

TEST(StateFile, missingRequiredFieldNamesFileAndField)
{
    test::ScratchDirectory dir("required");
    const std::string path = dir / "particles.h5";
    writeState(path, randomState(3), StateMetadata{});
    EXPECT_EQ(readState(path, nullptr, {"int8x1", "float64x3"}).count(), 3u);
    expectErrorNaming([&] { readState(path, nullptr, {"int8x1", "velocity"}); }, path, "'velocity'");
}

TEST(StateFile, hdf5FileThatIsNoStateIsRejected)
{
    test::ScratchDirectory dir("noState");
    const std::string bare = dir / "bare.h5";
    H5Fclose(H5Fcreate(bare.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    expectErrorNaming([&] { readState(bare, nullptr); }, bare, "particleCount");

    const std::string noFields = dir / "noFields.h5";
    writeState(noFields, randomState(2), StateMetadata{});
    const hid_t file = H5Fopen(noFields.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(H5Ldelete(file, "/fields", H5P_DEFAULT), 0);
    H5Fclose(file);
    expectErrorNaming([&] { readState(noFields, nullptr); }, noFields, "/fields");
}
