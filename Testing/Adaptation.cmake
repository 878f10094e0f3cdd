# The adaptive loop: the size field from a solution's error, and adaptive remeshing.
target_sources(CoreTests PRIVATE Cxx/TestSizeFromSolution.cxx)
target_sources(CoreTests PRIVATE Cxx/TestAdaptiveRemesh.cxx)
target_sources(FilterTests PRIVATE Cxx/TestAdaptiveRemesher.cxx)
if (ADAPTIVE_REMESHING_PARAVIEW)
  add_test(NAME pvpython.AdaptiveRemesh
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestAdaptiveRemesh.py"
      "$<TARGET_FILE:AdaptiveRemeshing>" "${PROJECT_SOURCE_DIR}/Data")
  set_tests_properties(pvpython.AdaptiveRemesh PROPERTIES TIMEOUT 300)
endif ()
