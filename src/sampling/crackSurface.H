// Crack surface of the solids in one written state, from the broken
// pseudo-springs (paper section 3.3), as VTK XML PolyData for ParaView.
//
// Facets. Each broken spring between slots s and t whose reference length is
// at most facetSpringLength * dp gives one facet: the square of side dp on the
// plane normal to the spring (unit normal e = (X_t - X_s)/|X_t - X_s|, s < t)
// through its midpoint (X_s + X_t)/2, with edges along u = e x a / |e x a|
// (a: the coordinate axis least aligned with e, the first of x, y, z on a
// tie) and v = e x u, corners c -+ u dp/2 -+ v dp/2 counter-clockwise about
// e. On the simple-cubic lattice of spacing dp these are the faces of the
// particles' dual cells (cubes of side dp) between the two ends: the facets
// of the broken nearest-neighbour springs tile a cut exactly, and a plane cut
// through a block of n1 x n2 particle columns has area n1 n2 dp^2. The
// diagonal springs (sqrt(2) dp, sqrt(3) dp, within the spring radius of
// fracture/pseudoSpringNetwork.H) give no facet: on the lattice every cut
// that separates two particles breaks the nearest-neighbour springs between
// them, and the diagonal ones crossing the same cut would only cover it twice.
// A spring counts as broken when either end marks it (bit k of the
// "brokenSpringMask" of a slot is its k-th spring, as fragments.H) and both
// ends are in the state; a spring with an end that left the domain gives none.
//
// Geometry: the reference positions ("referencePosition", the network's), so
// a crack stays where it formed. Where the state has "displacement" (u = x -
// X) the four points of a facet carry the mean u of the spring's two ends as
// point data "displacement": ParaView's Warp By Vector (scale 1) moves the
// facets with the material (each facet keeps its own points: no point is
// shared between facets). Crack area = facets * dp^2.
//
// Cell data: firstBrokenTime (the time of the first analysed state in which
// the facet's spring was broken, tracked over the states in time order by
// CrackSurfaceTracker; colour by it to see the crack grow), springLength [m],
// body (index into the case's bodies), normal (e, unit). Field data
// TimeValue: the state's time.
//
// system/crackSampleDict (optional):
//   surface
//   {
//       facetSpringLength 1.2;  // [dp] springs up to this reference length give
//   }                           // facets (default 1.2: the nearest neighbours; >= 1)
// Written by crackSample for every state with the fields of fragments.H:
// postProcessing/crackSample/<startTime>/surface/crackSurface_<timeName>.vtp
// (UInt64-headed appended raw data, little-endian Float64 points) and
// crackSurface.pvd next to them, the collection of those files with their
// times (open it in ParaView to play the series).
#pragma once
#include "dictionary/dictionary.H"
#include "fracture/pseudoSpringNetwork.H"
#include "sphCore/minimumImage.H"
#include "stateFieldAccess.H"
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace sph
{
struct CrackSurfaceSettings
{
    double facetSpringLength = 1.2;  // in dp
};

// The surface sub-dictionary (keywords checked; facetSpringLength >= 1).
CrackSurfaceSettings readCrackSurfaceSettings(const Dictionary& surface);

struct CrackFacet
{
    std::array<std::array<double, 3>, 4> corners{};  // counter-clockwise about normal
    std::array<double, 3> centre{0, 0, 0};           // the spring's midpoint
    std::array<double, 3> normal{0, 0, 0};           // unit, from the lower slot's end to the other
    std::array<double, 3> displacement{0, 0, 0};     // mean u of the two ends (0 without the field)
    double springLength = 0;                         // reference length [m]
    double firstBrokenTime = 0;
    int body = -1;
};

struct CrackSurface
{
    double time = 0;
    std::string timeName;
    double side = 0;                 // facet side = dp [m]
    bool hasDisplacement = false;    // the state has "displacement"
    std::vector<CrackFacet> facets;  // by lower slot, then CSR rank

    double area() const { return double(facets.size()) * side * side; }
};

// dp of a state: its "dp" attribute, else dp of <caseDir>/system/blockParticlesDict
double caseParticleSpacing(const SampledState& state, const std::string& caseDir);

class CrackSurfaceTracker
{
public:
    // net: the network of fragments.H (slots of `first`); dp [m]; image: the
    // periodic axes the network's springs cross
    CrackSurfaceTracker(const PseudoSpringNetwork& net, const CrackSurfaceSettings& settings, double dp,
                        const MinimumImage& image = {});

    // The facets of one state (fields referencePosition, springSlot,
    // brokenSpringMask, body; displacement if present), later than the states
    // before (FatalError otherwise); remembers when each spring first broke.
    CrackSurface surface(const SampledState& state);

private:
    const PseudoSpringNetwork& net_;
    MinimumImageT<double> image_;
    double dp_, maxLength_;
    std::vector<double> firstBroken_;  // per CSR entry of the lower slot; nan: not seen broken
    bool any_ = false;
    double lastTime_ = 0;
};

// VTK XML PolyData of the surface (one quad polygon per facet); FatalError
// naming the file if it cannot be written.
void writeCrackSurfaceVtp(const std::string& path, const CrackSurface& surface);

// ParaView collection of (time, file) pairs; file names relative to the .pvd's folder.
void writeCrackSurfacePvd(const std::string& path, const std::vector<std::pair<double, std::string>>& files);
}
