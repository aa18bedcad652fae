#include "regressionCase.H"
#include "dictionary/dictionaryTextEdit.H"
#include "caseIO/timeDirectories.H"
#include "dictionary/dictionary.H"
#include "sphCore/fatalError.H"
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sph::regression
{
namespace
{
std::string copyCase(const fs::path& source, const std::string& tag)
{
    const fs::path target = fs::temp_directory_path() / ("sphRegression-" + tag + "-" + std::to_string(getpid()));
    fs::remove_all(target);
    fs::create_directories(target);
    for (const char* part : {"system", "constant"}) fs::copy(source / part, target / part, fs::copy_options::recursive);
    return target.string();
}
}

std::string copyTutorial(const std::string& tutorial, const std::string& tag)
{
    return copyCase(fs::path(SPH_SOURCE_DIR) / "tutorials" / tutorial, tag);
}

std::string copyTestCase(const std::string& name, const std::string& tag)
{
    return copyCase(fs::path(SPH_SOURCE_DIR) / "tests" / "regression" / "cases" / name, tag);
}

void setEntry(const std::string& dictFile, const std::string& key, const std::string& valueText)
{
    const TextEdit e = setInText(dictFile, readFileText(dictFile), key, valueText, std::string(SPH_SOURCE_DIR) + "/etc");
    writeFileAtomically(dictFile, e.text);
}

namespace
{
// runs executable on the case; std::runtime_error with its output if it fails
void runOrThrow(const std::string& executable, const std::string& caseDir, const std::string& arguments = "")
{
    const RunResult r = runOnCase(executable, caseDir, arguments);
    if (r.exitCode != 0)
        throw std::runtime_error(fs::path(executable).filename().string() + " failed on " + caseDir + ":\n" +
                                 r.output);
}

std::string prepared(const std::string& c, const std::vector<EntryEdit>& edits)
{
    for (const EntryEdit& e : edits) setEntry(c + "/" + e.file, e.key, e.value);
    runOrThrow(SPH_BLOCKPARTICLES_EXE, c);
    return c;
}
}

std::string preparedTutorial(const std::string& tutorial, const std::string& tag,
                             const std::vector<EntryEdit>& edits)
{
    return prepared(copyTutorial(tutorial, tag), edits);
}

std::string solvedTutorial(const std::string& tutorial, const std::string& tag,
                           const std::vector<EntryEdit>& edits, const std::vector<std::string>& postProcessing)
{
    const std::string c = preparedTutorial(tutorial, tag, edits);
    runOrThrow(SPH_SPHFSIFOAM_EXE, c, "-device cpu");
    for (const std::string& post : postProcessing) runOrThrow(post, c);
    return c;
}

std::string solvedTestCase(const std::string& name, const std::string& tag, const std::vector<EntryEdit>& edits)
{
    const std::string c = prepared(copyTestCase(name, tag), edits);
    runOrThrow(SPH_SPHFSIFOAM_EXE, c, "-device cpu");
    return c;
}

RunResult runOnCase(const std::string& executable, const std::string& caseDir, const std::string& arguments)
{
    const std::string log = caseDir + "/log." + fs::path(executable).filename().string();
    const std::string command = "OMP_NUM_THREADS=1 '" + executable + "' -case '" + caseDir + "' " + arguments +
                                " > '" + log + "' 2>&1";
    RunResult r;
    const int status = std::system(command.c_str());
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(log);
    std::ostringstream text;
    text << in.rdbuf();
    r.output = text.str();
    return r;
}

std::string latestStatePath(const std::string& caseDir)
{
    const auto times = listTimes(caseDir);
    if (times.empty()) throw FatalError("No state", "case '" + caseDir + "' has no time folder");
    return stateFilePath(caseDir, times.back().second);
}

double metricValue(const std::string& metricFile, const std::string& name)
{
    std::ifstream in(metricFile);
    std::string line;
    if (!std::getline(in, line)) throw std::runtime_error("no metric file " + metricFile);
    std::istringstream words(line);
    for (std::string key, value; words >> key >> value;)
        if (key == name) return std::stod(value);
    throw std::runtime_error("no '" + name + "' in " + metricFile + ": " + line);
}

std::map<std::string, std::string> readKeyValueLines(const std::string& path)
{
    std::ifstream in(path);
    std::map<std::string, std::string> m;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream is(line);
        std::string k, v;
        if (is >> k >> v) m[k] = v;
    }
    return m;
}
}
