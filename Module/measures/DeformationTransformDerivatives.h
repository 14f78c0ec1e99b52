/**
 * @file DeformationTransformDerivatives.h
 * @brief vtkDeformationMeasures' ANALYTIC derivative stage: u and du/dx of a
 * transform at every grid point, exactly where its pieces are linear or
 * B-splines, handed to the MeasureWriter row by row (private to the module).
 */
#ifndef DeformationTransformDerivatives_h
#define DeformationTransformDerivatives_h

class vtkAbstractTransform;
class vtkAlgorithm;
class vtkDataArray;
class vtkImageData;

namespace deformcast
{
class MeasureWriter;

/**
 * The measures of every point of @a grid from @a transform's derivatives,
 * and u = T(x) - x into @a displacement (3 components, float or double,
 * one tuple per point) where it is not null.
 */
void ComputeTransformDerivatives(vtkAbstractTransform* transform, vtkImageData* grid,
  vtkDataArray* displacement, const MeasureWriter& writer, vtkAlgorithm* algorithm);
}

#endif
