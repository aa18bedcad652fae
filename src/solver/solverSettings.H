// Everything the particle engine needs to know about a case, as plain values
// (read on the host from the case's dictionaries by readSolverSettings()).
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/vec3.H"
#include "fluid/continuity.H"
#include <string>
#include <vector>

namespace sph
{
// Run-time selected model of how fluid particles move (system/sphSchemes,
// fluid { type ...; }).
enum class FluidModel
{
    freeFall,           // ballistic: gravity only, no particle interaction
    weaklyCompressible  // WCSPH of the paper's section 2
};

// A material of constant/physicalProperties.
struct Material
{
    std::string name;
    bool isFluid = false;
    double rho0 = 1000;  // reference density [kg/m^3]
    double c0 = 0;       // fluid: artificial sound speed [m/s]
    double mu = 0;       // fluid: dynamic viscosity [Pa s]
    double E = 0, nu = 0;       // solid: Young's modulus [Pa], Poisson's ratio
    double failureStrain = 0;   // solid: pseudo-spring failure strain (0: no fracture, no spring state)
    bool fractures() const { return !isFluid && failureStrain > 0; }
};

// The pseudo-spring solid of the paper's section 3 (system/sphSchemes,
// solid { type pseudoSpring; ... }): used when the case has solid particles.
// How eq. (22) applies the kernel-gradient correction (solid/solidMomentum.H).
enum class SolidMomentumForm
{
    paper,        // eq. (22) as printed: B_i on both stress terms of the pair
    conservative  // each stress term with its own particle's B: pairwise antisymmetric
};

// solid { springStrain { type elongation|particleStrain; } } (fracture/springStrain.H)
enum class SpringStrainMeasure
{
    elongation,     // the spring's own stretch from the displacements (the default)
    particleStrain  // the mean normal strain of its two particles' strain tensors
};

struct SolidScheme
{
    double beta1 = 1.5, beta2 = 1.5;  // artificial viscosity between solid particles (paper: rubber gate)
    double gamma = 0.25;              // artificial pressure, eq. (15) (paper: 0.25)
    double springRadius = 1.8;        // pseudo-spring radius / dp (fracture/pseudoSpringNetwork.H)
    double hourglassAlpha = 0.05;     // hourglass control, not in the paper (solid/hourglassControl.H); 0: off
    SolidMomentumForm momentum = SolidMomentumForm::paper;
    SpringStrainMeasure springStrain = SpringStrainMeasure::elongation;
    // solid { subCycling { type heldFluidForce; maxSubSteps N; } } (not in the
    // paper; SphEngine::subCycleSolid): with water, the step follows the
    // water's limits and the solid takes sub-steps of its own limit inside each
    // half step, the water's force held; maxSubSteps bounds them per half step
    bool subCycling = false;
    int maxSubSteps = 64;
    // solid { wallContact { type none|noPenetration; } } (not in the paper;
    // solid/wallContact.H): solid particles may not move into rigid walls
    bool wallContact = false;
};

struct SolverSettings
{
    std::string caseDir;
    double dp = 0;           // initial particle spacing (blockParticlesDict)
    double hOverDp = 1.3;    // smoothing length ratio (sphSchemes)
    double h() const { return hOverDp * dp; }
    double supportRadius() const { return 2 * h(); }  // Wendland C2 support
    int cellsPerSupport = 2;  // neighbour grid cells of edge supportRadius / cellsPerSupport (sphSchemes)
    Vec3T<double> gravity;   // constant/physicalProperties
    Vec3T<double> domainMin, domainMax;  // the neighbour grid covers this box
    unsigned periodic = 0;   // bit k: axis k is periodic, its period domainMax - domainMin (particleGeneration/periodicAxes.H)

    FluidModel fluidModel = FluidModel::weaklyCompressible;
    DensityDiffusion densityDiffusion = DensityDiffusion::fourtakas;  // eq. (5)
    double delta = 0.1;            // delta-SPH coefficient
    bool viscous = true;           // viscous stress tau of eq. (3) (laminar), mu from the material
    bool artificialViscosity = true;  // Monaghan pi_ij, eqs. (7)-(8)
    double beta1 = 0.03, beta2 = 0;   // paper's water values
    int fluidMaterial = -1;        // index of the (single) fluid material, -1 if none
    const Material& fluid() const { return materials.at(std::size_t(fluidMaterial)); }
    // the scene has weakly compressible water (the fluid passes, its step limits, its audit)
    bool hasWater() const { return fluidModel == FluidModel::weaklyCompressible && fluidMaterial >= 0; }
    std::vector<Material> materials;     // index = the particles' "material" field

    SolidScheme solid;
    bool hasSolidMaterial() const;
    bool anyFracture() const;
    double maxSolidWaveSpeed() const;    // largest longitudinal wave speed of the solid materials (0: none)
    // traction zones of blockParticlesDict: the load ramps up linearly over this time [s]
    double tractionRampTime = 0;
};

// Reads system/sphSchemes, constant/physicalProperties and the domain and dp
// of system/blockParticlesDict.
SolverSettings readSolverSettings(const std::string& caseDir);
}
