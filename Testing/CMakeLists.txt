find_package(GTest REQUIRED)
include(GoogleTest)

add_library(MeshChecker STATIC Cxx/MeshChecker.cxx Cxx/MesherCases.cxx)
target_link_libraries(MeshChecker PUBLIC AdaptiveRemeshingCore)
target_include_directories(MeshChecker PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")

# Each test executable's sources are listed here, in one place; the *.cmake
# files included at the end hold only the tests that run scripts.

# The Core on its own, without VTK.
add_executable(CoreTests
  Cxx/TestGeometry.cxx
  Cxx/TestFrontTree.cxx
  Cxx/TestFaceHeap.cxx
  Cxx/TestSizeField.cxx
  Cxx/TestMesher.cxx
  Cxx/TestMesherFeatures.cxx
  Cxx/TestMesherGaps.cxx
  Cxx/TestPatchRemesher.cxx
  Cxx/TestMesherErrors.cxx
  Cxx/TestSegmentTree.cxx
  Cxx/TestSimplexLocator.cxx
  Cxx/TestMesherRandom.cxx
  Cxx/TestMesherFrame.cxx
  Cxx/TestMemoryBudget.cxx
  Cxx/TestSizeFromSolution.cxx
  Cxx/TestMeditFormat.cxx
  Cxx/TestAdaptiveRemesh.cxx)
target_link_libraries(CoreTests PRIVATE AdaptiveRemeshingCore MeshChecker GTest::gtest_main)
gtest_discover_tests(CoreTests DISCOVERY_MODE PRE_TEST)

# The random test again on a Core built with ARM_FRONT_CHECKS: after every
# triangle the front's area plus the mesh's must equal the domain's and no
# front point may lie inside the new triangle (quadratic cost: fewer cases).
set(checked_core_sources)
foreach (source IN LISTS ADAPTIVE_REMESHING_CORE_SOURCES)
  list(APPEND checked_core_sources "${PROJECT_SOURCE_DIR}/${source}")
endforeach ()
add_executable(CoreInvariantTests Cxx/TestMesherRandom.cxx Cxx/MeshChecker.cxx
  Cxx/MesherCases.cxx ${checked_core_sources})
target_include_directories(CoreInvariantTests PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core"
  "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")
target_compile_definitions(CoreInvariantTests PRIVATE ARM_FRONT_CHECKS ARM_RANDOM_CASES=150)
target_link_libraries(CoreInvariantTests PRIVATE GTest::gtest_main)
add_test(NAME CoreInvariants.RandomPolygons COMMAND CoreInvariantTests)

# The VTK classes, and helpers that make their inputs.
add_executable(FilterTests
  Cxx/TestAdvancingFrontMesher.cxx
  Cxx/TestTrianglePolyReader.cxx
  Cxx/TestMeditReader.cxx
  Cxx/TestSegmentTreeCellLocator.cxx
  Cxx/TestSegmentTreeProbeFilter.cxx
  Cxx/TestPatchRemesherFilter.cxx
  Cxx/TestMeshSizeFromSolution.cxx
  Cxx/TestAdaptiveRemesher.cxx
  Cxx/FilterMeshes.cxx
  Cxx/SquareMeshes.cxx)
target_link_libraries(FilterTests PRIVATE AdaptiveRemeshing::Filters MeshChecker VTK::IOXML
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore GTest::gtest_main)
target_compile_definitions(FilterTests PRIVATE
  "ARM_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
gtest_discover_tests(FilterTests DISCOVERY_MODE PRE_TEST)

# The mesher on several threads and across ranks (Filters/Core/Parallel):
# Core and the VTK filter.
add_executable(ParallelTests
  Cxx/ParallelCases.cxx
  Cxx/TestParallelMesher.cxx
  Cxx/TestRankMesher.cxx)
target_link_libraries(ParallelTests PRIVATE AdaptiveRemeshing::Filters MeshChecker VTK::IOXML
  VTK::CommonCore VTK::CommonDataModel GTest::gtest_main)
target_compile_definitions(ParallelTests PRIVATE "ARM_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
gtest_discover_tests(ParallelTests DISCOVERY_MODE PRE_TEST)

# Robustness: random valid and bad inputs (Testing/Fuzz), and, with clang,
# libFuzzer targets (Testing/Fuzz/run_libfuzzer.sh).
add_library(FuzzCases STATIC
  Fuzz/FuzzDomains.cxx
  Fuzz/FuzzBadInputs.cxx
  Fuzz/FuzzCases.cxx)
target_link_libraries(FuzzCases PUBLIC MeshChecker AdaptiveRemeshingCore)
target_include_directories(FuzzCases PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz")

# A bounded sample (300 valid domains and 300 bad inputs, about 10 s in Release).
add_executable(FuzzSampleTests Fuzz/TestFuzzSample.cxx)
target_link_libraries(FuzzSampleTests PRIVATE FuzzCases GTest::gtest_main)
gtest_discover_tests(FuzzSampleTests DISCOVERY_MODE PRE_TEST)

# Any count from any seed, failing cases kept as files (Fuzz/run_fuzz.sh).
add_executable(fuzz_domains Fuzz/fuzz_domains.cxx)
target_link_libraries(fuzz_domains PRIVATE FuzzCases)

# libFuzzer needs clang: configure with CXX=clang++ and this option on.
option(ADAPTIVE_REMESHING_LIBFUZZER "Build the libFuzzer targets (clang only)" OFF)
if (ADAPTIVE_REMESHING_LIBFUZZER)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ADAPTIVE_REMESHING_LIBFUZZER needs clang (CMAKE_CXX_COMPILER=clang++)")
  endif ()
  add_executable(fuzz_mesher_bytes Fuzz/FuzzMesherBytes.cxx)
  target_link_libraries(fuzz_mesher_bytes PRIVATE AdaptiveRemeshingCore)
  target_compile_options(fuzz_mesher_bytes PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_mesher_bytes PRIVATE -fsanitize=fuzzer)
  add_executable(fuzz_poly_reader Fuzz/FuzzPolyReader.cxx)
  target_link_libraries(fuzz_poly_reader PRIVATE AdaptiveRemeshing::Filters VTK::CommonCore
    VTK::CommonDataModel)
  target_compile_options(fuzz_poly_reader PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_poly_reader PRIVATE -fsanitize=fuzzer)
endif ()

if (ADAPTIVE_REMESHING_PARAVIEW)
  find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
  add_test(NAME pvpython.MeshPolyFile
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestMeshPolyFile.py"
      "$<TARGET_FILE:AdaptiveRemeshing>" "${PROJECT_SOURCE_DIR}/Data")
  set_tests_properties(pvpython.MeshPolyFile PROPERTIES TIMEOUT 300)
  add_test(NAME pvpython.SegmentTreeProbe
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestSegmentTreeProbe.py"
      "$<TARGET_FILE:AdaptiveRemeshing>" "${PROJECT_SOURCE_DIR}/Data")
  set_tests_properties(pvpython.SegmentTreeProbe PROPERTIES TIMEOUT 300)
  add_test(NAME pvpython.AdaptiveLoop
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${PROJECT_SOURCE_DIR}/Examples/Python/adaptive_loop.py"
      "$<TARGET_FILE:AdaptiveRemeshing>" "${PROJECT_SOURCE_DIR}/Data")
  set_tests_properties(pvpython.AdaptiveLoop PROPERTIES TIMEOUT 300)
endif ()

# The command-line mesher (Examples/Cxx/arm_mesh.cxx, added after this folder):
# its usage, and clear one-line errors for a missing file and a bad option value.
add_test(NAME arm_mesh.Help COMMAND arm_mesh --help)
set_tests_properties(arm_mesh.Help PROPERTIES PASS_REGULAR_EXPRESSION "usage: .*--size h")
add_test(NAME arm_mesh.MissingInput COMMAND arm_mesh "${CMAKE_CURRENT_BINARY_DIR}/no-such-file.vtp")
set_tests_properties(arm_mesh.MissingInput PROPERTIES
  PASS_REGULAR_EXPRESSION "cannot read .*no-such-file.vtp" FAIL_REGULAR_EXPRESSION "vtkXMLReader")
add_test(NAME arm_mesh.BadSize COMMAND arm_mesh "${PROJECT_SOURCE_DIR}/Data/square.vtp" --size abc)
set_tests_properties(arm_mesh.BadSize PROPERTIES PASS_REGULAR_EXPRESSION "--size needs a number above 0")
add_test(NAME arm_mesh.GradationOutOfRange
  COMMAND arm_mesh "${PROJECT_SOURCE_DIR}/Data/square.vtp" --gradation 20)
set_tests_properties(arm_mesh.GradationOutOfRange PROPERTIES
  PASS_REGULAR_EXPRESSION "--gradation needs a number above 1 and at most 10")
add_test(NAME arm_mesh.MeshesTheSquare COMMAND arm_mesh "${PROJECT_SOURCE_DIR}/Data/square.vtp"
  "${CMAKE_CURRENT_BINARY_DIR}/square_cli.vtu" --size 0.1)
set_tests_properties(arm_mesh.MeshesTheSquare PROPERTIES
  PASS_REGULAR_EXPRESSION "square.vtp: [0-9]+ triangles.*-> .*square_cli.vtu")

# The Filters module on its own, with find_package(VTK) against ParaView's VTK,
# as a plain VTK C++ project would build it.
if (ADAPTIVE_REMESHING_PARAVIEW AND DEFINED VTK_DIR)
  add_test(NAME build.PlainVTK
    COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${PROJECT_SOURCE_DIR}"
      "${CMAKE_BINARY_DIR}/plain-vtk" --build-generator "${CMAKE_GENERATOR}"
      --build-options -DADAPTIVE_REMESHING_PARAVIEW=OFF -DBUILD_TESTING=OFF
        "-DVTK_DIR=${VTK_DIR}" -DCMAKE_BUILD_TYPE=Release
      --test-command "${CMAKE_BINARY_DIR}/plain-vtk/bin/arm_mesh"
        "${PROJECT_SOURCE_DIR}/Data/square.vtp" "${CMAKE_BINARY_DIR}/plain-vtk/square.vtu")
  set_tests_properties(build.PlainVTK PROPERTIES TIMEOUT 900)
endif ()

# The VTK classes against VTK 9.1's API (compiled, not linked; see the script).
find_program(BASH_EXECUTABLE bash)
if (BASH_EXECUTABLE AND (CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR CMAKE_CXX_COMPILER_ID MATCHES "Clang"))
  add_test(NAME build.Vtk91Api
    COMMAND "${BASH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/CheckVtk91Api.sh"
      "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/Filters" "${CMAKE_BINARY_DIR}/vtk-9.1"
      "${CMAKE_CXX_COMPILER}")
  set_tests_properties(build.Vtk91Api PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif ()

# The tests that run scripts, in files of their own, one per part of the project.
foreach (part Docs Images Defaults Adaptation Convergence GUI Parallel MPI Formats)
  include("${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake")
endforeach ()
