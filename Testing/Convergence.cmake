# Finite-element convergence on the L-shape (uniform against adaptive meshes)
# and a front moving through meshes remeshed in patches: pvpython scripts in
# Examples/Python that exit non-zero when the adaptive loop misses its bars.
if (ADAPTIVE_REMESHING_PARAVIEW)
  add_test(NAME pvpython.LShapeConvergence
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${PROJECT_SOURCE_DIR}/Examples/Python/lshape_convergence.py"
      "$<TARGET_FILE:AdaptiveRemeshing>" "${CMAKE_CURRENT_BINARY_DIR}/convergence.png"
      --csv "${CMAKE_CURRENT_BINARY_DIR}/convergence.csv")
  set_tests_properties(pvpython.LShapeConvergence PROPERTIES TIMEOUT 600)
  add_test(NAME pvpython.MovingFront
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${PROJECT_SOURCE_DIR}/Examples/Python/moving_front.py"
      "$<TARGET_FILE:AdaptiveRemeshing>" --csv "${CMAKE_CURRENT_BINARY_DIR}/moving_front.csv")
  set_tests_properties(pvpython.MovingFront PROPERTIES TIMEOUT 600)
endif ()
