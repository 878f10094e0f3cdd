find_package(GTest REQUIRED)
include(GoogleTest)

add_library(MeshChecker STATIC Cxx/MeshChecker.cxx Cxx/MesherCases.cxx)
target_link_libraries(MeshChecker PUBLIC AdaptiveRemeshingCore)
target_include_directories(MeshChecker PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")

add_executable(CoreTests
  Cxx/TestGeometry.cxx
  Cxx/TestFrontTree.cxx
  Cxx/TestSizeField.cxx
  Cxx/TestMesher.cxx
  Cxx/TestMesherErrors.cxx
  Cxx/TestMesherRandom.cxx)
target_link_libraries(CoreTests PRIVATE AdaptiveRemeshingCore MeshChecker GTest::gtest_main)
gtest_discover_tests(CoreTests DISCOVERY_MODE PRE_TEST)

add_executable(FilterTests
  Cxx/TestAdvancingFrontMesher.cxx
  Cxx/TestTrianglePolyReader.cxx)
target_link_libraries(FilterTests PRIVATE AdaptiveRemeshing::Filters MeshChecker VTK::IOXML
  VTK::CommonCore VTK::CommonDataModel GTest::gtest_main)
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
endif ()
