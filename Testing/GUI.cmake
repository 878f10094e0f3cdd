# The plugin in the real ParaView GUI (paraview --script) on a private Xvfb
# display, driven through its Qt widgets with PyQt5: every property of every
# proxy in Plugin/*.xml has a visible, documented widget in the Properties
# panel (gui.Panels), the Filters-menu and Apply workflow meets Adaptive
# Remesh's point target (gui.Workflow), and an array chosen from Python shows
# in the panel and survives Apply (gui.PythonArrays). Skipped (77) without
# Xvfb, the paraview GUI or PyQt5 (Debian: xvfb, paraview, python3-pyqt5).
if (ADAPTIVE_REMESHING_PARAVIEW)
  find_program(BASH_EXECUTABLE bash)
  if (BASH_EXECUTABLE)
    set(gui_tests Panels check_panels Workflow check_workflow PythonArrays check_python_arrays)
    while (gui_tests)
      list(POP_FRONT gui_tests name script)
      add_test(NAME gui.${name}
        COMMAND "${BASH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/GUI/run_gui_test.sh"
          "$<TARGET_FILE:AdaptiveRemeshing>" "${PROJECT_SOURCE_DIR}"
          "${CMAKE_CURRENT_SOURCE_DIR}/GUI/${script}.py")
      set_tests_properties(gui.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
    endwhile ()
  endif ()
endif ()
