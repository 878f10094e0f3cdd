# pvpython's spelling, AdvancingFrontMesher(..., NumberOfThreads=2): the
# default 0, and two threads meshing the square in parts within 10% of one.
if (ADAPTIVE_REMESHING_PARAVIEW)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/TestNumberOfThreads.py" [=[
import sys
from paraview.simple import *
LoadPlugin(sys.argv[1], remote=False, ns=globals())
reader = XMLPolyDataReader(FileName=[sys.argv[2] + "/square.vtp"])
assert AdvancingFrontMesher(Input=reader).NumberOfThreads == 0
one = AdvancingFrontMesher(Input=reader, TargetSize=0.01, NumberOfThreads=1)
two = AdvancingFrontMesher(Input=reader, TargetSize=0.01, NumberOfThreads=2)
one.UpdatePipeline()
two.UpdatePipeline()
cells = [m.GetDataInformation().GetNumberOfCells() for m in (one, two)]
print("cells on one and two threads:", cells)
assert abs(cells[1] / cells[0] - 1.0) < 0.1, cells
assert two.CellData["MinAngle"].GetRange()[0] >= 30.0
]=])
  add_test(NAME pvpython.NumberOfThreads
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_BINARY_DIR}/TestNumberOfThreads.py"
      "$<TARGET_FILE:AdaptiveRemeshing>" "${PROJECT_SOURCE_DIR}/Data")
  set_tests_properties(pvpython.NumberOfThreads PROPERTIES TIMEOUT 300)
endif ()
