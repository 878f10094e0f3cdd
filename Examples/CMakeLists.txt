# The command-line mesher: reads a boundary (.vtp or .poly), writes a .vtu and
# prints the triangle count, quality and time.
add_executable(arm_mesh Cxx/arm_mesh.cxx)
target_link_libraries(arm_mesh PRIVATE AdaptiveRemeshing::Filters VTK::IOXML VTK::CommonCore
  VTK::CommonDataModel)
