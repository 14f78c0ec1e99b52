/**
 * @file DeformationTransformText.h
 * @brief Numbers and words in transform files' text, read as the tools
 * write them whatever the process's locale (private to the module).
 */
#ifndef DeformationTransformText_h
#define DeformationTransformText_h

#include <cmath>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

namespace deformcast
{
/// @a word as a finite number; false for anything else ("nan", "1e999", "x").
inline bool ParseFiniteNumber(const std::string& word, double& value)
{
  std::istringstream stream(word);
  stream.imbue(std::locale::classic());
  return static_cast<bool>(stream >> value) && stream.peek() == std::char_traits<char>::eof() &&
    std::isfinite(value);
}

/**
 * The whitespace-separated numbers of @a text, appended to @a values; false
 * with @a problem naming the first that is not a finite number.
 */
inline bool ParseFiniteNumbers(
  const std::string& text, std::vector<double>& values, std::string& problem)
{
  std::istringstream words(text);
  words.imbue(std::locale::classic());
  std::string word;
  while (words >> word)
  {
    double value = 0.0;
    if (!ParseFiniteNumber(word, value))
    {
      problem =
        "value " + std::to_string(values.size() + 1) + ", '" + word + "', is not a finite number";
      return false;
    }
    values.push_back(value);
  }
  return true;
}
}

#endif
