// A progress bar on stderr for the steps of deformcast that can take long
// (SPEC "Command line"): it appears once a step has run for a second
// (DEFORMCAST_PROGRESS_AFTER=seconds changes that), only when stderr is a
// terminal, so scripts and pipes see nothing of it.
#ifndef DeformCastProgressBar_h
#define DeformCastProgressBar_h

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

class vtkAlgorithm;

namespace deformcast
{
class ProgressBar
{
public:
  /// Starts the step @a label ("reading brain.nii.gz"); its clock runs from here.
  explicit ProgressBar(std::string label);
  /// Ends the step: a bar that was shown is completed and its line ended.
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// The fraction done, in [0, 1]; until the first call the bar only ticks.
  void SetFraction(double fraction);
  /// Takes the fraction from @a algorithm's progress events while it lives.
  void Observe(vtkAlgorithm* algorithm);

  /// Whether bars are drawn at all: stderr is a terminal.
  static bool Enabled();

private:
  void Draw(bool final);
  void Run();

  std::string Label;
  std::chrono::steady_clock::time_point Start;
  std::atomic<double> Fraction{ -1.0 };
  bool Shown = false;
  bool Finished = false;
  std::mutex Mutex;
  std::condition_variable Wake;
  std::thread Painter;
  vtkAlgorithm* Observed = nullptr;
  unsigned long ObserverTag = 0;
};
}

#endif
