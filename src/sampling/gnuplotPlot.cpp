#include "gnuplotPlot.H"
#include "samplerOutput.H"
#include "sphCore/fatalError.H"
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
// a gnuplot single-quoted string ('' stands for ')
std::string gpQuoted(const std::string& s)
{
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
    return q + "'";
}

// a shell single-quoted word
std::string shQuoted(const std::string& s)
{
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string number(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}
}

std::string gnuplotExecutable() { return SPH_GNUPLOT_EXECUTABLE; }

void plotPng(const PlotRequest& req)
{
    const std::string exe = gnuplotExecutable();
    if (exe.empty())
        throw FatalError("gnuplot not found", "-plot needs gnuplot, which was not found when the suite was "
                                              "configured (install gnuplot-nox and re-run cmake)");
    const std::string stem = (fs::path(req.png).parent_path() / fs::path(req.png).stem()).string();
    const std::string script = stem + ".gp", log = stem + ".gnuplot.log";
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1000,700 noenhanced font 'sans,11'\n"
       << "set output " << gpQuoted(req.png) << "\n"
       << "set title " << gpQuoted(req.title) << "\n"
       << "set xlabel " << gpQuoted(req.xLabel) << "\n"
       << "set ylabel " << gpQuoted(req.yLabel) << "\n"
       << "set grid\nset key left top\nplot ";
    for (std::size_t k = 0; k < req.series.size(); ++k)
    {
        const PlotSeries& s = req.series[k];
        gp << (k ? ", \\\n     " : "") << gpQuoted(s.dataFile) << " using ($" << s.xColumn << "*" << number(s.xScale)
           << "):($" << s.yColumn << "*" << number(s.yScale) << ") with "
           << (s.points ? "points pt 7 ps 1.2" : "linespoints pt 6 ps 0.6 lw 2") << " title " << gpQuoted(s.title);
    }
    gp << "\n";
    writeTextFile(script, gp.str());
    std::error_code ec;
    fs::remove(req.png, ec);
    const int rc = std::system((shQuoted(exe) + " " + shQuoted(script) + " > " + shQuoted(log) + " 2>&1").c_str());
    std::ifstream logIn(log);
    const std::string output((std::istreambuf_iterator<char>(logIn)), std::istreambuf_iterator<char>());
    fs::remove(log, ec);
    const bool made = fs::is_regular_file(req.png, ec) && fs::file_size(req.png, ec) > 0;
    if (rc != 0 || !made)
        throw FatalError("Plot failed", "gnuplot " + script + " (exit " + std::to_string(rc) + ") did not write " +
                                            req.png + (output.empty() ? "" : ":\n" + output),
                         SourceLocation{script});
}
}
