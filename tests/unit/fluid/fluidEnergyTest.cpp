// Energies of the fluid's energy audit (fluid/fluidEnergy.H): the compression
// energy of the Tait fluid, eq. (4), and the gravitational potential energy.
#include "fluid/fluidEnergy.H"
#include <gtest/gtest.h>
#include <cmath>

using namespace sph;

TEST(FluidEnergy, CompressionEnergyIsThePressureWork)
{
    const TaitEosT<double> eos(1000, 20);
    EXPECT_EQ(compressionEnergyPerMass(eos, 1000.0), 0);
    // de/drho = p / rho^2 (central difference of the closed form)
    for (double rho : {950.0, 990.0, 1000.0, 1004.0, 1060.0})
    {
        const double d = 1e-3;
        const double dedrho = (compressionEnergyPerMass(eos, rho + d) - compressionEnergyPerMass(eos, rho - d)) / (2 * d);
        EXPECT_NEAR(dedrho, eos.pressure(rho) / (rho * rho), 1e-6 * std::abs(eos.p0) / (rho * rho)) << rho;
    }
    // second order near rho0: e ~ c0^2 / 2 (x - 1)^2, positive on both sides
    for (double y : {-1e-3, 1e-3})
        EXPECT_NEAR(compressionEnergyPerMass(eos, 1000 * (1 + y)), 0.5 * 400 * y * y, 0.01 * 0.5 * 400 * y * y) << y;
    // by hand at x = 1.1: p0/rho0 [(1.1^6 - 1)/6 + 1/1.1 - 1]
    const double p0 = 400.0 * 1000 / 7;
    EXPECT_NEAR(compressionEnergyPerMass(eos, 1100.0), p0 / 1000 * ((std::pow(1.1, 6) - 1) / 6 + 1 / 1.1 - 1), 1e-9);
}

TEST(FluidEnergy, SinglePrecisionDensityKeepsTheSecondOrderTerm)
{
    // a density 1e-4 above rho0 in float: e is 2e-6 of p0/rho0, the linear
    // terms that cancel are 1e-4; the double evaluation keeps 3 digits
    const TaitEosT<float> eos(1000.f, 20.f);
    const float rho = 1000.1f;
    const double y = double(rho) / 1000 - 1;
    const double expected = double(eos.p0) / 1000 * ((std::pow(1 + y, 6) - 1) / 6 + 1 / (1 + y) - 1);
    EXPECT_NEAR(compressionEnergyPerMass(eos, rho), expected, 1e-3 * expected);
    EXPECT_GT(compressionEnergyPerMass(eos, rho), 0);
}

TEST(FluidEnergy, PotentialEnergyRisesAgainstGravity)
{
    const Vec3T<double> g(0, 0, -9.81);
    EXPECT_DOUBLE_EQ(potentialEnergy(2, g, Vec3T<double>(0.3, -1, 0.5)), 2 * 9.81 * 0.5);
    EXPECT_DOUBLE_EQ(potentialEnergy(2, Vec3T<double>(1, 0, 0), Vec3T<double>(0.5, 7, 7)), -1);
}
