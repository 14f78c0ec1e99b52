// Seconds of one itk::DisplacementFieldJacobianDeterminantFilter update on
// a field read from a MetaImage file, at a given number of threads (work
// units), in a fresh process: what `deformcast measures --timing` reports as
// compute_seconds, for ITK.
//
// Usage: ItkJacobianUpdate FIELD.mha [threads]   (default 2)
// Prints compute_seconds=<value> to stderr, as deformcast does.
#include "itkDisplacementFieldJacobianDeterminantFilter.h"
#include "itkImageFileReader.h"
#include "itkMultiThreaderBase.h"
#include "itkVector.h"

#include <chrono>
#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: ItkJacobianUpdate FIELD.mha [threads]\n";
    return EXIT_FAILURE;
  }
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(threads);
  itk::MultiThreaderBase::SetGlobalMaximumNumberOfThreads(threads);

  using Field = itk::Image<itk::Vector<float, 3>, 3>;
  using Determinant = itk::Image<float, 3>;
  auto reader = itk::ImageFileReader<Field>::New();
  reader->SetFileName(argv[1]);
  reader->Update();

  auto jacobian = itk::DisplacementFieldJacobianDeterminantFilter<Field, float, Determinant>::New();
  jacobian->SetInput(reader->GetOutput());
  jacobian->SetUseImageSpacingOn();
  jacobian->SetNumberOfWorkUnits(threads);
  const auto start = std::chrono::steady_clock::now();
  jacobian->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "compute_seconds=" << seconds << "\n";
  std::cout << "determinant at the centre: "
            << jacobian->GetOutput()->GetPixel({ { 90, 108, 90 } }) << "\n";
  return EXIT_SUCCESS;
}
