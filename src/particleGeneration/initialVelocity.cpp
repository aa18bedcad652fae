#include "initialVelocity.H"
#include <algorithm>
#include <cstdio>

namespace sph
{
InitialVelocity uniformVelocity(const Point& value)
{
    char buf[128];
    std::snprintf(buf, sizeof buf, "uniform (%g %g %g) m/s", value.x, value.y, value.z);
    return InitialVelocity{"uniform", buf, [value](const Point&) { return value; }, {}};
}

Point CantileverBendingMode::velocity(const Point& p) const
{
    const double s = std::max(0.0, p[axis] - clampedEnd);
    const double v = tipVelocity * CantileverModeShape{length, kL}(s);
    return Point(direction == 0 ? v : 0, direction == 1 ? v : 0, direction == 2 ? v : 0);
}

InitialVelocity cantileverBendingVelocity(const CantileverBendingMode& mode)
{
    const char* xyz = "xyz";
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "cantileverBendingMode: v_%c = %g m/s * phi(s), s = %c - %g m from the clamped root, "
                  "length %g m, kL %.10g",
                  xyz[mode.direction], mode.tipVelocity, xyz[mode.axis], mode.clampedEnd, mode.length, mode.kL);
    return InitialVelocity{"cantileverBendingMode", buf, [mode](const Point& p) { return mode.velocity(p); }, {}};
}
}
