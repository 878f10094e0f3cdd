set(classes
  vtkAdaptiveRemesher
  vtkMeshSizeFromSolution
  vtkAdvancingFrontMesher
  vtkPatchRemesher
  vtkSegmentTreeCellLocator
  vtkSegmentTreeProbeFilter
  vtkMeditReader vtkMeditWriter
  vtkGmshWriter
  vtkTrianglePolyReader)
if (ADAPTIVE_REMESHING_GMSH)
  list(APPEND classes vtkGmshReader)
endif ()

# The Core is compiled into the module: it is plain C++ with no VTK include.
set(core_sources)
foreach (source IN LISTS ADAPTIVE_REMESHING_CORE_SOURCES)
  list(APPEND core_sources "${PROJECT_SOURCE_DIR}/${source}")
endforeach ()

# The glue the classes share (Private/), .h/.cxx pairs compiled into the
# module: included as "Private/<name>.h", never installed.
set(private_glue
  Private/MeshPieces
  Private/OutOfMemory
  Private/PlanarTriangles
  Private/ProbeExchange
  Private/ProgressAndAbort
  Private/RankGroup
  Private/RankPieces
  Private/TriangleOutput
  Private/WriterCells)
set(private_sources)
set(private_headers)
foreach (glue IN LISTS private_glue)
  list(APPEND private_sources "${glue}.cxx")
  list(APPEND private_headers "${glue}.h")
endforeach ()

vtk_module_add_module(AdaptiveRemeshing::Filters
  CLASSES ${classes}
  SOURCES ${private_sources} ${core_sources}
  PRIVATE_HEADERS ${private_headers})
# Core's headers are included by their folder ("Meshing/Mesher2D.h").
vtk_module_include(AdaptiveRemeshing::Filters PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
# The Core compiled in uses std::thread (Core/Parallel).
vtk_module_link(AdaptiveRemeshing::Filters PRIVATE Threads::Threads)
if (ADAPTIVE_REMESHING_GMSH)
  vtk_module_include(AdaptiveRemeshing::Filters PRIVATE "${GMSH_INCLUDE_DIR}")
  vtk_module_link(AdaptiveRemeshing::Filters PRIVATE "${GMSH_LIBRARY}")
endif ()
