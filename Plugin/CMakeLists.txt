paraview_add_plugin(AdaptiveRemeshing
  VERSION "${PROJECT_VERSION}"
  MODULES AdaptiveRemeshing::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML AdaptiveRemeshing.xml Adaptation.xml Formats.xml)
