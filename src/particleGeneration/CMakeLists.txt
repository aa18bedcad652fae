# Box-lattice particle generation for blockParticles: geometry, precedence,
# initial state (with the initial velocity of solids), the reading of
# system/blockParticlesDict, and the case summary.
add_library(sphParticleGeneration STATIC generateParticles.cpp readBlockParticlesDict.cpp caseSummary.cpp
  initialVelocity.cpp readInitialVelocity.cpp)
target_link_libraries(sphParticleGeneration PUBLIC sphCore sphDictionary)
