/**
 * @class vtkDeformationStatistics
 * @brief The numbers registration evaluations report of a displacement
 * field, each as its reference defines it, for the whole field (or its mask)
 * and for each label of a label map.
 *
 * Inputs: port 0 the field (as vtkDeformationMeasures takes it: a
 * 3-component point array in physical units on any grid), port 1 an
 * optional mask (nonzero: in), port 2 an optional label map (each nonzero
 * integer value a structure). A mask or label map on another grid is
 * resampled nearest-neighbour onto the field's grid (each field voxel takes
 * the value of the voxel nearest its physical point, 0 outside), with a
 * warning; on the same grid it is taken as it is.
 *
 * Output: a vtkTable, one row for the whole field (or the mask; region
 * "whole" or "mask", label -1), then one row per label, in increasing order
 * (region "label N", label N; within the mask where there is one). Columns:
 *   voxels, volume_mm3          the region's voxels and their volume
 *   det_min, det_max, det_mean, det_std, det_p01, det_p50, det_p99
 *                               det J by vtkDeformationMeasures' central
 *                               differences (h = 1, its borders), in physical
 *                               units; std with divisor n, percentiles
 *                               interpolated linearly between order
 *                               statistics (numpy's default)
 *   folds_central, folds_central_percent
 *                               det J <= 0 (or not finite) by those
 *                               differences
 *   folds_digital, folds_digital_percent
 *                               any of the ten stencils of Liu et al. (IJCV
 *                               2024) <= 0 (DeformationDigitalJacobians.h)
 *   ndv, ndv_mm3, ndv_percent   their non-diffeomorphic volume, in voxels,
 *                               in mm^3, and 100 NDV / voxels
 *   sdlogj, sdlogj_excluded     the standard deviation of ln det J over the
 *                               voxels with a finite det J > 0, and how
 *                               many were left out
 *   sdlogj_l2r                  Learn2Reg's SDlogJ as its evaluation code
 *                               computes it: det J by central differences
 *                               [-1/2, 0, 1/2] of the displacement in voxel
 *                               units, zero outside the field, over the
 *                               voxels at least 2 from every face, then the
 *                               standard deviation of
 *                               log(clip(det J + 3, 1e-9, 1e9))
 *   volume_change_mm3, volume_change_percent
 *                               the sum of (det J - 1) voxel volume, and
 *                               100 times the mean of det J - 1: how much
 *                               the region grew (+) or shrank (-)
 *   nonfinite                   voxels whose det J is not finite (left out
 *                               of the det and volume-change columns)
 * A region without voxels gets 0 for the counts and NaN for the rest.
 *
 * A transform (SetTransform: a chain vtkDeformationTransformReader read)
 * takes the place of the field's array: port 0 then gives the grid alone,
 * det J is the transform's own (vtkDeformationMeasures' ANALYTIC), and the
 * numbers defined on the discrete field (the digital stencils, NDV,
 * sdlogj_l2r) take u = T(x) - x sampled on that grid.
 *
 * Pieces (ParaView's ranks): every input is requested whole, on every
 * piece, and piece 0 alone outputs the rows (the others the columns
 * without rows), so that the ranks' tables, concatenated, hold each row
 * once.
 *
 * Bad input (everything vtkDeformationMeasures refuses, a mask or label map
 * that is not a one-component image, one whose grid cannot be resampled, a
 * mask that selects no voxel) is reported with vtkErrorMacro and fails the
 * request.
 */
#ifndef vtkDeformationStatistics_h
#define vtkDeformationStatistics_h

#include "DeformCastModule.h" // For export macro
#include "vtkSmartPointer.h"  // For Transform
#include "vtkTableAlgorithm.h"

class vtkAbstractTransform;
class vtkImageData;

class DEFORMCAST_EXPORT vtkDeformationStatistics : public vtkTableAlgorithm
{
public:
  static vtkDeformationStatistics* New();
  vtkTypeMacro(vtkDeformationStatistics, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The mask (port 1) and the label map (port 2), both optional.
  void SetMaskConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetMaskData(vtkDataObject* mask) { this->SetInputData(1, mask); }
  void SetLabelsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  void SetLabelsData(vtkDataObject* labels) { this->SetInputData(2, labels); }

  ///@{
  /// The transform measured on port 0's grid instead of its field (default none).
  void SetTransform(vtkAbstractTransform* transform);
  vtkAbstractTransform* GetTransform();
  ///@}

  vtkMTimeType GetMTime() override;

  /// Whether @a image lies on @a field's grid (extent, origin, spacing and
  /// direction), so that it is taken as it is rather than resampled.
  static bool IsOnGridOf(vtkImageData* image, vtkImageData* field);

  /// The table's numeric columns, in order (after "region" and "label").
  static int GetNumberOfStatisticColumns();
  static const char* GetStatisticColumnName(int column);

protected:
  vtkDeformationStatistics();
  ~vtkDeformationStatistics() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkDeformationStatistics(const vtkDeformationStatistics&) = delete;
  void operator=(const vtkDeformationStatistics&) = delete;

  vtkSmartPointer<vtkAbstractTransform> Transform;
};

#endif
