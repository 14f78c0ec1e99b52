// DeformCast's reading of an ANTs registration against ANTs' own outputs
// (Testing/Data/Transforms/ants, written by ANTs 2.6.5: an affine + SyN
// registration of a phantom pair on a rotated, anisotropic, offset grid;
// make-ants-data.sh):
// - the chain 1Warp.nii.gz then 0GenericAffine.mat, taken as
//   antsApplyTransforms takes -t reg_1Warp.nii.gz -t reg_0GenericAffine.mat,
//   gives antsApplyTransforms' composed field (-o [field,1]) within 1e-4 mm;
// - its det J, the affine's exact Jacobian times the warp's central
//   differences, is DeformCast's central differences of ANTs' composed field
//   within 1e-5 relative: the chain rule holds; CreateJacobianDeterminantImage
//   differentiates the same field with ITK's fourth-order stencil
//   (DeformationFieldGradientTensorImageFilter: (-u2 + 8 u1 - 8 u-1 + u-2) / 12
//   per voxel axis, edge voxels repeated), which this test applies to ANTs'
//   field and to DeformCast's sampled one alike, and both give ANTs' det J
//   file within 1e-5 relative (the means of the two stencils are printed);
// - the warp alone gives ANTs' warp-only field and det J, and NonlinearOnly on
//   the chain gives the same; the affine's share of det J is det M;
// - the affine alone, its inverse ([mat,1]) and antsRegistration's composite
//   .h5 give ANTs' fields.
// Where antsApplyTransforms is given (Debian forky has ANTs), it writes the
// composed field again from the same files, checked the same way.
//   DeformCastCxxTests TestTransformsAgainstAnts DATA_DIR OUTDIR [antsApplyTransforms]
#include "DeformCastTesting.h"
#include "ToolAgreementTesting.h"
#include "vtkDeformationIO.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationTransformReader.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using tool_agreement::LargestDifferenceInside;
using tool_agreement::ReadImage;

std::string Data;

/// The measures of the chain of @a files (antsApplyTransforms' -t order; a
/// "!"-prefixed one inverted) on the fixed image's grid.
vtkSmartPointer<vtkImageData> Measure(
  const std::vector<std::string>& files, bool nonlinearOnly = false)
{
  vtkNew<vtkDeformationTransformReader> reader;
  for (const std::string& file : files)
  {
    const bool invert = file[0] == '!';
    reader->AddFileName((Data + "/" + (invert ? file.substr(1) : file)).c_str(), invert);
  }
  reader->SetNonlinearOnly(nonlinearOnly);
  vtkSmartPointer<vtkImageData> grid = ReadImage(Data + "/fixed.nii.gz");
  if (!reader->Update() || !grid)
  {
    std::cerr << reader->GetErrorMessage() << "\n";
    ++deformcast_testing::FailureCount();
    return nullptr;
  }
  vtkNew<vtkImageData> reference;
  reference->CopyStructure(grid);
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(reference);
  measures->SetTransform(reader->GetTransform());
  measures->SetOutputPrecision(vtkDeformationMeasures::DOUBLE_PRECISION);
  measures->Update();
  auto output = vtkSmartPointer<vtkImageData>::New();
  output->ShallowCopy(measures->GetOutput());
  return output;
}

double Mean(vtkDataArray* values)
{
  double sum = 0.0;
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    sum += values->GetComponent(id, 0);
  }
  return sum / values->GetNumberOfTuples();
}

/**
 * det J of @a field's displacement as ANTs' CreateJacobianDeterminantImage
 * takes it: ITK's DeformationFieldGradientTensorImageFilter, fourth-order
 * differences along each voxel axis over the spacing, edge voxels repeated
 * beyond the faces (ZeroFluxNeumannBoundaryCondition), rotated into
 * physical space by the direction matrix.
 */
vtkSmartPointer<vtkDataArray> FourthOrderDeterminant(vtkImageData* field)
{
  vtkDataArray* u = field->GetPointData()->GetVectors();
  int size[3];
  field->GetDimensions(size);
  const double* spacing = field->GetSpacing();
  vtkMatrix3x3* direction = field->GetDirectionMatrix();
  auto det = vtkSmartPointer<vtkDoubleArray>::New();
  det->SetNumberOfTuples(field->GetNumberOfPoints());
  const auto at = [&](int i, int j, int k, int component)
  {
    i = std::clamp(i, 0, size[0] - 1);
    j = std::clamp(j, 0, size[1] - 1);
    k = std::clamp(k, 0, size[2] - 1);
    return u->GetComponent(i + size[0] * (j + static_cast<vtkIdType>(size[1]) * k), component);
  };
  for (int k = 0; k < size[2]; ++k)
  {
    for (int j = 0; j < size[1]; ++j)
    {
      for (int i = 0; i < size[0]; ++i)
      {
        double index[3][3], jacobian[3][3];
        for (int axis = 0; axis < 3; ++axis)
        {
          const int step[3] = { axis == 0, axis == 1, axis == 2 };
          for (int c = 0; c < 3; ++c)
          {
            const auto shifted = [&](int n)
            { return at(i + n * step[0], j + n * step[1], k + n * step[2], c); };
            index[c][axis] =
              (-shifted(2) + 8 * shifted(1) - 8 * shifted(-1) + shifted(-2)) / (12 * spacing[axis]);
          }
        }
        for (int c = 0; c < 3; ++c)
        {
          for (int column = 0; column < 3; ++column)
          {
            jacobian[c][column] = c == column;
            for (int axis = 0; axis < 3; ++axis)
            {
              jacobian[c][column] += index[c][axis] * direction->GetElement(column, axis);
            }
          }
        }
        det->SetValue(i + size[0] * (j + static_cast<vtkIdType>(size[1]) * k),
          vtkMath::Determinant3x3(jacobian));
      }
    }
  }
  return det;
}

/// The chain's u against ANTs' field @a field, and, given, its det J against @a jacobian.
void Compare(const std::vector<std::string>& files, const std::string& field,
  const std::string& jacobian, const std::string& what, bool nonlinearOnly = false)
{
  vtkSmartPointer<vtkImageData> ours = Measure(files, nonlinearOnly);
  vtkSmartPointer<vtkImageData> theirs = ReadImage(field);
  if (!ours || !theirs)
  {
    return;
  }
  const double u = LargestDifferenceInside(
    ours, ours->GetPointData()->GetVectors(), theirs->GetPointData()->GetArray(0), 0, false);
  std::cout << what << ": largest |u - ANTs'| " << u << " mm";
  DC_CHECK(u <= 1e-4);
  vtkDataArray* det = ours->GetPointData()->GetArray("Determinant");
  if (!jacobian.empty())
  {
    vtkSmartPointer<vtkImageData> ants = ReadImage(jacobian);
    vtkDataArray* antsDet = ants ? ants->GetPointData()->GetArray(0) : nullptr;
    if (antsDet)
    {
      // DeformCast's stencil on ANTs' field, against the chain's exact composition.
      vtkNew<vtkDeformationMeasures> dense;
      dense->SetInputData(theirs);
      dense->SetOutputPrecision(vtkDeformationMeasures::DOUBLE_PRECISION);
      dense->Update();
      const double chain = LargestDifferenceInside(
        ours, det, dense->GetOutput()->GetPointData()->GetArray("Determinant"), 1, true);
      // ITK's fourth-order stencil, on ANTs' field and on ours.
      vtkSmartPointer<vtkDataArray> fourthOfTheirs = FourthOrderDeterminant(theirs);
      vtkSmartPointer<vtkDataArray> fourthOfOurs = FourthOrderDeterminant(ours);
      const double stencilTheirs = LargestDifferenceInside(ours, fourthOfTheirs, antsDet, 0, true);
      const double stencilOurs = LargestDifferenceInside(ours, fourthOfOurs, antsDet, 0, true);
      std::cout << ", det J relative to DeformCast's differences of ANTs' field " << chain
                << "; ITK's fourth-order stencil relative to CreateJacobianDeterminantImage's, on "
                   "ANTs' field "
                << stencilTheirs << ", on ours " << stencilOurs << "; mean det J " << Mean(det)
                << " (central differences), " << Mean(antsDet) << " (fourth order)";
      DC_CHECK(chain <= 1e-5);
      DC_CHECK(stencilTheirs <= 1e-5);
      DC_CHECK(stencilOurs <= 1e-5);
    }
  }
  std::cout << "\n";
}
}

int TestTransformsAgainstAnts(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: TestTransformsAgainstAnts DATA_DIR OUTDIR [antsApplyTransforms]\n";
    return EXIT_FAILURE;
  }
  Data = argv[1];
  const std::string chain[] = { "reg_1Warp.nii.gz", "reg_0GenericAffine.mat" };
  Compare({ chain[0], chain[1] }, Data + "/composed_field.nii.gz",
    Data + "/composed_jacobian.nii.gz", "-t reg_1Warp.nii.gz -t reg_0GenericAffine.mat");
  Compare({ chain[0] }, Data + "/warp_only_field.nii.gz", Data + "/warp_only_jacobian.nii.gz",
    "-t reg_1Warp.nii.gz");
  Compare({ chain[0], chain[1] }, Data + "/warp_only_field.nii.gz",
    Data + "/warp_only_jacobian.nii.gz", "the chain with NonlinearOnly", true);
  Compare({ chain[1] }, Data + "/affine_only_field.nii.gz", "", "-t reg_0GenericAffine.mat");
  Compare(
    { "!" + chain[1] }, Data + "/inverse_affine_field.nii.gz", "", "-t [reg_0GenericAffine.mat,1]");
  Compare({ "reg_Composite.h5" }, Data + "/composite_field.nii.gz", "", "-t reg_Composite.h5");
  // The affine's share of det J: the chain's over the warp's, voxel by voxel.
  vtkSmartPointer<vtkImageData> whole = Measure({ chain[0], chain[1] });
  vtkSmartPointer<vtkImageData> warp = Measure({ chain[0] });
  if (whole && warp)
  {
    vtkDataArray* a = whole->GetPointData()->GetArray("Determinant");
    vtkDataArray* b = warp->GetPointData()->GetArray("Determinant");
    for (vtkIdType id = 0; id < a->GetNumberOfTuples(); id += 97)
    {
      DC_CHECK_NEAR(a->GetComponent(id, 0) / b->GetComponent(id, 0), 1.278982, 5e-6);
    }
  }
  if (argc > 3 && argv[3][0] != '\0')
  {
    const std::string out = std::string(argv[2]) + "/ants-composed.nii.gz";
    const std::string command = std::string(argv[3]) + " -d 3 --float 0 -r " + Data +
      "/fixed.nii.gz -o [" + out + ",1] -t " + Data + "/" + chain[0] + " -t " + Data + "/" +
      chain[1] + " > /dev/null 2>&1";
    DC_CHECK(std::system(command.c_str()) == 0);
    Compare({ chain[0], chain[1] }, out, "", "this machine's antsApplyTransforms, the same chain");
  }
  return deformcast_testing::Result();
}
