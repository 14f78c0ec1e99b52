// Assertions for the VTK-style tests: report every failed check with its
// values, and make the test return EXIT_FAILURE at the end.
#ifndef DeformCastTesting_h
#define DeformCastTesting_h

#include <cmath>
#include <iostream>

namespace deformcast_testing
{
inline int& FailureCount()
{
  static int count = 0;
  return count;
}

inline int Result()
{
  return FailureCount() == 0 ? 0 : 1;
}
}

#define DC_CHECK(condition)                                                                        \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #condition "\n";              \
      ++deformcast_testing::FailureCount();                                                        \
    }                                                                                              \
  } while (0)

#define DC_CHECK_NEAR(actual, expected, tolerance)                                                 \
  do                                                                                               \
  {                                                                                                \
    const double dcActual = static_cast<double>(actual);                                           \
    const double dcExpected = static_cast<double>(expected);                                       \
    if (!(std::abs(dcActual - dcExpected) <= static_cast<double>(tolerance)))                      \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": " #actual " = " << dcActual << ", expected "  \
                << dcExpected << " within " << (tolerance) << "\n";                                \
      ++deformcast_testing::FailureCount();                                                        \
    }                                                                                              \
  } while (0)

#endif
