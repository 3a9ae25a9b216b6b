# core: particles, settings, box, random, errors, geometry, restart-state interface, forces, fills.
target_sources(dpmEngine PRIVATE externalForce.cpp initialParticles.cpp particles.cpp state.cpp threads.cpp)
