// DeformCast's reading of NiftyReg's cubic B-spline control-point grids
// (reg_f3d -cpp) against NiftyReg's own tools (Testing/Data/Transforms/niftyreg,
// written by NiftyReg 2.0.0: a registration of a phantom pair on a rotated,
// anisotropic, offset grid; CONVENTIONS.md pins the conventions down from
// NiftyReg's sources; make-niftyreg-data.sh):
// - on the reference grid, u within 1e-4 mm of reg_transform -disp and det J
//   within 1e-5 relative of reg_jacobian -jac;
// - on an oblique, coarser probe lattice that reaches past the control
//   points, where NiftyReg slides: a node beyond the lattice carries its
//   border node's displacement, so T is defined everywhere;
// - a grid made with reg_f3d -aff holds the affine in its nodes.
//   DeformCastCxxTests TestTransformsAgainstNiftyReg DATA_DIR
#include "DeformCastTesting.h"
#include "ToolAgreementTesting.h"
#include "vtkDeformationIO.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationTransformReader.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <cmath>
#include <iostream>
#include <string>

namespace
{
using tool_agreement::LargestDifference;
using tool_agreement::ReadImage;

/// The grid @a cpp on @a grid's points against NiftyReg's displacement (and det J, given).
void Compare(const std::string& data, const std::string& cpp, const std::string& grid,
  const std::string& displacement, const std::string& jacobian)
{
  vtkNew<vtkDeformationTransformReader> reader;
  reader->AddFileName((data + "/" + cpp).c_str());
  vtkSmartPointer<vtkImageData> points = ReadImage(data + "/" + grid);
  vtkSmartPointer<vtkImageData> theirs = ReadImage(data + "/" + displacement);
  if (!reader->Update() || !points || !theirs)
  {
    std::cerr << reader->GetErrorMessage() << "\n";
    ++deformcast_testing::FailureCount();
    return;
  }
  vtkNew<vtkImageData> reference;
  reference->CopyStructure(points);
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(reference);
  measures->SetTransform(reader->GetTransform());
  measures->SetOutputPrecision(vtkDeformationMeasures::DOUBLE_PRECISION);
  measures->Update();
  vtkPointData* ours = measures->GetOutput()->GetPointData();
  const double u =
    LargestDifference(ours->GetVectors(), theirs->GetPointData()->GetArray(0), false);
  std::cout << cpp << " on " << grid << ": largest |u - reg_transform's| " << u << " mm";
  DC_CHECK(u <= 1e-4);
  if (!jacobian.empty())
  {
    vtkSmartPointer<vtkImageData> det = ReadImage(data + "/" + jacobian);
    const double relative = det
      ? LargestDifference(ours->GetArray("Determinant"), det->GetPointData()->GetArray(0), true)
      : 1.0;
    std::cout << ", det J relative to reg_jacobian's " << relative;
    DC_CHECK(relative <= 1e-5);
  }
  std::cout << " (" << reader->GetPieceDescription(0) << ")\n";
}
}

int TestTransformsAgainstNiftyReg(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestTransformsAgainstNiftyReg DATA_DIR\n";
    return EXIT_FAILURE;
  }
  const std::string data = argv[1];
  Compare(data, "cpp.nii.gz", "ref.nii.gz", "disp.nii.gz", "jac.nii.gz");
  Compare(data, "cpp.nii.gz", "probe.nii.gz", "probe_disp.nii.gz", "probe_jac.nii.gz");
  Compare(data, "cpp_aff.nii.gz", "ref.nii.gz", "disp_aff.nii.gz", "");
  // The same grid as a field is refused, pointing at --transform.
  std::string error;
  DC_CHECK(!vtkDeformationIO::Read(data + "/cpp.nii.gz", error) &&
    error.find("read it as a transform (--transform FILE)") != std::string::npos);
  return deformcast_testing::Result();
}
