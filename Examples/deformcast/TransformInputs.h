// --transform, --reference and --nonlinear-only: the transforms
// registration tools write, as every command that reads a field takes them.
#ifndef DeformCastTransformInputs_h
#define DeformCastTransformInputs_h

#include "CommandLine.h"

#include "vtkDeformationTransformReader.h" // For the chain
#include "vtkImageData.h"                  // For its grid
#include "vtkSmartPointer.h"               // For both

#include <string>
#include <vector>

class vtkAbstractTransform;

namespace deformcast
{
/// The three options' specs, for a command's option list.
std::vector<OptionSpec> TransformSpecs();

/// The chain --transform names and the grid it is measured on.
struct TransformInput
{
  vtkSmartPointer<vtkDeformationTransformReader> Reader; ///< null without --transform
  vtkSmartPointer<vtkImageData> Grid;                    ///< --reference's, else the files'
  std::string Files;                                     ///< "'a' then 'b'", for messages
  std::string GridName;                                  ///< which grid Grid is
  bool GridFromFiles = false;                            ///< no --reference

  explicit operator bool() const { return this->Reader != nullptr; }
  vtkAbstractTransform* Transform() const;
  /// A note on stderr of which grid the files named, where --reference
  /// named none: for a command's end, once all went well.
  void NoteGrid(const std::string& command) const;
};

/**
 * The chain the options name (empty without --transform), read, with its
 * grid: --reference's (geometry only), else the one the files name.
 * UsageError for bad usage or a file that cannot be read; the files'
 * warnings go to stderr. Refuses --field with --transform, and --reference
 * or --nonlinear-only without it.
 */
TransformInput ReadTransformInput(const ParsedOptions& options, const std::string& command);

/**
 * The chain sampled onto its grid (u = T(x) - x, float), for the commands
 * that draw a dense field; one note on stderr says so, on which grid and
 * what for (@a why).
 */
vtkSmartPointer<vtkImageData> SampleTransform(
  const TransformInput& input, const std::string& command, const std::string& why);
}

#endif
