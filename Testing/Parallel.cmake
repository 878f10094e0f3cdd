# The mesher on several threads (Filters/Core/Parallel): Core and the VTK filter.
add_executable(ParallelTests Cxx/TestParallelMesher.cxx)
target_link_libraries(ParallelTests PRIVATE AdaptiveRemeshing::Filters MeshChecker VTK::IOXML
  VTK::CommonCore VTK::CommonDataModel GTest::gtest_main)
target_compile_definitions(ParallelTests PRIVATE "ARM_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
gtest_discover_tests(ParallelTests DISCOVERY_MODE PRE_TEST)
