/**
 * @file DeformationProgress.h
 * @brief Progress of a filter whose work is split over vtkSMPTools threads
 * (private to the module).
 */
#ifndef DeformationProgress_h
#define DeformationProgress_h

#include "vtkType.h"

#include <atomic>
#include <thread>

class vtkAlgorithm;

namespace deformcast
{
/// Progress events only from the thread that called Update: observers such
/// as GUIs expect them there. The other threads only count.
class ProgressReporter
{
public:
  ProgressReporter(vtkAlgorithm* algorithm, vtkIdType total);

  void Advance(vtkIdType amount);

private:
  vtkAlgorithm* Algorithm;
  std::thread::id StartingThread;
  vtkIdType Total;
  std::atomic<vtkIdType> Done{ 0 };
};
}

#endif
