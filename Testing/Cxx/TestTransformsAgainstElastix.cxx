// DeformCast's exact evaluation of elastix's own transforms against
// transformix's, both ends written by the tools: elastix registers a
// phantom pair on a rotated, anisotropic, offset grid, with an affine and
// then a B-spline (and with an Euler and then a B-spline); transformix
// writes -def all, -jac all and -jacmat all on the fixed grid; the reader
// and vtkDeformationMeasures (ANALYTIC) must give the same u within 1e-4
// mm, det J within 1e-5 relative and J within 1e-5, on every voxel. The
// B-spline file alone (NoInitialTransform) is what NonlinearOnly gives.
// It also prints how far the dense route (central differences of
// transformix's field) is from transformix's own det J.
//   DeformCastCxxTests TestTransformsAgainstElastix ELASTIX TRANSFORMIX OUTDIR
#include "DeformCastTesting.h"
#include "ToolAgreementTesting.h"
#include "vtkDeformationIO.h"
#include "vtkDeformationMeasures.h"
#include "vtkDeformationTransformReader.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
using tool_agreement::LargestDifference;
using tool_agreement::ReadImage;

/// A smooth phantom: four Gaussian blobs.
double Phantom(const double p[3])
{
  const double centres[4][3] = { { 0, 0, 0 }, { 15, 5, 0 }, { -10, 10, 5 }, { 5, -12, -8 } };
  const double radii[4] = { 14, 7, 6, 8 };
  const double weights[4] = { 1, 0.6, 0.8, 0.5 };
  double value = 0.0;
  for (int blob = 0; blob < 4; ++blob)
  {
    value += weights[blob] *
      std::exp(
        -vtkMath::Distance2BetweenPoints(p, centres[blob]) / (2 * radii[blob] * radii[blob]));
  }
  return 100.0 * value;
}

/// The moving image's point for fixed point @a x: a small rotation, a
/// shift and a local bulge.
void MovingPoint(const double x[3], double y[3])
{
  const double c = std::cos(0.05), s = std::sin(0.05);
  y[0] = c * x[0] - s * x[1] + 1.0;
  y[1] = s * x[0] + c * x[1] + 1.0;
  y[2] = x[2] + 1.0;
  const double centre[3] = { 15, 5, 0 };
  const double bulge = 3.0 * std::exp(-vtkMath::Distance2BetweenPoints(x, centre) / 80.0) / 8.0;
  for (int i = 0; i < 3; ++i)
  {
    y[i] += bulge * (x[i] - centre[i]);
  }
}

vtkSmartPointer<vtkImageData> Image(bool moving)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(40, 36, 24);
  image->SetSpacing(2.0, 2.5, 3.0);
  image->SetOrigin(-40.0, -35.0, -30.0);
  const double c = std::cos(vtkMath::RadiansFromDegrees(20.0));
  const double s = std::sin(vtkMath::RadiansFromDegrees(20.0));
  const double direction[9] = { c, -s, 0, s, c, 0, 0, 0, 1 };
  image->SetDirectionMatrix(direction);
  vtkNew<vtkFloatArray> values;
  values->SetName("Scalars");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double x[3], y[3];
    image->GetPoint(id, x);
    MovingPoint(x, y);
    values->SetValue(id, static_cast<float>(Phantom(moving ? y : x)));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

std::string Parameters(const std::string& transform)
{
  const bool bspline = transform == "BSplineTransform";
  return "(FixedInternalImagePixelType \"float\")\n(MovingInternalImagePixelType \"float\")\n"
         "(Registration \"MultiResolutionRegistration\")\n(Interpolator \"BSplineInterpolator\")\n"
         "(ResampleInterpolator \"FinalBSplineInterpolator\")\n(Resampler \"DefaultResampler\")\n"
         "(FixedImagePyramid \"FixedSmoothingImagePyramid\")\n"
         "(MovingImagePyramid \"MovingSmoothingImagePyramid\")\n"
         "(Optimizer \"AdaptiveStochasticGradientDescent\")\n(Transform \"" +
    transform + "\")\n(Metric \"AdvancedMeanSquares\")\n" +
    (bspline
        ? "(FinalGridSpacingInPhysicalUnits 12)\n"
        : "(AutomaticScalesEstimation \"true\")\n(AutomaticTransformInitialization \"true\")\n") +
    "(HowToCombineTransforms \"Compose\")\n(NumberOfResolutions 1)\n"
    "(MaximumNumberOfIterations 100)\n(NumberOfSpatialSamples 2000)\n"
    "(NewSamplesEveryIteration \"true\")\n(ImageSampler \"Random\")\n"
    "(BSplineInterpolationOrder 1)\n(FinalBSplineInterpolationOrder 3)\n(DefaultPixelValue 0)\n"
    "(WriteResultImage \"false\")\n(ResultImageFormat \"mha\")\n(RandomSeed 12345)\n";
}

bool Run(const std::string& command)
{
  if (std::system((command + " > /dev/null 2>&1").c_str()) != 0)
  {
    std::cerr << "failed: " << command << "\n";
    ++deformcast_testing::FailureCount();
    return false;
  }
  return true;
}

/// The measures of the chain in @a file, on the grid it names.
vtkSmartPointer<vtkImageData> Measure(const std::string& file, bool nonlinearOnly)
{
  vtkNew<vtkDeformationTransformReader> reader;
  reader->AddFileName(file.c_str());
  reader->SetNonlinearOnly(nonlinearOnly);
  if (!reader->Update())
  {
    std::cerr << reader->GetErrorMessage() << "\n";
    ++deformcast_testing::FailureCount();
    return nullptr;
  }
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(reader->GetReferenceGrid());
  measures->SetTransform(reader->GetTransform());
  measures->ComputeJacobianOn();
  measures->SetOutputPrecision(vtkDeformationMeasures::DOUBLE_PRECISION);
  measures->Update();
  auto output = vtkSmartPointer<vtkImageData>::New();
  output->ShallowCopy(measures->GetOutput());
  return output;
}

/// transformix on @a reference against the reader on @a ours (NonlinearOnly
/// where @a nonlinearOnly).
void Compare(const std::string& transformix, const std::string& reference, const std::string& chain,
  bool nonlinearOnly, const std::string& out, const std::string& what)
{
  if (!Run(transformix + " -tp " + reference + " -def all -jac all -jacmat all -out " + out))
  {
    return;
  }
  vtkSmartPointer<vtkImageData> ours = Measure(chain, nonlinearOnly);
  vtkSmartPointer<vtkImageData> field = ReadImage(out + "/deformationField.mha");
  vtkSmartPointer<vtkImageData> determinant = ReadImage(out + "/spatialJacobian.mha");
  vtkSmartPointer<vtkImageData> jacobian = ReadImage(out + "/fullSpatialJacobian.mha");
  if (!ours || !field || !determinant || !jacobian)
  {
    return;
  }
  vtkPointData* values = ours->GetPointData();
  const double u = LargestDifference(values->GetVectors(), field->GetPointData()->GetArray(0));
  const double det = LargestDifference(
    values->GetArray("Determinant"), determinant->GetPointData()->GetArray(0), true);
  const double j =
    LargestDifference(values->GetArray("Jacobian"), jacobian->GetPointData()->GetArray(0));
  std::cout << what << ": largest |u - transformix's| " << u << " mm, det J relative " << det
            << ", J " << j << " over " << ours->GetNumberOfPoints() << " voxels\n";
  DC_CHECK(u <= 1e-4);
  DC_CHECK(det <= 1e-5);
  DC_CHECK(j <= 1e-5);
  // The dense route: central differences of transformix's own field.
  vtkNew<vtkDeformationMeasures> dense;
  dense->SetInputData(field);
  dense->Update();
  std::cout << what << ": central differences of transformix's field: det J off its own by up to "
            << LargestDifference(dense->GetOutput()->GetPointData()->GetArray("Determinant"),
                 determinant->GetPointData()->GetArray(0))
            << "\n";
}

/// TransformParameters.1.txt without its initial transform.
std::string BSplineAlone(const std::string& chained, const std::string& alone)
{
  std::ifstream input(chained);
  std::ofstream output(alone);
  for (std::string line; std::getline(input, line);)
  {
    output << (line.find("(InitialTransformParameter") == 0
                  ? "(InitialTransformParametersFileName \"NoInitialTransform\")"
                  : line)
           << "\n";
  }
  return alone;
}
}

int TestTransformsAgainstElastix(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: TestTransformsAgainstElastix ELASTIX TRANSFORMIX OUTDIR\n";
    return EXIT_FAILURE;
  }
  const std::string elastix = argv[1], transformix = argv[2],
                    dir = std::string(argv[3]) + "/elastix";
  std::string error;
  std::system(("mkdir -p " + dir + "/affine " + dir + "/euler").c_str());
  if (!vtkDeformationIO::Write(Image(false), dir + "/fixed.mha", error) ||
    !vtkDeformationIO::Write(Image(true), dir + "/moving.mha", error))
  {
    std::cerr << error << "\n";
    return EXIT_FAILURE;
  }
  for (const char* linear : { "AffineTransform", "EulerTransform" })
  {
    std::ofstream(dir + "/" + linear + ".txt") << Parameters(linear);
  }
  std::ofstream(dir + "/bspline.txt") << Parameters("BSplineTransform");
  for (const std::string name : { "affine", "euler" })
  {
    const std::string linear = name == "affine" ? "AffineTransform" : "EulerTransform";
    const std::string out = dir + "/" + name;
    if (!Run(elastix + " -f " + dir + "/fixed.mha -m " + dir + "/moving.mha -p " + dir + "/" +
          linear + ".txt -p " + dir + "/bspline.txt -out " + out + " -threads 2"))
    {
      continue;
    }
    std::system(("mkdir -p " + out + "/chain " + out + "/alone").c_str());
    const std::string chained = out + "/TransformParameters.1.txt";
    Compare(transformix, chained, chained, false, out + "/chain", linear + " + BSplineTransform");
    Compare(transformix, BSplineAlone(chained, out + "/TransformParameters.alone.txt"), chained,
      true, out + "/alone", "the same with NonlinearOnly, against its B-spline alone");
  }
  return deformcast_testing::Result();
}
