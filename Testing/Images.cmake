# The ParaView pictures of docs/images, rendered into the build tree (never
# into docs/images) on private Xvfb servers (never the user's display),
# checked to be written and not blank, and their label numbers compared with
# the committed docs/images/images.csv; with xdotool and ImageMagick also the
# GUI screenshot. Skipped (77) without Xvfb and xvfb-run: Debian's ParaView
# renders through X only.
if (ADAPTIVE_REMESHING_PARAVIEW)
  find_program(BASH_EXECUTABLE bash)
  if (BASH_EXECUTABLE)
    add_test(NAME pvpython.Images
      COMMAND "${BASH_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/docs/images/test_images.sh"
        "${PVPYTHON_EXECUTABLE}" "$<TARGET_FILE:AdaptiveRemeshing>" "${PROJECT_SOURCE_DIR}"
        "${CMAKE_CURRENT_BINARY_DIR}/images")
    set_tests_properties(pvpython.Images PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
  endif ()
endif ()
