// ItkTransformReference OUTDIR
//
// Writes 3-D ITK transforms in every format ITK writes for them, plus reference
// values computed by ITK itself, so DeformCast's readers can be checked:
//   OUTDIR/NAME.tfm   ITK text (TxtTransformIO)        every case
//   OUTDIR/NAME.h5    HDF5 (HDF5TransformIO)            every case
//   OUTDIR/NAME.mat   MATLAB (MatlabTransformIO)        linear single transforms
//   OUTDIR/NAME.reference.txt   '#' header lines, then one line per point:
//     x y z Tx Ty Tz J00 J01 J02 J10 J11 J12 J20 J21 J22   (%.17g)
//   T = TransformPoint(x) in double, evaluated on the transform read back from
//   NAME.h5; J_ij = dT_i/dx_j by central differences of TransformPoint with step
//   h (kStep); nan for the displacement field (trilinear, not differentiable).
//   OUTDIR/affine.txt is the affine case again as ITK text with a .txt suffix.
// Every written file is read back and must reproduce the same parameters
// (float files with ITK's float reader).  Written for ITK 5.2 (Debian 12) and
// 5.4 (Debian 13) alike: it uses no API added or removed between them.

#include "itkAffineTransform.h"
#include "itkBSplineDeformableTransform.h"
#include "itkBSplineTransform.h"
#include "itkCompositeTransform.h"
#include "itkDisplacementFieldTransform.h"
#include "itkEuler3DTransform.h"
#include "itkImageRegionIteratorWithIndex.h"
#include "itkMatrixOffsetTransformBase.h"
#include "itkScaleSkewVersor3DTransform.h"
#include "itkScaleVersor3DTransform.h"
#include "itkSimilarity3DTransform.h"
#include "itkTransformFactory.h"
#include "itkTransformFileReader.h"
#include "itkTransformFileWriter.h"
#include "itkTranslationTransform.h"
#include "itkVersion.h"
#include "itkVersorRigid3DTransform.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
constexpr unsigned int Dim = 3;
using TransformType = itk::Transform<double, Dim, Dim>;
using PointType = TransformType::InputPointType;
using VectorType = itk::Vector<double, Dim>;
using MatrixType = itk::Matrix<double, Dim, Dim>;
using JacobianType = std::array<double, Dim * Dim>;

// Central-difference step in mm (domains are ~100-200 mm, see the h vs h/2
// check printed for the B-spline cases).
constexpr double kStep = 1e-4;

// Deterministic, library-independent pseudo-random numbers (splitmix64).
class Rng
{
public:
  explicit Rng(std::uint64_t seed)
    : m_State(seed)
  {
  }
  double Uniform() // [0, 1)
  {
    std::uint64_t z = (m_State += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * this->Uniform(); }
  unsigned int Index(unsigned int n)
  {
    return std::min(n - 1, static_cast<unsigned int>(this->Uniform() * n));
  }

private:
  std::uint64_t m_State;
};

double Deg(double degrees)
{
  return degrees * 3.14159265358979323846 / 180.0;
}

// R = Rz(az) * Ry(ay) * Rx(ax), angles in degrees.
MatrixType Rotation(double axDeg, double ayDeg, double azDeg)
{
  const double cx = std::cos(Deg(axDeg)), sx = std::sin(Deg(axDeg));
  const double cy = std::cos(Deg(ayDeg)), sy = std::sin(Deg(ayDeg));
  const double cz = std::cos(Deg(azDeg)), sz = std::sin(Deg(azDeg));
  MatrixType rx, ry, rz;
  rx.SetIdentity();
  ry.SetIdentity();
  rz.SetIdentity();
  rx(1, 1) = cx;
  rx(1, 2) = -sx;
  rx(2, 1) = sx;
  rx(2, 2) = cx;
  ry(0, 0) = cy;
  ry(0, 2) = sy;
  ry(2, 0) = -sy;
  ry(2, 2) = cy;
  rz(0, 0) = cz;
  rz(0, 1) = -sz;
  rz(1, 0) = sz;
  rz(1, 1) = cz;
  return rz * ry * rx;
}

MatrixType MakeMatrix(const std::array<double, 9>& v)
{
  MatrixType m;
  for (unsigned int i = 0; i < 9; ++i)
  {
    m(i / 3, i % 3) = v[i];
  }
  return m;
}

PointType MakePoint(double x, double y, double z)
{
  PointType p;
  p[0] = x;
  p[1] = y;
  p[2] = z;
  return p;
}

VectorType MakeVector(double x, double y, double z)
{
  VectorType v;
  v[0] = x;
  v[1] = y;
  v[2] = z;
  return v;
}

double Determinant(const JacobianType& j)
{
  return j[0] * (j[4] * j[8] - j[5] * j[7]) - j[1] * (j[3] * j[8] - j[5] * j[6]) +
    j[2] * (j[3] * j[7] - j[4] * j[6]);
}

double MatrixDeterminant(const MatrixType& m)
{
  JacobianType j{};
  for (unsigned int k = 0; k < Dim * Dim; ++k)
  {
    j[k] = m(k / Dim, k % Dim);
  }
  return Determinant(j);
}

JacobianType CentralDifferenceJacobian(const TransformType* t, const PointType& x, double h)
{
  JacobianType jac{};
  for (unsigned int j = 0; j < Dim; ++j)
  {
    PointType xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const PointType tp = t->TransformPoint(xp);
    const PointType tm = t->TransformPoint(xm);
    for (unsigned int i = 0; i < Dim; ++i)
    {
      // Divide by the step actually taken (exact in floating point), not 2h.
      jac[i * Dim + j] = (tp[i] - tm[i]) / (xp[j] - xm[j]);
    }
  }
  return jac;
}

void Require(bool condition, const std::string& message)
{
  if (!condition)
  {
    throw std::runtime_error(message);
  }
}

// ---------------------------------------------------------------- file I/O

template <typename TScalar>
void WriteTransformFile(const itk::Object* transform, const std::string& fileName)
{
  auto writer = itk::TransformFileWriterTemplate<TScalar>::New();
  writer->SetFileName(fileName);
  writer->SetInput(transform);
  writer->Update();
}

// Reads a single-transform file with ITK's reader of the given precision.
template <typename TScalar>
typename itk::Transform<TScalar, Dim, Dim>::Pointer ReadTransformFile(const std::string& fileName)
{
  auto reader = itk::TransformFileReaderTemplate<TScalar>::New();
  reader->SetFileName(fileName);
  reader->Update();
  const auto* list = reader->GetTransformList();
  Require(list != nullptr && list->size() == 1,
    fileName + ": expected exactly one transform, got " + std::to_string(list ? list->size() : 0));
  auto* t = dynamic_cast<itk::Transform<TScalar, Dim, Dim>*>(list->front().GetPointer());
  Require(t != nullptr, fileName + ": not a 3-D transform of the requested precision");
  return t;
}

template <typename TArray>
bool SameArray(const TArray& a, const std::vector<double>& b)
{
  if (a.Size() != b.size())
  {
    return false;
  }
  for (unsigned int i = 0; i < a.Size(); ++i)
  {
    if (!(static_cast<double>(a[i]) == b[i]))
    {
      return false;
    }
  }
  return true;
}

template <typename TArray>
std::vector<double> ToVector(const TArray& a)
{
  std::vector<double> v(a.Size());
  for (unsigned int i = 0; i < a.Size(); ++i)
  {
    v[i] = static_cast<double>(a[i]);
  }
  return v;
}

// ---------------------------------------------------------------- samples

struct Sample
{
  PointType x;
  bool outside = false; // outside the B-spline domain / field grid
};

// Box of side `side` mm around `centre`.
std::vector<Sample> BoxSamples(
  const PointType& centre, double side, unsigned int count, std::uint64_t seed)
{
  Rng rng(seed);
  std::vector<Sample> samples(count);
  for (auto& s : samples)
  {
    for (unsigned int d = 0; d < Dim; ++d)
    {
      s.x[d] = centre[d] + rng.Uniform(-0.5 * side, 0.5 * side);
    }
  }
  return samples;
}

// Oriented box: x = origin + direction * (u .* extent), u in [0,1]^3 inside.
struct OrientedBox
{
  PointType origin;
  MatrixType direction;
  std::array<double, Dim> extent{};
  std::array<double, Dim> spacing{};
  PointType At(const std::array<double, Dim>& u) const
  {
    VectorType local;
    for (unsigned int d = 0; d < Dim; ++d)
    {
      local[d] = u[d] * extent[d];
    }
    return origin + direction * local;
  }
};

// `inside` points with u in [m, 1-m], m = (2h + 1e-3 spacing)/extent, then
// `outside` points with one coordinate of u well outside [0, 1].
std::vector<Sample> DomainSamples(
  const OrientedBox& box, unsigned int inside, unsigned int outside, std::uint64_t seed)
{
  Rng rng(seed);
  std::vector<Sample> samples;
  for (unsigned int n = 0; n < inside; ++n)
  {
    std::array<double, Dim> u{};
    for (unsigned int d = 0; d < Dim; ++d)
    {
      const double margin = (2.0 * kStep + 1e-3 * box.spacing[d]) / box.extent[d];
      u[d] = rng.Uniform(margin, 1.0 - margin);
    }
    samples.push_back({ box.At(u), false });
  }
  for (unsigned int n = 0; n < outside; ++n)
  {
    std::array<double, Dim> u{};
    for (unsigned int d = 0; d < Dim; ++d)
    {
      u[d] = rng.Uniform(-0.2, 1.2);
    }
    const unsigned int axis = rng.Index(Dim);
    u[axis] = (rng.Uniform() < 0.5) ? rng.Uniform(-0.5, -0.15) : rng.Uniform(1.15, 1.5);
    samples.push_back({ box.At(u), true });
  }
  return samples;
}

// Checks that x and x +- h e_j lie inside (or x well outside) the valid region
// of a B-spline coefficient grid: continuous index in [1, size - 2).
template <typename TBSpline>
void CheckBSplineRegion(
  const TBSpline* bspline, const std::vector<Sample>& samples, const std::string& name)
{
  const auto* image = bspline->GetCoefficientImages()[0].GetPointer();
  const auto size = image->GetLargestPossibleRegion().GetSize();
  const auto start = image->GetLargestPossibleRegion().GetIndex();
  for (const auto& s : samples)
  {
    for (int k = -1; k <= static_cast<int>(2 * Dim); ++k)
    {
      PointType p = s.x;
      if (k >= 0)
      {
        p[k / 2] += (k % 2 ? -1.0 : 1.0) * kStep;
      }
      itk::ContinuousIndex<double, Dim> ci;
      const bool inBuffer = image->TransformPhysicalPointToContinuousIndex(p, ci);
      Require(inBuffer || s.outside, name + ": sample outside the coefficient grid");
      bool inside = true;
      for (unsigned int d = 0; d < Dim; ++d)
      {
        const double lo = static_cast<double>(start[d]) + 1.0;
        const double hi = static_cast<double>(start[d]) + static_cast<double>(size[d]) - 2.0;
        if (s.outside)
        {
          inside = inside && ci[d] >= lo - 0.1 && ci[d] < hi + 0.1;
        }
        else
        {
          inside = inside && ci[d] >= lo + 1e-4 && ci[d] < hi - 1e-4;
        }
      }
      Require(s.outside ? !inside : inside, name + ": sample not where intended");
    }
  }
}

// ---------------------------------------------------------------- cases

constexpr unsigned int kLinearSamples = 300, kInsideSamples = 280, kOutsideSamples = 20;

struct Case
{
  std::string name;
  itk::Object::ConstPointer transform; // what gets written
  bool isFloat = false;
  bool writeMat = false;
  bool jacobian = true;
  std::vector<Sample> samples;
  std::vector<std::string> notes; // extra '#' lines
  // Exact expected T for samples marked outside (nullptr: T(x) = x).
  std::function<PointType(const PointType&)> outsideMap;
  // In-memory original, for the original-vs-file comparison (double only).
  TransformType::ConstPointer original;
};

Case MakeCase(const std::string& name, const itk::Object* transform, bool isFloat = false)
{
  Case c;
  c.name = name;
  c.transform = transform;
  c.isFloat = isFloat;
  return c;
}

std::string Format17(double v)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

std::string MatrixNote(const char* label, const MatrixType& m)
{
  std::string s = std::string("# ") + label + " (row-major):";
  for (unsigned int i = 0; i < Dim; ++i)
  {
    for (unsigned int j = 0; j < Dim; ++j)
    {
      s += " " + Format17(m(i, j));
    }
  }
  return s;
}

template <typename TArray>
std::string ArrayNote(const char* label, const TArray& a, unsigned int n = Dim)
{
  std::string s = std::string("# ") + label + ":";
  for (unsigned int i = 0; i < n; ++i)
  {
    s += " " + Format17(static_cast<double>(a[i]));
  }
  return s;
}

std::string FixedParametersNote(const TransformType* t)
{
  return ArrayNote("fixed parameters", t->GetFixedParameters(), t->GetFixedParameters().Size());
}

struct Summary
{
  double maxOriginalDiff = 0.0;
  double maxTextDoubleDiff = 0.0; // float case: .tfm read as double vs .h5
  double detMin = std::numeric_limits<double>::infinity();
  double detMax = -std::numeric_limits<double>::infinity();
  double maxJacobianStepDiff = 0.0; // |J(h) - J(h/2)|, inside points
};

// ---------------------------------------------------------------- reference files

std::vector<std::string> CaseFileNames(const Case& c, const std::string& base)
{
  std::vector<std::string> files = { base + ".tfm", base + ".h5" };
  if (c.writeMat)
  {
    files.push_back(base + ".mat");
  }
  return files;
}

void WriteCaseFiles(const Case& c, const std::vector<std::string>& files)
{
  for (const auto& f : files)
  {
    if (c.isFloat)
    {
      WriteTransformFile<float>(c.transform, f);
    }
    else
    {
      WriteTransformFile<double>(c.transform, f);
    }
  }
}

// What was written, float parameters widened to double.
struct WrittenParameters
{
  std::vector<double> parameters;
  std::vector<double> fixedParameters;
  std::string typeName;
};

template <typename TScalar>
WrittenParameters ParametersOf(const itk::Object* transform)
{
  const auto* t = dynamic_cast<const itk::Transform<TScalar, Dim, Dim>*>(transform);
  return { ToVector(t->GetParameters()), ToVector(t->GetFixedParameters()),
    t->GetTransformTypeAsString() };
}

// Read-back parameters must agree exactly with the original and between files.
template <typename TTransform>
void RequireWrittenParameters(const TTransform* t, const WrittenParameters& written,
  const std::string& file, const std::string& what)
{
  Require(SameArray(t->GetParameters(), written.parameters),
    file + ": " + what + " differ after read-back");
  Require(SameArray(t->GetFixedParameters(), written.fixedParameters),
    file + ": fixed parameters differ after read-back");
}

struct ReadBackFile
{
  std::string name;
  TransformType::Pointer transform; // read as double
  bool exactInDouble;               // parameters as written, see ReadBackFiles
};

// Float files: ITK's float reader must reproduce the float parameters in
// every format.  ITK's double reader reproduces them exactly only from the
// binary formats; the text file holds the shortest decimal that round-trips
// in float, which a double parse does not widen exactly (see CompareFiles).
std::vector<ReadBackFile> ReadBackFiles(
  const Case& c, const std::vector<std::string>& files, const WrittenParameters& written)
{
  std::vector<ReadBackFile> readBack;
  for (const auto& f : files)
  {
    if (c.isFloat)
    {
      RequireWrittenParameters(
        ReadTransformFile<float>(f).GetPointer(), written, f, "float parameters");
    }
    const bool exact = !c.isFloat || f.substr(f.size() - 4) != ".tfm";
    TransformType::Pointer t = ReadTransformFile<double>(f);
    if (exact)
    {
      RequireWrittenParameters(t.GetPointer(), written, f, "parameters");
    }
    readBack.push_back({ f, t, exact });
  }
  return readBack;
}

void WritePointCount(FILE* out, const std::vector<Sample>& samples)
{
  unsigned int nOutside = 0;
  for (const auto& s : samples)
  {
    nOutside += s.outside ? 1 : 0;
  }
  if (nOutside > 0)
  {
    std::fprintf(out, "# points: %zu (first %zu inside, last %u outside)\n", samples.size(),
      samples.size() - nOutside, nOutside);
  }
  else
  {
    std::fprintf(out, "# points: %zu\n", samples.size());
  }
}

void WriteReferenceHeader(
  FILE* out, const Case& c, const std::string& typeName, const std::vector<ReadBackFile>& files)
{
  std::fprintf(out, "# %s %s\n", c.name.c_str(), typeName.c_str());
  std::fprintf(
    out, "# written by ItkTransformReference with ITK %s\n", itk::Version::GetITKVersion());
  std::fprintf(out, "# files:");
  for (const auto& f : files)
  {
    std::fprintf(out, " %s", std::filesystem::path(f.name).filename().string().c_str());
  }
  std::fprintf(
    out, "\n# columns: x y z Tx Ty Tz J00 J01 J02 J10 J11 J12 J20 J21 J22 (J_ij = dT_i/dx_j)\n");
  if (c.jacobian)
  {
    std::fprintf(out,
      "# J: central differences of TransformPoint, h = %.17g mm, divided by (x+h)-(x-h) as "
      "rounded\n",
      kStep);
  }
  else
  {
    std::fprintf(out, "# J: nan (trilinear field, not differentiable across grid planes)\n");
  }
  WritePointCount(out, c.samples);
  for (const auto& note : c.notes)
  {
    std::fprintf(out, "%s\n", note.c_str());
  }
}

void TrackMaxDifference(double& maxDiff, const PointType& a, const PointType& b)
{
  for (unsigned int d = 0; d < Dim; ++d)
  {
    maxDiff = std::max(maxDiff, std::abs(a[d] - b[d]));
  }
}

// Every file must map x to y = T_reference(x) exactly, except a float case's
// text read as double, whose deviation is only measured.
void CompareFiles(
  const std::vector<ReadBackFile>& files, const PointType& x, const PointType& y, Summary& summary)
{
  for (const auto& f : files)
  {
    const PointType yf = f.transform->TransformPoint(x);
    if (f.exactInDouble)
    {
      Require(yf == y, f.name + ": TransformPoint differs between files");
    }
    else
    {
      TrackMaxDifference(summary.maxTextDoubleDiff, yf, y);
    }
  }
}

// Records det J, and for inside points how much J changes when h is halved.
JacobianType SampleJacobian(
  const Case& c, const TransformType* reference, const Sample& s, Summary& summary)
{
  if (!c.jacobian)
  {
    JacobianType undefined;
    undefined.fill(std::numeric_limits<double>::quiet_NaN());
    return undefined;
  }
  const JacobianType jac = CentralDifferenceJacobian(reference, s.x, kStep);
  const double det = Determinant(jac);
  summary.detMin = std::min(summary.detMin, det);
  summary.detMax = std::max(summary.detMax, det);
  if (!s.outside)
  {
    const JacobianType half = CentralDifferenceJacobian(reference, s.x, 0.5 * kStep);
    for (unsigned int k = 0; k < Dim * Dim; ++k)
    {
      summary.maxJacobianStepDiff =
        std::max(summary.maxJacobianStepDiff, std::abs(jac[k] - half[k]));
    }
  }
  return jac;
}

std::string ReferenceLine(const PointType& x, const PointType& y, const JacobianType& jac)
{
  std::string line = Format17(x[0]) + " " + Format17(x[1]) + " " + Format17(x[2]);
  for (unsigned int d = 0; d < Dim; ++d)
  {
    line += " " + Format17(y[d]);
  }
  for (double v : jac)
  {
    line += " " + Format17(v);
  }
  return line;
}

void WriteSampleLine(FILE* out, const Case& c, const std::vector<ReadBackFile>& files,
  const Sample& s, Summary& summary)
{
  const TransformType* reference = files[1].transform; // NAME.h5 read as double
  const PointType y = reference->TransformPoint(s.x);
  CompareFiles(files, s.x, y, summary);
  if (c.original)
  {
    TrackMaxDifference(summary.maxOriginalDiff, c.original->TransformPoint(s.x), y);
  }
  if (s.outside)
  {
    const PointType expected = c.outsideMap ? c.outsideMap(s.x) : s.x;
    Require(y == expected, c.name + ": outside point not mapped as expected");
  }
  const JacobianType jac = SampleJacobian(c, reference, s, summary);
  std::fprintf(out, "%s\n", ReferenceLine(s.x, y, jac).c_str());
}

Summary WriteReferenceFile(const Case& c, const std::string& typeName,
  const std::vector<ReadBackFile>& files, const std::string& fileName)
{
  Summary summary;
  FILE* out = std::fopen(fileName.c_str(), "w");
  Require(out != nullptr, "cannot write " + fileName);
  WriteReferenceHeader(out, c, typeName, files);
  for (const auto& s : c.samples)
  {
    WriteSampleLine(out, c, files, s, summary);
  }
  Require(std::fclose(out) == 0, "error writing " + fileName);
  return summary;
}

Summary ProcessCase(const Case& c, const std::string& outDir)
{
  const std::string base = outDir + "/" + c.name;
  const std::vector<std::string> files = CaseFileNames(c, base);
  WriteCaseFiles(c, files);
  const WrittenParameters written =
    c.isFloat ? ParametersOf<float>(c.transform) : ParametersOf<double>(c.transform);
  const std::vector<ReadBackFile> readBack = ReadBackFiles(c, files, written);
  return WriteReferenceFile(c, written.typeName, readBack, base + ".reference.txt");
}

// ---------------------------------------------------------------- smooth fields

// Smooth pseudo-random field: a few random plane waves per component.
class SmoothField
{
public:
  SmoothField(std::uint64_t seed, double amplitude, double minFrequency, double maxFrequency)
  {
    Rng rng(seed);
    for (auto& component : m_Waves)
    {
      for (auto& w : component)
      {
        for (unsigned int d = 0; d < Dim; ++d)
        {
          w.k[d] = 2.0 * 3.14159265358979323846 * rng.Uniform(minFrequency, maxFrequency) *
            (rng.Uniform() < 0.5 ? -1.0 : 1.0);
        }
        w.a = amplitude * rng.Uniform(0.5, 1.0);
        w.phase = rng.Uniform(0.0, 2.0 * 3.14159265358979323846);
      }
    }
  }
  // q: coordinates in the field's own units (control-point index or mm).
  VectorType operator()(const std::array<double, Dim>& q) const
  {
    VectorType v;
    for (unsigned int c = 0; c < Dim; ++c)
    {
      double sum = 0.0;
      for (const auto& w : m_Waves[c])
      {
        sum += w.a * std::sin(w.k[0] * q[0] + w.k[1] * q[1] + w.k[2] * q[2] + w.phase);
      }
      v[c] = sum;
    }
    return v;
  }

private:
  struct Wave
  {
    std::array<double, Dim> k{};
    double a = 0.0;
    double phase = 0.0;
  };
  std::array<std::array<Wave, 3>, Dim> m_Waves{};
};

// Fills coefficient parameters (all x, then all y, then all z; x-index fastest)
// from `field` evaluated at the control-point index.
TransformType::ParametersType BSplineCoefficients(
  const itk::Size<Dim>& gridSize, const SmoothField& field)
{
  const std::size_t n = gridSize[0] * gridSize[1] * gridSize[2];
  TransformType::ParametersType p(static_cast<unsigned int>(Dim * n));
  std::size_t idx = 0;
  for (unsigned int k = 0; k < gridSize[2]; ++k)
  {
    for (unsigned int j = 0; j < gridSize[1]; ++j)
    {
      for (unsigned int i = 0; i < gridSize[0]; ++i, ++idx)
      {
        const VectorType v =
          field({ static_cast<double>(i), static_cast<double>(j), static_cast<double>(k) });
        for (unsigned int c = 0; c < Dim; ++c)
        {
          p[static_cast<unsigned int>(c * n + idx)] = v[c];
        }
      }
    }
  }
  return p;
}

// ---------------------------------------------------------------- reused transforms

using AffineType = itk::AffineTransform<double, 3>;
using EulerType = itk::Euler3DTransform<double>;
using TranslationType = itk::TranslationTransform<double, 3>;
using BSplineType = itk::BSplineTransform<double, 3, 3>;
using BSplineDeformableType = itk::BSplineDeformableTransform<double, 3, 3>;

// Transforms that the composite cases and the closing checks use again.
struct ReusedTransforms
{
  AffineType::Pointer affine;
  EulerType::Pointer euler;
  TranslationType::Pointer translation;
  BSplineType::Pointer bspline;
  OrientedBox bsplineDomain;
  BSplineDeformableType::Pointer bsplineDeformable;
  OrientedBox bsplineDeformableDomain; // its valid region
};

// ---------------------------------------------------------------- linear cases

// General non-symmetric matrix, det ~ 1.2, off-origin centre.
AffineType::Pointer MakeAffine()
{
  auto affine = AffineType::New();
  affine->SetCenter(MakePoint(12.5, -20.0, 35.0));
  affine->SetMatrix(Rotation(25.0, -15.0, 20.0) *
    MakeMatrix({ 1.10, 0.12, -0.05, 0.08, 1.05, 0.10, -0.06, 0.04, 1.04 }));
  affine->SetTranslation(MakeVector(5.5, -3.25, 8.0));
  return affine;
}

itk::AffineTransform<float, 3>::Pointer SinglePrecision(const AffineType* affine)
{
  itk::Matrix<float, 3, 3> mf;
  itk::Point<float, 3> cf;
  itk::Vector<float, 3> tf;
  for (unsigned int i = 0; i < Dim; ++i)
  {
    for (unsigned int j = 0; j < Dim; ++j)
    {
      mf(i, j) = static_cast<float>(affine->GetMatrix()(i, j));
    }
    cf[i] = static_cast<float>(affine->GetCenter()[i]);
    tf[i] = static_cast<float>(affine->GetTranslation()[i]);
  }
  auto affineFloat = itk::AffineTransform<float, 3>::New();
  affineFloat->SetCenter(cf);
  affineFloat->SetMatrix(mf);
  affineFloat->SetTranslation(tf);
  return affineFloat;
}

itk::MatrixOffsetTransformBase<double, 3, 3>::Pointer MakeMatrixOffset()
{
  auto matrixOffset = itk::MatrixOffsetTransformBase<double, 3, 3>::New();
  matrixOffset->SetCenter(MakePoint(-30.0, 15.0, 22.0));
  matrixOffset->SetMatrix(Rotation(-12.0, 18.0, -28.0) *
    MakeMatrix({ 0.92, -0.07, 0.11, 0.05, 1.18, -0.09, 0.13, 0.06, 0.97 }));
  matrixOffset->SetTranslation(MakeVector(-6.0, 9.5, -4.25));
  return matrixOffset;
}

// Same angles for both rotation orders.
EulerType::Pointer MakeEuler(bool computeZYX)
{
  auto euler = EulerType::New();
  euler->SetComputeZYX(computeZYX);
  euler->SetCenter(MakePoint(-15.0, 30.0, 22.0));
  euler->SetRotation(Deg(17.0), Deg(-12.0), Deg(26.0));
  euler->SetTranslation(MakeVector(4.0, -6.0, 2.5));
  return euler;
}

itk::VersorRigid3DTransform<double>::Pointer MakeVersorRigid()
{
  auto versorRigid = itk::VersorRigid3DTransform<double>::New();
  versorRigid->SetCenter(MakePoint(10.0, -5.0, 40.0));
  versorRigid->SetRotation(MakeVector(1.0, 2.0, -0.5), Deg(22.0));
  versorRigid->SetTranslation(MakeVector(-7.0, 3.0, 5.0));
  return versorRigid;
}

itk::Similarity3DTransform<double>::Pointer MakeSimilarity()
{
  auto similarity = itk::Similarity3DTransform<double>::New();
  similarity->SetCenter(MakePoint(-20.0, 10.0, 15.0));
  similarity->SetRotation(MakeVector(-0.3, 1.0, 0.6), Deg(18.0));
  similarity->SetScale(1.15);
  similarity->SetTranslation(MakeVector(6.0, 2.0, -4.0));
  return similarity;
}

itk::ScaleVersor3DTransform<double>::Pointer MakeScaleVersor()
{
  auto scaleVersor = itk::ScaleVersor3DTransform<double>::New();
  scaleVersor->SetCenter(MakePoint(25.0, 18.0, -12.0));
  scaleVersor->SetRotation(MakeVector(0.5, -1.0, 1.5), Deg(27.0));
  scaleVersor->SetScale(MakeVector(0.85, 1.2, 1.05));
  scaleVersor->SetTranslation(MakeVector(-3.5, 7.0, 4.5));
  return scaleVersor;
}

itk::ScaleSkewVersor3DTransform<double>::Pointer MakeScaleSkewVersor()
{
  auto scaleSkew = itk::ScaleSkewVersor3DTransform<double>::New();
  scaleSkew->SetCenter(MakePoint(-8.0, 33.0, 19.0));
  scaleSkew->SetRotation(MakeVector(1.0, -0.4, 0.7), Deg(14.0));
  scaleSkew->SetScale(MakeVector(1.1, 0.9, 1.25));
  itk::ScaleSkewVersor3DTransform<double>::SkewVectorType skew;
  const double s[6] = { 0.05, -0.08, 0.10, 0.03, -0.06, 0.07 };
  for (unsigned int i = 0; i < 6; ++i)
  {
    skew[i] = s[i];
  }
  scaleSkew->SetSkew(skew);
  scaleSkew->SetTranslation(MakeVector(8.0, -2.5, -6.0));
  return scaleSkew;
}

TranslationType::Pointer MakeTranslation()
{
  auto translation = TranslationType::New();
  translation->SetOffset(MakeVector(12.5, -7.25, 3.125));
  return translation;
}

// Linear transforms are also written as .mat, and sampled in a 200 mm box.
Case LinearCase(const std::string& name, const TransformType* transform, const PointType& centre,
  std::uint64_t seed)
{
  Case c = MakeCase(name, transform);
  c.writeMat = true;
  c.samples = BoxSamples(centre, 200.0, kLinearSamples, seed);
  c.original = transform;
  return c;
}

Case AffineCase(const AffineType* affine)
{
  Case c = LinearCase("affine", affine, affine->GetCenter(), 101);
  c.notes.push_back("# det(matrix) = " + Format17(MatrixDeterminant(affine->GetMatrix())));
  return c;
}

// As LinearCase, less the in-memory original: that comparison is double only.
Case AffineFloatCase(const AffineType* affine)
{
  Case c = MakeCase("affine_float", SinglePrecision(affine), true);
  c.writeMat = true;
  c.samples = BoxSamples(affine->GetCenter(), 200.0, kLinearSamples, 102);
  c.notes.push_back("# T evaluated in double from the float parameters widened exactly (as "
                    "read from .h5/.mat)");
  c.notes.push_back(
    "# .tfm holds each float as its shortest float decimal: parse as float, then widen");
  c.notes.push_back(
    "# (ITK's double reader parses them as double; T then differs by up to ~3e-6 mm)");
  return c;
}

void AddLinearCases(std::vector<Case>& cases, ReusedTransforms& reused)
{
  reused.affine = MakeAffine();
  cases.push_back(AffineCase(reused.affine));
  cases.push_back(AffineFloatCase(reused.affine));
  const auto matrixOffset = MakeMatrixOffset();
  cases.push_back(LinearCase("matrixoffset", matrixOffset, matrixOffset->GetCenter(), 103));
  reused.euler = MakeEuler(false);
  cases.push_back(LinearCase("euler", reused.euler, reused.euler->GetCenter(), 104));
  const auto eulerZYX = MakeEuler(true);
  cases.push_back(LinearCase("euler_zyx", eulerZYX, eulerZYX->GetCenter(), 105));
  const auto versorRigid = MakeVersorRigid();
  cases.push_back(LinearCase("versorrigid", versorRigid, versorRigid->GetCenter(), 106));
  const auto similarity = MakeSimilarity();
  cases.push_back(LinearCase("similarity", similarity, similarity->GetCenter(), 107));
  const auto scaleVersor = MakeScaleVersor();
  cases.push_back(LinearCase("scaleversor", scaleVersor, scaleVersor->GetCenter(), 108));
  const auto scaleSkew = MakeScaleSkewVersor();
  cases.push_back(LinearCase("scaleskewversor", scaleSkew, scaleSkew->GetCenter(), 109));
  reused.translation = MakeTranslation();
  cases.push_back(LinearCase("translation", reused.translation, MakePoint(5.0, -10.0, 20.0), 110));
}

// ---------------------------------------------------------------- B-spline cases

BSplineType::MeshSizeType BSplineMeshSize()
{
  BSplineType::MeshSizeType meshSize;
  meshSize[0] = 5;
  meshSize[1] = 6;
  meshSize[2] = 4;
  return meshSize;
}

// Oblique and anisotropic.
OrientedBox BSplineDomain(const BSplineType::MeshSizeType& meshSize)
{
  OrientedBox domain;
  domain.origin = MakePoint(-55.0, -40.0, -25.0);
  domain.direction = Rotation(12.0, -18.0, 25.0);
  domain.extent = { 120.0, 96.0, 80.0 };
  for (unsigned int d = 0; d < Dim; ++d)
  {
    domain.spacing[d] = domain.extent[d] / meshSize[d];
  }
  return domain;
}

BSplineType::Pointer MakeBSpline(
  const OrientedBox& domain, const BSplineType::MeshSizeType& meshSize)
{
  BSplineType::PhysicalDimensionsType physical;
  for (unsigned int d = 0; d < Dim; ++d)
  {
    physical[d] = domain.extent[d];
  }
  auto bspline = BSplineType::New();
  bspline->SetTransformDomainOrigin(domain.origin);
  bspline->SetTransformDomainPhysicalDimensions(physical);
  bspline->SetTransformDomainDirection(domain.direction);
  bspline->SetTransformDomainMeshSize(meshSize);
  const auto gridSize = bspline->GetCoefficientImages()[0]->GetLargestPossibleRegion().GetSize();
  bspline->SetParametersByValue(BSplineCoefficients(gridSize, SmoothField(201, 3.6, 0.08, 0.22)));
  return bspline;
}

Case BSplineCase(ReusedTransforms& reused)
{
  const BSplineType::MeshSizeType meshSize = BSplineMeshSize();
  reused.bsplineDomain = BSplineDomain(meshSize);
  reused.bspline = MakeBSpline(reused.bsplineDomain, meshSize);
  const OrientedBox& domain = reused.bsplineDomain;
  Case c = MakeCase("bspline", reused.bspline);
  c.samples = DomainSamples(domain, kInsideSamples, kOutsideSamples, 111);
  CheckBSplineRegion(reused.bspline.GetPointer(), c.samples, c.name);
  c.notes.push_back(ArrayNote("domain origin", domain.origin));
  c.notes.push_back(ArrayNote("domain physical dimensions", domain.extent));
  c.notes.push_back(ArrayNote("domain mesh size", meshSize));
  c.notes.push_back(MatrixNote("domain direction", domain.direction));
  c.notes.push_back(FixedParametersNote(reused.bspline));
  c.original = reused.bspline;
  return c;
}

// The legacy transform, on a grid of its own.
BSplineDeformableType::Pointer MakeBSplineDeformable()
{
  BSplineDeformableType::RegionType::SizeType size;
  size[0] = 9;
  size[1] = 8;
  size[2] = 7;
  BSplineDeformableType::RegionType region;
  region.SetSize(size); // index 0
  BSplineDeformableType::SpacingType spacing;
  spacing[0] = 18.0;
  spacing[1] = 20.0;
  spacing[2] = 22.0;
  auto bsplineDeformable = BSplineDeformableType::New();
  bsplineDeformable->SetGridSpacing(spacing);
  bsplineDeformable->SetGridOrigin(MakePoint(-70.0, -60.0, -45.0));
  bsplineDeformable->SetGridDirection(Rotation(-20.0, 14.0, -30.0));
  bsplineDeformable->SetGridRegion(region);
  bsplineDeformable->SetParametersByValue(
    BSplineCoefficients(size, SmoothField(202, 4.2, 0.08, 0.22)));
  return bsplineDeformable;
}

// Valid region: continuous grid index in [1, size - 2).
OrientedBox ValidDomain(const BSplineDeformableType* bsplineDeformable)
{
  const auto size = bsplineDeformable->GetGridRegion().GetSize();
  const auto spacing = bsplineDeformable->GetGridSpacing();
  OrientedBox domain;
  VectorType oneCell;
  for (unsigned int d = 0; d < Dim; ++d)
  {
    oneCell[d] = spacing[d];
    domain.extent[d] = spacing[d] * (static_cast<double>(size[d]) - 3.0);
    domain.spacing[d] = spacing[d];
  }
  domain.origin =
    bsplineDeformable->GetGridOrigin() + bsplineDeformable->GetGridDirection() * oneCell;
  domain.direction = bsplineDeformable->GetGridDirection();
  return domain;
}

Case BSplineDeformableCase(ReusedTransforms& reused)
{
  reused.bsplineDeformable = MakeBSplineDeformable();
  reused.bsplineDeformableDomain = ValidDomain(reused.bsplineDeformable);
  const BSplineDeformableType* t = reused.bsplineDeformable;
  Case c = MakeCase("bspline_deformable", t);
  c.samples = DomainSamples(reused.bsplineDeformableDomain, kInsideSamples, kOutsideSamples, 112);
  CheckBSplineRegion(t, c.samples, c.name);
  c.notes.push_back(ArrayNote("grid size", t->GetGridRegion().GetSize()));
  c.notes.push_back(ArrayNote("grid origin", t->GetGridOrigin()));
  c.notes.push_back(ArrayNote("grid spacing", t->GetGridSpacing()));
  c.notes.push_back(MatrixNote("grid direction", t->GetGridDirection()));
  c.notes.push_back(
    ArrayNote("valid domain origin (grid index 1)", reused.bsplineDeformableDomain.origin));
  c.notes.push_back(FixedParametersNote(t));
  c.original = t;
  return c;
}

// ---------------------------------------------------------------- displacement field case

using DisplacementType = itk::DisplacementFieldTransform<double, 3>;
using FieldType = DisplacementType::DisplacementFieldType;

// A small oblique grid.
FieldType::Pointer MakeDisplacementField()
{
  FieldType::SizeType size;
  size[0] = 12;
  size[1] = 10;
  size[2] = 8;
  FieldType::SpacingType spacing;
  spacing[0] = 9.0;
  spacing[1] = 11.0;
  spacing[2] = 13.5;
  auto field = FieldType::New();
  field->SetRegions(FieldType::RegionType(size));
  field->SetSpacing(spacing);
  field->SetOrigin(MakePoint(-50.0, -40.0, -45.0));
  field->SetDirection(Rotation(15.0, 22.0, -10.0));
  field->Allocate();
  const SmoothField wave(203, 1.6, 1.0 / 150.0, 1.0 / 60.0); // in mm
  itk::ImageRegionIteratorWithIndex<FieldType> it(field, field->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    PointType p;
    field->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    it.Set(wave({ p[0], p[1], p[2] }));
  }
  return field;
}

// `inside` points within the outermost grid points, then `outside` points
// with one axis at least one voxel beyond them.
std::vector<Sample> FieldSamples(
  const FieldType* field, unsigned int inside, unsigned int outside, std::uint64_t seed)
{
  const auto size = field->GetLargestPossibleRegion().GetSize();
  Rng rng(seed);
  std::vector<Sample> samples;
  for (unsigned int n = 0; n < inside + outside; ++n)
  {
    const bool isOutside = n >= inside;
    VectorType local;
    for (unsigned int d = 0; d < Dim; ++d)
    {
      const double last = static_cast<double>(size[d]) - 1.0;
      local[d] = isOutside ? rng.Uniform(-1.0, last + 1.0) : rng.Uniform(0.0, last);
    }
    if (isOutside)
    {
      const unsigned int axis = rng.Index(Dim);
      const double last = static_cast<double>(size[axis]) - 1.0;
      local[axis] =
        (rng.Uniform() < 0.5) ? rng.Uniform(-3.0, -1.0) : rng.Uniform(last + 1.0, last + 3.0);
    }
    for (unsigned int d = 0; d < Dim; ++d)
    {
      local[d] *= field->GetSpacing()[d];
    }
    samples.push_back({ field->GetOrigin() + field->GetDirection() * local, isOutside });
  }
  return samples;
}

Case DisplacementCase()
{
  const FieldType::Pointer field = MakeDisplacementField();
  auto displacement = DisplacementType::New();
  displacement->SetDisplacementField(field);
  Case c = MakeCase("displacement", displacement);
  c.jacobian = false;
  c.samples = FieldSamples(field, kInsideSamples, kOutsideSamples, 113);
  c.notes.push_back(ArrayNote("field size", field->GetLargestPossibleRegion().GetSize()));
  c.notes.push_back(ArrayNote("field origin", field->GetOrigin()));
  c.notes.push_back(ArrayNote("field spacing", field->GetSpacing()));
  c.notes.push_back(MatrixNote("field direction", field->GetDirection()));
  c.original = displacement;
  return c;
}

// ---------------------------------------------------------------- composite cases

// T(x) = affine(bspline(x)) (last added is applied first).
Case CompositeCase(const ReusedTransforms& reused)
{
  auto composite = itk::CompositeTransform<double, 3>::New();
  composite->AddTransform(reused.affine);
  composite->AddTransform(reused.bspline);
  Case c = MakeCase("composite", composite);
  c.samples = DomainSamples(reused.bsplineDomain, kInsideSamples, kOutsideSamples, 114);
  CheckBSplineRegion(reused.bspline.GetPointer(), c.samples, c.name);
  c.outsideMap = [affine = reused.affine](const PointType& x) { return affine->TransformPoint(x); };
  c.notes.push_back("# T(x) = affine(bspline(x)); same affine and bspline as those cases");
  c.notes.push_back("# outside points: outside the B-spline domain, T = affine(x)");
  c.original = composite;
  return c;
}

// Points x with translation(x) in the B-spline domain: x = y - offset.
std::vector<Sample> SamplesBeforeTranslation(
  const ReusedTransforms& reused, const std::string& name, std::uint64_t seed)
{
  std::vector<Sample> samples =
    DomainSamples(reused.bsplineDomain, kInsideSamples, kOutsideSamples, seed);
  for (auto& s : samples)
  {
    s.x = s.x - reused.translation->GetOffset();
  }
  // Check the B-spline input points (x + offset), including x +- h e_j.
  std::vector<Sample> shifted = samples;
  for (auto& s : shifted)
  {
    s.x = reused.translation->TransformPoint(s.x);
  }
  CheckBSplineRegion(reused.bspline.GetPointer(), shifted, name);
  return samples;
}

// T(x) = euler(bspline(translation(x))).
Case Composite3Case(const ReusedTransforms& reused)
{
  auto composite3 = itk::CompositeTransform<double, 3>::New();
  composite3->AddTransform(reused.euler);
  composite3->AddTransform(reused.bspline);
  composite3->AddTransform(reused.translation);
  Case c = MakeCase("composite3", composite3);
  c.samples = SamplesBeforeTranslation(reused, c.name, 115);
  c.outsideMap = [euler = reused.euler, translation = reused.translation](const PointType& x)
  { return euler->TransformPoint(translation->TransformPoint(x)); };
  c.notes.push_back(
    "# T(x) = euler(bspline(translation(x))); same euler, bspline, translation as those cases");
  c.notes.push_back(
    "# outside points: translation(x) outside the B-spline domain, T = euler(translation(x))");
  c.original = composite3;
  return c;
}

std::vector<Case> MakeCases(ReusedTransforms& reused)
{
  std::vector<Case> cases;
  AddLinearCases(cases, reused);
  cases.push_back(BSplineCase(reused));
  cases.push_back(BSplineDeformableCase(reused));
  cases.push_back(DisplacementCase());
  cases.push_back(CompositeCase(reused));
  cases.push_back(Composite3Case(reused));
  return cases;
}

// ---------------------------------------------------------------- running

// Read-back needs these in the transform factory (not all are defaults).
void RegisterReadBackTransforms()
{
  itk::TransformFactory<itk::MatrixOffsetTransformBase<double, 3, 3>>::RegisterTransform();
  itk::TransformFactory<itk::BSplineDeformableTransform<double, 3, 3>>::RegisterTransform();
  itk::TransformFactory<itk::DisplacementFieldTransform<double, 3>>::RegisterTransform();
}

void PrintSummary(const Case& c, const Summary& s)
{
  std::cout << c.name << ": " << c.samples.size()
            << " points, max |T_file - T_memory| = " << s.maxOriginalDiff;
  if (c.jacobian)
  {
    std::cout << ", det J in [" << s.detMin << ", " << s.detMax << "]"
              << ", max |J(h) - J(h/2)| = " << s.maxJacobianStepDiff;
  }
  if (c.isFloat)
  {
    std::cout << ", max |T(.tfm read as double) - T(.h5)| = " << s.maxTextDoubleDiff;
  }
  std::cout << "\n";
}

// Min / max of det J over a dense lattice inside the domain (fold check).
std::pair<double, double> DenseDeterminantRange(
  const TransformType* t, const OrientedBox& box, unsigned int n)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (unsigned int k = 0; k < n; ++k)
  {
    for (unsigned int j = 0; j < n; ++j)
    {
      for (unsigned int i = 0; i < n; ++i)
      {
        const double margin = 1e-3;
        const auto u = [&](unsigned int m)
        { return margin + (1.0 - 2.0 * margin) * m / (n - 1.0); };
        const double det =
          Determinant(CentralDifferenceJacobian(t, box.At({ u(i), u(j), u(k) }), kStep));
        lo = std::min(lo, det);
        hi = std::max(hi, det);
      }
    }
  }
  return { lo, hi };
}

// Dense fold check of the two B-spline transforms.
void CheckBSplineFolds(const ReusedTransforms& reused)
{
  const auto r1 = DenseDeterminantRange(reused.bspline, reused.bsplineDomain, 40);
  const auto r2 =
    DenseDeterminantRange(reused.bsplineDeformable, reused.bsplineDeformableDomain, 40);
  std::cout << "dense 40^3 det J: bspline [" << r1.first << ", " << r1.second
            << "], bspline_deformable [" << r2.first << ", " << r2.second << "]\n";
  Require(r1.first > 0.2 && r2.first > 0.2, "B-spline field folds or nearly folds");
}

void WriteAffineTxt(const AffineType* affine, const std::string& outDir)
{
  WriteTransformFile<double>(affine, outDir + "/affine.txt");
  Require(
    ReadTransformFile<double>(outDir + "/affine.txt")->GetParameters() == affine->GetParameters(),
    "affine.txt read-back differs");
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: " << argv[0] << " OUTDIR\n";
    return 2;
  }
  const std::string outDir = argv[1];
  try
  {
    std::filesystem::create_directories(outDir);
    RegisterReadBackTransforms();
    ReusedTransforms reused;
    const std::vector<Case> cases = MakeCases(reused);
    std::cout << "ITK " << itk::Version::GetITKVersion() << ", h = " << kStep << " mm\n";
    for (const auto& c : cases)
    {
      PrintSummary(c, ProcessCase(c, outDir));
    }
    CheckBSplineFolds(reused);
    WriteAffineTxt(reused.affine, outDir);
  }
  catch (const std::exception& e)
  {
    std::cerr << "ItkTransformReference: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
