// Helpers of the transform tests: files written for a test, a chain read,
// its point and Jacobian compared with the formula it must give, and a
// refusal's message.
#ifndef TransformTesting_h
#define TransformTesting_h

#include "DeformCastTesting.h"
#include "vtkDeformationTransformReader.h"

#include "vtkAbstractTransform.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace transform_testing
{
/// The folder ctest gives with -T.
inline std::string OutputDirectory(int argc, char* argv[])
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      return argv[i + 1];
    }
  }
  return ".";
}

inline std::string Write(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// The chain of @a files read (each "!"-prefixed one inverted), or null with the error printed.
inline vtkSmartPointer<vtkDeformationTransformReader> Read(
  const std::vector<std::string>& files, bool nonlinearOnly = false)
{
  auto reader = vtkSmartPointer<vtkDeformationTransformReader>::New();
  for (const std::string& file : files)
  {
    const bool invert = !file.empty() && file[0] == '!';
    reader->AddFileName((invert ? file.substr(1) : file).c_str(), invert);
  }
  reader->SetNonlinearOnly(nonlinearOnly);
  if (!reader->Update())
  {
    std::cerr << "unexpected failure: " << reader->GetErrorMessage() << "\n";
    ++deformcast_testing::FailureCount();
    return nullptr;
  }
  return reader;
}

/// T(x) and J(x) = dT_i / dx_j of a formula.
using Formula = std::function<void(const double x[3], double out[3], double jacobian[3][3])>;

/// The transform against the formula at a few points spread over +-60 mm.
inline void CheckAgainst(
  vtkAbstractTransform* transform, const Formula& formula, double tolerance = 1e-9)
{
  if (!transform)
  {
    return;
  }
  transform->Update();
  for (int sample = 0; sample < 27; ++sample)
  {
    const double x[3] = { -60.0 + 60.0 * (sample % 3) + 0.37,
      -60.0 + 60.0 * ((sample / 3) % 3) - 1.3, -60.0 + 60.0 * (sample / 9) + 2.9 };
    double out[3], jacobian[3][3], expected[3], expectedJacobian[3][3];
    transform->InternalTransformDerivative(x, out, jacobian);
    formula(x, expected, expectedJacobian);
    for (int row = 0; row < 3; ++row)
    {
      DC_CHECK_NEAR(out[row], expected[row], tolerance);
      for (int column = 0; column < 3; ++column)
      {
        DC_CHECK_NEAR(jacobian[row][column], expectedJacobian[row][column], tolerance);
      }
    }
  }
}

/// x -> A (x - c) + c + t.
inline Formula Affine(const double a[3][3], const double c[3], const double t[3])
{
  std::vector<double> values(a[0], a[0] + 9);
  const std::vector<double> centre(c, c + 3), shift(t, t + 3);
  return [values, centre, shift](const double x[3], double out[3], double jacobian[3][3])
  {
    for (int row = 0; row < 3; ++row)
    {
      out[row] = centre[row] + shift[row];
      for (int column = 0; column < 3; ++column)
      {
        out[row] += values[3 * row + column] * (x[column] - centre[column]);
        jacobian[row][column] = values[3 * row + column];
      }
    }
  };
}

/// @a second after @a first, by the chain rule.
inline Formula Then(const Formula& first, const Formula& second)
{
  return [first, second](const double x[3], double out[3], double jacobian[3][3])
  {
    double middle[3], j1[3][3], j2[3][3];
    first(x, middle, j1);
    second(middle, out, j2);
    for (int row = 0; row < 3; ++row)
    {
      for (int column = 0; column < 3; ++column)
      {
        jacobian[row][column] = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          jacobian[row][column] += j2[row][k] * j1[k][column];
        }
      }
    }
  };
}

/// That reading @a files fails with a message containing each of @a parts.
inline void CheckRefused(
  const std::vector<std::string>& files, const std::vector<std::string>& parts)
{
  vtkNew<vtkDeformationTransformReader> reader;
  for (const std::string& file : files)
  {
    const bool invert = !file.empty() && file[0] == '!';
    reader->AddFileName((invert ? file.substr(1) : file).c_str(), invert);
  }
  if (reader->Update())
  {
    std::cerr << "not refused: " << files.front() << "\n";
    ++deformcast_testing::FailureCount();
    return;
  }
  const std::string message = reader->GetErrorMessage();
  for (const std::string& part : parts)
  {
    if (message.find(part) == std::string::npos)
    {
      std::cerr << "message '" << message << "' lacks '" << part << "'\n";
      ++deformcast_testing::FailureCount();
    }
  }
  if (message.find('\n') != std::string::npos)
  {
    std::cerr << "message '" << message << "' is not one line\n";
    ++deformcast_testing::FailureCount();
  }
}
}

#endif
