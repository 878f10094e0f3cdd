# The filters' defaults in pvpython on readers that were never updated: the
# input's MeshSize is used, None still gives Target Size, and the Patch
# Remesher and the probe keep their default array names (Python/TestDefaults.py).
if (ADAPTIVE_REMESHING_PARAVIEW)
  add_test(NAME pvpython.Defaults
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestDefaults.py"
      "$<TARGET_FILE:AdaptiveRemeshing>" "${PROJECT_SOURCE_DIR}/Data")
  set_tests_properties(pvpython.Defaults PROPERTIES TIMEOUT 300)
endif ()
