// What blockParticles is asked to build, as plain data: read from
// system/blockParticlesDict and constant/physicalProperties by
// readBlockParticlesDict(), or filled in directly (tests). Every entry keeps
// the file and lines it came from, so geometry errors found later point there.
//
// Bodies are the named fluid blocks, wall blocks and solid blocks, numbered in
// that order (all fluids, then all walls, then all solids, each in file order).
#pragma once
#include "initialVelocity.H"
#include "latticeBox.H"
#include "sphCore/fatalError.H"
#include <array>
#include <string>
#include <vector>

namespace sph
{
enum class MaterialType { fluid, solid };

// One entry of 'materials' in constant/physicalProperties (the part blockParticles needs)
struct MaterialSpec
{
    std::string name;
    MaterialType type = MaterialType::fluid;
    double rho0 = 0;      // reference density [kg/m^3]
    double c0 = 0;        // fluid: sound speed [m/s] (required for fluids, 0 when absent)
    double mu = 0;        // fluid: dynamic viscosity [Pa s] (0: inviscid / absent)
    double E = 0, nu = 0; // solid: Young's modulus [Pa] and Poisson ratio (0 when absent)
    SourceLocation where;
};

// A box whose particles are selected (clamped zone) ...
struct ZoneSpec
{
    std::string name;
    Box box;
    SourceLocation where;
};

// ... or loaded by a prescribed stress vector, ramped up linearly over rampTime
struct TractionZoneSpec
{
    std::string name;
    Box box;
    std::array<double, 3> stress{0, 0, 0};  // [Pa]
    double rampTime = 0;                    // [s]
    SourceLocation where;
};

struct FluidBlockSpec
{
    std::string name;
    Box box;                     // filled with fluid particles
    std::string material;        // a fluid material
    SourceLocation where, materialWhere;
};

// Rigid box-shaped tank: 'inner' gives the inner (fluid-side) faces; 'layers'
// layers of particles go outward from each face, at dp/2, 3dp/2, ... outside it.
struct WallBlockSpec
{
    std::string name;
    Box inner;
    int layers = 0;              // 0: enough to fill the kernel support, ceil(2h/dp)
    bool openTop = false;        // no wall on the +z face
    std::string material;        // "" : the material of the first fluid block
    SourceLocation where, materialWhere, layersWhere;
};

struct SolidBlockSpec
{
    std::string name;
    Box box;
    std::string material;        // a solid material
    std::vector<ZoneSpec> clamped;
    std::vector<TractionZoneSpec> traction;
    InitialVelocity initialVelocity;   // at rest when atRest()
    SourceLocation where, materialWhere;
};

// Box whose particles (of any body) are removed: notches, pre-cracks
struct VoidSpec
{
    std::string name;
    Box box;
    SourceLocation where;
};

// Tags the particle of 'body' nearest to 'position'
struct ProbeSpec
{
    std::string name;
    Point position;
    std::string body;
    SourceLocation where, bodyWhere;
};

struct BlockParticlesSpec
{
    double dp = 0;                         // particle spacing [m]
    SourceLocation dpWhere;
    Box domain;                            // particles outside are removed
    unsigned periodic = 0;                 // bit k: axis k is periodic, its period the domain's extent
    SourceLocation domainWhere;
    double hOverDp = 1.3;                  // smoothing length / dp (system/sphSchemes)
    Point gravity;                         // [m/s^2] (constant/physicalProperties)
    std::vector<MaterialSpec> materials;   // in the order of constant/physicalProperties
    std::vector<FluidBlockSpec> fluids;
    std::vector<WallBlockSpec> walls;
    std::vector<SolidBlockSpec> solids;
    std::vector<VoidSpec> voids;
    std::vector<ProbeSpec> probes;
};
}
