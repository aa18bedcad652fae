#include "shepardInterpolation.H"
#include "sphCore/fatalError.H"
#include "sphCore/wendlandKernel.H"
#include <cmath>
#include <limits>

namespace sph
{
ShepardSample shepardInterpolate(const std::array<double, 3>& p, const std::vector<double>& x,
                                 const std::vector<double>& y, const std::vector<double>& z,
                                 const std::vector<double>& volume,
                                 const std::vector<const std::vector<double>*>& fields, double h)
{
    if (!(h > 0)) throw FatalError("Bad smoothing length", "point interpolation needs h > 0");
    const WendlandC2T<double> kernel(h);
    const double support2 = kernel.supportRadius() * kernel.supportRadius();
    ShepardSample s;
    s.values.assign(fields.size(), 0.0);
    double weight = 0;
    for (std::size_t j = 0; j < x.size(); ++j)
    {
        const double dx = p[0] - x[j], dy = p[1] - y[j], dz = p[2] - z[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= support2) continue;
        const double w = volume[j] * kernel.value(std::sqrt(r2));
        ++s.neighbours;
        weight += w;
        for (std::size_t f = 0; f < fields.size(); ++f) s.values[f] += w * (*fields[f])[j];
    }
    for (double& v : s.values)
        v = s.neighbours > 0 && weight > 0 ? v / weight : std::numeric_limits<double>::quiet_NaN();
    return s;
}
}
