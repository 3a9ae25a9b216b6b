# closures: ideal-gas density, Ergun, minimum fluidization and terminal velocity.
target_sources(dpmEngine PRIVATE fluidization.cpp)
