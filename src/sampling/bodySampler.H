// type body: integral quantities of one body.
//   gate { type body; body gate; }
// Columns: centre of mass (mass-weighted), bounding box min and max of the
// particle positions, kinetic energy 0.5 sum m |v|^2, total mass; for a solid
// body (bodyKinds of the case) whose initial state has the "material" field
// (every case blockParticles builds; hand-made states without it keep the
// columns above) also
//   strainEnergy = sum_i V_i [ S_i:S_i / (4 mu) + p_i^2 / (2 K) ],  V_i = m_i / rho_i,
//   totalEnergy  = kineticEnergy + strainEnergy,
//   deviatoricEnergy = sum_i V_i S_i:S_i / (4 mu), volumetricEnergy = sum_i V_i p_i^2 / (2 K)
//   (the two parts of strainEnergy: a drift of the density shows in the second),
// the linear-elastic energy of the deviatoric stress S ("deviatoricStress",
// real x6: xx yy zz xy yz xz, S:S = Sxx^2 + Syy^2 + Szz^2 + 2 (Sxy^2 + Syz^2 + Sxz^2))
// and of the pressure p = K (rho/rho0 - 1) ("pressure"), with
// K = E / (3 (1 - 2 nu)) and mu = E / (2 (1 + nu)) of the body's material
// (the "material" field of its particles in the initial state, named by the
// state's "materials" attribute, E and nu from <case>/constant/physicalProperties).
// No gravitational potential energy is counted: totalEnergy is conserved only
// without gravity. A state without "deviatoricStress" (blockParticles' initial
// state) has NaN strain and total energy: its stress is unknown, not zero.
#pragma once
#include "sampler.H"
#include <memory>

namespace sph
{
class BodySampler : public Sampler
{
public:
    BodySampler(const std::string& name, const Dictionary& dict);
    static std::unique_ptr<Sampler> create(const std::string& name, const Dictionary& dict);

    std::vector<std::string> requiredFields() const override;
    std::vector<std::string> optionalFields() const override;
    void start(const SampledState& initial) override;
    std::vector<std::string> columns() const override;
    std::vector<std::string> description() const override;
    std::vector<double> sample(const SampledState& state) override;

private:
    // bulk and shear modulus of the body's material, from the case of `initial`
    void readModuli(const SampledState& initial);
    struct StrainEnergy
    {
        double deviatoric, volumetric;
    };
    StrainEnergy strainEnergy(const SampledState& state) const;

    Dictionary dict_;
    std::string bodyName_;
    int body_ = -1;
    bool solid_ = false;
    std::string material_;
    double K_ = 0, mu_ = 0;
};
}
