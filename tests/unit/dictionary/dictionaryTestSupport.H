// Helpers of the dictionary tests: a temporary directory with files, and
// catching the FatalError an action must throw.
#pragma once
#include "dictionary/dictionary.H"
#include <functional>
#include <string>

namespace sph::test
{
class TempDir
{
public:
    TempDir();   // a fresh, empty directory under the system temp directory
    ~TempDir();  // removed with everything in it
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::string& path() const { return path_; }
    // writes text to path()/relative (creating folders); returns the full path
    std::string write(const std::string& relative, const std::string& text) const;

private:
    std::string path_;
};

std::string readText(const std::string& path);

// The FatalError that action throws; a test failure if it throws none.
FatalError errorOf(const std::function<void()>& action);

// Parses text named "test.dict" and returns the error it gives.
FatalError parseError(const std::string& text);

bool contains(const std::string& text, const std::string& part);
}
