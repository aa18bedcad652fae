// The periodic axes of a case: domain { min ..; max ..; periodic (y); } in
// system/blockParticlesDict, any of x y z (default none). Along a periodic
// axis the domain's extent is the period: the water leaving one face comes
// back through the other, and every pair interacts through its periodic
// images (sphCore/neighbourGrid.H). Read by blockParticles and sphFsiFoam.
#pragma once
#include "dictionary/dictionary.H"
#include "sphCore/neighbourGrid.H"
#include <string>

namespace sph
{
inline PeriodicAxes readPeriodicAxes(const Dictionary& domain)
{
    if (!domain.found("periodic")) return 0;
    PeriodicAxes axes = 0;
    for (const std::string& w : domain.getWordList("periodic"))
    {
        const std::size_t k = std::string("xyz").find(w);
        if (w.size() != 1 || k == std::string::npos)
            domain.fail("periodic", "'periodic' lists axes among x y z, for example periodic (y); got '" + w + "'");
        if (axes & (1u << k)) domain.fail("periodic", "axis '" + w + "' is listed twice in 'periodic'");
        axes |= 1u << k;
    }
    return axes;
}

inline std::string periodicAxesText(PeriodicAxes axes)
{
    std::string t;
    for (int k = 0; k < 3; ++k)
        if (axes & (1u << k)) t += std::string(t.empty() ? "" : " ") + "xyz"[k];
    return t;
}
}
