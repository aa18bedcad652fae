// Running a tutorial case the way a user does, for the regression tests: a
// fresh copy in a temporary folder, dictionary entries edited, the real
// executables (their paths are compile definitions) run on it.
#pragma once
#include <string>

namespace sph::regression
{
// Copies <source dir>/tutorials/<tutorial> (without generated time folders and
// logs) to a new temporary folder named after tag; returns its path.
std::string copyTutorial(const std::string& tutorial, const std::string& tag);

// Sets entry key (scoped "a/b") of the dictionary file to valueText (expanded rewrite).
void setEntry(const std::string& dictFile, const std::string& key, const std::string& valueText);

struct RunResult
{
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

// Runs "<executable> -case <caseDir> <arguments>" with one OpenMP thread (the
// tests themselves run in parallel).
RunResult runOnCase(const std::string& executable, const std::string& caseDir, const std::string& arguments = "");

// The state of the newest time folder of the case.
std::string latestStatePath(const std::string& caseDir);
}
