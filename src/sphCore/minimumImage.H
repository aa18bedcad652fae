// The nearest periodic image of a pair separation. The neighbour grid hands
// its visitors the image separation (neighbourGrid.H); the solid's spring
// sums and fracture take theirs from the particles' positions instead, so a
// spring across a periodic face needs the image here: along a periodic axis
// of period P the separation d becomes d - P round(d / P). That image is the
// partner while |d| stays under P / 2, which holds for springs when the
// period exceeds twice the spring radius (buildPseudoSpringNetwork checks it)
// and the solid deforms by less than the rest of P / 2 along the axis.
#pragma once
#include "hostDevice.H"
#include "vec3.H"
#include <cmath>

namespace sph
{
template <class T>
struct MinimumImageT
{
    T period[3] = {0, 0, 0};  // 0: a bounded axis, left as it is

    SPH_HD bool any() const { return period[0] > 0 || period[1] > 0 || period[2] > 0; }

    SPH_HD Vec3T<T> operator()(Vec3T<T> d) const
    {
        if (period[0] > 0) d.x -= period[0] * floor(d.x / period[0] + T(0.5));
        if (period[1] > 0) d.y -= period[1] * floor(d.y / period[1] + T(0.5));
        if (period[2] > 0) d.z -= period[2] * floor(d.z / period[2] + T(0.5));
        return d;
    }
};

using MinimumImage = MinimumImageT<real>;
}
