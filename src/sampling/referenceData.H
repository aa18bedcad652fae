// Reference (measured or analytic) curves for probeHistory, from CSV files:
// '#' lines and blank lines are comments; the first other line is the header
// of comma-separated column names; every further line is a row of
// comma-separated numbers with exactly one cell per column, where an empty
// cell is a missing value (a curve that needs it skips the row).
//
// In a sampler dictionary:
//   reference
//   {
//       file    "$FOAM_CASE/constant/validation/martin_moyce.csv";
//       xColumn T;  yColumn Z;          // CSV columns of the reference curve
//       column  x;                      // sampled column mapped to y (default: the first)
//       xScale  #eval{ sqrt(2*9.81/0.05715) };   // sampled time * xScale -> reference x
//       yScale  #eval{ 1/0.05715 };              // sampled column * yScale -> reference y
//       title   "Martin & Moyce (1952)";         // legend (default: the file name)
//       select  { component x; }                 // optional: only the rows whose cell in
//   }                                            // column 'component' is the text 'x'
// file: $VAR and ${VAR} are environment variables, $FOAM_CASE and $SPH_CASE
// the case directory; a relative path is relative to the case directory.
#pragma once
#include "dictionary/dictionary.H"
#include "sphCore/fatalError.H"
#include <string>
#include <utility>
#include <vector>

namespace sph
{
struct Curve
{
    std::vector<double> x, y;
};

struct ReferenceSpec
{
    std::string file;              // expanded path
    std::string xColumn, yColumn;  // CSV columns
    std::string column;            // sampled column ("" = the first)
    double xScale = 1, yScale = 1;
    std::string title;
    std::vector<std::pair<std::string, std::string>> select;  // (column, text) every used row matches
    SourceLocation where;          // the reference entry of the dictionary
};

// The reference sub-dictionary (keywords checked); FatalError at the entry
// for an unset environment variable.
ReferenceSpec readReferenceSpec(const Dictionary& reference, const std::string& caseDir);

// $VAR/${VAR} expansion as described above; `fail` locates the error.
std::string expandPath(const std::string& text, const std::string& caseDir, const Dictionary& dict,
                       const std::string& key);

// The (xColumn, yColumn) curve of a CSV file. Missing file: FatalError at
// requestedAt; malformed line (wrong number of cells, a cell that is not a
// number, no header): FatalError at file:line; unknown column: FatalError at
// requestedAt listing the file's columns. With `select`, only the rows whose
// cell in each named column equals the given text (the column unknown:
// FatalError at requestedAt).
Curve readReferenceCsv(const std::string& path, const std::string& xColumn, const std::string& yColumn,
                       const SourceLocation& requestedAt,
                       const std::vector<std::pair<std::string, std::string>>& select = {});
}
