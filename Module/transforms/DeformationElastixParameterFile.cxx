// elastix's parameter file syntax, as its itk::ParameterFileParser reads
// it: one "(Name value value ...)" a line, values separated by spaces,
// strings in double quotes (spaces kept), "//" to the end of a line a
// comment, tabs as spaces, each name once.
#include "DeformationTransformFiles.h"

#include <algorithm>
#include <sstream>

namespace
{
std::string Trim(const std::string& text)
{
  const size_t first = text.find_first_not_of(" \r");
  const size_t last = text.find_last_not_of(" \r");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

/// The words of a line's inside: split at spaces outside quotes and at every quote.
std::vector<std::string> SplitWords(const std::string& inside)
{
  std::vector<std::string> words(1);
  bool quoted = false;
  for (const char c : inside)
  {
    if (c == '"' || (c == ' ' && !quoted))
    {
      quoted = c == '"' ? !quoted : quoted;
      words.emplace_back();
    }
    else
    {
      words.back().push_back(c);
    }
  }
  return words;
}

/// One line's parameter into @a parameters; false with @a problem set.
bool ParseLine(
  std::string line, int number, deformcast::ElastixParameterMap& parameters, std::string& problem)
{
  for (char& c : line)
  {
    c = c == '\t' ? ' ' : c;
  }
  line = Trim(line.substr(0, line.find("//")));
  if (line.empty())
  {
    return true;
  }
  const std::string where = "line " + std::to_string(number);
  if (line.front() != '(' || line.back() != ')')
  {
    problem = where + " is not between brackets, \"(Name value ...)\"";
    return false;
  }
  const std::string inside = line.substr(1, line.size() - 2);
  if (std::count(inside.begin(), inside.end(), '"') % 2 != 0)
  {
    problem = where + " has an odd number of quotes";
    return false;
  }
  std::vector<std::string> words = SplitWords(inside);
  const std::string name = words.front();
  std::vector<std::string> values;
  for (size_t i = 1; i < words.size(); ++i)
  {
    if (!words[i].empty())
    {
      values.push_back(words[i]);
    }
  }
  if (name.empty() || values.empty() ||
    name.find_first_of(".,:;!@#$%^&-+|<>?") != std::string::npos)
  {
    problem = where + " is not \"(Name value ...)\" with a name of letters and digits";
    return false;
  }
  if (!parameters.emplace(name, values).second)
  {
    problem = where + ": " + name + " is given more than once";
    return false;
  }
  return true;
}
}

namespace deformcast
{
bool ParseElastixParameters(
  const std::string& text, ElastixParameterMap& parameters, std::string& problem)
{
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number)
  {
    if (!ParseLine(line, number, parameters, problem))
    {
      return false;
    }
  }
  if (parameters.empty())
  {
    problem = "no parameter: not an elastix parameter file";
    return false;
  }
  return true;
}
}
