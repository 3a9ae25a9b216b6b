# Benchmarks: programs that print figures (`name: value`), never timed tests.
add_executable(collisionBenchmark collisionBenchmark.cpp)
target_link_libraries(collisionBenchmark PRIVATE dpm)
add_executable(softSphereBenchmark softSphereBenchmark.cpp)
target_link_libraries(softSphereBenchmark PRIVATE dpmEngine)
