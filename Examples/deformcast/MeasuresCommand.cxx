// deformcast measures: growth, determinant, magnitude, fold mask and log
// determinant of a displacement field (vtkDeformationMeasures), written to
// a file.
#include "CommandLine.h"

#include "ProgressBar.h"
#include "TransformInputs.h"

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
#include <sstream>

namespace deformcast
{
namespace
{
// The first four are what .vti holds without --array (SPEC "Command line");
// LogDeterminant is optional: computed only when --array names it.
const std::vector<std::string> MeasureNames = { vtkDeformationMeasures::GrowthArrayName(),
  vtkDeformationMeasures::DeterminantArrayName(), vtkDeformationMeasures::MagnitudeArrayName(),
  vtkDeformationMeasures::FoldMaskArrayName(), vtkDeformationMeasures::LogDeterminantArrayName(),
  vtkDeformationMeasures::NonDiffeomorphicVolumeArrayName() };

std::vector<OptionSpec> MakeMeasuresOptions()
{
  std::vector<OptionSpec> specs = { { "--field", "FILE",
                                      "the displacement field: .vti, .mhd, .mha, .nii, .nii.gz "
                                      "(required, unless --transform)" },
    VectorFrameSpec() };
  for (const auto& group : { TransformSpecs(), DerivativeOptions::Specs(true) })
  {
    specs.insert(specs.end(), group.begin(), group.end());
  }
  specs.insert(specs.end(),
    {
      FoldCriterionSpec(),
      { "--timing", "", "print compute_seconds=<value> (compute only, no I/O) to stderr" },
      { "--array", "NAME[,NAME...]",
        "compute and write only these: Growth, Determinant, Magnitude, FoldMask, "
        "LogDeterminant, NonDiffeomorphicVolume (digital only); one for .mhd, .mha, .nii, "
        ".nii.gz, a comma list for .vti (default: .vti holds the first four, and "
        "NonDiffeomorphicVolume under --fold-criterion digital)" },
      { "-o", "OUT", "where to write (required)" },
      { "--help", "", "show this help" },
    });
  return specs;
}

const std::vector<OptionSpec> MeasuresOptions = MakeMeasuresOptions();

/// The filter, configured from the derivative options (on @a transform's
/// field where one is given) and, when --array names some, computing those
/// alone.
void Configure(const ParsedOptions& options, const std::vector<std::string>& arrays,
  const TransformInput& transform, vtkDeformationMeasures* measures)
{
  measures->SetTransform(transform.Transform());
  DerivativeOptions::Parse(options, "measures", static_cast<bool>(transform)).ApplyTo(measures);
  const int criterion = ParseFoldCriterion(options);
  measures->SetFoldCriterion(criterion);
  const auto asked = [&arrays](const char* name)
  { return std::find(arrays.begin(), arrays.end(), name) != arrays.end(); };
  if (asked(vtkDeformationMeasures::NonDiffeomorphicVolumeArrayName()) &&
    criterion != vtkDeformationMeasures::FOLD_DIGITAL)
  {
    throw UsageError("measures: --array NonDiffeomorphicVolume needs --fold-criterion digital");
  }
  if (arrays.empty())
  {
    return;
  }
  measures->ComputeDisplacementOff();
  measures->SetComputeGrowth(asked(vtkDeformationMeasures::GrowthArrayName()));
  measures->SetComputeDeterminant(asked(vtkDeformationMeasures::DeterminantArrayName()));
  measures->SetComputeMagnitude(asked(vtkDeformationMeasures::MagnitudeArrayName()));
  measures->SetComputeFoldMask(asked(vtkDeformationMeasures::FoldMaskArrayName()) ||
    asked(vtkDeformationMeasures::NonDiffeomorphicVolumeArrayName()));
  measures->SetComputeLogDeterminant(asked(vtkDeformationMeasures::LogDeterminantArrayName()));
}

/// The measures --array names (empty without it), checked against the
/// output file: single-array formats take exactly one.
std::vector<std::string> OutputArrays(const ParsedOptions& options, const std::string& output)
{
  if (!vtkDeformationIO::IsSupportedFileName(output))
  {
    throw UsageError("measures: '" + output + "': unknown extension (" +
      vtkDeformationIO::DescribeExtensions() + ")");
  }
  std::vector<std::string> arrays;
  if (options.Has("--array"))
  {
    std::istringstream list(options.Get("--array") + ",");
    for (std::string name; std::getline(list, name, ',');)
    {
      if (std::find(MeasureNames.begin(), MeasureNames.end(), name) == MeasureNames.end())
      {
        throw UsageError("measures: option --array needs Growth, Determinant, Magnitude, FoldMask, "
                         "LogDeterminant or NonDiffeomorphicVolume, not '" +
          name + "'");
      }
      arrays.push_back(name);
    }
  }
  if (arrays.size() != 1 && vtkDeformationIO::HoldsOneArray(output))
  {
    throw UsageError("measures: '" + output +
      "' holds one array: choose it with --array "
      "Growth|Determinant|Magnitude|FoldMask|LogDeterminant|NonDiffeomorphicVolume");
  }
  return arrays;
}
}

int RunMeasures(const std::vector<std::string>& arguments)
{
  const ParsedOptions options("measures", MeasuresOptions, arguments);
  if (options.Has("--help"))
  {
    std::cout
      << "usage: deformcast measures (--field FILE | --transform FILE...) [options] -o OUT\n\n"
      << DescribeOptions(MeasuresOptions);
    return 0;
  }
  if (!options.Has("--field") && !options.Has("--transform"))
  {
    throw UsageError("measures: missing --field FILE (or --transform FILE)");
  }
  if (!options.Has("-o"))
  {
    throw UsageError("measures: missing -o OUT");
  }
  const std::string output = options.Get("-o");
  const std::vector<std::string> arrays = OutputArrays(options, output);
  const TransformInput transform = ReadTransformInput(options, "measures");
  const std::string fieldPath = transform ? transform.Files : "'" + options.Get("--field") + "'";
  vtkNew<vtkDeformationMeasures> measures;
  Configure(options, arrays, transform, measures);
  if (transform)
  {
    measures->SetInputData(transform.Grid);
  }
  else
  {
    vtkSmartPointer<vtkImageData> field = ReadInput(options, options.Get("--field"), "measures");
    vtkDataArray* displacement = FindDisplacement(field, options.Get("--field"), "measures");
    measures->SetInputData(field);
    if (displacement->GetName())
    {
      measures->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, displacement->GetName());
    }
  }
  double seconds = 0.0;
  {
    vtkDeformationMessageCapture capture;
    ProgressBar progress("measures");
    progress.Observe(measures);
    const auto start = std::chrono::steady_clock::now();
    measures->Update();
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (capture.HasError())
    {
      throw UsageError("measures: " + fieldPath + ": " + capture.GetFirstMessage());
    }
  }
  if (options.Has("--timing"))
  {
    std::cerr << "compute_seconds=" << seconds << "\n";
  }
  std::string error;
  if (!vtkDeformationIO::Write(measures->GetOutput(), output, error,
        vtkDeformationIO::HoldsOneArray(output) ? arrays.front() : std::string()))
  {
    throw UsageError("measures: " + error);
  }
  transform.NoteGrid("measures");
  std::cout << "wrote " << output << "\n";
  return 0;
}
}
