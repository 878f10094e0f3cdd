/**
 * @class   vtkSegmentTreeProbeFilter
 * @brief   Samples the point data of a source mesh at the points of an input,
 *          locating them with vtkSegmentTreeCellLocator.
 *
 * Input (port 0) is the geometry to sample at: any vtkDataSet, typically the
 * new mesh of an adaptive step. Source (port 1) carries the data: a
 * vtkUnstructuredGrid or vtkPolyData of triangles, quads, tetrahedra,
 * hexahedra or other cells of dimension 2 or 3. The output is the input's
 * geometry with every point array of the source interpolated with the
 * containing cell's weights, the containing cell's cell data (when
 * SampleSourceCellData is on) and a mask array (ValidPointMaskArrayName,
 * default "vtkValidPointMask") of 1 where a cell was found and 0 where not.
 *
 * Where a point lies in no cell, floating-point arrays get NaN (or NullValue
 * when NullValueIsNaN is off), so a miss is never mistaken for data, and
 * integer arrays 0.
 *
 * As in ParaView's Resample With Dataset: PassPointArrays, PassCellArrays and
 * PassFieldArrays keep the input's own arrays (a probed array of the same name
 * wins); ComputeTolerance (default on) uses 1e-9 of the source's diagonal,
 * otherwise Tolerance (absolute, default 1e-6) is how far outside a cell a
 * point may lie and still take its values.
 *
 * The points are processed in parallel with vtkSMPTools; the result does not
 * depend on the thread count. Bad input (no source, an empty source, cells of
 * dimension 0 or 1, non-finite coordinates) gives an error and an empty output.
 *
 * Under MPI (the global vtkMultiProcessController has K > 1 processes and the
 * pipeline asks for K pieces, as pvbatch --symmetric and pvserver do) Input
 * and Source may both be distributed: each rank takes its own piece of the
 * source, locates its input points there, and sends the points it misses to
 * the ranks whose source bounds hold them; of several ranks that find a point
 * the lowest gives the values. Every input point is thus found wherever its
 * cell lives, as in a serial probe of the whole source (the tolerance, too,
 * comes from the whole source's diagonal). All ranks must execute the filter
 * together; an empty source piece is fine, a source empty on every rank is an
 * error. Without VTK::ParallelCore, with one process, or when the pipeline
 * asks for one piece, the probe is serial and needs the whole source.
 * GetLocator() is then built on this rank's piece only.
 */
#ifndef vtkSegmentTreeProbeFilter_h
#define vtkSegmentTreeProbeFilter_h

#include "AdaptiveRemeshingFiltersModule.h"
#include "vtkDataSetAlgorithm.h"

#include <set>
#include <string>

class vtkSegmentTreeCellLocator;

class ADAPTIVEREMESHINGFILTERS_EXPORT vtkSegmentTreeProbeFilter : public vtkDataSetAlgorithm
{
public:
  static vtkSegmentTreeProbeFilter* New();
  vtkTypeMacro(vtkSegmentTreeProbeFilter, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The data to sample (input port 1).
  void SetSourceConnection(vtkAlgorithmOutput* output);
  void SetSourceData(vtkDataObject* source);

  vtkSetMacro(PassPointArrays, bool);
  vtkGetMacro(PassPointArrays, bool);
  vtkBooleanMacro(PassPointArrays, bool);
  vtkSetMacro(PassCellArrays, bool);
  vtkGetMacro(PassCellArrays, bool);
  vtkBooleanMacro(PassCellArrays, bool);
  vtkSetMacro(PassFieldArrays, bool);
  vtkGetMacro(PassFieldArrays, bool);
  vtkBooleanMacro(PassFieldArrays, bool);

  /// Also sample the source's cell data (the containing cell's value). Default on.
  vtkSetMacro(SampleSourceCellData, bool);
  vtkGetMacro(SampleSourceCellData, bool);
  vtkBooleanMacro(SampleSourceCellData, bool);

  vtkSetMacro(ComputeTolerance, bool);
  vtkGetMacro(ComputeTolerance, bool);
  vtkBooleanMacro(ComputeTolerance, bool);
  vtkSetClampMacro(Tolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Tolerance, double);

  ///@{
  /// Where no cell holds a point, floating-point arrays get NaN while
  /// NullValueIsNaN is on (the default), and NullValue when it is off.
  vtkSetMacro(NullValueIsNaN, bool);
  vtkGetMacro(NullValueIsNaN, bool);
  vtkBooleanMacro(NullValueIsNaN, bool);
  vtkSetMacro(NullValue, double);
  vtkGetMacro(NullValue, double);
  ///@}

  /// Name of the mask array, 1 where a cell holds the point. Default "vtkValidPointMask".
  vtkSetStringMacro(ValidPointMaskArrayName);
  vtkGetStringMacro(ValidPointMaskArrayName);

  /// The locator used by the last run (built on the source).
  vtkSegmentTreeCellLocator* GetLocator();

protected:
  vtkSegmentTreeProbeFilter();
  ~vtkSegmentTreeProbeFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The work of RequestData, which turns running out of memory into an error.
  int Run(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  /// The input's point arrays whose names no sampled array took, and its
  /// cell and field data, as PassPointArrays, PassCellArrays and
  /// PassFieldArrays ask.
  void PassInputArrays(
    vtkDataSet* input, const std::set<std::string>& sampledNames, vtkDataSet* output);

  bool PassPointArrays = false;
  bool PassCellArrays = false;
  bool PassFieldArrays = true;
  bool SampleSourceCellData = true;
  bool ComputeTolerance = true;
  double Tolerance = 1e-6; // as the plugin XML
  bool NullValueIsNaN = true;
  double NullValue = 0.0;
  char* ValidPointMaskArrayName = nullptr;
  vtkSegmentTreeCellLocator* Locator;

private:
  vtkSegmentTreeProbeFilter(const vtkSegmentTreeProbeFilter&) = delete;
  void operator=(const vtkSegmentTreeProbeFilter&) = delete;
};

#endif
