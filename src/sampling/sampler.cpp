#include "sampler.H"
#include <cstdio>

namespace sph
{
std::vector<std::string> samplerKeywords(std::vector<std::string> own)
{
    // executeInterval: the solver's in-loop sampling (solverFunctions.H); a
    // post-processing run samples every selected state
    for (const char* k : {"type", "reference", "metric", "executeInterval"}) own.push_back(k);
    return own;
}

std::vector<std::string> componentColumns(const std::string& name, int components)
{
    if (components == 1) return {name};
    std::vector<std::string> c;
    for (int k = 0; k < components; ++k)
        c.push_back(name + "_" + (components == 3 ? std::string(1, "xyz"[k]) : std::to_string(k)));
    return c;
}

std::string pointText(const std::array<double, 3>& p)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%g %g %g)", p[0], p[1], p[2]);
    return buf;
}
}
