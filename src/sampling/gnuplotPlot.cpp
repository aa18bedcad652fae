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

std::string gnuplotQuoted(const std::string& s)
{
    std::string q = "'";
    for (char c : s)
        q += c == '\'' ? std::string("''") : c == '\n' ? std::string("'.\"\\n\".'") : std::string(1, c);
    return q + "'";
}

void runGnuplotScript(const std::string& script, const std::string& png)
{
    const std::string exe = gnuplotExecutable();
    if (exe.empty())
        throw FatalError("gnuplot not found", "-plot needs gnuplot, which was not found when the suite was "
                                              "configured (install gnuplot-nox and re-run cmake)");
    const std::string log = (fs::path(script).parent_path() / fs::path(script).stem()).string() + ".gnuplot.log";
    std::error_code ec;
    fs::remove(png, ec);
    const int rc = std::system((shQuoted(exe) + " " + shQuoted(script) + " > " + shQuoted(log) + " 2>&1").c_str());
    std::ifstream logIn(log);
    const std::string output((std::istreambuf_iterator<char>(logIn)), std::istreambuf_iterator<char>());
    fs::remove(log, ec);
    if (rc != 0 || !fs::is_regular_file(png, ec) || fs::file_size(png, ec) == 0)
        throw FatalError("Plot failed", "gnuplot " + script + " (exit " + std::to_string(rc) + ") did not write " +
                                            png + (output.empty() ? "" : ":\n" + output),
                         SourceLocation{script});
}

void plotPng(const PlotRequest& req)
{
    const std::string stem = (fs::path(req.png).parent_path() / fs::path(req.png).stem()).string();
    const std::string script = stem + ".gp";
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1000,700 noenhanced font 'sans,11'\n"
       << "set output " << gnuplotQuoted(req.png) << "\n"
       << "set title " << gnuplotQuoted(req.title) << "\n"
       << "set xlabel " << gnuplotQuoted(req.xLabel) << "\n"
       << "set ylabel " << gnuplotQuoted(req.yLabel) << "\n"
       << "set grid\nset key left top\nplot ";
    for (std::size_t k = 0; k < req.series.size(); ++k)
    {
        const PlotSeries& s = req.series[k];
        gp << (k ? ", \\\n     " : "") << gnuplotQuoted(s.dataFile) << " using ($" << s.xColumn << "*" << number(s.xScale)
           << "):($" << s.yColumn << "*" << number(s.yScale) << ") with "
           << (s.points ? "points pt 7 ps 1.2" : "linespoints pt 6 ps 0.6 lw 2") << " title " << gnuplotQuoted(s.title);
    }
    gp << "\n";
    writeTextFile(script, gp.str());
    runGnuplotScript(script, req.png);
}
}
