// Reads what blockParticles builds from a case:
//   system/blockParticlesDict    geometry (below)
//   constant/physicalProperties  gravity (default 0) and materials { name { type fluid|solid; rho ..;
//                                c0 ..; mu ..; E ..; nu ..; } } (in file order = material index)
//   system/sphSchemes            hOverDp (optional file and entry, default 1.3)
//
// system/blockParticlesDict:
//   dp      0.002;                        // particle spacing [m] (#eval{} allowed)
//   domain  { min (x y z); max (x y z); periodic (y); } // particles outside are removed;
//             // periodic (optional, any of x y z): the extent along the axis is the period
//             // (a whole number of dp, over 2h); walls across it are not made
//   fluid   { column { min (..); max (..); material water; } }
//   walls   { tank { type box; min (..); max (..); layers 3; openTop yes; material water; } }
//             // min/max: inner (fluid-side) faces; layers default ceil(2h/dp);
//             // material (a fluid) default: that of the first fluid block
//   solids  { gate { min (..); max (..); material rubber;
//                    clamped { min (..); max (..); }        // or clamped { a { min; max; } b {..} }
//                    traction { top { min (..); max (..); stress (0 1e6 0); rampTime 0; } }
//                    initialVelocity { type uniform; value (0 0 0.1); } } }   // readInitialVelocity.H
//   voids   { notch { min (..); max (..); } }
//   probes  { tip { position (x y z); body gate; } }
// Every sub-dictionary is optional except domain. Unknown keywords are errors
// ("did you mean"); geometry is checked by generateParticles().
#pragma once
#include "blockParticlesSpec.H"
#include <string>

namespace sph
{
BlockParticlesSpec readBlockParticlesDict(const std::string& caseDir);
}
