#include "CommandLine.h"

#include "ProgressBar.h"

#include <vtkDataArray.h>
#include <vtkDeformationIO.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace deformcast
{
ParsedOptions::ParsedOptions(const std::string& command, const std::vector<OptionSpec>& specs,
  const std::vector<std::string>& arguments)
  : Command(command)
{
  for (size_t i = 0; i < arguments.size(); ++i)
  {
    const std::string& name = arguments[i];
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& candidate : specs)
    {
      if (candidate.Name == name)
      {
        spec = &candidate;
      }
    }
    if (!spec)
    {
      throw UsageError(
        command + ": unknown option '" + name + "' (see deformcast " + command + " --help)");
    }
    if (spec->ValueName.empty())
    {
      this->Values[name] = { "" };
      continue;
    }
    if (i + 1 >= arguments.size())
    {
      throw UsageError(command + ": option " + name + " needs a value " + spec->ValueName);
    }
    this->Values[name].push_back(arguments[++i]);
  }
}

bool ParsedOptions::Has(const std::string& name) const
{
  return this->Values.count(name) != 0;
}

std::string ParsedOptions::Get(const std::string& name, const std::string& fallback) const
{
  auto found = this->Values.find(name);
  return found == this->Values.end() ? fallback : found->second.back();
}

std::vector<std::string> ParsedOptions::GetAll(const std::string& name) const
{
  auto found = this->Values.find(name);
  return found == this->Values.end() ? std::vector<std::string>() : found->second;
}

namespace
{
bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(value);
}
}

double ParsedOptions::GetNumber(const std::string& name, double fallback) const
{
  if (!this->Has(name))
  {
    return fallback;
  }
  double value = 0.0;
  if (!ParseNumber(this->Get(name), value))
  {
    throw UsageError(
      this->Command + ": option " + name + " needs a finite number, not '" + this->Get(name) + "'");
  }
  return value;
}

void ParsedOptions::GetTriple(const std::string& name, double value[3]) const
{
  std::vector<double> numbers;
  std::istringstream parts(this->Get(name));
  for (std::string part; std::getline(parts, part, ',');)
  {
    double number = 0.0;
    if (!ParseNumber(part, number))
    {
      numbers.clear();
      break;
    }
    numbers.push_back(number);
  }
  if (numbers.size() == 1)
  {
    numbers.assign(3, numbers[0]);
  }
  if (numbers.size() != 3)
  {
    throw UsageError(this->Command + ": option " + name + " needs X,Y,Z or one number, not '" +
      this->Get(name) + "'");
  }
  for (int i = 0; i < 3; ++i)
  {
    value[i] = numbers[i];
  }
}

void ParsedOptions::GetColor(const std::string& name, double rgb[3]) const
{
  this->GetTriple(name, rgb);
  for (int i = 0; i < 3; ++i)
  {
    if (rgb[i] < 0.0 || rgb[i] > 1.0)
    {
      throw UsageError(this->Command + ": option " + name + " needs R,G,B in [0, 1], not '" +
        this->Get(name) + "'");
    }
  }
}

int ParsedOptions::GetChoice(
  const std::string& name, const std::vector<std::pair<std::string, int>>& choices) const
{
  const std::string word = this->Get(name, choices.front().first);
  std::string words;
  for (size_t index = 0; index < choices.size(); ++index)
  {
    if (choices[index].first == word)
    {
      return choices[index].second;
    }
    words +=
      (index == 0 ? "" : (index + 1 == choices.size() ? " or " : ", ")) + choices[index].first;
  }
  throw UsageError(this->Command + ": option " + name + " needs " + words + ", not '" + word + "'");
}

std::vector<OptionSpec> DerivativeOptions::Specs(bool analytic)
{
  return {
    analytic ? OptionSpec{ "--method", "analytic|central|gaussian",
                 "derivatives: the transform's own, exact (default with --transform), or of "
                 "the field sampled from it, or the field's central differences (default with "
                 "--field) or Gaussian kernels" }
             : OptionSpec{ "--method", "central|gaussian",
                 "derivatives: central differences (default) or Gaussian kernels" },
    { "--scale", "H", "central differences: sample spacing in voxels, H >= 1 (default 1)" },
    { "--sigma", "S",
      "Gaussian: sigma in voxels, S or SX,SY,SZ (default 1); the paper's kernel "
      "radius r is sigma = r / 3 (kernels reach 3 sigma)" },
    { "--reverse", "", "negate growth: read the field as moving -> fixed" },
  };
}

DerivativeOptions DerivativeOptions::Parse(
  const ParsedOptions& options, const std::string& command, bool transform)
{
  using Measures = vtkDeformationMeasures;
  std::vector<std::pair<std::string, int>> methods = { { "central", Measures::CENTRAL_DIFFERENCES },
    { "gaussian", Measures::GAUSSIAN } };
  if (transform)
  {
    methods.insert(methods.begin(), { "analytic", Measures::ANALYTIC });
  }
  else if (options.Get("--method") == "analytic")
  {
    throw UsageError(command +
      ": --method analytic needs --transform (a field has no "
      "derivatives of its own)");
  }
  DerivativeOptions parsed;
  parsed.Method = options.GetChoice("--method", methods);
  const std::string method = Measures::GetDerivativeMethodName(parsed.Method);
  for (const char* option : { "--scale", "--sigma" })
  {
    const bool applies = std::string(option) == "--scale"
      ? parsed.Method == Measures::CENTRAL_DIFFERENCES
      : parsed.Method == Measures::GAUSSIAN;
    if (options.Has(option) && !applies)
    {
      throw UsageError(command + ": option " + option + " does not apply to --method " + method);
    }
  }
  parsed.Scale = options.GetNumber("--scale", 1.0);
  if (parsed.Scale < 1.0)
  {
    throw UsageError(
      command + ": option --scale needs H >= 1, not '" + options.Get("--scale") + "'");
  }
  if (options.Has("--sigma"))
  {
    options.GetTriple("--sigma", parsed.Sigma);
    if (parsed.Sigma[0] < 0.0 || parsed.Sigma[1] < 0.0 || parsed.Sigma[2] < 0.0)
    {
      throw UsageError(
        command + ": option --sigma needs sigmas >= 0, not '" + options.Get("--sigma") + "'");
    }
  }
  parsed.Reverse = options.Has("--reverse");
  return parsed;
}

OptionSpec VectorFrameSpec()
{
  return { "--vector-frame", "ras|lps",
    "frame of the field's vector components (default: the file's; NIfTI by intent "
    "code: 1006 RAS, 1007 LPS, others LPS with a warning)" };
}

OptionSpec FoldCriterionSpec()
{
  return { "--fold-criterion", "central|digital",
    "what is a fold: det J <= 0 by central differences (default), or by any of the ten "
    "stencils of Liu et al. (IJCV 2024), which also see a voxel that moves against both "
    "its neighbours" };
}

int ParseFoldCriterion(const ParsedOptions& options)
{
  std::vector<std::pair<std::string, int>> choices;
  for (int criterion :
    { vtkDeformationMeasures::FOLD_CENTRAL, vtkDeformationMeasures::FOLD_DIGITAL })
  {
    choices.emplace_back(vtkDeformationMeasures::GetFoldCriterionName(criterion), criterion);
  }
  return options.GetChoice("--fold-criterion", choices);
}

vtkSmartPointer<vtkImageData> ReadInput(
  const ParsedOptions& options, const std::string& path, const std::string& command)
{
  vtkDeformationIO::VectorFrame frame = vtkDeformationIO::VectorFrame::FromHeader;
  const std::string word = options.Get("--vector-frame");
  if (options.Has("--vector-frame") && !vtkDeformationIO::ParseVectorFrame(word, frame))
  {
    throw UsageError(command + ": option --vector-frame needs ras or lps, not '" + word + "'");
  }
  std::string error;
  std::vector<std::string> warnings;
  vtkSmartPointer<vtkImageData> image;
  {
    ProgressBar progress("reading " + path);
    image = vtkDeformationIO::Read(path, error, frame, &warnings);
  }
  for (const std::string& warning : warnings)
  {
    std::cerr << "deformcast: warning: " << warning << "\n";
  }
  if (!image)
  {
    throw UsageError(command + ": " + error);
  }
  return image;
}

vtkDataArray* FindDisplacement(
  vtkImageData* field, const std::string& path, const std::string& command)
{
  vtkPointData* pointData = field->GetPointData();
  if (pointData->GetVectors())
  {
    return pointData->GetVectors();
  }
  vtkDataArray* found = nullptr;
  for (int i = 0; i < pointData->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = pointData->GetArray(i);
    if (array && array->GetNumberOfComponents() == 3)
    {
      if (found)
      {
        throw UsageError(command + ": '" + path +
          "': several 3-component point arrays and none is the active vectors");
      }
      found = array;
    }
  }
  if (!found)
  {
    throw UsageError(
      command + ": '" + path + "': no 3-component point array (a displacement field)");
  }
  return found;
}

std::string DescribeOptions(const std::vector<OptionSpec>& specs)
{
  std::ostringstream text;
  for (const OptionSpec& spec : specs)
  {
    std::string left = "  " + spec.Name + (spec.ValueName.empty() ? "" : " " + spec.ValueName);
    // A flag is off unless given; its help need not say so.
    const bool saysDefault = spec.Help.find("default") != std::string::npos ||
      spec.Help.find("required") != std::string::npos || spec.Name == "--help";
    text << left << std::string(left.size() < 28 ? 28 - left.size() : 1, ' ') << spec.Help
         << (spec.ValueName.empty() && !saysDefault ? " (default off)" : "") << "\n";
  }
  return text.str();
}
}
