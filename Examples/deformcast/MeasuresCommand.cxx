// deformcast measures: growth, determinant, magnitude and fold mask of a
// displacement field (vtkDeformationMeasures), written to a file.
#include "CommandLine.h"

#include <vtkDataArray.h>
#include <vtkDeformationIO.h>
#include <vtkDeformationMeasures.h>
#include <vtkDeformationMessageCapture.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <chrono>
#include <iostream>

namespace deformcast
{
namespace
{
const std::vector<std::string> MeasureNames = { vtkDeformationMeasures::GrowthArrayName(),
  vtkDeformationMeasures::DeterminantArrayName(), vtkDeformationMeasures::MagnitudeArrayName(),
  vtkDeformationMeasures::FoldMaskArrayName() };

std::vector<OptionSpec> MakeMeasuresOptions()
{
  std::vector<OptionSpec> specs = { { "--field", "FILE",
                                      "the displacement field: .vti, .mhd, .mha, .nii, .nii.gz "
                                      "(required)" },
    VectorFrameSpec() };
  for (const OptionSpec& spec : DerivativeOptions::Specs())
  {
    specs.push_back(spec);
  }
  specs.insert(specs.end(),
    {
      { "--timing", "", "print compute_seconds=<value> (compute only, no I/O) to stderr" },
      { "--array", "NAME",
        "the one array of .mhd, .mha, .nii, .nii.gz output: Growth, Determinant, "
        "Magnitude or FoldMask (.vti holds all)" },
      { "-o", "OUT", "where to write (required)" },
      { "--help", "", "show this help" },
    });
  return specs;
}

const std::vector<OptionSpec> MeasuresOptions = MakeMeasuresOptions();

/// The filter, configured from the derivative options.
void Configure(const ParsedOptions& options, vtkDeformationMeasures* measures)
{
  DerivativeOptions::Parse(options, "measures").ApplyTo(measures);
}

/// The output file and, for single-array formats, the measure it holds.
std::string OutputArray(const ParsedOptions& options, const std::string& output)
{
  if (!vtkDeformationIO::IsSupportedFileName(output))
  {
    throw UsageError("measures: '" + output + "': unknown extension (" +
      vtkDeformationIO::DescribeExtensions() + ")");
  }
  const std::string array = options.Get("--array");
  if (options.Has("--array") &&
    std::find(MeasureNames.begin(), MeasureNames.end(), array) == MeasureNames.end())
  {
    throw UsageError("measures: option --array needs Growth, Determinant, Magnitude or FoldMask, "
                     "not '" +
      array + "'");
  }
  if (array.empty() && vtkDeformationIO::HoldsOneArray(output))
  {
    throw UsageError("measures: '" + output +
      "' holds one array: choose it with --array Growth|Determinant|Magnitude|FoldMask");
  }
  return array;
}
}

int RunMeasures(const std::vector<std::string>& arguments)
{
  const ParsedOptions options("measures", MeasuresOptions, arguments);
  if (options.Has("--help"))
  {
    std::cout << "usage: deformcast measures --field FILE [options] -o OUT\n\n"
              << DescribeOptions(MeasuresOptions);
    return 0;
  }
  if (!options.Has("--field"))
  {
    throw UsageError("measures: missing --field FILE");
  }
  if (!options.Has("-o"))
  {
    throw UsageError("measures: missing -o OUT");
  }
  const std::string fieldPath = options.Get("--field");
  const std::string output = options.Get("-o");
  const std::string arrayName = OutputArray(options, output);
  vtkNew<vtkDeformationMeasures> measures;
  Configure(options, measures);

  vtkSmartPointer<vtkImageData> field = ReadInput(options, fieldPath, "measures");
  vtkDataArray* displacement = FindDisplacement(field, fieldPath, "measures");
  measures->SetInputData(field);
  if (displacement->GetName())
  {
    measures->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, displacement->GetName());
  }
  double seconds = 0.0;
  {
    vtkDeformationMessageCapture capture;
    const auto start = std::chrono::steady_clock::now();
    measures->Update();
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (capture.HasError())
    {
      throw UsageError("measures: '" + fieldPath + "': " + capture.GetFirstMessage());
    }
  }
  if (options.Has("--timing"))
  {
    std::cerr << "compute_seconds=" << seconds << "\n";
  }
  std::string error;
  if (!vtkDeformationIO::Write(measures->GetOutput(), output, error, arrayName))
  {
    throw UsageError("measures: " + error);
  }
  std::cout << "wrote " << output << "\n";
  return 0;
}
}
