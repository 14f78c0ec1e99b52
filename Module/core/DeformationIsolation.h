/**
 * @file DeformationIsolation.h
 * @brief Work done in a child process, so that a library that crashes,
 * hangs or runs out of memory on a damaged file cannot take the process
 * (a command, ParaView) down with it (private to the module).
 *
 * HDF5 1.10's own code overflows buffers and loops on damaged files, in
 * places no check before it can reach (fuzzing found them): reading an .h5
 * goes through here, and a file that makes the library fail is refused.
 */
#ifndef DeformationIsolation_h
#define DeformationIsolation_h

#include <functional>
#include <string>

namespace deformcast
{
/**
 * Runs @a work in a child process and hands its bytes back in @a result.
 * False with @a problem set where the child did not finish it: stopped by
 * a signal (a crash), still running after @a seconds, or out of memory
 * (the child may take @a bytes more than this process holds; not enforced
 * under AddressSanitizer, which reserves address space of its own).
 * Where no child can be made (no fork: not POSIX, or a fuzzing build, whose
 * coverage a child would hide), @a work runs in this process.
 */
bool RunIsolated(const std::function<std::string()>& work, unsigned seconds, double bytes,
  std::string& result, std::string& problem);
}

#endif
