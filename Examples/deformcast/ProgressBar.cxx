#include "ProgressBar.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace deformcast
{
namespace
{
constexpr std::chrono::milliseconds Period(100);
constexpr int Width = 30;

/// How long a step runs before its bar shows: a second, or
/// DEFORMCAST_PROGRESS_AFTER seconds (0 shows every step's bar).
std::chrono::milliseconds Delay()
{
  const char* setting = std::getenv("DEFORMCAST_PROGRESS_AFTER");
  char* end = nullptr;
  const double seconds = setting ? std::strtod(setting, &end) : 1.0;
  const bool valid = setting && end != setting && *end == '\0' && seconds >= 0.0 && seconds < 1e6;
  return std::chrono::milliseconds(static_cast<long>(1000.0 * (valid ? seconds : 1.0)));
}

void OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  static_cast<ProgressBar*>(clientData)->SetFraction(*static_cast<double*>(callData));
}
}

bool ProgressBar::Enabled()
{
  return isatty(STDERR_FILENO) != 0;
}

ProgressBar::ProgressBar(std::string label)
  : Label(std::move(label))
  , Start(std::chrono::steady_clock::now())
{
  if (Enabled())
  {
    this->Painter = std::thread(&ProgressBar::Run, this);
  }
}

ProgressBar::~ProgressBar()
{
  if (this->Observed)
  {
    this->Observed->RemoveObserver(this->ObserverTag);
  }
  if (!this->Painter.joinable())
  {
    return;
  }
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Finished = true;
  }
  this->Wake.notify_one();
  this->Painter.join();
  if (this->Shown)
  {
    this->Fraction = 1.0;
    this->Draw(true);
  }
}

void ProgressBar::SetFraction(double fraction)
{
  this->Fraction = fraction < 0.0 ? 0.0 : (fraction > 1.0 ? 1.0 : fraction);
}

void ProgressBar::Observe(vtkAlgorithm* algorithm)
{
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(OnProgress);
  callback->SetClientData(this);
  this->Observed = algorithm;
  this->ObserverTag = algorithm->AddObserver(vtkCommand::ProgressEvent, callback);
}

void ProgressBar::Run()
{
  std::unique_lock<std::mutex> lock(this->Mutex);
  if (this->Wake.wait_for(lock, Delay(), [this] { return this->Finished; }))
  {
    return;
  }
  this->Shown = true;
  do
  {
    this->Draw(false);
  } while (!this->Wake.wait_for(lock, Period, [this] { return this->Finished; }));
}

void ProgressBar::Draw(bool final)
{
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
  const double fraction = this->Fraction;
  char bar[Width + 1];
  if (fraction >= 0.0)
  {
    const int filled = static_cast<int>(fraction * Width + 0.5);
    for (int i = 0; i < Width; ++i)
    {
      bar[i] = i < filled ? '#' : '.';
    }
    bar[Width] = '\0';
    std::fprintf(stderr, "\r%s [%s] %3d%% %6.1f s\033[K", this->Label.c_str(), bar,
      static_cast<int>(fraction * 100.0 + 0.5), seconds);
  }
  else
  {
    // Unknown fraction: a marker that bounces, so the step is seen alive.
    const int position = static_cast<int>(seconds * 10.0) % (2 * (Width - 3));
    const int at = position < Width - 3 ? position : 2 * (Width - 3) - position;
    for (int i = 0; i < Width; ++i)
    {
      bar[i] = (i >= at && i < at + 3) ? '=' : ' ';
    }
    bar[Width] = '\0';
    std::fprintf(stderr, "\r%s [%s] %6.1f s\033[K", this->Label.c_str(), bar, seconds);
  }
  if (final)
  {
    std::fputc('\n', stderr);
  }
  std::fflush(stderr);
}
}
