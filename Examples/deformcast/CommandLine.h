// The deformcast command line: options, usage errors and their exit status.
#ifndef DeformCastCommandLine_h
#define DeformCastCommandLine_h

#include "vtkDeformationMeasures.h" // For DerivativeOptions::ApplyTo
#include "vtkSmartPointer.h"        // For ReadInput

#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

class vtkDataArray;
class vtkImageData;

namespace deformcast
{
/// Exit status for bad usage or bad input (SPEC "Command line").
constexpr int ExitBadUsage = 2;

/// Bad usage or bad input: main prints the message as one line, exits 2.
class UsageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// One option a subcommand accepts.
struct OptionSpec
{
  std::string Name;      ///< e.g. "--field"
  std::string ValueName; ///< e.g. "FILE"; empty for a flag
  std::string Help;
};

/// The options given on the command line, checked against the specs.
class ParsedOptions
{
public:
  ParsedOptions(const std::string& command, const std::vector<OptionSpec>& specs,
    const std::vector<std::string>& arguments);

  bool Has(const std::string& name) const;
  std::string Get(const std::string& name, const std::string& fallback = "") const;
  /// Every value of an option given more than once, in the order given.
  std::vector<std::string> GetAll(const std::string& name) const;
  /// The value as a finite number; UsageError names the option otherwise.
  double GetNumber(const std::string& name, double fallback) const;
  /// The value as "x,y,z" (or one number for all three).
  void GetTriple(const std::string& name, double value[3]) const;
  /// The value as "r,g,b" in [0, 1].
  void GetColor(const std::string& name, double rgb[3]) const;
  /// The value of the word given, of @a choices (the first without the
  /// option); UsageError lists the words otherwise.
  int GetChoice(
    const std::string& name, const std::vector<std::pair<std::string, int>>& choices) const;

private:
  std::string Command;
  std::map<std::string, std::vector<std::string>> Values;
};

/// How derivatives are taken: --method, --scale, --sigma, --reverse, as
/// `measures`, `probe` and `render` share them.
struct DerivativeOptions
{
  int Method = vtkDeformationMeasures::CENTRAL_DIFFERENCES;
  double Scale = 1.0;
  double Sigma[3] = { 1.0, 1.0, 1.0 };
  bool Reverse = false;

  /// The four options' specs, for a command's option list; with
  /// @a analytic, --method offers the transform's own derivatives too.
  static std::vector<OptionSpec> Specs(bool analytic);
  /**
   * Checked values; UsageError names the option otherwise. With
   * @a transform (--transform given) the method is analytic unless
   * --method names another; without, analytic is refused.
   */
  static DerivativeOptions Parse(
    const ParsedOptions& options, const std::string& command, bool transform = false);

  /// Onto a vtkDeformationMeasures or a vtkDeformationVolumeProperty.
  template <typename Target>
  void ApplyTo(Target* target) const
  {
    target->SetDerivativeMethod(this->Method);
    target->SetScale(this->Scale);
    target->SetSigma(this->Sigma);
    target->SetReverseSemantics(this->Reverse);
  }
};

/// --vector-frame ras|lps, for every command that reads a field.
OptionSpec VectorFrameSpec();

/// --fold-criterion central|digital, for every command that shows folds.
OptionSpec FoldCriterionSpec();
/// Its value as vtkDeformationMeasures::FOLD_CENTRAL or FOLD_DIGITAL
/// (central without the option); UsageError for another.
int ParseFoldCriterion(const ParsedOptions& options);

/**
 * The image in @a path, its vectors in the frame --vector-frame names (the
 * file's own by default). The reader's warnings go to stderr as
 * "deformcast: warning: ..." lines; a failure is a UsageError.
 */
vtkSmartPointer<vtkImageData> ReadInput(
  const ParsedOptions& options, const std::string& path, const std::string& command);

/**
 * The displacement of the field read from @a path: its active vectors, else
 * its only 3-component point array; UsageError when it has none, or several
 * and none is active.
 */
vtkDataArray* FindDisplacement(
  vtkImageData* field, const std::string& path, const std::string& command);

/// "  --field FILE   help" lines for a subcommand's --help.
std::string DescribeOptions(const std::vector<OptionSpec>& specs);

int RunRender(const std::vector<std::string>& arguments);
int RunSynth(const std::vector<std::string>& arguments);
int RunMeasures(const std::vector<std::string>& arguments);
int RunProbe(const std::vector<std::string>& arguments);
int RunSlice(const std::vector<std::string>& arguments);
int RunStats(const std::vector<std::string>& arguments);
/// deformcast --version.
int RunVersion();
}

#endif
