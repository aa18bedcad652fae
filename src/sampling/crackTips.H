// Crack-tip analysis of the damaged solid particles, for the mode-I crack
// branching plate of the paper (section "3D crack branching under mode-I
// loading", v_crack = |x_t - x_{t-dt}| / dt). Host code; the solver may call
// analyseCrackTips on its host copy of the particles in the time loop, and
// feed CrackHistory::add, as crackSample does with the written states.
//
// One state (analyseCrackTips). With s = (x - origin).direction (along the
// crack) and y = (x - origin).branchAxis (across it, in the plate's plane):
//  1. the damaged particles (D > damageThreshold; solid kind; of `body` if
//     given) with s >= -dp are cut into slices of sliceWidth*dp along s,
//     slice k holding -dp + k*w <= s < -dp + (k+1)*w;
//  2. in each slice they are sorted by y and split into clusters wherever two
//     neighbours are more than gap*dp apart; clusters of fewer than
//     minParticles particles are dropped (isolated broken particles);
//  3. damaged length L = the largest s of a kept cluster's particle;
//     branches = the largest cluster count of the slices that reach into the
//     outer half of the damaged length (slice end > L/2, the last slice
//     always). A wide straight crack is one cluster per slice, so 1; a
//     Y-shaped crack whose arms are more than gap*dp apart in its outer half
//     is 2. The stem near the notch, where the arms have not yet separated,
//     does not lower the count;
//  4. tips: the slices are walked from the last one back to the origin and
//     the clusters chained: a cluster continues a chain whose latest cluster
//     lies one or two slices farther out (one empty slice is bridged) and is
//     at most gap*dp away across the crack (y intervals); a cluster that
//     continues none starts a chain, i.e. it is the outermost cluster of a
//     branch, and gives a tip. The tip is the cluster's mean position moved
//     along `direction` to the cluster's largest s (its farthest damaged
//     particle), so the tip does not jitter by half a slice as the crack
//     grows one particle at a time; its length is that s (the origin's s is
//     0). Tips are listed leading (largest length) first.
//  5. initiated: some damaged particle lies within 3 dp of the origin in the
//     (direction, branchAxis) plane; the thickness coordinate is ignored, as
//     the notch front is a line across the plate.
//
// Series (CrackHistory), over the states in time order:
//   initiation time  the first state that is initiated (point 5);
//   branching time   the first state with branches >= 2 whose next state, if
//                    there is one, also has branches >= 2;
//   tip speed        |x_lead(t) - x_prev| / (t - t_prev) (paper), x_lead the
//                    leading tip at t and x_prev the tip of the previous state
//                    nearest to it (so that a switch of the leading arm after
//                    branching is not taken for a jump); undefined while
//                    either state has no tip.
//
// Dictionary (the crack sub-dictionary of system/crackSampleDict):
//   crack
//   {
//       body       plate;             // optional: only this solid body (default: all solids)
//       origin     (0.05 0.02 0.002); // the notch tip
//       direction  (1 0 0);           // the direction the crack runs (normalised)
//       branchAxis (0 1 0);           // in-plane axis normal to direction along which branches separate
//       sliceWidth 2;                 // slice width in dp (default 2)
//       gap        3;                 // cluster gap in dp, > 1 (default 3)
//       minParticles 2;               // smallest cluster (default 2)
//       dp         0.0002;            // optional: particle spacing (default: the state's dp attribute)
//       rayleighSpeed 2120;           // optional: Rayleigh wave speed [m/s], the bound drawn by -plot
//   }
#pragma once
#include "dictionary/dictionary.H"
#include "sphCore/particleFields.H"
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace sph
{
inline constexpr double crackInitiationRadius = 3;  // in dp, point 5 above

struct CrackTipSettings
{
    std::array<double, 3> origin{0, 0, 0};
    std::array<double, 3> direction{1, 0, 0};   // unit
    std::array<double, 3> branchAxis{0, 1, 0};  // unit, normal to direction
    double sliceWidth = 2, gap = 3;             // in dp
    std::size_t minParticles = 2;
    double damageThreshold = 0;
    std::string bodyName;   // "" = every solid body
    int body = -1;          // index of bodyName in the case's bodies, -1 = every solid body
    double dp = 0;          // 0 = take the state's dp attribute
    double rayleighSpeed = 0;  // 0 = none
    // measured or published initiation and branching times [s] that the
    // summary compares with (initiationError, branchingError, timingError); 0 = none
    double initiationReference = 0, branchingReference = 0;
};

// The crack sub-dictionary (keywords checked, located errors: direction or
// branchAxis zero, branchAxis not normal to direction, sliceWidth <= 0,
// gap <= 1, minParticles < 1 ...). body is left unresolved (-1).
CrackTipSettings readCrackTipSettings(const Dictionary& crack, double damageThreshold);

struct CrackCluster
{
    std::size_t particles = 0;
    std::array<double, 3> mean{0, 0, 0};  // mean position
    double sMax = 0;                      // largest s of its particles
    double yMin = 0, yMax = 0;            // its extent along branchAxis
};

struct CrackSlice
{
    long index = 0;
    double sBegin = 0, sEnd = 0;        // relative to the origin
    std::vector<CrackCluster> clusters;  // by increasing y
};

struct CrackTip
{
    std::array<double, 3> position{0, 0, 0};
    double length = 0;  // (position - origin).direction
};

struct CrackTipState
{
    std::size_t damagedAhead = 0;   // damaged particles with s >= -dp
    bool initiated = false;         // point 5
    double damagedLength = 0;       // L of point 3 (0 without clusters)
    int branches = 0;               // point 3 (0 without clusters)
    std::vector<CrackSlice> slices; // with at least one kept cluster, by increasing s
    std::vector<CrackTip> tips;     // leading first

    bool hasTip() const { return !tips.empty(); }
    const CrackTip& leadingTip() const { return tips.front(); }
    double crackLength() const { return tips.empty() ? 0.0 : tips.front().length; }
};

// One state; needs the fields position and damage (kind and body if present
// or asked for). FatalError naming a missing field or a dp <= 0.
CrackTipState analyseCrackTips(const ParticleFields& fields, const CrackTipSettings& settings, double dp);

struct CrackHistoryEntry
{
    double time = 0;
    CrackTipState state;
    bool hasSpeed = false;  // both this and the previous state have a tip
    double tipSpeed = 0;    // of the leading tip, see above
};

class CrackHistory
{
public:
    // Appends a state later than the last one (FatalError otherwise) and
    // computes its tip speed.
    const CrackHistoryEntry& add(double time, CrackTipState state);

    const std::vector<CrackHistoryEntry>& entries() const { return entries_; }
    std::optional<double> initiationTime() const;
    // provisional for the last state (its next state is not known yet)
    std::optional<double> branchingTime() const;
    std::optional<double> maxTipSpeed() const;
    std::optional<double> maxTipSpeedTime() const;
    double finalCrackLength() const;  // 0 when empty

private:
    std::vector<CrackHistoryEntry> entries_;
};
}
