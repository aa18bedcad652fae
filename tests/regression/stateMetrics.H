// Measurements on a written particle state (a ParticleFields read with
// readState) that the regression tests compare with physics: the hydrostatic
// tank's bottom pressure, speeds and free surface, and a dam break's surge
// front.
#pragma once
#include "sphCore/particleFields.H"
#include <string>
#include <vector>

namespace sph::regression
{
// Inner faces of a box tank whose floor is z = 0 and gravity is -z.
struct TankGeometry
{
    double length = 0, width = 0;  // x in [0, length], y in [0, width]
    double depth = 0;              // initial water depth H
    double dp = 0;                 // particle spacing
    double rho0 = 0, g = 0;        // reference density, |g|
};

struct TankMetrics
{
    std::size_t fluidParticles = 0;
    std::size_t fluidOutsideTank = 0;  // fluid particles not inside the tank's inner box
    // bottom pressure: mean over the lowest fluid layer (z < dp) of p_i + rho0 g z_i,
    // i.e. each particle's pressure carried hydrostatically down to the floor
    double bottomPressure = 0;
    double bottomPressureSpread = 0;   // largest |p_i + rho0 g z_i - bottomPressure| of that layer
    double maxSpeed = 0;               // largest |v| of the fluid
    // free surface: the highest fluid particle of each dp x dp column (x, y)
    double surfaceMin = 0, surfaceMax = 0;
    double meanSurface = 0;
};

TankMetrics measureTank(const ParticleFields& state, const TankGeometry& tank);

// The surge front: the q-quantile (0 < q <= 1) of the x of the fluid
// particles, so that a few detached droplets ahead of the front do not count.
double surgeFront(const ParticleFields& state, double quantile);

// Martin & Moyce (1952) surge front, (T, Z) pairs of the tabulated CSV
// (columns Z, T, ...; '#' lines are comments).
struct SurgePoint { double T, Z; };
std::vector<SurgePoint> readMartinMoyce(const std::string& csvPath);

// Z at T by linear interpolation of the table (T within its range).
double martinMoyceFront(const std::vector<SurgePoint>& table, double T);
}
