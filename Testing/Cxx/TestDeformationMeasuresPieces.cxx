// Pieces and sub-extents, as ParaView's ranks and streaming ask for them:
// the source evaluates only the part asked for, at the whole grid's
// positions; the measures filter asks for as many more voxels (ghost levels
// for pieces) as its stencil reaches, and every value it outputs is the
// whole grid's, for central differences at a fractional scale and for
// anisotropic Gaussian derivatives.
#include "DeformCastTesting.h"
#include "vtkDeformationMeasures.h"
#include "vtkSyntheticDeformationSource.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>

namespace
{
/// Largest |a - b| of an array over the points of @a part, against the same
/// points of @a whole.
double LargestDifference(vtkImageData* part, vtkImageData* whole, const char* name)
{
  vtkDataArray* partArray = part->GetPointData()->GetArray(name);
  vtkDataArray* wholeArray = whole->GetPointData()->GetArray(name);
  if (!partArray || !wholeArray)
  {
    return HUGE_VAL;
  }
  const int* extent = part->GetExtent();
  double largest = 0.0;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        int ijk[3] = { i, j, k };
        const vtkIdType partId = part->ComputePointId(ijk);
        const vtkIdType wholeId = whole->ComputePointId(ijk);
        for (int c = 0; c < wholeArray->GetNumberOfComponents(); ++c)
        {
          largest = std::max(largest,
            std::abs(partArray->GetComponent(partId, c) - wholeArray->GetComponent(wholeId, c)));
        }
      }
    }
  }
  return largest;
}

void CheckPieces(vtkDeformationMeasures* measures, const char* label)
{
  measures->UpdateWholeExtent();
  vtkNew<vtkImageData> whole;
  whole->DeepCopy(measures->GetOutput());

  int reach[3];
  measures->GetStencilReach(reach);
  std::cerr << label << ": stencil reach " << reach[0] << " " << reach[1] << " " << reach[2]
            << "\n";
  // Two and three pieces, with and without ghost levels of the output's own.
  for (int pieces : { 2, 3 })
  {
    for (int ghostLevels : { 0, 1 })
    {
      for (int piece = 0; piece < pieces; ++piece)
      {
        measures->UpdatePiece(piece, pieces, ghostLevels);
        vtkImageData* part = measures->GetOutput();
        const int* extent = part->GetExtent();
        DC_CHECK(part->GetNumberOfPoints() < whole->GetNumberOfPoints());
        for (const char* name : { "Magnitude", "Determinant", "Growth", "FoldMask", "Jacobian",
               "NonDiffeomorphicVolume" })
        {
          if (!whole->GetPointData()->GetArray(name))
          {
            continue;
          }
          const double difference = LargestDifference(part, whole, name);
          if (!(difference == 0.0))
          {
            std::cerr << label << ": piece " << piece << " of " << pieces << " (ghost levels "
                      << ghostLevels << ", extent " << extent[0] << ".." << extent[1] << " "
                      << extent[2] << ".." << extent[3] << " " << extent[4] << ".." << extent[5]
                      << ") " << name << " differs by " << difference << "\n";
          }
          DC_CHECK(difference == 0.0);
        }
      }
    }
  }
  // A sub-extent, as streaming asks for it (both filters run afresh: data
  // that holds the request already would be kept).
  const int sub[6] = { 10, 30, 5, 40, 20, 21 };
  measures->GetInputAlgorithm()->Modified();
  measures->Modified();
  measures->UpdateExtent(sub);
  vtkImageData* part = measures->GetOutput();
  DC_CHECK(std::equal(sub, sub + 6, part->GetExtent()));
  DC_CHECK(LargestDifference(part, whole, "Growth") == 0.0);
  DC_CHECK(LargestDifference(part, whole, "Jacobian") == 0.0);
}
}

int TestDeformationMeasuresPieces(int, char*[])
{
  vtkNew<vtkSyntheticDeformationSource> source;
  source->ApplyPreset("fig2");
  source->UpdateWholeExtent();
  vtkNew<vtkImageData> field;
  field->DeepCopy(source->GetOutput());

  // The source: a sub-extent holds the whole grid's values there.
  const int sub[6] = { 3, 17, 40, 63, 0, 9 };
  source->Modified();
  source->UpdateExtent(sub);
  DC_CHECK(std::equal(sub, sub + 6, source->GetOutput()->GetExtent()));
  DC_CHECK(LargestDifference(source->GetOutput(), field, "Displacement") == 0.0);
  DC_CHECK(LargestDifference(source->GetOutput(), field, "AnalyticGrowth") == 0.0);

  vtkNew<vtkDeformationMeasures> central;
  central->SetInputConnection(source->GetOutputPort());
  central->SetScale(2.5);
  central->ComputeJacobianOn();
  int reach[3];
  central->GetStencilReach(reach);
  DC_CHECK(reach[0] == 3 && reach[1] == 3 && reach[2] == 3);
  CheckPieces(central, "central differences, h = 2.5");

  vtkNew<vtkDeformationMeasures> gaussian;
  gaussian->SetInputConnection(source->GetOutputPort());
  gaussian->SetDerivativeMethodToGaussian();
  gaussian->SetSigma(1.5, 0.0, 0.5);
  gaussian->ComputeJacobianOn();
  gaussian->GetStencilReach(reach);
  DC_CHECK(reach[0] == 5 && reach[1] == 1 && reach[2] == 2);
  CheckPieces(gaussian, "Gaussian, sigma = (1.5, 0, 0.5)");

  // The digital criterion's stencils reach one voxel, beyond the faces of
  // the piece too: a sink strong enough to fold, at h = 1.
  vtkNew<vtkSyntheticDeformationSource> folding;
  folding->ApplyPreset("fig2");
  const double centre[3] = { 20.0, 44.0, 32.0 };
  folding->AddPrimitive(vtkSyntheticDeformationSource::SINK, centre, 1.6, 5.0, nullptr);
  vtkNew<vtkDeformationMeasures> digital;
  digital->SetInputConnection(folding->GetOutputPort());
  digital->SetFoldCriterion(vtkDeformationMeasures::FOLD_DIGITAL);
  digital->ComputeJacobianOn();
  digital->UpdateWholeExtent();
  vtkDataArray* volume = digital->GetOutput()->GetPointData()->GetArray("NonDiffeomorphicVolume");
  DC_CHECK(volume && volume->GetRange()[1] > 0.0);
  CheckPieces(digital, "digital folds, h = 1");

  // Magnitude alone takes no derivatives: no ghost levels.
  vtkNew<vtkDeformationMeasures> magnitude;
  magnitude->SetInputConnection(source->GetOutputPort());
  magnitude->ComputeDeterminantOff();
  magnitude->ComputeGrowthOff();
  magnitude->ComputeFoldMaskOff();
  magnitude->GetStencilReach(reach);
  DC_CHECK(reach[0] == 0 && reach[1] == 0 && reach[2] == 0);
  return deformcast_testing::Result();
}
