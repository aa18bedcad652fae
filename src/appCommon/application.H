// What every application of the suite shares: the command line (-case DIR,
// -help and the application's own options), the start banner, the final
// "ExecutionTime ... ClockTime ..." and "End", and the rule that any
// FatalError ends the run with its message and exit code 1.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace sph
{
struct AppOption
{
    std::string name;      // without the leading '-', e.g. "device"
    std::string argument;  // "" for a flag, else the argument's name, e.g. "auto|cpu|gpu"
    std::string help;
};

struct AppInfo
{
    std::string name;                       // "sphFsiFoam"
    std::string synopsis;                   // one line of what it does
    std::vector<AppOption> options;         // besides -case and -help
    std::vector<std::string> dictionaries;  // what it reads, e.g. "system/controlDict"
};

class ArgList
{
public:
    ArgList(const AppInfo& info, int argc, char** argv);  // FatalError on bad options

    const std::string& caseDir() const { return caseDir_; }  // "." unless -case
    bool helpRequested() const { return help_; }
    bool found(const std::string& option) const { return values_.count(option) != 0; }
    std::string get(const std::string& option, const std::string& deflt = "") const;
    // -option's value as a number; FatalError naming the option if not a number
    double getNumber(const std::string& option, double deflt) const;
    std::string commandLine() const { return commandLine_; }

private:
    std::string caseDir_ = ".";
    bool help_ = false;
    std::map<std::string, std::string> values_;
    std::string commandLine_;
};

// Text of -help for an application.
std::string helpText(const AppInfo& info);

// Runs body between the banner and "End". Returns the process exit code:
// 0 on success, 1 after a FatalError (message on stderr), 1 on any other
// exception. -help prints helpText and returns 0 without running body.
int runApplication(const AppInfo& info, int argc, char** argv,
                   const std::function<void(const ArgList&)>& body);
}
