// Synthetic cases for the sampling tests: particles placed by hand, written
// with writeState into time folders of a scratch case directory, so every
// sampled answer is known exactly.
#pragma once
#include "scratchDirectory.H"
#include "sampling/crackSample.H"
#include "caseIO/stateFile.H"
#include "sphCore/hostDevice.H"
#include "sphCore/particleKind.H"
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sph::test
{
struct Particle
{
    std::array<double, 3> x{0, 0, 0};
    std::array<double, 3> v{0, 0, 0};
    double pressure = 0, density = 1000, mass = 1;
    ParticleKind kind = ParticleKind::fluid;
    int body = 0;
    std::int64_t id = 0;
};

// bodies "column gate" (fluid, solid), dp 0.01, h 0.013
StateMetadata syntheticMetadata(double time);

ParticleFields makeFields(const std::vector<Particle>& particles);

// makeFields plus a real "damage" field, D_i = damageOf(particle i)
ParticleFields withDamage(const std::vector<Particle>& particles, const std::function<double(const Particle&)>& damageOf);

// <dir>/<timeName(t)>/particles.h5
void writeTime(const ScratchDirectory& dir, double t, const std::vector<Particle>& particles);
void writeTime(const ScratchDirectory& dir, double t, const ParticleFields& fields, const StateMetadata& meta);

// nx*ny*nz lattice of spacing dp from origin, kind/body given, ids from firstId
std::vector<Particle> lattice(std::array<double, 3> origin, int nx, int ny, int nz, double dp, ParticleKind kind,
                              int body, std::int64_t firstId);

// by brute force: for each particle s, the particles t != s within radius
// of it (with a relative tolerance of 1e-6), in index order; through the
// nearest image along x when periodX > 0
std::vector<std::vector<std::size_t>> partnersWithin(const std::vector<Particle>& particles, double radius,
                                                     double periodX = 0);

// runCrackSample on the case dir, its log in *log when given
CrackSampleReport crackSampleOf(const ScratchDirectory& dir, std::string* log = nullptr);

// writes <dir>/<relative> with text (folders created)
void writeFile(const ScratchDirectory& dir, const std::string& relative, const std::string& text);
std::string readFile(const std::string& path);

// the FatalError message of f(), "" if it does not throw
template <class F> std::string errorOf(F&& f)
{
    try { f(); }
    catch (const std::exception& e) { return e.what(); }
    return "";
}
}
