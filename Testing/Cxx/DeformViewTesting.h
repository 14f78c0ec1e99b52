// Assertions for the VTK-style tests: report every failed check with its
// values, and make the test return EXIT_FAILURE at the end.
#ifndef DeformViewTesting_h
#define DeformViewTesting_h

#include <cmath>
#include <iostream>

namespace deformview_testing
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

#define DV_CHECK(condition)                                                                        \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #condition "\n";              \
      ++deformview_testing::FailureCount();                                                        \
    }                                                                                              \
  } while (0)

#define DV_CHECK_NEAR(actual, expected, tolerance)                                                 \
  do                                                                                               \
  {                                                                                                \
    const double dvActual = static_cast<double>(actual);                                           \
    const double dvExpected = static_cast<double>(expected);                                       \
    if (!(std::abs(dvActual - dvExpected) <= static_cast<double>(tolerance)))                      \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": " #actual " = " << dvActual << ", expected "  \
                << dvExpected << " within " << (tolerance) << "\n";                                \
      ++deformview_testing::FailureCount();                                                        \
    }                                                                                              \
  } while (0)

#endif
