// Initial velocity of the particles of a solid block, as a function of the
// particle position; made by the models of readInitialVelocity.H or directly.
// A block without one starts at rest, and its clamped particles always do.
//
// uniform:               v = value everywhere.
// cantileverBendingMode: the first bending mode of a cantilever clamped at
//   x_axis = clampedEnd and extending towards +axis:
//   v_direction = tipVelocity * phi(s), the other components 0, with
//   s = max(0, x_axis - clampedEnd) (0 at or behind the root, e.g. in the
//   clamped region) and phi the mode shape of cantileverModeShape.H, so
//   v(clampedEnd + length) = tipVelocity.
#pragma once
#include "cantileverModeShape.H"
#include "latticeBox.H"
#include "sphCore/fatalError.H"
#include <functional>
#include <string>

namespace sph
{
struct InitialVelocity
{
    std::string type;                        // the model ("" : at rest)
    std::string description;                 // one line for the case summary
    std::function<Point(const Point&)> at;   // velocity [m/s] at a particle position
    SourceLocation where;                    // the initialVelocity entry
    bool atRest() const { return !at; }
};

InitialVelocity uniformVelocity(const Point& value);

struct CantileverBendingMode
{
    double clampedEnd = 0;   // root position along axis [m]
    int axis = 0;            // along the length (0 x, 1 y, 2 z)
    int direction = 2;       // velocity component (!= axis)
    double length = 0;       // free length L [m]
    double tipVelocity = 0;  // velocity at s = L [m/s]
    double kL = CantileverModeShape::firstModeKL;

    Point velocity(const Point& p) const;
};

InitialVelocity cantileverBendingVelocity(const CantileverBendingMode& mode);
}
