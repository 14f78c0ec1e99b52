/**
 * @class vtkDeformationMessageCapture
 * @brief While it lives, what VTK reports through vtkOutputWindow (errors,
 * warnings, text) is collected instead of printed, so that a caller can turn
 * a failed reader or filter into one message of its own.
 *
 * vtkDeformationIO wraps every VTK reader and writer in one; the deformcast
 * command line wraps its filters, so that bad input ends in exactly one line
 * on stderr. The previous output window is restored on destruction.
 * Captures nest (the innermost one collects); they are not thread-safe,
 * because vtkOutputWindow is a process-wide singleton.
 *
 * VTK 9 also sends every error and warning to vtkLogger, which prints to
 * stderr on its own: the capture turns vtkLogger's stderr output off while
 * it lives and then restores vtkLogger's verbosity cutoff as it found it
 * (which is the stderr verbosity unless a log file or callback is more
 * verbose; vtkLogger has no getter for the stderr verbosity alone).
 */
#ifndef vtkDeformationMessageCapture_h
#define vtkDeformationMessageCapture_h

#include "DeformCastModule.h" // For export macro
#include "vtkLogger.h"        // For members
#include "vtkSmartPointer.h"  // For members

#include <string> // For API

class vtkOutputWindow;

class DEFORMCAST_EXPORT vtkDeformationMessageCapture
{
public:
  vtkDeformationMessageCapture();
  ~vtkDeformationMessageCapture();
  vtkDeformationMessageCapture(const vtkDeformationMessageCapture&) = delete;
  vtkDeformationMessageCapture& operator=(const vtkDeformationMessageCapture&) = delete;

  /// Whether an error was reported.
  bool HasError() const;

  /**
   * The first error, or without one the first warning, as one line without
   * VTK's "ERROR: In file, line N" and "vtkClass (0x...): " decorations;
   * empty when nothing was reported.
   */
  std::string GetFirstMessage() const;

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkSmartPointer<vtkOutputWindow> Collector;
  vtkLogger::Verbosity PreviousLoggerVerbosity;
};

#endif
