// Running the suite's executables on temporary copies of small cases:
// the end-to-end tests of tests/applications and tests/tutorials.
#pragma once
#include "sphCore/particleFields.H"
#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace sph::test
{
struct AppResult
{
    int exitCode = -1;  // -1: killed by a signal (or could not start)
    std::string out, err;
};

// Runs an executable (no shell) with its stdout and stderr in
// <logDir>/<logName>.out/.err and waits for it.
AppResult runApp(const std::string& exe, const std::vector<std::string>& args,
                 const std::filesystem::path& logDir, const std::string& logName);

// A process started in the background, its output in files.
class BackgroundApp
{
public:
    BackgroundApp(const std::string& exe, const std::vector<std::string>& args,
                  const std::filesystem::path& logDir, const std::string& logName);
    ~BackgroundApp();  // kills it if still running
    BackgroundApp(const BackgroundApp&) = delete;
    BackgroundApp& operator=(const BackgroundApp&) = delete;

    // true once stdout holds text (polls for up to timeoutSeconds)
    bool waitForOutput(const std::string& text, double timeoutSeconds) const;
    void sendSignal(int sig) const;
    // waits (up to timeoutSeconds, then SIGKILL) and collects the output
    AppResult wait(double timeoutSeconds);

private:
    pid_t pid_ = -1;
    std::filesystem::path out_, err_;
};

std::string readText(const std::filesystem::path& file);
void writeText(const std::filesystem::path& file, const std::string& text);

// A fresh copy of a case directory in the temp dir (a folder of its own per
// test and name, holding the copy and the logs of its runs), removed at the end.
class CaseCopy
{
public:
    // source: a directory; the copy is named <name>
    enum class Copy { everything, inputsOnly };
    // inputsOnly: system/ and constant/ alone (a tutorial folder may hold a user's run output)
    CaseCopy(const std::filesystem::path& source, const std::string& name, Copy what = Copy::everything);
    ~CaseCopy();
    CaseCopy(const CaseCopy&) = delete;
    CaseCopy& operator=(const CaseCopy&) = delete;

    const std::filesystem::path& dir() const { return dir_; }
    std::string str() const { return dir_.string(); }
    std::filesystem::path operator/(const std::string& rel) const { return dir_ / rel; }

    // sets keyword (scoped a/b) to valueText in the dictionary file rel (no #include in it)
    void set(const std::string& rel, const std::string& keyword, const std::string& valueText) const;
    // replaces the first occurrence of `from` in file rel; fails the test if absent
    void replace(const std::string& rel, const std::string& from, const std::string& to) const;

    AppResult blockParticles(const std::vector<std::string>& extra = {}) const;
    AppResult sphFsiFoam(const std::vector<std::string>& extra = {}) const;
    BackgroundApp startSphFsiFoam(const std::vector<std::string>& extra = {}) const;

    // time folder names holding particles.h5, by increasing time
    std::vector<std::string> times() const;
    // every file under the case whose name ends in .tmp
    std::vector<std::string> tempFiles() const;

private:
    std::filesystem::path root_, dir_;
    mutable int runs_ = 0;
};

// a case of tests/applications/cases
std::filesystem::path testCase(const std::string& name);

// The raw bytes of every dataset under /fields of an HDF5 state file (read
// with the file's own types, independent of sphCaseIO) and the numeric root
// attributes time, deltaT (as bytes), timeIndex, particleCount.
struct RawState
{
    std::vector<std::pair<std::string, std::vector<unsigned char>>> datasets;  // by name
    std::vector<std::pair<std::string, std::vector<unsigned char>>> attributes;
};
RawState readRawState(const std::filesystem::path& h5);
bool operator==(const RawState& a, const RawState& b);
}
