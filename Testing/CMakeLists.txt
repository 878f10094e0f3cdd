find_package(GTest REQUIRED)
include(GoogleTest)

add_library(MeshChecker STATIC Cxx/MeshChecker.cxx Cxx/MesherCases.cxx)
target_link_libraries(MeshChecker PUBLIC AdaptiveRemeshingCore)
target_include_directories(MeshChecker PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")

add_executable(CoreTests
  Cxx/TestGeometry.cxx
  Cxx/TestFrontTree.cxx
  Cxx/TestFaceHeap.cxx
  Cxx/TestSizeField.cxx
  Cxx/TestMesher.cxx
  Cxx/TestMesherFeatures.cxx
  Cxx/TestPatchRemesher.cxx
  Cxx/TestMesherErrors.cxx
  Cxx/TestSegmentTree.cxx
  Cxx/TestSimplexLocator.cxx
  Cxx/TestMesherRandom.cxx
  Cxx/TestMesherFrame.cxx
  Cxx/TestMemoryBudget.cxx)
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

add_executable(FilterTests
  Cxx/TestAdvancingFrontMesher.cxx
  Cxx/TestTrianglePolyReader.cxx
  Cxx/TestSegmentTreeCellLocator.cxx
  Cxx/TestSegmentTreeProbeFilter.cxx
  Cxx/SquareMeshes.cxx)
target_link_libraries(FilterTests PRIVATE AdaptiveRemeshing::Filters MeshChecker VTK::IOXML
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore GTest::gtest_main)
target_compile_definitions(FilterTests PRIVATE
  "ARM_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
gtest_discover_tests(FilterTests DISCOVERY_MODE PRE_TEST)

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

# Tests kept in files of their own, one per part of the project.
foreach (part Docs Images Defaults Adaptation Robustness Convergence)
  include("${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake" OPTIONAL)
endforeach ()
include("${CMAKE_CURRENT_SOURCE_DIR}/GUI.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/Parallel.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/MPI.cmake" OPTIONAL)
