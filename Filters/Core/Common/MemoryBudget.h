// What a mesh of a given triangle count needs in memory, and what the machine
// has: the mesher refuses, before it allocates, a mesh that cannot fit, so a
// size typed too small gets an error instead of taking the process down.
#pragma once

#include <string>

namespace arm
{

/// Peak bytes per output triangle of a mesh run, from the Core's arrays to
/// the VTK filter's output and its writer (measured in docs/design.md,
/// "Memory").
constexpr double MeshBytesPerTriangle = 120.0;

/// Above this many triangles the mesher warns that the mesh is large.
constexpr double LargeMeshTriangles = 5e7;

/// The bytes this process may still allocate: the smallest of the memory
/// the system has available (MemAvailable in /proc/meminfo), the room left
/// under the address-space and data limits (getrlimit) and under the
/// control group's limit; infinity where none of them can be read.
double availableMemoryBytes();

/// An error for a mesh of at least `triangles` triangles when it cannot fit
/// in `available` bytes (empty when it fits): the count, the memory it needs
/// and the factor by which the sizes must grow. `what` names the sizes.
std::string meshMemoryRefusal(double triangles, double available, const std::string& what);

/// A warning for a mesh of about `triangles` triangles (a prediction) above
/// LargeMeshTriangles (empty below), for the filters to give before meshing.
std::string largeMeshWarning(double triangles, double available);

} // namespace arm
