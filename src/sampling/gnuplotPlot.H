// PNG plots through gnuplot (pngcairo terminal, runs headless). The script is
// kept next to the picture (<png minus .png>.gp) so a plot can be redrawn or
// restyled by hand. The gnuplot used is the one found at configure time.
#pragma once
#include <string>
#include <vector>

namespace sph
{
struct PlotSeries
{
    std::string dataFile;      // whitespace-separated columns, '#' comments
    int xColumn = 1, yColumn = 2;  // 1-based columns of dataFile
    double xScale = 1, yScale = 1;
    std::string title;
    bool points = false;       // points only (reference data), else lines with points
};

struct PlotRequest
{
    std::string png;           // output file
    std::string title, xLabel, yLabel;
    std::vector<PlotSeries> series;
};

// gnuplot found at configure time ("" if none)
std::string gnuplotExecutable();

// Writes the script and runs gnuplot; FatalError if gnuplot is missing, fails
// (its output is in the message), or leaves no non-empty PNG.
void plotPng(const PlotRequest& request);

// A gnuplot single-quoted string ('' stands for '); a newline in s becomes a line
// break (the string expression 'a'."\n".'b').
std::string gnuplotQuoted(const std::string& s);

// Runs gnuplot on a script file that draws png, with plotPng's checks and errors.
void runGnuplotScript(const std::string& script, const std::string& png);
}
