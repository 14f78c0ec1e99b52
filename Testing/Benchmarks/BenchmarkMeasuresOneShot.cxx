// What a one-shot `deformcast measures --array Determinant` costs on the
// paper's brain grid (181 x 217 x 181), and where the time goes:
//
// 1. In a fresh process that has read the field, as deformcast's: the first
//    execution of vtkDeformationMeasures (input and outputs touched for the
//    first time), a re-execution into its own arrays (nothing new) and a new
//    filter's execution (new outputs only), with the four default outputs
//    and with Determinant alone: what first touch costs the compute, and how
//    much of that is the outputs'.
// 2. Whole processes: `deformcast measures --field F --array Determinant
//    -o out.mha --timing` (this build's, and a baseline command if given),
//    `plastimatch jacobian --input F --output-img out.mha` where plastimatch
//    is on the PATH, and one ITK update if given: wall, user and system
//    time, minor page faults and compute_seconds, as medians.
//
// Usage: BenchmarkMeasuresOneShot [--runs N] [--field F] [--baseline CMD]
//                                 [--itk ItkJacobianUpdate]
//   --runs N      runs per row, medians (default 7)
//   --field F     the field (default: a synthetic one written to a temp dir)
//   --baseline C  another deformcast to run the same way (e.g. a script that
//                 runs an older build), printed as "baseline"
//   --itk P       the program of Testing/Benchmarks/ItkJacobian (built
//                 outside this build): one ITK
//                 DisplacementFieldJacobianDeterminantFilter update at 2
//                 threads, whose compute_seconds is set against deformcast's
// Prints tables; asserts nothing (timings on a shared machine are not
// assertions).
#include "vtkDeformationIO.h"
#include "vtkDeformationMeasures.h"
#include "vtkSyntheticDeformationSource.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const int Size[3] = { 181, 217, 181 };

struct Sample
{
  double Wall = 0.0;
  double User = 0.0;
  double System = 0.0;
  double MinorFaults = 0.0;
  double Compute = -1.0; // compute_seconds, where the command prints it
};

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

Sample MedianSample(const std::vector<Sample>& samples)
{
  const auto median = [&](double Sample::*member)
  {
    std::vector<double> values;
    for (const Sample& sample : samples)
    {
      values.push_back(sample.*member);
    }
    return Median(values);
  };
  Sample result;
  result.Wall = median(&Sample::Wall);
  result.User = median(&Sample::User);
  result.System = median(&Sample::System);
  result.MinorFaults = median(&Sample::MinorFaults);
  result.Compute = median(&Sample::Compute);
  return result;
}

double Seconds(const timeval& time)
{
  return time.tv_sec + 1e-6 * time.tv_usec;
}

/// Runs @a command through /bin/sh, stdout to /dev/null and stderr to
/// @a stderrPath; its own resource usage from wait4.
Sample RunProcess(const std::string& command, const std::string& stderrPath)
{
  Sample sample;
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if (child == 0)
  {
    const int out = open("/dev/null", O_WRONLY);
    const int err = open(stderrPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, STDOUT_FILENO);
    dup2(err, STDERR_FILENO);
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  sample.Wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sample.User = Seconds(usage.ru_utime);
  sample.System = Seconds(usage.ru_stime);
  sample.MinorFaults = static_cast<double>(usage.ru_minflt);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    std::fprintf(stderr, "failed (status %d): %s\n", status, command.c_str());
    std::exit(EXIT_FAILURE);
  }
  std::ifstream errors(stderrPath);
  for (std::string line; std::getline(errors, line);)
  {
    if (line.rfind("compute_seconds=", 0) == 0)
    {
      sample.Compute = std::atof(line.c_str() + std::strlen("compute_seconds="));
    }
  }
  return sample;
}

/// A field with growth, shrinkage and a rotation on the brain grid, float.
std::string WriteField(const std::string& directory)
{
  vtkNew<vtkSyntheticDeformationSource> source;
  source->SetDimensions(Size[0], Size[1], Size[2]);
  const double growth[3] = { 70.0, 100.0, 90.0 };
  const double shrink[3] = { 110.0, 120.0, 80.0 };
  const double swirl[3] = { 90.0, 80.0, 100.0 };
  const double axis[3] = { 0.0, 0.0, 1.0 };
  source->AddPrimitive(vtkSyntheticDeformationSource::SOURCE, growth, 0.3, 15.0, nullptr);
  source->AddPrimitive(vtkSyntheticDeformationSource::SINK, shrink, 0.2, 20.0, nullptr);
  source->AddPrimitive(vtkSyntheticDeformationSource::ROTATION, swirl, 0.4, 25.0, axis);
  source->Update();
  const std::string path = directory + "/field.mha";
  std::string error;
  if (!vtkDeformationIO::Write(
        source->GetOutput(), path, error, vtkSyntheticDeformationSource::DisplacementArrayName()))
  {
    std::fprintf(stderr, "cannot write %s: %s\n", path.c_str(), error.c_str());
    std::exit(EXIT_FAILURE);
  }
  return path;
}

long MinorFaultsSoFar()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

/// Seconds and minor page faults of one filter execution.
Sample TimeExecution(vtkDeformationMeasures* measures)
{
  const long faults = MinorFaultsSoFar();
  const auto start = std::chrono::steady_clock::now();
  measures->Modified();
  measures->Update();
  Sample sample;
  sample.Wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sample.MinorFaults = static_cast<double>(MinorFaultsSoFar() - faults);
  return sample;
}

/// In a child process, as deformcast runs: read the field, then time a
/// first execution (the input and the outputs touched for the first time),
/// a re-execution into the same arrays (nothing new) and a fresh filter's
/// execution (new outputs, the input warm).
std::vector<Sample> TimeInChild(
  const std::string& field, const std::function<void(vtkDeformationMeasures*)>& configure)
{
  int channel[2];
  if (pipe(channel) != 0)
  {
    std::exit(EXIT_FAILURE);
  }
  const pid_t child = fork();
  if (child == 0)
  {
    close(channel[0]);
    std::string error;
    vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(field, error);
    Sample samples[3];
    vtkNew<vtkDeformationMeasures> measures;
    measures->SetInputData(image);
    configure(measures);
    samples[0] = TimeExecution(measures);
    samples[1] = TimeExecution(measures);
    vtkNew<vtkDeformationMeasures> fresh;
    fresh->SetInputData(image);
    configure(fresh);
    samples[2] = TimeExecution(fresh);
    const ssize_t written = write(channel[1], samples, sizeof(samples));
    _exit(written == sizeof(samples) ? 0 : 1);
  }
  close(channel[1]);
  Sample samples[3];
  const ssize_t received = read(channel[0], samples, sizeof(samples));
  close(channel[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (received != sizeof(samples) || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    std::fprintf(stderr, "the measuring child failed\n");
    std::exit(EXIT_FAILURE);
  }
  return { samples[0], samples[1], samples[2] };
}

void PrintInProcess(const std::string& field, int runs)
{
  std::printf("in a fresh process after reading the field: vtkDeformationMeasures, central "
              "differences h = 1, float output, %d threads (%s), medians of %d\n"
              "  first: the process's first execution (input and outputs new to it)\n"
              "  again: re-executed into its own arrays (nothing new)\n"
              "  fresh: a new filter (new outputs, the input warm)\n"
              "  first-touch %%: (first - again) / first; outputs %%: (fresh - again) / first\n\n",
    vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), runs);
  std::printf("%-22s %9s %9s %9s %14s %10s %10s %10s\n", "outputs", "first s", "again s", "fresh s",
    "first-touch %", "outputs %", "first flt", "fresh flt");
  const std::pair<const char*, std::function<void(vtkDeformationMeasures*)>> settings[] = {
    { "all four (defaults)", [](vtkDeformationMeasures*) {} },
    { "Determinant alone",
      [](vtkDeformationMeasures* measures)
      {
        measures->ComputeMagnitudeOff();
        measures->ComputeGrowthOff();
        measures->ComputeFoldMaskOff();
      } },
  };
  for (const auto& setting : settings)
  {
    std::vector<Sample> first, again, fresh;
    for (int run = 0; run < runs; ++run)
    {
      const std::vector<Sample> samples = TimeInChild(field, setting.second);
      first.push_back(samples[0]);
      again.push_back(samples[1]);
      fresh.push_back(samples[2]);
    }
    const Sample f = MedianSample(first);
    const Sample a = MedianSample(again);
    const Sample n = MedianSample(fresh);
    std::printf("%-22s %9.4f %9.4f %9.4f %14.1f %10.1f %10.0f %10.0f\n", setting.first, f.Wall,
      a.Wall, n.Wall, 100.0 * (f.Wall - a.Wall) / f.Wall, 100.0 * (n.Wall - a.Wall) / f.Wall,
      f.MinorFaults, n.MinorFaults);
  }
}

void PrintProcessRow(const char* label, const Sample& sample, double reference)
{
  char compute[32] = "-";
  if (sample.Compute >= 0.0)
  {
    std::snprintf(compute, sizeof(compute), "%.4f", sample.Compute);
  }
  std::printf("%-34s %9.4f %9.4f %9.4f %8.1f %12.0f %10s %9.2f\n", label, sample.Wall, sample.User,
    sample.System, 100.0 * sample.System / sample.Wall, sample.MinorFaults, compute,
    sample.Wall / reference);
}
}

int main(int argc, char* argv[])
{
  int runs = 7;
  std::string field;
  std::string baseline;
  std::string itk;
  for (int index = 1; index + 1 < argc; index += 2)
  {
    const std::string option = argv[index];
    const std::string value = argv[index + 1];
    if (option == "--runs")
    {
      runs = std::max(1, std::atoi(value.c_str()));
    }
    else if (option == "--field")
    {
      field = value;
    }
    else if (option == "--baseline")
    {
      baseline = value;
    }
    else if (option == "--itk")
    {
      itk = value;
    }
  }
  char directoryTemplate[] = "/tmp/deformcast-oneshot-XXXXXX";
  const std::string directory = mkdtemp(directoryTemplate);
  if (field.empty())
  {
    field = WriteField(directory);
  }
  {
    std::string error;
    vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(field, error);
    if (!image || !image->GetPointData()->GetVectors())
    {
      std::fprintf(stderr, "cannot read a field from %s: %s\n", field.c_str(), error.c_str());
      return EXIT_FAILURE;
    }
    int dimensions[3];
    image->GetDimensions(dimensions);
    std::printf("field %s: %d x %d x %d, %s\n\n", field.c_str(), dimensions[0], dimensions[1],
      dimensions[2], image->GetPointData()->GetVectors()->GetDataTypeAsString());
  }
  PrintInProcess(field, runs);

  // deformcast lies beside this program in build/bin.
  const std::string self = argv[0];
  const std::string deformcast = self.substr(0, self.find_last_of('/') + 1) + "deformcast";
  const std::string output = directory + "/out.mha";
  const std::string measures =
    " measures --field '" + field + "' --array Determinant --timing -o '" + output + "'";
  std::vector<std::pair<std::string, std::string>> commands = { { "deformcast (this build)",
    "'" + deformcast + "'" + measures } };
  if (!baseline.empty())
  {
    commands.push_back({ "deformcast (baseline)", baseline + measures });
  }
  const bool plastimatch = std::system("command -v plastimatch > /dev/null 2>&1") == 0;
  if (plastimatch)
  {
    commands.push_back({ "plastimatch jacobian",
      "plastimatch jacobian --input '" + field + "' --output-img '" + output + "'" });
  }
  else
  {
    std::printf("\nplastimatch is not on the PATH: no comparison with it\n");
  }
  if (!itk.empty())
  {
    commands.push_back({ "ITK jacobian update, 2 threads", "'" + itk + "' '" + field + "' 2" });
  }

  std::printf("\nwhole processes: deformcast measures --array Determinant -o out.mha --timing, "
              "medians of %d (runs interleaved)\n\n",
    runs);
  std::printf("%-34s %9s %9s %9s %8s %12s %10s %9s\n", "command", "wall s", "user s", "sys s",
    "sys %", "minor flt", "compute s", "x first");
  std::vector<std::vector<Sample>> samples(commands.size());
  for (int run = 0; run < runs; ++run)
  {
    for (size_t index = 0; index < commands.size(); ++index)
    {
      samples[index].push_back(RunProcess(commands[index].second, directory + "/stderr.txt"));
    }
  }
  std::vector<Sample> medians;
  for (const auto& perCommand : samples)
  {
    medians.push_back(MedianSample(perCommand));
  }
  for (size_t index = 0; index < commands.size(); ++index)
  {
    PrintProcessRow(commands[index].first.c_str(), medians[index], medians[0].Wall);
  }
  std::printf("\nratios (this build's deformcast in the denominator)\n");
  if (plastimatch)
  {
    const size_t row = baseline.empty() ? 1 : 2;
    std::printf("  plastimatch jacobian wall / deformcast wall     : %6.2f  (target >= 3)\n",
      medians[row].Wall / medians[0].Wall);
  }
  if (!itk.empty())
  {
    std::printf("  ITK update compute / deformcast compute_seconds : %6.2f  (target >= 5)\n",
      medians.back().Compute / medians[0].Compute);
  }
  std::printf("\n(results in %s)\n", directory.c_str());
  return EXIT_SUCCESS;
}
