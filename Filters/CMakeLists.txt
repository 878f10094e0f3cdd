set(classes
  vtkAdaptiveRemesher
  vtkMeshSizeFromSolution
  vtkAdvancingFrontMesher
  vtkPatchRemesher
  vtkSegmentTreeCellLocator
  vtkSegmentTreeProbeFilter
  vtkTrianglePolyReader)

# The Core is compiled into the module: it is plain C++ with no VTK include.
set(core_sources)
foreach (source IN LISTS ADAPTIVE_REMESHING_CORE_SOURCES)
  list(APPEND core_sources "${PROJECT_SOURCE_DIR}/${source}")
endforeach ()

# The glue the classes share (Private/): included as "Private/<name>.h",
# never installed.
set(private_headers
  Private/MeshPieces.h
  Private/OutOfMemory.h
  Private/PlanarTriangles.h
  Private/ProbeExchange.h
  Private/ProgressAndAbort.h
  Private/RankPieces.h)

vtk_module_add_module(AdaptiveRemeshing::Filters
  CLASSES ${classes}
  SOURCES ${core_sources}
  PRIVATE_HEADERS ${private_headers})
# Core's headers are included by their folder ("Meshing/Mesher2D.h").
vtk_module_include(AdaptiveRemeshing::Filters PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
# The Core compiled in uses std::thread (Core/Parallel).
vtk_module_link(AdaptiveRemeshing::Filters PRIVATE Threads::Threads)
