#include "appTestSupport.H"
#include "caseIO/hdf5Handle.H"
#include "caseIO/timeDirectories.H"
#include "dictionary/dictionary.H"
#include <gtest/gtest.h>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sph::test
{
namespace
{
pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const fs::path& out, const fs::path& err)
{
    std::vector<std::string> argv{exe};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0)
    {
        const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (o < 0 || e < 0) ::_exit(126);
        ::dup2(o, 1);
        ::dup2(e, 2);
        ::execv(exe.c_str(), cargv.data());
        ::_exit(127);
    }
    return pid;
}

int exitCodeOf(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }
}

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeText(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

AppResult runApp(const std::string& exe, const std::vector<std::string>& args, const fs::path& logDir,
                 const std::string& logName)
{
    BackgroundApp app(exe, args, logDir, logName);
    return app.wait(120);
}

BackgroundApp::BackgroundApp(const std::string& exe, const std::vector<std::string>& args, const fs::path& logDir,
                             const std::string& logName)
    : out_(logDir / (logName + ".out")), err_(logDir / (logName + ".err"))
{
    pid_ = spawn(exe, args, out_, err_);
}

BackgroundApp::~BackgroundApp()
{
    if (pid_ > 0)
    {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
    }
}

bool BackgroundApp::waitForOutput(const std::string& text, double timeoutSeconds) const
{
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
    do
    {
        if (readText(out_).find(text) != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    } while (std::chrono::steady_clock::now() < end);
    return false;
}

void BackgroundApp::sendSignal(int sig) const { ::kill(pid_, sig); }

AppResult BackgroundApp::wait(double timeoutSeconds)
{
    AppResult r;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
    int status = 0;
    while (::waitpid(pid_, &status, WNOHANG) == 0)
    {
        if (std::chrono::steady_clock::now() > end)
        {
            ADD_FAILURE() << "process " << pid_ << " still running after " << timeoutSeconds << " s: killed";
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, &status, 0);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    pid_ = -1;
    r.exitCode = exitCodeOf(status);
    r.out = readText(out_);
    r.err = readText(err_);
    return r;
}

fs::path testCase(const std::string& name) { return fs::path(SPH_APP_TEST_CASES) / name; }

CaseCopy::CaseCopy(const fs::path& source, const std::string& name, Copy what)
{
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() /
            ("sphApps-" + std::to_string(::getpid()) + "-" + (info ? info->name() : "suite") + "-" + name);
    fs::remove_all(root_);
    fs::create_directories(root_);
    dir_ = root_ / name;
    if (what == Copy::everything)
    {
        fs::copy(source, dir_, fs::copy_options::recursive);
        return;
    }
    fs::create_directories(dir_);
    for (const char* input : {"system", "constant"})
        if (fs::exists(source / input)) fs::copy(source / input, dir_ / input, fs::copy_options::recursive);
}

CaseCopy::~CaseCopy()
{
    std::error_code ec;
    fs::remove_all(root_, ec);
}

void CaseCopy::set(const std::string& rel, const std::string& keyword, const std::string& valueText) const
{
    Dictionary d = Dictionary::readFile((dir_ / rel).string());
    d.set(keyword, valueText);
    d.writeFile((dir_ / rel).string());
}

void CaseCopy::replace(const std::string& rel, const std::string& from, const std::string& to) const
{
    std::string text = readText(dir_ / rel);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << "'" << from << "' not in " << rel;
    text.replace(at, from.size(), to);
    writeText(dir_ / rel, text);
}

AppResult CaseCopy::blockParticles(const std::vector<std::string>& extra) const
{
    std::vector<std::string> args{"-case", str()};
    args.insert(args.end(), extra.begin(), extra.end());
    return runApp(SPH_BLOCK_PARTICLES_EXE, args, root_, "blockParticles" + std::to_string(runs_++));
}

AppResult CaseCopy::sphFsiFoam(const std::vector<std::string>& extra) const
{
    std::vector<std::string> args{"-case", str()};
    args.insert(args.end(), extra.begin(), extra.end());
    return runApp(SPH_FSI_FOAM_EXE, args, root_, "sphFsiFoam" + std::to_string(runs_++));
}

BackgroundApp CaseCopy::startSphFsiFoam(const std::vector<std::string>& extra) const
{
    std::vector<std::string> args{"-case", str()};
    args.insert(args.end(), extra.begin(), extra.end());
    return BackgroundApp(SPH_FSI_FOAM_EXE, args, root_, "sphFsiFoam" + std::to_string(runs_++));
}

std::vector<std::string> CaseCopy::times() const
{
    std::vector<std::string> names;
    for (const auto& t : listTimes(str())) names.push_back(t.second);
    return names;
}

std::vector<std::string> CaseCopy::tempFiles() const
{
    std::vector<std::string> found;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
        if (e.path().extension() == ".tmp") found.push_back(fs::relative(e.path(), dir_).string());
    return found;
}

namespace
{
std::vector<unsigned char> readDataset(hid_t file, const std::string& path)
{
    Hdf5Handle d(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.valid())
    {
        ADD_FAILURE() << "cannot open dataset " << path;
        return {};
    }
    Hdf5Handle type(H5Dget_type(d.get()), H5Tclose);
    Hdf5Handle space(H5Dget_space(d.get()), H5Sclose);
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    std::vector<unsigned char> bytes(std::size_t(n) * H5Tget_size(type.get()));
    if (H5Dread(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0)
        ADD_FAILURE() << "cannot read dataset " << path;
    return bytes;
}

herr_t collectName(hid_t, const char* name, const H5L_info_t*, void* names)
{
    static_cast<std::vector<std::string>*>(names)->push_back(name);
    return 0;
}
}

RawState readRawState(const fs::path& h5)
{
    silenceHdf5Errors();
    RawState s;
    Hdf5Handle file(H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file.valid())
    {
        ADD_FAILURE() << "cannot open " << h5;
        return s;
    }
    std::vector<std::string> names;
    H5Literate_by_name(file.get(), "/fields", H5_INDEX_NAME, H5_ITER_INC, nullptr, collectName, &names, H5P_DEFAULT);
    for (const std::string& n : names) s.datasets.emplace_back(n, readDataset(file.get(), "/fields/" + n));
    for (const char* a : {"time", "deltaT", "timeIndex", "particleCount"})
    {
        Hdf5Handle attr(H5Aopen(file.get(), a, H5P_DEFAULT), H5Aclose);
        Hdf5Handle type(H5Aget_type(attr.get()), H5Tclose);
        std::vector<unsigned char> bytes(attr.valid() ? H5Tget_size(type.get()) : 0);
        if (!attr.valid() || H5Aread(attr.get(), type.get(), bytes.data()) < 0)
            ADD_FAILURE() << "cannot read attribute " << a << " of " << h5;
        s.attributes.emplace_back(a, bytes);
    }
    return s;
}

bool operator==(const RawState& a, const RawState& b)
{
    return a.datasets == b.datasets && a.attributes == b.attributes;
}
}
