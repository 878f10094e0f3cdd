# The README's pvpython snippets, each run as written (Python/TestReadmeSnippets.py),
# and the documentation's rules: README.md at most 350 lines, no tracked *.md
# speaks of the work's history (the word it looks for is in the script).
if (ADAPTIVE_REMESHING_PARAVIEW)
  add_test(NAME pvpython.ReadmeSnippets
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestReadmeSnippets.py"
      "${PVPYTHON_EXECUTABLE}" "$<TARGET_FILE:AdaptiveRemeshing>" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(pvpython.ReadmeSnippets PROPERTIES TIMEOUT 900)
endif ()
