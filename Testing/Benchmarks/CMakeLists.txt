# Google Benchmark programs; never part of ctest. Build with
#   cmake -S . -B build -DADAPTIVE_REMESHING_BENCHMARKS=ON && cmake --build build -j2
#   ./build/bin/BenchMesher && ./build/bin/BenchLocator && ./build/bin/BenchAdaptiveStep
#   ./build/bin/BenchFormats (the Medit and Gmsh files against .vtu)
# FreeFem/run_adaptive_step.sh runs BenchAdaptiveStep against FreeFEM's adaptmesh
# and FreeFem/run_lshape.sh the L-shape convergence against it (FreeFem++).
find_package(benchmark REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)

add_executable(BenchMesher BenchMesher.cxx)
target_include_directories(BenchMesher PRIVATE "${GMSH_INCLUDE_DIR}")
target_link_libraries(BenchMesher PRIVATE AdaptiveRemeshingCore benchmark::benchmark
  "${GMSH_LIBRARY}")

add_executable(BenchLocator BenchLocator.cxx BenchLocatorInputs.cxx BenchLocatorPeers.cxx
  ../Cxx/SquareMeshes.cxx)
target_include_directories(BenchLocator PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Cxx")
target_link_libraries(BenchLocator PRIVATE AdaptiveRemeshing::Filters AdaptiveRemeshingCore
  benchmark::benchmark VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore)

# One adaptive step through the VTK filter, stage by stage, against the mesher.
add_executable(BenchAdaptiveStep BenchAdaptiveStep.cxx)
target_link_libraries(BenchAdaptiveStep PRIVATE AdaptiveRemeshing::Filters
  VTK::CommonCore VTK::CommonDataModel)

# One thread against two on the unit square, through the Core and the VTK filter.
add_executable(BenchParallelMesher BenchParallelMesher.cxx)
target_link_libraries(BenchParallelMesher PRIVATE AdaptiveRemeshing::Filters AdaptiveRemeshingCore
  VTK::CommonCore VTK::CommonDataModel)

# The Medit and Gmsh readers and writers against VTK's .vtu, through the VTK classes.
add_executable(BenchFormats BenchFormats.cxx)
target_link_libraries(BenchFormats PRIVATE AdaptiveRemeshing::Filters benchmark::benchmark
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
if (ADAPTIVE_REMESHING_GMSH)
  target_compile_definitions(BenchFormats PRIVATE ARM_BENCH_GMSH_READER)
endif ()
