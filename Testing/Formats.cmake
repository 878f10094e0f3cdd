# Medit .mesh/.sol interop (the Core's and the VTK classes' own tests are in
# CoreTests and FilterTests): meshio reads what vtkMeditWriter writes and the
# reader reads what meshio writes (Python/TestMeditMeshio.py); FreeFEM solves
# on a written .mesh and its savemesh and savesol output reads back
# (Python/TestMeditFreeFem.py, skipped when FreeFem++ or its medit plugin is
# missing).
if (ADAPTIVE_REMESHING_PARAVIEW)
  foreach (test Meshio FreeFem)
    add_test(NAME pvpython.Medit${test}
      COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
        "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestMedit${test}.py"
        "$<TARGET_FILE:AdaptiveRemeshing>" "${CMAKE_CURRENT_BINARY_DIR}/medit-${test}")
    set_tests_properties(pvpython.Medit${test} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  endforeach ()
endif ()

# The Medit parser under libFuzzer (clang; Fuzz/run_libfuzzer_medit.sh builds
# and runs it). Core only: the bytes go to the parser without a file.
if (ADAPTIVE_REMESHING_LIBFUZZER)
  add_executable(fuzz_medit Fuzz/FuzzMedit.cxx)
  target_link_libraries(fuzz_medit PRIVATE AdaptiveRemeshingCore)
  target_compile_options(fuzz_medit PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_medit PRIVATE -fsanitize=fuzzer)
endif ()

# Gmsh .msh: vtkGmshReader and vtkGmshWriter (Cxx/TestGmsh.cxx, which reads
# the files MakeGmshSquare writes with the Gmsh SDK), and meshio against them
# (Python/TestGmshMeshio.py). Without the SDK there is no reader: skipped.
if (ADAPTIVE_REMESHING_GMSH)
  add_executable(MakeGmshSquare Cxx/MakeGmshSquare.cxx)
  target_include_directories(MakeGmshSquare PRIVATE "${GMSH_INCLUDE_DIR}")
  target_link_libraries(MakeGmshSquare PRIVATE "${GMSH_LIBRARY}")
  add_executable(GmshTests Cxx/TestGmsh.cxx)
  target_link_libraries(GmshTests PRIVATE AdaptiveRemeshing::Filters VTK::CommonCore
    VTK::CommonDataModel GTest::gtest_main)
  target_compile_definitions(GmshTests PRIVATE
    "ARM_MAKE_GMSH_SQUARE=\"$<TARGET_FILE:MakeGmshSquare>\"")
  gtest_discover_tests(GmshTests DISCOVERY_MODE PRE_TEST)
  if (ADAPTIVE_REMESHING_PARAVIEW)
    add_test(NAME pvpython.GmshMeshio
      COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
        "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestGmshMeshio.py"
        "$<TARGET_FILE:AdaptiveRemeshing>" "${CMAKE_CURRENT_BINARY_DIR}/gmsh-meshio")
    set_tests_properties(pvpython.GmshMeshio PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  endif ()
else ()
  add_test(NAME Gmsh.SkippedWithoutSdk COMMAND "${CMAKE_COMMAND}" -E echo
    "libgmsh-dev is not installed: no vtkGmshReader, Gmsh tests skipped")
  set_tests_properties(Gmsh.SkippedWithoutSdk PROPERTIES DISABLED ON)
endif ()
