#include "application.H"
#include "sphCore/fatalError.H"
#include "sphCore/hostDevice.H"
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace sph
{
namespace
{
const AppOption* findOption(const AppInfo& info, const std::string& name)
{
    for (const auto& o : info.options) if (o.name == name) return &o;
    return nullptr;
}

std::string buildString()
{
    std::string s = std::string("sphFsiFoam suite ") + SPH_VERSION + ", " +
                    (sizeof(real) == 4 ? "single" : "double") + " precision, backends cpu";
#ifdef SPH_HAVE_CUDA
    s += "+gpu";
#endif
    s += std::string(", CPU ") + (SPH_CPU_ARCH[0] ? SPH_CPU_ARCH : "compiler default");
    s += ", built " __DATE__ " " __TIME__;
    return s;
}

std::string nowString()
{
    std::time_t t = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
    return buf;
}
}

ArgList::ArgList(const AppInfo& info, int argc, char** argv)
{
    for (int i = 0; i < argc; ++i) commandLine_ += (i ? " " : "") + std::string(argv[i]);
    for (int i = 1; i < argc; ++i)
    {
        std::string a = argv[i];
        if (a == "-help" || a == "--help" || a == "-h") { help_ = true; continue; }
        if (a.size() < 2 || a[0] != '-')
            throw FatalError("Bad command line", "unexpected argument '" + a + "' (see " + info.name + " -help)");
        const std::string name = a.substr(1);
        if (name == "case")
        {
            if (i + 1 >= argc) throw FatalError("Bad command line", "-case needs a directory");
            caseDir_ = argv[++i];
            continue;
        }
        const AppOption* o = findOption(info, name);
        if (!o)
        {
            std::string valid = "-case -help";
            for (const auto& op : info.options) valid += " -" + op.name;
            throw FatalError("Bad command line", "unknown option '" + a + "'; valid options: " + valid);
        }
        if (o->argument.empty()) values_[name] = "";
        else
        {
            if (i + 1 >= argc)
                throw FatalError("Bad command line", "option -" + name + " needs an argument <" + o->argument + ">");
            values_[name] = argv[++i];
        }
    }
}

std::string ArgList::get(const std::string& option, const std::string& deflt) const
{
    auto it = values_.find(option);
    return it == values_.end() ? deflt : it->second;
}

double ArgList::getNumber(const std::string& option, double deflt) const
{
    auto it = values_.find(option);
    if (it == values_.end()) return deflt;
    try
    {
        std::size_t pos = 0;
        double v = std::stod(it->second, &pos);
        if (pos == it->second.size()) return v;
    }
    catch (const std::exception&) {}
    throw FatalError("Bad command line", "option -" + option + " expects a number, got '" + it->second + "'");
}

std::string helpText(const AppInfo& info)
{
    std::ostringstream os;
    os << "Usage: " << info.name << " [OPTIONS]\n\n" << info.synopsis << "\n\nOptions:\n";
    os << "  -case <dir>          case directory (default: current directory)\n";
    for (const auto& o : info.options)
    {
        std::string left = "-" + o.name + (o.argument.empty() ? "" : " <" + o.argument + ">");
        os << "  " << left;
        for (std::size_t k = left.size(); k < 20; ++k) os << ' ';
        os << " " << o.help << "\n";
    }
    os << "  -help                print this help and exit\n";
    if (!info.dictionaries.empty())
    {
        os << "\nReads:\n";
        for (const auto& d : info.dictionaries) os << "  " << d << "\n";
    }
    return os.str();
}

int runApplication(const AppInfo& info, int argc, char** argv,
                   const std::function<void(const ArgList&)>& body)
{
    const auto wall0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    try
    {
        ArgList args(info, argc, argv);
        if (args.helpRequested())
        {
            std::cout << helpText(info);
            return 0;
        }
        char host[256] = "unknown";
        gethostname(host, sizeof host - 1);
        std::cout << "/*---------------------------------------------------------------------------*\\\n"
                  << "  " << info.name << ": " << info.synopsis << "\n"
                  << "  Build : " << buildString() << "\n"
                  << "  Exec  : " << args.commandLine() << "\n"
                  << "  Date  : " << nowString() << "\n"
                  << "  Host  : " << host << "\n"
                  << "  PID   : " << getpid() << "\n"
                  << "  Case  : " << args.caseDir() << "\n"
                  << "\\*---------------------------------------------------------------------------*/\n"
                  << std::endl;
        body(args);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
        std::printf("\nExecutionTime = %.2f s  ClockTime = %.0f s\n\nEnd\n\n", cpu, wall);
        std::fflush(stdout);
        return 0;
    }
    catch (const FatalError& e)
    {
        std::cout.flush();
        std::cerr << "\n" << e.what() << "\n\n" << info.name << ": stopped (exit 1)\n";
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cout.flush();
        std::cerr << "\n--> FATAL ERROR: " << e.what() << "\n\n" << info.name << ": stopped (exit 1)\n";
        return 1;
    }
}
}
