#include "samplerOutput.H"
#include "caseIO/atomicFile.H"
#include "sphCore/fatalError.H"
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace sph
{
std::string samplerOutputDir(const std::string& caseDir, const std::string& name)
{
    return (fs::path(caseDir) / "postProcessing" / name).string();
}

std::string samplerDataPath(const std::string& caseDir, const std::string& name, const std::string& startTimeName)
{
    return (fs::path(samplerOutputDir(caseDir, name)) / startTimeName / (name + ".dat")).string();
}

void writeTextFile(const std::string& path, const std::string& text)
{
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    const std::string tmp = tempPathOf(path);
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.flush();
        if (!out)
        {
            discardTempFile(tmp);
            throw FatalError("Cannot write file", "cannot write '" + path + "'", SourceLocation{path});
        }
    }
    commitTempFile(tmp, path);
}

void writeSamplerData(const std::string& path, const Sampler& sampler, const SampledSeries& series)
{
    std::ostringstream os;
    os << "# Sampler " << sampler.name() << " (type " << sampler.type() << ")\n";
    for (const std::string& line : sampler.description()) os << "# " << line << "\n";
    char buf[64];
    std::snprintf(buf, sizeof buf, "# %-14s", "Time");
    os << buf;
    for (const std::string& c : series.columns)
    {
        std::snprintf(buf, sizeof buf, " %-16s", c.c_str());
        os << buf;
    }
    os << "\n";
    for (std::size_t r = 0; r < series.times.size(); ++r)
    {
        std::snprintf(buf, sizeof buf, "%-16.9g", series.times[r]);
        os << buf;
        for (double v : series.rows[r])
        {
            std::snprintf(buf, sizeof buf, " %-16.9g", v);
            os << buf;
        }
        os << "\n";
    }
    writeTextFile(path, os.str());
}
}
