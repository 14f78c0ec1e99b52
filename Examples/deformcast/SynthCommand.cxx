// deformcast synth: a synthetic deformation field (paper section 4) with its
// analytic determinant and growth, for checks and for the paper's figures.
#include "CommandLine.h"

#include <vtkDeformationIO.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkSyntheticDeformationSource.h>

#include <iostream>

namespace deformcast
{
namespace
{
std::string PresetNames()
{
  std::string names;
  for (const std::string& name : vtkSyntheticDeformationSource::GetPresetNames())
  {
    names += (names.empty() ? "" : ", ") + name;
  }
  return names;
}

std::vector<OptionSpec> SynthOptions()
{
  return {
    { "--preset", "NAME", "the scene: " + PresetNames() + " (required)" },
    { "-o", "OUT",
      "where to write (required): .vti holds the field, AnalyticDeterminant and "
      "AnalyticGrowth; .mhd, .mha, .nii, .nii.gz the field only" },
    { "--help", "", "show this help" },
  };
}
}

int RunSynth(const std::vector<std::string>& arguments)
{
  const std::vector<OptionSpec> specs = SynthOptions();
  const ParsedOptions options("synth", specs, arguments);
  if (options.Has("--help"))
  {
    std::cout << "usage: deformcast synth --preset NAME -o OUT.vti\n\n" << DescribeOptions(specs);
    return 0;
  }
  if (!options.Has("--preset"))
  {
    throw UsageError("synth: missing --preset NAME (" + PresetNames() + ")");
  }
  if (!options.Has("-o"))
  {
    throw UsageError("synth: missing -o OUT.vti");
  }
  const std::string output = options.Get("-o");
  if (!vtkDeformationIO::IsSupportedFileName(output))
  {
    throw UsageError("synth: '" + output + "': unknown extension (" +
      vtkDeformationIO::DescribeExtensions() + ")");
  }
  vtkNew<vtkSyntheticDeformationSource> source;
  const std::string preset = options.Get("--preset");
  if (!source->ApplyPreset(preset))
  {
    throw UsageError("synth: unknown preset '" + preset + "' (" + PresetNames() + ")");
  }
  source->Update();
  std::string error;
  if (!vtkDeformationIO::Write(
        source->GetOutput(), output, error, vtkSyntheticDeformationSource::DisplacementArrayName()))
  {
    throw UsageError("synth: " + error);
  }
  std::cout << "wrote " << output << "\n";
  return 0;
}
}
