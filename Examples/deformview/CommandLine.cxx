#include "CommandLine.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace deformview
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
      throw UsageError(command + ": unknown option '" + name + "' (see deformview " + command +
        " --help)");
    }
    if (spec->ValueName.empty())
    {
      this->Values[name] = "";
      continue;
    }
    if (i + 1 >= arguments.size())
    {
      throw UsageError(command + ": option " + name + " needs a value " + spec->ValueName);
    }
    this->Values[name] = arguments[++i];
  }
}

bool ParsedOptions::Has(const std::string& name) const
{
  return this->Values.count(name) != 0;
}

std::string ParsedOptions::Get(const std::string& name, const std::string& fallback) const
{
  auto found = this->Values.find(name);
  return found == this->Values.end() ? fallback : found->second;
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
    throw UsageError(this->Command + ": option " + name + " needs a finite number, not '" +
      this->Get(name) + "'");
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

std::string DescribeOptions(const std::vector<OptionSpec>& specs)
{
  std::ostringstream text;
  for (const OptionSpec& spec : specs)
  {
    std::string left = "  " + spec.Name + (spec.ValueName.empty() ? "" : " " + spec.ValueName);
    text << left << std::string(left.size() < 26 ? 26 - left.size() : 1, ' ') << spec.Help
         << "\n";
  }
  return text.str();
}
}
