// Structure particles as boundary particles of the water, paper section 4.
//
// A structure (solid) particle a near the water gets, for the fluid-structure
// interaction only, the state of a generalized wall particle
// (boundary/generalizedWall.H): the pressure p_a extrapolated from its fluid
// neighbours with eq. (9), using a's own acceleration a_a, and the density rho_a
// of the inverse equation of state, eq. (10). This p_a and rho_a never enter the
// solid's own stress (section 4: "applied solely for computing interactions
// within the fluid particles").
//
// The forces, eqs. (23) and (24), are the pressure and artificial-viscosity
// terms of the fluid's momentum equation (fluid/momentum.H) for the pair (i, a):
//   f_i^s = -m_i sum_a m~_a (p_i/rho_i^2 + p_a/rho_a^2 + pi_ia) gradW_ia     (23)
//   f_a^F = -m~_a sum_i m_i (p_a/rho_a^2 + p_i/rho_i^2 + pi_ai) gradW_ai     (24)
// so f_a^F is equal and opposite to the forces on the fluid pair by pair
// (gradW_ai = -gradW_ia) and the momentum exchanged sums to zero. (The paper
// prints "- pi delta" inside the bracket of eqs. (23)-(24) as in eq. (6);
// fluid/momentum.H explains the sign convention.)
//
// Mass of the boundary particle: eqs. (23)-(24) write m_a. Seen from the water,
// a boundary particle stands for its volume V_a filled with the boundary state,
// so the mass that goes with p_a / rho_a^2 is
//   m~_a = rho_a V_a,   V_a = m_a / rho_s,a   (rho_s,a: the solid's own density)
// which is the wall particles' rule (their mass is rho0 V). With the structure's
// own mass m_a = rho_s,a V_a instead, the pressure force of the water on a
// structure of density 2500 kg/m3 would be 2.5 times too large: a submerged
// block would feel 2.5 times Archimedes' force (tests/regression/
// couplingTest.cpp checks the force against rho g V). The structure's own
// momentum still changes by f_a^F: its acceleration is f_a^F / m_a.
#pragma once
#include "sphCore/hostDevice.H"

namespace sph
{
template <class T>
struct StructureBoundaryMassT
{
    // m~_a = rho_a V_a, V_a = m_a / rho_s,a
    SPH_HD T operator()(T solidMass, T solidDensity, T boundaryDensity) const
    {
        return solidMass * (boundaryDensity / solidDensity);
    }
};

using StructureBoundaryMass = StructureBoundaryMassT<real>;
}
