// Running a tutorial case the way a user does, for the regression tests: a
// fresh copy in a temporary folder, dictionary entries edited, the real
// executables (their paths are compile definitions) run on it.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace sph::regression
{
// Copies <source dir>/tutorials/<tutorial> (without generated time folders and
// logs) to a new temporary folder named after tag; returns its path.
std::string copyTutorial(const std::string& tutorial, const std::string& tag);

// The same for the test cases of tests/regression/cases/<name>.
std::string copyTestCase(const std::string& name, const std::string& tag);

// Sets entry key (scoped "a/b") of the dictionary file to valueText, editing
// only that entry's text as sphDictionary -set does: entries that use it
// through $variables or #eval (e.g. everything built from dp) follow it.
void setEntry(const std::string& dictFile, const std::string& key, const std::string& valueText);

struct RunResult
{
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

// Runs "<executable> -case <caseDir> <arguments>" with one OpenMP thread (the
// tests themselves run in parallel).
RunResult runOnCase(const std::string& executable, const std::string& caseDir, const std::string& arguments = "");

struct EntryEdit
{
    std::string file;  // relative to the case, e.g. "system/controlDict"
    std::string key, value;
};

// copyTutorial, then setEntry for each edit, then blockParticles on the copy
// (std::runtime_error with its output if that fails); returns the copy's path.
std::string preparedTutorial(const std::string& tutorial, const std::string& tag,
                             const std::vector<EntryEdit>& edits);

// preparedTutorial, then sphFsiFoam -device cpu and each post-processing
// executable on the copy (std::runtime_error with the output of the first
// that fails); returns the copy's path.
std::string solvedTutorial(const std::string& tutorial, const std::string& tag,
                           const std::vector<EntryEdit>& edits,
                           const std::vector<std::string>& postProcessing = {});

// The same for tests/regression/cases/<name>: copyTestCase, the edits,
// blockParticles and sphFsiFoam -device cpu.
std::string solvedTestCase(const std::string& name, const std::string& tag,
                           const std::vector<EntryEdit>& edits = {});

// The state of the newest time folder of the case.
std::string latestStatePath(const std::string& caseDir);

// The value of "name" in the first line ("name value name value ...") of a
// metric file that probeHistory or crackSample wrote; std::runtime_error
// when the file or the name is missing.
double metricValue(const std::string& metricFile, const std::string& name);

// The "key value" lines of a file such as crackSample.summary ('#' comments
// and empty lines skipped); empty when the file is missing.
std::map<std::string, std::string> readKeyValueLines(const std::string& path);
}
