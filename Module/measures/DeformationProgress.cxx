#include "DeformationProgress.h"

#include "vtkAlgorithm.h"

#include <algorithm>

namespace deformcast
{
ProgressReporter::ProgressReporter(vtkAlgorithm* algorithm, vtkIdType total)
  : Algorithm(algorithm)
  , StartingThread(std::this_thread::get_id())
  , Total(std::max<vtkIdType>(total, 1))
{
}

void ProgressReporter::Advance(vtkIdType amount)
{
  const vtkIdType done = (this->Done += amount);
  if (std::this_thread::get_id() == this->StartingThread)
  {
    this->Algorithm->UpdateProgress(static_cast<double>(done) / static_cast<double>(this->Total));
  }
}
}
