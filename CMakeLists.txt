cmake_minimum_required(VERSION 3.16)
# C is enabled because ParaView's package finds MPI for C.
project(AdaptiveRemeshing VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(ADAPTIVE_REMESHING_PARAVIEW "Build the ParaView plugin (otherwise only the VTK module)" ON)
option(BUILD_TESTING "Build the tests" ON)
option(ADAPTIVE_REMESHING_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(BUILD_SHARED_LIBS "Shared libraries (a loadable ParaView plugin needs them)" ON)
option(ADAPTIVE_REMESHING_SANITIZE
  "Build everything with AddressSanitizer and UBSan (for the tests; the plugin then needs the ASan runtime preloaded)" OFF)
if (ADAPTIVE_REMESHING_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# The algorithms on plain arrays, without VTK: tests and benchmarks use this
# library directly; the VTK module compiles the same sources into itself.
# Every .cxx of a Core folder or of its parts' folders is part of it (a new
# file needs no edit here).
file(GLOB ADAPTIVE_REMESHING_CORE_SOURCES CONFIGURE_DEPENDS
  RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Core/*/*.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Core/*/*/*.cxx")
add_library(AdaptiveRemeshingCore STATIC ${ADAPTIVE_REMESHING_CORE_SOURCES})
target_include_directories(AdaptiveRemeshingCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Core")
# Filters/Core/Parallel meshes subdomains on a std::thread pool of its own.
find_package(Threads REQUIRED)
target_link_libraries(AdaptiveRemeshingCore PUBLIC Threads::Threads)

# vtkGmshReader reads .msh through Debian's Gmsh SDK (libgmsh-dev); without
# it the module has no Gmsh reader and the tests that need it are skipped.
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY gmsh)
if (GMSH_INCLUDE_DIR AND GMSH_LIBRARY)
  set(ADAPTIVE_REMESHING_GMSH ON)
else ()
  set(ADAPTIVE_REMESHING_GMSH OFF)
endif ()

if (ADAPTIVE_REMESHING_PARAVIEW)
  find_package(ParaView REQUIRED)
  set("_paraview_plugin_default_${CMAKE_PROJECT_NAME}" ON)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  plugins
    REQUIRES_MODULES  required_modules)
  foreach (module IN LISTS required_modules)
    if (NOT TARGET "${module}")
      message(FATAL_ERROR "ParaView lacks the module ${module} that the plugin needs.")
    endif ()
  endforeach ()
  paraview_plugin_build(
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
    PLUGINS ${plugins}
    AUTOLOAD ${plugins})
  # `cmake --install` also copies the plugin into ParaView's own plugin folder
  # (on Debian /usr/lib/x86_64-linux-gnu/paraview-5.11/plugins), whatever the
  # install prefix, so the ParaView that was built against finds it there.
  get_filename_component(_paraview_libdir "${ParaView_DIR}/../.." ABSOLUTE)
  set(ADAPTIVE_REMESHING_PARAVIEW_PLUGIN_DIR "${_paraview_libdir}/${PARAVIEW_PLUGIN_SUBDIR}"
    CACHE PATH "ParaView's plugin folder, where cmake --install copies the plugin")
  # The copy is of the installed files, whose run paths are relative ($ORIGIN).
  set(_installed_plugin "${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/AdaptiveRemeshing")
  install(CODE "
    set(_from \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${_installed_plugin}\")
    set(_to \"\$ENV{DESTDIR}${ADAPTIVE_REMESHING_PARAVIEW_PLUGIN_DIR}\")
    if (NOT _from STREQUAL \"\${_to}/AdaptiveRemeshing\")
      message(STATUS \"Copying the plugin into ParaView's plugin folder: \${_to}\")
      file(COPY \"\${_from}\" DESTINATION \"\${_to}\" FILES_MATCHING PATTERN \"*.so*\")
    endif ()")
else ()
  find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOXML)
  vtk_module_scan(
    MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
    REQUEST_MODULES  AdaptiveRemeshing::Filters
    PROVIDES_MODULES modules
    ENABLE_TESTS     OFF)
  vtk_module_build(MODULES ${modules} INSTALL_HEADERS ON)
endif ()

if (BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
if (ADAPTIVE_REMESHING_BENCHMARKS)
  add_subdirectory(Testing/Benchmarks)
endif ()
add_subdirectory(Examples)
