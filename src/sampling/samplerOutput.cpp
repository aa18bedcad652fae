#include "samplerOutput.H"
#include "caseIO/atomicFile.H"
#include "sphCore/fatalError.H"
#include <cstdio>
#include <cstdlib>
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

SampledSeries readSamplerData(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw FatalError("Cannot read file", "cannot open '" + path + "'", SourceLocation{path});
    SampledSeries series;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line))
    {
        ++lineNumber;
        if (line.empty()) continue;
        std::istringstream words(line[0] == '#' ? line.substr(1) : line);
        if (line[0] == '#')
        {
            std::string first, w;
            words >> first;
            if (first != "Time") continue;
            series.columns.clear();
            while (words >> w) series.columns.push_back(w);
            continue;
        }
        std::vector<double> values;
        std::string w;
        while (words >> w)
        {
            char* end = nullptr;
            const double v = std::strtod(w.c_str(), &end);
            if (end == w.c_str() || *end != '\0')
                throw FatalError("Bad sampler data", "'" + w + "' is not a number",
                                 SourceLocation{path, lineNumber, lineNumber});
            values.push_back(v);
        }
        if (values.size() != series.columns.size() + 1)
            throw FatalError("Bad sampler data", "a row of " + std::to_string(values.size()) +
                             " values; the header names Time and " + std::to_string(series.columns.size()) +
                             " columns", SourceLocation{path, lineNumber, lineNumber});
        series.times.push_back(values[0]);
        series.rows.emplace_back(values.begin() + 1, values.end());
    }
    return series;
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
