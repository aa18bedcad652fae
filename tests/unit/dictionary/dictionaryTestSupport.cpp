#include "dictionaryTestSupport.H"
#include <gtest/gtest.h>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace sph::test
{
TempDir::TempDir()
{
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = (std::filesystem::temp_directory_path() /
             ("sphDictTest-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + "-" +
              (info ? info->name() : "x")))
                .string();
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
}

TempDir::~TempDir()
{
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& relative, const std::string& text) const
{
    const std::filesystem::path p = std::filesystem::path(path_) / relative;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
}

std::string readText(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

FatalError errorOf(const std::function<void()>& action)
{
    try
    {
        action();
    }
    catch (const FatalError& e)
    {
        return e;
    }
    ADD_FAILURE() << "expected a FatalError";
    return FatalError("none", "none");
}

FatalError parseError(const std::string& text)
{
    return errorOf([&] { Dictionary::parseString(text, "test.dict"); });
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}
