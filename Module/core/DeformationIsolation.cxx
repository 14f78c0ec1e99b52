#include "DeformationIsolation.h"

#if defined(__unix__) && !defined(DEFORMCAST_FUZZ_IN_PROCESS)
#define DEFORMCAST_ISOLATE 1
#include <cerrno>
#include <csignal>
#include <fstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

#if defined(__SANITIZE_ADDRESS__)
#define DEFORMCAST_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DEFORMCAST_ADDRESS_SANITIZER 1
#endif
#endif

namespace deformcast
{
#ifdef DEFORMCAST_ISOLATE
namespace
{
bool WriteAll(int descriptor, const std::string& bytes)
{
  for (size_t written = 0; written < bytes.size();)
  {
    const ssize_t count = write(descriptor, bytes.data() + written, bytes.size() - written);
    if (count <= 0)
    {
      return false;
    }
    written += static_cast<size_t>(count);
  }
  return true;
}

std::string ReadAll(int descriptor)
{
  std::string bytes;
  char buffer[65536];
  for (ssize_t count; (count = read(descriptor, buffer, sizeof(buffer))) > 0;)
  {
    bytes.append(buffer, static_cast<size_t>(count));
  }
  return bytes;
}

/// At most @a bytes more address space than this process has now.
void LimitMemory(double bytes)
{
#ifndef DEFORMCAST_ADDRESS_SANITIZER
  long pages = 0;
  std::ifstream("/proc/self/statm") >> pages;
  const double limit = static_cast<double>(pages) * sysconf(_SC_PAGESIZE) + bytes;
  if (pages > 0 && limit < static_cast<double>(RLIM_INFINITY))
  {
    const rlimit memory = { static_cast<rlim_t>(limit), static_cast<rlim_t>(limit) };
    setrlimit(RLIMIT_AS, &memory);
  }
#else
  (void)bytes;
#endif
}

std::string DescribeEnd(int status, unsigned seconds)
{
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
  {
    return "still running after " + std::to_string(seconds) + " s";
  }
  if (WIFSIGNALED(status))
  {
    return "stopped by signal " + std::to_string(WTERMSIG(status));
  }
  return "stopped with status " + std::to_string(WEXITSTATUS(status));
}
}

bool RunIsolated(const std::function<std::string()>& work, unsigned seconds, double bytes,
  std::string& result, std::string& problem)
{
  int ends[2];
  if (pipe(ends) != 0)
  {
    result = work();
    return true;
  }
  const pid_t child = fork();
  if (child < 0)
  {
    close(ends[0]);
    close(ends[1]);
    result = work();
    return true;
  }
  if (child == 0)
  {
    close(ends[0]);
    alarm(seconds);
    LimitMemory(bytes);
    // _exit: none of this process's exit handlers, nor its buffered output, twice.
    _exit(WriteAll(ends[1], work()) ? 0 : 1);
  }
  close(ends[1]);
  result = ReadAll(ends[0]);
  close(ends[0]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0)
  {
    if (errno != EINTR)
    {
      return true; // no status to be had (SIGCHLD ignored): the caller checks the bytes
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
  {
    return true;
  }
  problem = DescribeEnd(status, seconds);
  return false;
}
#else
bool RunIsolated(
  const std::function<std::string()>& work, unsigned, double, std::string& result, std::string&)
{
  result = work();
  return true;
}
#endif
}
