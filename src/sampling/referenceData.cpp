#include "referenceData.H"
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace sph
{
namespace
{
std::string trim(const std::string& s)
{
    const std::size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> cells(const std::string& line)
{
    std::vector<std::string> c;
    std::size_t start = 0;
    while (true)
    {
        const std::size_t k = line.find(',', start);
        c.push_back(trim(line.substr(start, k == std::string::npos ? std::string::npos : k - start)));
        if (k == std::string::npos) return c;
        start = k + 1;
    }
}

bool isVariableChar(char c) { return std::isalnum((unsigned char)c) || c == '_'; }
}

std::string expandPath(const std::string& text, const std::string& caseDir, const Dictionary& dict,
                       const std::string& key)
{
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i)
    {
        if (text[i] != '$') { out += text[i]; continue; }
        std::string name;
        if (i + 1 < text.size() && text[i + 1] == '{')
        {
            const std::size_t close = text.find('}', i + 2);
            if (close == std::string::npos) dict.fail(key, "unclosed '${' in '" + text + "'");
            name = text.substr(i + 2, close - i - 2);
            i = close;
        }
        else
        {
            std::size_t j = i + 1;
            while (j < text.size() && isVariableChar(text[j])) ++j;
            name = text.substr(i + 1, j - i - 1);
            i = j - 1;
        }
        if (name.empty()) dict.fail(key, "'$' without a variable name in '" + text + "'");
        if (name == "FOAM_CASE" || name == "SPH_CASE") { out += caseDir; continue; }
        const char* value = std::getenv(name.c_str());
        if (!value)
            dict.fail(key, "environment variable '" + name + "' in '" + text +
                               "' is not set (source etc/bashrc for SPH_PROJECT_DIR)");
        out += value;
    }
    std::filesystem::path p(out);
    if (p.is_relative()) p = std::filesystem::path(caseDir) / p;
    return p.lexically_normal().string();
}

ReferenceSpec readReferenceSpec(const Dictionary& d, const std::string& caseDir)
{
    d.checkKeywords({"file", "xColumn", "yColumn", "column", "xScale", "yScale", "title", "select"});
    ReferenceSpec r;
    r.where = d.where();
    r.file = expandPath(d.getWord("file"), caseDir, d, "file");
    r.xColumn = d.getWord("xColumn");
    r.yColumn = d.getWord("yColumn");
    r.column = d.getWordOr("column", "");
    r.xScale = d.getScalarOr("xScale", 1.0);
    r.yScale = d.getScalarOr("yScale", 1.0);
    r.title = d.getWordOr("title", std::filesystem::path(r.file).filename().string());
    if (d.found("select"))
    {
        const Dictionary& sel = d.subDict("select");
        for (const std::string& column : sel.keys()) r.select.emplace_back(column, sel.getWord(column));
    }
    return r;
}

Curve readReferenceCsv(const std::string& path, const std::string& xColumn, const std::string& yColumn,
                       const SourceLocation& requestedAt,
                       const std::vector<std::pair<std::string, std::string>>& select)
{
    std::vector<int> selectColumn(select.size(), -1);
    std::ifstream in(path);
    if (!in)
        throw FatalError("Missing reference file", "cannot open reference file '" + path + "'", requestedAt);
    std::vector<std::string> header;
    int ix = -1, iy = -1;
    Curve c;
    std::string line;
    for (int lineNo = 1; std::getline(in, line); ++lineNo)
    {
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        const SourceLocation here{path, lineNo, lineNo};
        std::vector<std::string> row = cells(t);
        if (header.empty())
        {
            header = row;
            std::string list;
            for (std::size_t k = 0; k < header.size(); ++k)
            {
                if (header[k].empty())
                    throw FatalError("Malformed reference file", "empty column name in the header line", here);
                if (header[k] == xColumn) ix = int(k);
                if (header[k] == yColumn) iy = int(k);
                for (std::size_t q = 0; q < select.size(); ++q)
                    if (header[k] == select[q].first) selectColumn[q] = int(k);
                list += " " + header[k];
            }
            for (std::size_t q = 0; q < select.size(); ++q)
                if (selectColumn[q] < 0)
                    throw FatalError("Unknown reference column",
                                     "reference file '" + path + "' has no column '" + select[q].first +
                                         "' to select rows by; its columns are:" + list,
                                     requestedAt);
            if (ix < 0 || iy < 0)
                throw FatalError("Unknown reference column",
                                 "reference file '" + path + "' has no column '" + (ix < 0 ? xColumn : yColumn) +
                                     "'; its columns are:" + list,
                                 requestedAt);
            continue;
        }
        if (row.size() != header.size())
            throw FatalError("Malformed reference file",
                             "line has " + std::to_string(row.size()) + " cells, the header " +
                                 std::to_string(header.size()) + " (an empty cell is written as nothing between commas)",
                             here);
        bool selected = true;
        for (std::size_t q = 0; q < select.size(); ++q)
            selected = selected && row[std::size_t(selectColumn[q])] == select[q].second;
        if (!selected) continue;
        double v[2];
        bool missing = false;
        const int cols[2] = {ix, iy};
        for (int k = 0; k < 2; ++k)
        {
            const std::string& cell = row[std::size_t(cols[k])];
            if (cell.empty()) { missing = true; continue; }
            char* end = nullptr;
            v[k] = std::strtod(cell.c_str(), &end);
            if (*end != '\0' || !std::isfinite(v[k]))
                throw FatalError("Malformed reference file",
                                 "column '" + header[std::size_t(cols[k])] + "': '" + cell + "' is not a number", here);
        }
        if (missing) continue;
        c.x.push_back(v[0]);
        c.y.push_back(v[1]);
    }
    if (header.empty())
        throw FatalError("Malformed reference file", "no header line of column names in '" + path + "'",
                         SourceLocation{path});
    if (c.x.empty())
        throw FatalError("Empty reference curve", "reference file '" + path + "' has no row with both '" + xColumn +
                                                      "' and '" + yColumn + "'",
                         SourceLocation{path});
    return c;
}
}
