#include "xdmfSeries.H"
#include "atomicFile.H"
#include "stateFile.H"
#include "timeDirectories.H"
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace sph
{
namespace
{
std::string xmlEscape(const std::string& s)
{
    std::string out;
    for (char c : s)
    {
        switch (c)
        {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += c;
        }
    }
    return out;
}

// NumberType and Precision of an XDMF DataItem
std::string xdmfNumber(FieldType t)
{
    switch (t)
    {
        case FieldType::int8: return "NumberType=\"Char\" Precision=\"1\"";
        case FieldType::int32: return "NumberType=\"Int\" Precision=\"4\"";
        case FieldType::int64: return "NumberType=\"Int\" Precision=\"8\"";
        case FieldType::float32: return "NumberType=\"Float\" Precision=\"4\"";
        case FieldType::float64: return "NumberType=\"Float\" Precision=\"8\"";
    }
    return "";
}

const char* attributeType(int components)
{
    switch (components)
    {
        case 1: return "Scalar";
        case 3: return "Vector";
        // 6 components (symmetric tensors, stored xx yy zz xy yz xz like VTK's
        // symmetric tensors): "Tensor6" makes ParaView 5.11's XDMF Reader drop
        // the array and every later one, "Matrix" gives a 6-component array
        case 9: return "Tensor";
        default: return "Matrix";
    }
}

// shortest decimal that reads back as exactly t
std::string timeString(double t)
{
    char buf[32];
    for (int digits = 15; digits <= 17; ++digits)
    {
        std::snprintf(buf, sizeof(buf), "%.*g", digits, t);
        if (std::strtod(buf, nullptr) == t) break;
    }
    return buf;
}

void writeDataItem(std::ostream& os, const FieldInfo& f, std::size_t count, const std::string& h5)
{
    os << "          <DataItem Format=\"HDF\" " << xdmfNumber(f.type) << " Dimensions=\"" << count;
    if (f.components > 1) os << ' ' << f.components;
    os << "\">" << xmlEscape(h5) << ":/fields/" << xmlEscape(f.name) << "</DataItem>\n";
}

void writeGrid(std::ostream& os, const std::string& timeName, const std::string& h5, const StateInfo& info,
               const std::string& statePath)
{
    const FieldInfo* position = nullptr;
    for (const auto& f : info.fields)
        if (f.name == fieldName::position && f.components == 3) position = &f;
    if (!position)
        throw FatalError("Bad state file", "'" + statePath + "' has no 3-component field 'position' "
                         "to place the particles", SourceLocation{statePath});

    os << "      <Grid Name=\"" << xmlEscape(timeName) << "\" GridType=\"Uniform\">\n"
       << "        <Time Value=\"" << timeString(info.meta.time) << "\"/>\n"
       << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << info.count
       << "\" NodesPerElement=\"1\"/>\n"
       << "        <Geometry GeometryType=\"XYZ\">\n";
    writeDataItem(os, *position, info.count, h5);
    os << "        </Geometry>\n";
    for (const auto& f : info.fields)
    {
        os << "        <Attribute Name=\"" << xmlEscape(f.name) << "\" AttributeType=\""
           << attributeType(f.components) << "\" Center=\"Node\">\n";
        writeDataItem(os, f, info.count, h5);
        os << "        </Attribute>\n";
    }
    os << "      </Grid>\n";
}
}

void writeXdmfSeries(const std::string& caseDir, const std::string& fileName)
{
    const fs::path xdmf = fs::path(caseDir) / fileName;
    const fs::path base = fs::absolute(xdmf).parent_path();
    const auto times = listTimes(caseDir);
    if (times.empty())
        throw FatalError("No time directories", "case directory '" + caseDir + "' has no time folder holding " +
                         stateFileName + " to index in '" + xdmf.string() + "'", SourceLocation{caseDir});

    std::ostringstream os;
    os << "<?xml version=\"1.0\" ?>\n"
       << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
       << "<Xdmf Version=\"2.0\">\n"
       << "  <Domain>\n"
       << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& t : times)
    {
        const std::string statePath = stateFilePath(caseDir, t.second);
        const std::string h5 = fs::absolute(statePath).lexically_relative(base).generic_string();
        writeGrid(os, t.second, h5, readStateInfo(statePath), statePath);
    }
    os << "    </Grid>\n"
       << "  </Domain>\n"
       << "</Xdmf>\n";

    const std::string path = xdmf.string(), tmp = tempPathOf(path);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << os.str();
        out.close();
        if (!out)
        {
            discardTempFile(tmp);
            throw FatalError("Cannot write file", "writing '" + tmp + "' failed", SourceLocation{path});
        }
    }
    commitTempFile(tmp, path);
}

std::string xdmfFileName(const std::string& caseDir)
{
    std::filesystem::path p = std::filesystem::absolute(caseDir).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();  // "dir/" and "." end in a separator
    const std::string n = p.filename().string();
    return (n.empty() ? std::string("case") : n) + ".xdmf";
}
}
