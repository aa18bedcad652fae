// A fresh, empty directory under the system temp dir for one test, removed
// with everything in it when the test ends.
#pragma once
#include <filesystem>
#include <string>
#include <unistd.h>

namespace sph::test
{
class ScratchDirectory
{
public:
    explicit ScratchDirectory(const std::string& name)
        : path_(std::filesystem::temp_directory_path() /
                ("sphCaseIO-" + name + "-" + std::to_string(::getpid())))
    {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDirectory() { std::filesystem::remove_all(path_); }
    ScratchDirectory(const ScratchDirectory&) = delete;
    ScratchDirectory& operator=(const ScratchDirectory&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::string str() const { return path_.string(); }
    std::string operator/(const std::string& sub) const { return (path_ / sub).string(); }

private:
    std::filesystem::path path_;
};
}
