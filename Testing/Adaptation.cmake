# The adaptive loop in pvpython: the size field from a solution's error, and
# adaptive remeshing (Python/TestAdaptiveRemesh.py).
if (ADAPTIVE_REMESHING_PARAVIEW)
  add_test(NAME pvpython.AdaptiveRemesh
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestAdaptiveRemesh.py"
      "$<TARGET_FILE:AdaptiveRemeshing>" "${PROJECT_SOURCE_DIR}/Data")
  set_tests_properties(pvpython.AdaptiveRemesh PROPERTIES TIMEOUT 300)
endif ()
