// DeformCast's reading of ITK's transform files against ITK itself:
// Testing/OutsideBuilds/ItkTransforms, built against this machine's ITK,
// writes every linear type, both B-spline classes, a displacement field and
// composites as .tfm, .h5 (and .mat where ITK writes one), with ITK's own
// TransformPoint at 300 points and its Jacobian by central differences of
// TransformPoint in double. Each file, read by vtkDeformationTransformReader,
// must give T within 1e-4 mm and J within 1e-5 (det J within 1e-5 relative)
// at every point, outside the B-spline's domain included (the identity
// there, as ITK's).
//   DeformCastCxxTests TestTransformsAgainstItk ITK_OUTPUT_DIR
#include "DeformCastTesting.h"
#include "vtkDeformationTransformReader.h"

#include "vtkAbstractTransform.h"
#include "vtkMath.h"
#include "vtkNew.h"

#include <vtksys/Directory.hxx>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Reference
{
  std::string Case;
  std::vector<std::string> Files;
  std::vector<std::vector<double>> Points; // x, T, J (row-major)
};

bool ReadReference(const std::string& path, Reference& reference)
{
  std::ifstream file(path);
  for (std::string line; std::getline(file, line);)
  {
    std::istringstream words(line);
    std::string first, second;
    if (line.rfind("# files:", 0) == 0)
    {
      words >> first >> second;
      for (std::string name; words >> name;)
      {
        reference.Files.push_back(name);
      }
    }
    else if (line[0] == '#' && reference.Case.empty())
    {
      words >> first >> reference.Case;
    }
    else if (line[0] != '#')
    {
      std::vector<double> values;
      for (std::string word; words >> word;)
      {
        values.push_back(word == "nan" ? std::nan("") : std::stod(word));
      }
      reference.Points.push_back(values);
    }
  }
  return !reference.Files.empty() && !reference.Points.empty() &&
    reference.Points.front().size() == 15;
}

/// The worst errors of @a file's transform over the reference's points.
void Check(const std::string& directory, const std::string& file, const Reference& reference)
{
  vtkNew<vtkDeformationTransformReader> reader;
  reader->AddFileName((directory + "/" + file).c_str());
  if (!reader->Update())
  {
    std::cerr << reader->GetErrorMessage() << "\n";
    ++deformcast_testing::FailureCount();
    return;
  }
  vtkAbstractTransform* transform = reader->GetTransform();
  double worstPoint = 0.0, worstJacobian = 0.0, worstDeterminant = 0.0;
  for (const std::vector<double>& values : reference.Points)
  {
    double out[3], jacobian[3][3], expected[3][3];
    transform->InternalTransformDerivative(values.data(), out, jacobian);
    for (int row = 0; row < 3; ++row)
    {
      worstPoint = std::max(worstPoint, std::abs(out[row] - values[3 + row]));
      for (int column = 0; column < 3; ++column)
      {
        expected[row][column] = values[6 + 3 * row + column];
        if (!std::isnan(expected[row][column]))
        {
          worstJacobian =
            std::max(worstJacobian, std::abs(jacobian[row][column] - expected[row][column]));
        }
      }
    }
    const double det = vtkMath::Determinant3x3(expected);
    if (!std::isnan(det))
    {
      worstDeterminant = std::max(
        worstDeterminant, std::abs(vtkMath::Determinant3x3(jacobian) - det) / std::abs(det));
    }
  }
  std::cout << file << ": largest |T - ITK's| " << worstPoint << " mm, |J - ITK's| "
            << worstJacobian << ", det J relative " << worstDeterminant << " over "
            << reference.Points.size() << " points\n";
  DC_CHECK(worstPoint <= 1e-4);
  DC_CHECK(worstJacobian <= 1e-5);
  DC_CHECK(worstDeterminant <= 1e-5);
}
}

int TestTransformsAgainstItk(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestTransformsAgainstItk ITK_OUTPUT_DIR\n";
    return EXIT_FAILURE;
  }
  const std::string directory = argv[1];
  vtksys::Directory listing;
  listing.Load(directory);
  int cases = 0;
  for (unsigned long i = 0; i < listing.GetNumberOfFiles(); ++i)
  {
    const std::string name = listing.GetFile(i);
    const std::string suffix = ".reference.txt";
    if (name.size() <= suffix.size() ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix))
    {
      continue;
    }
    Reference reference;
    if (!ReadReference(directory + "/" + name, reference))
    {
      std::cerr << name << ": not a reference file\n";
      ++deformcast_testing::FailureCount();
      continue;
    }
    ++cases;
    // The affine once more as ITK text with a .txt name, as elastix's are.
    if (reference.Case == "affine")
    {
      reference.Files.push_back("affine.txt");
    }
    for (const std::string& file : reference.Files)
    {
      Check(directory, file, reference);
    }
  }
  std::cout << cases << " cases\n";
  DC_CHECK(cases >= 15);
  return deformcast_testing::Result();
}
