/**
 * @file DeformationVectorisation.h
 * @brief What the per-voxel loops of vtkDeformationMeasures ask of the
 * compiler so that they vectorise (private to the module).
 *
 * The sources that hold such loops are also compiled with
 * -fno-math-errno -fno-trapping-math -ffp-contract=off (Module/CMakeLists.txt).
 */
#ifndef DeformationVectorisation_h
#define DeformationVectorisation_h

// flatten: GCC 12 keeps the per-voxel RowTargets::Write (DeformationMath.h
// and a GLM 3x3 product) out of the loops, inline as it is, and a call per
// voxel keeps them scalar (h = 1 central differences took 2.6 times as long,
// and NaN results came out with other sign bits). Inlined, they vectorise.
// The same loops are also compiled for AVX2 and AVX-512 and picked at load
// time where the CPU has them (GNU ifunc): two and four times the vector
// width (and AVX-512's 32 registers, which spare the h = 1 loop most of its
// spills: the filter takes 15% less time than with AVX2), the same IEEE
// operations, so the same results. No
// multiply-add is fused where the instructions exist: these sources are
// compiled with -ffp-contract=off.
#if defined(__GNUC__)
#if defined(__x86_64__) && defined(__linux__) && !defined(__clang__)
#define DEFORMCAST_VECTORISED __attribute__((flatten, target_clones("avx512f", "avx2", "default")))
#else
#define DEFORMCAST_VECTORISED __attribute__((flatten))
#endif
#else
#define DEFORMCAST_VECTORISED
#endif

// For the per-voxel loops: their outputs (up to a dozen arrays) never
// overlap each other nor their inputs, more pairs than the compiler checks at
// run time before it vectorises.
#if defined(__clang__)
#define DEFORMCAST_INDEPENDENT_ITERATIONS _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define DEFORMCAST_INDEPENDENT_ITERATIONS _Pragma("GCC ivdep")
#else
#define DEFORMCAST_INDEPENDENT_ITERATIONS
#endif

#endif
