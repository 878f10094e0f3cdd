# Tests under MPI: Segment Tree Probe and Resample With Dataset (Segment Tree
# locator) between distributed meshes in `pvbatch --symmetric` on 2 and 3
# ranks, the probe on a 2-rank pvserver with pvpython as the client, the
# mesher's pieces on 2 and 3 ranks, and Adaptive Remesh and the Patch Remesher
# on the mesher's distributed output on 2 and 3 ranks.
# Where mpirun, pvbatch or pvserver is missing the tests are still listed and
# report themselves skipped (SKIP_REGULAR_EXPRESSION), so the gap shows in
# ctest's summary, and configuring says why.
if (NOT ADAPTIVE_REMESHING_PARAVIEW)
  return ()
endif ()

find_program(MPIRUN_EXECUTABLE NAMES mpirun mpiexec)
find_program(PVBATCH_EXECUTABLE pvbatch)
find_program(PVSERVER_EXECUTABLE pvserver)
find_program(PVPYTHON_EXECUTABLE pvpython)

# Open MPI refuses to run as root and to start more ranks than cores unless told.
set(_mpi_options)
if (MPIRUN_EXECUTABLE)
  execute_process(COMMAND "${MPIRUN_EXECUTABLE}" --version
    OUTPUT_VARIABLE _mpirun_version ERROR_QUIET TIMEOUT 30)
  if (_mpirun_version MATCHES "Open MPI|OpenRTE")
    set(_mpi_options --allow-run-as-root --oversubscribe)
  endif ()
endif ()

set(_mpi_python "${CMAKE_CURRENT_SOURCE_DIR}/Python")
set(_mpi_tests mpi.Probe2Ranks mpi.Probe3Ranks mpi.ProbeServer2Ranks mpi.Mesher2Ranks mpi.Mesher3Ranks
  mpi.Remesh2Ranks mpi.Remesh3Ranks)
if (MPIRUN_EXECUTABLE AND PVBATCH_EXECUTABLE)
  foreach (ranks 2 3)
    add_test(NAME mpi.Probe${ranks}Ranks
      COMMAND "${MPIRUN_EXECUTABLE}" ${_mpi_options} -np ${ranks}
        "${PVBATCH_EXECUTABLE}" --symmetric "${_mpi_python}/MPIProbe.py"
        "$<TARGET_FILE:AdaptiveRemeshing>")
    add_test(NAME mpi.Mesher${ranks}Ranks
      COMMAND "${MPIRUN_EXECUTABLE}" ${_mpi_options} -np ${ranks}
        "${PVBATCH_EXECUTABLE}" --symmetric "${_mpi_python}/MPIMesher.py"
        "$<TARGET_FILE:AdaptiveRemeshing>" "${PROJECT_SOURCE_DIR}/Data")
    add_test(NAME mpi.Remesh${ranks}Ranks
      COMMAND "${MPIRUN_EXECUTABLE}" ${_mpi_options} -np ${ranks}
        "${PVBATCH_EXECUTABLE}" --symmetric "${_mpi_python}/MPIRemesh.py"
        "$<TARGET_FILE:AdaptiveRemeshing>" "${PROJECT_SOURCE_DIR}/Data")
  endforeach ()
else ()
  message(STATUS "MPI tests: mpirun or pvbatch not found; mpi.Probe*Ranks, mpi.Mesher*Ranks and mpi.Remesh*Ranks are skipped")
  foreach (ranks 2 3)
    add_test(NAME mpi.Probe${ranks}Ranks
      COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: mpirun or pvbatch not found")
    add_test(NAME mpi.Mesher${ranks}Ranks
      COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: mpirun or pvbatch not found")
    add_test(NAME mpi.Remesh${ranks}Ranks
      COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: mpirun or pvbatch not found")
  endforeach ()
endif ()
if (MPIRUN_EXECUTABLE AND PVSERVER_EXECUTABLE AND PVPYTHON_EXECUTABLE)
  add_test(NAME mpi.ProbeServer2Ranks
    COMMAND "${PVPYTHON_EXECUTABLE}" "${_mpi_python}/MPIProbeServer.py"
      "$<TARGET_FILE:AdaptiveRemeshing>" "${MPIRUN_EXECUTABLE}" "${PVSERVER_EXECUTABLE}" 2
      ${_mpi_options})
else ()
  message(STATUS "MPI tests: mpirun, pvserver or pvpython not found; mpi.ProbeServer2Ranks is skipped")
  add_test(NAME mpi.ProbeServer2Ranks
    COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: mpirun, pvserver or pvpython not found")
endif ()
# A wait on another rank must never hang ctest: each test has a time bound.
# PROCESSORS: the ranks share the machine's cores with the other tests.
set_tests_properties(${_mpi_tests} PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS mpi
  SKIP_REGULAR_EXPRESSION "^SKIPPED: ")
