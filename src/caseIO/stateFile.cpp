#include "stateFile.H"
#include "atomicFile.H"
#include "hdf5Handle.H"
#include <cstdint>
#include <cstring>
#include <filesystem>

namespace sph
{
namespace
{
const char* const fieldsGroup = "fields";
const char* const reservedAttributes[] = {"particleCount", "time", "timeIndex", "deltaT"};

[[noreturn]] void fail(const std::string& path, const std::string& what)
{
    throw FatalError("State file error", what, SourceLocation{path});
}

void require(bool ok, const std::string& path, const std::string& what)
{
    if (!ok) fail(path, what);
}

hid_t memoryType(FieldType t)
{
    switch (t)
    {
        case FieldType::int8: return H5T_NATIVE_INT8;
        case FieldType::int32: return H5T_NATIVE_INT32;
        case FieldType::int64: return H5T_NATIVE_INT64;
        case FieldType::float32: return H5T_NATIVE_FLOAT;
        case FieldType::float64: return H5T_NATIVE_DOUBLE;
    }
    return H5T_NATIVE_DOUBLE;
}

hid_t fileType(FieldType t)
{
    switch (t)
    {
        case FieldType::int8: return H5T_STD_I8LE;
        case FieldType::int32: return H5T_STD_I32LE;
        case FieldType::int64: return H5T_STD_I64LE;
        case FieldType::float32: return H5T_IEEE_F32LE;
        case FieldType::float64: return H5T_IEEE_F64LE;
    }
    return H5T_IEEE_F64LE;
}

// component-major [k*n + i] <-> particle-major [i*c + k], elements of es bytes
std::vector<unsigned char> transpose(const unsigned char* in, std::size_t rows, std::size_t cols,
                                     std::size_t es)
{
    std::vector<unsigned char> out(rows * cols * es);
    for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t c = 0; c < cols; ++c)
            std::memcpy(out.data() + (c * rows + r) * es, in + (r * cols + c) * es, es);
    return out;
}

// ---- writing ----------------------------------------------------------------

void writeNumberAttribute(hid_t loc, const char* name, hid_t ftype, hid_t mtype, const void* value,
                          const std::string& path)
{
    Hdf5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Hdf5Handle attr(H5Acreate2(loc, name, ftype, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    require(attr.valid() && H5Awrite(attr.get(), mtype, value) >= 0, path,
            std::string("cannot write attribute '") + name + "'");
}

void writeStringAttribute(hid_t loc, const std::string& name, const std::string& value,
                          const std::string& path)
{
    Hdf5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), value.size() + 1);
    H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
    Hdf5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Hdf5Handle attr(H5Acreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                    H5Aclose);
    require(attr.valid() && H5Awrite(attr.get(), type.get(), value.c_str()) >= 0, path,
            "cannot write attribute '" + name + "'");
}

void writeField(hid_t group, const FieldArray& f, std::size_t n, const std::string& path)
{
    const hsize_t dims[2] = {hsize_t(n), hsize_t(f.components)};
    Hdf5Handle space(H5Screate_simple(f.components == 1 ? 1 : 2, dims, nullptr), H5Sclose);
    Hdf5Handle ds(H5Dcreate2(group, f.name.c_str(), fileType(f.type), space.get(), H5P_DEFAULT,
                             H5P_DEFAULT, H5P_DEFAULT),
                  H5Dclose);
    require(ds.valid(), path, "cannot create dataset '/fields/" + f.name + "'");
    const std::vector<unsigned char> rows =
        f.components == 1 ? f.bytes : transpose(f.bytes.data(), f.components, n, fieldTypeSize(f.type));
    require(H5Dwrite(ds.get(), memoryType(f.type), H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()) >= 0,
            path, "cannot write dataset '/fields/" + f.name + "'");
}

void validate(const ParticleFields& fields, const StateMetadata& meta, const std::string& path)
{
    for (const auto& f : fields.fields())
    {
        require(!f.name.empty() && f.name.find('/') == std::string::npos && f.name != ".", path,
                "field name '" + f.name + "' is not a valid dataset name (empty, '.' or containing '/')");
        require(f.components >= 1 &&
                    f.bytes.size() == f.components * fields.count() * fieldTypeSize(f.type),
                path, "field '" + f.name + "' does not hold " + std::to_string(fields.count()) +
                          " particles of " + std::to_string(f.components) + " components");
    }
    for (const auto& a : meta.attributes)
        for (const char* r : reservedAttributes)
            require(a.first != r, path, "metadata attribute '" + a.first + "' is a reserved name");
}

void writeFile(const std::string& tmp, const ParticleFields& fields, const StateMetadata& meta,
               const std::string& path)
{
    Hdf5Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    require(file.valid(), path, "cannot create '" + tmp + "'");
    const std::int64_t count = std::int64_t(fields.count()), timeIndex = meta.timeIndex;
    writeNumberAttribute(file.get(), "particleCount", H5T_STD_I64LE, H5T_NATIVE_INT64, &count, path);
    writeNumberAttribute(file.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &meta.time, path);
    writeNumberAttribute(file.get(), "timeIndex", H5T_STD_I64LE, H5T_NATIVE_INT64, &timeIndex, path);
    writeNumberAttribute(file.get(), "deltaT", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &meta.deltaT, path);
    for (const auto& a : meta.attributes) writeStringAttribute(file.get(), a.first, a.second, path);
    {
        Hdf5Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
        H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
        Hdf5Handle group(H5Gcreate2(file.get(), fieldsGroup, H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                         H5Gclose);
        require(group.valid(), path, "cannot create group '/fields'");
        for (const auto& f : fields.fields()) writeField(group.get(), f, fields.count(), path);
    }
    require(file.close(), path, "cannot close (flush) '" + tmp + "'");
}

// ---- reading ----------------------------------------------------------------

Hdf5Handle openFile(const std::string& path)
{
    silenceHdf5Errors();
    require(std::filesystem::is_regular_file(path), path, "state file '" + path + "' does not exist");
    Hdf5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    require(file.valid(), path, "'" + path + "' is not a readable HDF5 file");
    return file;
}

template <class T>
T readNumberAttribute(hid_t loc, const char* name, hid_t mtype, const std::string& path)
{
    T value{};
    Hdf5Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    require(attr.valid() && H5Aread(attr.get(), mtype, &value) >= 0, path,
            "'" + path + "' has no readable attribute '" + name + "'");
    return value;
}

herr_t collectName(hid_t, const char* name, const H5A_info_t*, void* names)
{
    static_cast<std::vector<std::string>*>(names)->push_back(name);
    return 0;
}

bool isReserved(const std::string& name)
{
    for (const char* r : reservedAttributes)
        if (name == r) return true;
    return false;
}

std::string readStringAttribute(hid_t attr, hid_t type, const std::string& name, const std::string& path)
{
    if (H5Tis_variable_str(type) > 0)
    {
        Hdf5Handle mtype(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(mtype.get(), H5T_VARIABLE);
        char* s = nullptr;
        require(H5Aread(attr, mtype.get(), &s) >= 0, path, "cannot read attribute '" + name + "'");
        std::string value = s ? s : "";
        H5free_memory(s);
        return value;
    }
    std::vector<char> buf(H5Tget_size(type) + 1, '\0');
    require(H5Aread(attr, type, buf.data()) >= 0, path, "cannot read attribute '" + name + "'");
    return std::string(buf.data());
}

StateMetadata readMetadata(hid_t file, const std::string& path)
{
    StateMetadata meta;
    meta.time = readNumberAttribute<double>(file, "time", H5T_NATIVE_DOUBLE, path);
    meta.timeIndex = long(readNumberAttribute<std::int64_t>(file, "timeIndex", H5T_NATIVE_INT64, path));
    meta.deltaT = readNumberAttribute<double>(file, "deltaT", H5T_NATIVE_DOUBLE, path);
    std::vector<std::string> names;
    require(H5Aiterate2(file, H5_INDEX_NAME, H5_ITER_INC, nullptr, collectName, &names) >= 0, path,
            "cannot list the attributes of '" + path + "'");
    for (const auto& name : names)
    {
        if (isReserved(name)) continue;
        Hdf5Handle attr(H5Aopen(file, name.c_str(), H5P_DEFAULT), H5Aclose);
        Hdf5Handle type(H5Aget_type(attr.get()), H5Tclose);
        if (H5Tget_class(type.get()) == H5T_STRING)
            meta.attributes[name] = readStringAttribute(attr.get(), type.get(), name, path);
    }
    return meta;
}

FieldType fieldTypeOfDataset(hid_t ds, const std::string& where, const std::string& path)
{
    Hdf5Handle type(H5Dget_type(ds), H5Tclose);
    const H5T_class_t cls = H5Tget_class(type.get());
    const std::size_t size = H5Tget_size(type.get());
    if (cls == H5T_INTEGER && H5Tget_sign(type.get()) == H5T_SGN_2)
    {
        if (size == 1) return FieldType::int8;
        if (size == 4) return FieldType::int32;
        if (size == 8) return FieldType::int64;
    }
    if (cls == H5T_FLOAT)
    {
        if (size == 4) return FieldType::float32;
        if (size == 8) return FieldType::float64;
    }
    fail(path, "dataset '" + where + "' has an unsupported type; expected signed int8, int32, "
                                     "int64 or float32, float64");
}

struct OpenField
{
    FieldInfo info;
    Hdf5Handle ds;
};

OpenField openField(hid_t group, const std::string& name, std::size_t count, const std::string& path)
{
    const std::string where = "/fields/" + name;
    OpenField f{{name, FieldType::float64, 1}, Hdf5Handle(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose)};
    require(f.ds.valid(), path, "'" + where + "' is not a readable dataset");
    f.info.type = fieldTypeOfDataset(f.ds.get(), where, path);
    Hdf5Handle space(H5Dget_space(f.ds.get()), H5Sclose);
    hsize_t dims[2] = {0, 1};
    const int rank = H5Sget_simple_extent_ndims(space.get());
    require(rank == 1 || rank == 2, path, "dataset '" + where + "' must have shape (N) or (N, components)");
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    require(dims[0] == count && dims[1] >= 1, path,
            "dataset '" + where + "' holds " + std::to_string(dims[0]) + " rows, the file's particleCount is " +
                std::to_string(count));
    f.info.components = int(dims[1]);
    return f;
}

// names of the datasets under /fields, in creation order when the file tracks it
std::vector<std::string> fieldNames(hid_t group, const std::string& path)
{
    Hdf5Handle gcpl(H5Gget_create_plist(group), H5Pclose);
    unsigned flags = 0;
    H5Pget_link_creation_order(gcpl.get(), &flags);
    const H5_index_t index = (flags & H5P_CRT_ORDER_INDEXED) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
    H5G_info_t info;
    require(H5Gget_info(group, &info) >= 0, path, "cannot list '/fields'");
    std::vector<std::string> names;
    for (hsize_t i = 0; i < info.nlinks; ++i)
    {
        const ssize_t len = H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
        require(len >= 0, path, "cannot list '/fields'");
        std::vector<char> buf(std::size_t(len) + 1, '\0');
        H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, i, buf.data(), buf.size(), H5P_DEFAULT);
        names.emplace_back(buf.data());
    }
    return names;
}

Hdf5Handle openFieldsGroup(hid_t file, const std::string& path)
{
    Hdf5Handle group(H5Gopen2(file, fieldsGroup, H5P_DEFAULT), H5Gclose);
    require(group.valid(), path, "'" + path + "' has no group '/fields'");
    return group;
}

std::size_t readCount(hid_t file, const std::string& path)
{
    const auto n = readNumberAttribute<std::int64_t>(file, "particleCount", H5T_NATIVE_INT64, path);
    require(n >= 0, path, "negative particleCount in '" + path + "'");
    return std::size_t(n);
}
}

void writeState(const std::string& path, const ParticleFields& fields, const StateMetadata& meta)
{
    silenceHdf5Errors();
    validate(fields, meta, path);
    const std::string tmp = tempPathOf(path);
    try
    {
        writeFile(tmp, fields, meta, path);
    }
    catch (...)
    {
        discardTempFile(tmp);
        throw;
    }
    commitTempFile(tmp, path);
}

StateInfo readStateInfo(const std::string& path)
{
    Hdf5Handle file = openFile(path);
    StateInfo info;
    info.count = readCount(file.get(), path);
    info.meta = readMetadata(file.get(), path);
    Hdf5Handle group = openFieldsGroup(file.get(), path);
    for (const auto& name : fieldNames(group.get(), path))
        info.fields.push_back(openField(group.get(), name, info.count, path).info);
    return info;
}

ParticleFields readState(const std::string& path, StateMetadata* meta,
                         const std::vector<std::string>& required)
{
    Hdf5Handle file = openFile(path);
    ParticleFields fields(readCount(file.get(), path));
    if (meta) *meta = readMetadata(file.get(), path);
    Hdf5Handle group = openFieldsGroup(file.get(), path);
    for (const auto& name : fieldNames(group.get(), path))
    {
        OpenField f = openField(group.get(), name, fields.count(), path);
        FieldArray& a = fields.addRaw(name, f.info.type, f.info.components);
        std::vector<unsigned char> rows(a.bytes.size());
        require(H5Dread(f.ds.get(), memoryType(a.type), H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()) >= 0,
                path, "cannot read dataset '/fields/" + name + "'");
        a.bytes = a.components == 1 ? std::move(rows)
                                    : transpose(rows.data(), fields.count(), a.components, fieldTypeSize(a.type));
    }
    for (const auto& name : required)
        require(fields.has(name), path, "'" + path + "' has no field '" + name + "' (dataset /fields/" + name + ")");
    return fields;
}
}
