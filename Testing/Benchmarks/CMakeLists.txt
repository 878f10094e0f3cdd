# Google Benchmark programs; never part of ctest. Build with
#   cmake -S . -B build -DADAPTIVE_REMESHING_BENCHMARKS=ON && cmake --build build -j2
#   ./build/bin/BenchMesher
find_package(benchmark REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)

add_executable(BenchMesher BenchMesher.cxx)
target_include_directories(BenchMesher PRIVATE "${GMSH_INCLUDE_DIR}")
target_link_libraries(BenchMesher PRIVATE AdaptiveRemeshingCore benchmark::benchmark
  "${GMSH_LIBRARY}")
