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

struct Case
{
  std::string name;
  const itk::Object* transform = nullptr; // what gets written
  bool isFloat = false;
  bool writeMat = false;
  bool jacobian = true;
  std::vector<Sample> samples;
  std::vector<std::string> notes; // extra '#' lines
  // Exact expected T for samples marked outside (nullptr: T(x) = x).
  std::function<PointType(const PointType&)> outsideMap;
  // In-memory original, for the original-vs-file comparison (double only).
  const TransformType* original = nullptr;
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

struct Summary
{
  double maxOriginalDiff = 0.0;
  double maxTextDoubleDiff = 0.0; // float case: .tfm read as double vs .h5
  double detMin = std::numeric_limits<double>::infinity();
  double detMax = -std::numeric_limits<double>::infinity();
  double maxJacobianStepDiff = 0.0; // |J(h) - J(h/2)|, inside points
};

Summary ProcessCase(const Case& c, const std::string& outDir)
{
  const std::string base = outDir + "/" + c.name;
  std::vector<std::string> files = { base + ".tfm", base + ".h5" };
  if (c.writeMat)
  {
    files.push_back(base + ".mat");
  }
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

  // Read every file back; parameters must agree exactly with the original
  // (float parameters widened to double) and between files.
  std::vector<double> params, fixedParams;
  std::string typeName;
  if (c.isFloat)
  {
    const auto* t = dynamic_cast<const itk::Transform<float, Dim, Dim>*>(c.transform);
    params = ToVector(t->GetParameters());
    fixedParams = ToVector(t->GetFixedParameters());
    typeName = t->GetTransformTypeAsString();
  }
  else
  {
    const auto* t = dynamic_cast<const TransformType*>(c.transform);
    params = ToVector(t->GetParameters());
    fixedParams = ToVector(t->GetFixedParameters());
    typeName = t->GetTransformTypeAsString();
  }
  // Float files: ITK's float reader must reproduce the float parameters in
  // every format.  ITK's double reader reproduces them exactly only from the
  // binary formats; the text file holds the shortest decimal that round-trips
  // in float, which a double parse does not widen exactly (reported below).
  std::vector<TransformType::Pointer> readBack;
  std::vector<bool> exactInDouble;
  for (const auto& f : files)
  {
    if (c.isFloat)
    {
      const auto t = ReadTransformFile<float>(f);
      Require(
        SameArray(t->GetParameters(), params), f + ": float parameters differ after read-back");
      Require(SameArray(t->GetFixedParameters(), fixedParams),
        f + ": fixed parameters differ after read-back");
    }
    const bool exact = !c.isFloat || f.substr(f.size() - 4) != ".tfm";
    TransformType::Pointer t = ReadTransformFile<double>(f);
    if (exact)
    {
      Require(SameArray(t->GetParameters(), params), f + ": parameters differ after read-back");
      Require(SameArray(t->GetFixedParameters(), fixedParams),
        f + ": fixed parameters differ after read-back");
    }
    readBack.push_back(t);
    exactInDouble.push_back(exact);
  }
  const TransformType* reference = readBack[1]; // NAME.h5 read as double

  Summary summary;
  FILE* out = std::fopen((base + ".reference.txt").c_str(), "w");
  Require(out != nullptr, "cannot write " + base + ".reference.txt");
  std::fprintf(out, "# %s %s\n", c.name.c_str(), typeName.c_str());
  std::fprintf(
    out, "# written by ItkTransformReference with ITK %s\n", itk::Version::GetITKVersion());
  std::fprintf(out, "# files:");
  for (const auto& f : files)
  {
    std::fprintf(out, " %s", std::filesystem::path(f).filename().string().c_str());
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
  unsigned int nOutside = 0;
  for (const auto& s : c.samples)
  {
    nOutside += s.outside ? 1 : 0;
  }
  if (nOutside > 0)
  {
    std::fprintf(out, "# points: %zu (first %zu inside, last %u outside)\n", c.samples.size(),
      c.samples.size() - nOutside, nOutside);
  }
  else
  {
    std::fprintf(out, "# points: %zu\n", c.samples.size());
  }
  for (const auto& note : c.notes)
  {
    std::fprintf(out, "%s\n", note.c_str());
  }

  for (const auto& s : c.samples)
  {
    const PointType y = reference->TransformPoint(s.x);
    for (std::size_t k = 0; k < readBack.size(); ++k)
    {
      const PointType yk = readBack[k]->TransformPoint(s.x);
      if (exactInDouble[k])
      {
        Require(yk == y, files[k] + ": TransformPoint differs between files");
      }
      else
      {
        for (unsigned int d = 0; d < Dim; ++d)
        {
          summary.maxTextDoubleDiff = std::max(summary.maxTextDoubleDiff, std::abs(yk[d] - y[d]));
        }
      }
    }
    if (c.original)
    {
      const PointType yo = c.original->TransformPoint(s.x);
      for (unsigned int d = 0; d < Dim; ++d)
      {
        summary.maxOriginalDiff = std::max(summary.maxOriginalDiff, std::abs(yo[d] - y[d]));
      }
    }
    if (s.outside)
    {
      const PointType expected = c.outsideMap ? c.outsideMap(s.x) : s.x;
      Require(y == expected, c.name + ": outside point not mapped as expected");
    }
    JacobianType jac;
    if (c.jacobian)
    {
      jac = CentralDifferenceJacobian(reference, s.x, kStep);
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
    }
    else
    {
      jac.fill(std::numeric_limits<double>::quiet_NaN());
    }
    std::string line = Format17(s.x[0]) + " " + Format17(s.x[1]) + " " + Format17(s.x[2]);
    for (unsigned int d = 0; d < Dim; ++d)
    {
      line += " " + Format17(y[d]);
    }
    for (double v : jac)
    {
      line += " " + Format17(v);
    }
    std::fprintf(out, "%s\n", line.c_str());
  }
  Require(std::fclose(out) == 0, "error writing " + base + ".reference.txt");
  return summary;
}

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

    // Read-back needs these in the transform factory (not all are defaults).
    itk::TransformFactory<itk::MatrixOffsetTransformBase<double, 3, 3>>::RegisterTransform();
    itk::TransformFactory<itk::BSplineDeformableTransform<double, 3, 3>>::RegisterTransform();
    itk::TransformFactory<itk::DisplacementFieldTransform<double, 3>>::RegisterTransform();

    std::vector<Case> cases;
    const unsigned int nLinear = 300, nInside = 280, nOutside = 20;

    // ---- affine: general non-symmetric matrix, det ~ 1.2, off-origin centre.
    const MatrixType affineMatrix = Rotation(25.0, -15.0, 20.0) *
      MakeMatrix({ 1.10, 0.12, -0.05, 0.08, 1.05, 0.10, -0.06, 0.04, 1.04 });
    const PointType affineCentre = MakePoint(12.5, -20.0, 35.0);
    const VectorType affineTranslation = MakeVector(5.5, -3.25, 8.0);
    auto affine = itk::AffineTransform<double, 3>::New();
    affine->SetCenter(affineCentre);
    affine->SetMatrix(affineMatrix);
    affine->SetTranslation(affineTranslation);
    {
      Case c = MakeCase("affine", affine);
      c.samples = BoxSamples(affineCentre, 200.0, nLinear, 101);
      c.notes.push_back("# det(matrix) = " + Format17(MatrixDeterminant(affineMatrix)));
      c.original = affine;
      cases.push_back(c);
    }

    // ---- affine_float: the same, single precision.
    auto affineFloat = itk::AffineTransform<float, 3>::New();
    {
      itk::Matrix<float, 3, 3> mf;
      itk::Point<float, 3> cf;
      itk::Vector<float, 3> tf;
      for (unsigned int i = 0; i < Dim; ++i)
      {
        for (unsigned int j = 0; j < Dim; ++j)
        {
          mf(i, j) = static_cast<float>(affineMatrix(i, j));
        }
        cf[i] = static_cast<float>(affineCentre[i]);
        tf[i] = static_cast<float>(affineTranslation[i]);
      }
      affineFloat->SetCenter(cf);
      affineFloat->SetMatrix(mf);
      affineFloat->SetTranslation(tf);
      Case c = MakeCase("affine_float", affineFloat, true);
      c.samples = BoxSamples(affineCentre, 200.0, nLinear, 102);
      c.notes.push_back("# T evaluated in double from the float parameters widened exactly (as "
                        "read from .h5/.mat)");
      c.notes.push_back(
        "# .tfm holds each float as its shortest float decimal: parse as float, then widen");
      c.notes.push_back(
        "# (ITK's double reader parses them as double; T then differs by up to ~3e-6 mm)");
      cases.push_back(c);
    }

    // ---- matrixoffset: MatrixOffsetTransformBase<double,3,3>.
    auto matrixOffset = itk::MatrixOffsetTransformBase<double, 3, 3>::New();
    const PointType matrixOffsetCentre = MakePoint(-30.0, 15.0, 22.0);
    matrixOffset->SetCenter(matrixOffsetCentre);
    matrixOffset->SetMatrix(Rotation(-12.0, 18.0, -28.0) *
      MakeMatrix({ 0.92, -0.07, 0.11, 0.05, 1.18, -0.09, 0.13, 0.06, 0.97 }));
    matrixOffset->SetTranslation(MakeVector(-6.0, 9.5, -4.25));
    {
      Case c = MakeCase("matrixoffset", matrixOffset);
      c.samples = BoxSamples(matrixOffsetCentre, 200.0, nLinear, 103);
      c.original = matrixOffset;
      cases.push_back(c);
    }

    // ---- euler / euler_zyx: same angles, both rotation orders.
    const PointType eulerCentre = MakePoint(-15.0, 30.0, 22.0);
    auto euler = itk::Euler3DTransform<double>::New();
    euler->SetComputeZYX(false);
    euler->SetCenter(eulerCentre);
    euler->SetRotation(Deg(17.0), Deg(-12.0), Deg(26.0));
    euler->SetTranslation(MakeVector(4.0, -6.0, 2.5));
    auto eulerZYX = itk::Euler3DTransform<double>::New();
    eulerZYX->SetComputeZYX(true);
    eulerZYX->SetCenter(eulerCentre);
    eulerZYX->SetRotation(Deg(17.0), Deg(-12.0), Deg(26.0));
    eulerZYX->SetTranslation(MakeVector(4.0, -6.0, 2.5));
    {
      Case c = MakeCase("euler", euler);
      c.samples = BoxSamples(eulerCentre, 200.0, nLinear, 104);
      c.original = euler;
      cases.push_back(c);
      Case z = MakeCase("euler_zyx", eulerZYX);
      z.samples = BoxSamples(eulerCentre, 200.0, nLinear, 105);
      z.original = eulerZYX;
      cases.push_back(z);
    }

    // ---- versorrigid.
    const PointType versorCentre = MakePoint(10.0, -5.0, 40.0);
    auto versorRigid = itk::VersorRigid3DTransform<double>::New();
    versorRigid->SetCenter(versorCentre);
    versorRigid->SetRotation(MakeVector(1.0, 2.0, -0.5), Deg(22.0));
    versorRigid->SetTranslation(MakeVector(-7.0, 3.0, 5.0));
    {
      Case c = MakeCase("versorrigid", versorRigid);
      c.samples = BoxSamples(versorCentre, 200.0, nLinear, 106);
      c.original = versorRigid;
      cases.push_back(c);
    }

    // ---- similarity.
    const PointType similarityCentre = MakePoint(-20.0, 10.0, 15.0);
    auto similarity = itk::Similarity3DTransform<double>::New();
    similarity->SetCenter(similarityCentre);
    similarity->SetRotation(MakeVector(-0.3, 1.0, 0.6), Deg(18.0));
    similarity->SetScale(1.15);
    similarity->SetTranslation(MakeVector(6.0, 2.0, -4.0));
    {
      Case c = MakeCase("similarity", similarity);
      c.samples = BoxSamples(similarityCentre, 200.0, nLinear, 107);
      c.original = similarity;
      cases.push_back(c);
    }

    // ---- scaleversor.
    const PointType scaleVersorCentre = MakePoint(25.0, 18.0, -12.0);
    auto scaleVersor = itk::ScaleVersor3DTransform<double>::New();
    scaleVersor->SetCenter(scaleVersorCentre);
    scaleVersor->SetRotation(MakeVector(0.5, -1.0, 1.5), Deg(27.0));
    scaleVersor->SetScale(MakeVector(0.85, 1.2, 1.05));
    scaleVersor->SetTranslation(MakeVector(-3.5, 7.0, 4.5));
    {
      Case c = MakeCase("scaleversor", scaleVersor);
      c.samples = BoxSamples(scaleVersorCentre, 200.0, nLinear, 108);
      c.original = scaleVersor;
      cases.push_back(c);
    }

    // ---- scaleskewversor.
    const PointType scaleSkewCentre = MakePoint(-8.0, 33.0, 19.0);
    auto scaleSkew = itk::ScaleSkewVersor3DTransform<double>::New();
    scaleSkew->SetCenter(scaleSkewCentre);
    scaleSkew->SetRotation(MakeVector(1.0, -0.4, 0.7), Deg(14.0));
    scaleSkew->SetScale(MakeVector(1.1, 0.9, 1.25));
    {
      itk::ScaleSkewVersor3DTransform<double>::SkewVectorType skew;
      const double s[6] = { 0.05, -0.08, 0.10, 0.03, -0.06, 0.07 };
      for (unsigned int i = 0; i < 6; ++i)
      {
        skew[i] = s[i];
      }
      scaleSkew->SetSkew(skew);
    }
    scaleSkew->SetTranslation(MakeVector(8.0, -2.5, -6.0));
    {
      Case c = MakeCase("scaleskewversor", scaleSkew);
      c.samples = BoxSamples(scaleSkewCentre, 200.0, nLinear, 109);
      c.original = scaleSkew;
      cases.push_back(c);
    }

    // ---- translation.
    auto translation = itk::TranslationTransform<double, 3>::New();
    translation->SetOffset(MakeVector(12.5, -7.25, 3.125));
    {
      Case c = MakeCase("translation", translation);
      c.samples = BoxSamples(MakePoint(5.0, -10.0, 20.0), 200.0, nLinear, 110);
      c.original = translation;
      cases.push_back(c);
    }

    // ---- bspline: BSplineTransform over an oblique, anisotropic domain.
    using BSplineType = itk::BSplineTransform<double, 3, 3>;
    auto bspline = BSplineType::New();
    OrientedBox bsplineBox;
    BSplineType::MeshSizeType meshSize;
    BSplineType::PhysicalDimensionsType physical;
    meshSize[0] = 5;
    meshSize[1] = 6;
    meshSize[2] = 4;
    physical[0] = 120.0;
    physical[1] = 96.0;
    physical[2] = 80.0;
    bsplineBox.origin = MakePoint(-55.0, -40.0, -25.0);
    bsplineBox.direction = Rotation(12.0, -18.0, 25.0);
    for (unsigned int d = 0; d < Dim; ++d)
    {
      bsplineBox.extent[d] = physical[d];
      bsplineBox.spacing[d] = physical[d] / meshSize[d];
    }
    bspline->SetTransformDomainOrigin(bsplineBox.origin);
    bspline->SetTransformDomainPhysicalDimensions(physical);
    bspline->SetTransformDomainDirection(bsplineBox.direction);
    bspline->SetTransformDomainMeshSize(meshSize);
    {
      const auto gridSize =
        bspline->GetCoefficientImages()[0]->GetLargestPossibleRegion().GetSize();
      bspline->SetParametersByValue(
        BSplineCoefficients(gridSize, SmoothField(201, 3.6, 0.08, 0.22)));
    }
    {
      Case c = MakeCase("bspline", bspline);
      c.samples = DomainSamples(bsplineBox, nInside, nOutside, 111);
      CheckBSplineRegion(bspline.GetPointer(), c.samples, c.name);
      c.notes.push_back(ArrayNote("domain origin", bsplineBox.origin));
      c.notes.push_back(ArrayNote("domain physical dimensions", physical));
      c.notes.push_back(ArrayNote("domain mesh size", meshSize));
      c.notes.push_back(MatrixNote("domain direction", bsplineBox.direction));
      c.notes.push_back(ArrayNote(
        "fixed parameters", bspline->GetFixedParameters(), bspline->GetFixedParameters().Size()));
      c.original = bspline;
      cases.push_back(c);
    }

    // ---- bspline_deformable: legacy BSplineDeformableTransform, own grid.
    using BSplineDeformableType = itk::BSplineDeformableTransform<double, 3, 3>;
    auto bsplineDeformable = BSplineDeformableType::New();
    OrientedBox deformableBox;
    BSplineDeformableType::RegionType gridRegion;
    BSplineDeformableType::SpacingType gridSpacing;
    BSplineDeformableType::OriginType gridOrigin;
    const MatrixType gridDirection = Rotation(-20.0, 14.0, -30.0);
    {
      BSplineDeformableType::RegionType::SizeType size;
      size[0] = 9;
      size[1] = 8;
      size[2] = 7;
      gridRegion.SetSize(size); // index 0
      gridSpacing[0] = 18.0;
      gridSpacing[1] = 20.0;
      gridSpacing[2] = 22.0;
      gridOrigin = MakePoint(-70.0, -60.0, -45.0);
      // Valid region: continuous grid index in [1, size - 2).
      VectorType oneCell;
      for (unsigned int d = 0; d < Dim; ++d)
      {
        oneCell[d] = gridSpacing[d];
        deformableBox.extent[d] = gridSpacing[d] * (static_cast<double>(size[d]) - 3.0);
        deformableBox.spacing[d] = gridSpacing[d];
      }
      deformableBox.origin = gridOrigin + gridDirection * oneCell;
      deformableBox.direction = gridDirection;
    }
    bsplineDeformable->SetGridSpacing(gridSpacing);
    bsplineDeformable->SetGridOrigin(gridOrigin);
    bsplineDeformable->SetGridDirection(gridDirection);
    bsplineDeformable->SetGridRegion(gridRegion);
    bsplineDeformable->SetParametersByValue(
      BSplineCoefficients(gridRegion.GetSize(), SmoothField(202, 4.2, 0.08, 0.22)));
    {
      Case c = MakeCase("bspline_deformable", bsplineDeformable);
      c.samples = DomainSamples(deformableBox, nInside, nOutside, 112);
      CheckBSplineRegion(bsplineDeformable.GetPointer(), c.samples, c.name);
      c.notes.push_back(ArrayNote("grid size", gridRegion.GetSize()));
      c.notes.push_back(ArrayNote("grid origin", gridOrigin));
      c.notes.push_back(ArrayNote("grid spacing", gridSpacing));
      c.notes.push_back(MatrixNote("grid direction", gridDirection));
      c.notes.push_back(ArrayNote("valid domain origin (grid index 1)", deformableBox.origin));
      c.notes.push_back(ArrayNote("fixed parameters", bsplineDeformable->GetFixedParameters(),
        bsplineDeformable->GetFixedParameters().Size()));
      c.original = bsplineDeformable;
      cases.push_back(c);
    }

    // ---- displacement: DisplacementFieldTransform over a small oblique grid.
    using FieldType = itk::DisplacementFieldTransform<double, 3>::DisplacementFieldType;
    auto field = FieldType::New();
    FieldType::SizeType fieldSize;
    FieldType::SpacingType fieldSpacing;
    fieldSize[0] = 12;
    fieldSize[1] = 10;
    fieldSize[2] = 8;
    fieldSpacing[0] = 9.0;
    fieldSpacing[1] = 11.0;
    fieldSpacing[2] = 13.5;
    const PointType fieldOrigin = MakePoint(-50.0, -40.0, -45.0);
    const MatrixType fieldDirection = Rotation(15.0, 22.0, -10.0);
    field->SetRegions(FieldType::RegionType(fieldSize));
    field->SetSpacing(fieldSpacing);
    field->SetOrigin(fieldOrigin);
    field->SetDirection(fieldDirection);
    field->Allocate();
    {
      const SmoothField wave(203, 1.6, 1.0 / 150.0, 1.0 / 60.0); // in mm
      itk::ImageRegionIteratorWithIndex<FieldType> it(field, field->GetLargestPossibleRegion());
      for (; !it.IsAtEnd(); ++it)
      {
        PointType p;
        field->TransformIndexToPhysicalPoint(it.GetIndex(), p);
        it.Set(wave({ p[0], p[1], p[2] }));
      }
    }
    auto displacement = itk::DisplacementFieldTransform<double, 3>::New();
    displacement->SetDisplacementField(field);
    {
      Case c = MakeCase("displacement", displacement);
      c.jacobian = false;
      Rng rng(113);
      for (unsigned int n = 0; n < nInside + nOutside; ++n)
      {
        const bool outside = n >= nInside;
        VectorType local;
        for (unsigned int d = 0; d < Dim; ++d)
        {
          const double last = static_cast<double>(fieldSize[d]) - 1.0;
          local[d] = outside ? rng.Uniform(-1.0, last + 1.0) : rng.Uniform(0.0, last);
        }
        if (outside) // one axis at least one voxel beyond the outermost points
        {
          const unsigned int axis = rng.Index(Dim);
          const double last = static_cast<double>(fieldSize[axis]) - 1.0;
          local[axis] =
            (rng.Uniform() < 0.5) ? rng.Uniform(-3.0, -1.0) : rng.Uniform(last + 1.0, last + 3.0);
        }
        for (unsigned int d = 0; d < Dim; ++d)
        {
          local[d] *= fieldSpacing[d];
        }
        c.samples.push_back({ fieldOrigin + fieldDirection * local, outside });
      }
      c.notes.push_back(ArrayNote("field size", fieldSize));
      c.notes.push_back(ArrayNote("field origin", fieldOrigin));
      c.notes.push_back(ArrayNote("field spacing", fieldSpacing));
      c.notes.push_back(MatrixNote("field direction", fieldDirection));
      c.original = displacement;
      cases.push_back(c);
    }

    // ---- composite: T(x) = affine(bspline(x)) (last added is applied first).
    auto composite = itk::CompositeTransform<double, 3>::New();
    composite->AddTransform(affine);
    composite->AddTransform(bspline);
    {
      Case c = MakeCase("composite", composite);
      c.samples = DomainSamples(bsplineBox, nInside, nOutside, 114);
      CheckBSplineRegion(bspline.GetPointer(), c.samples, c.name);
      c.outsideMap = [affine](const PointType& x) { return affine->TransformPoint(x); };
      c.notes.push_back("# T(x) = affine(bspline(x)); same affine and bspline as those cases");
      c.notes.push_back("# outside points: outside the B-spline domain, T = affine(x)");
      c.original = composite;
      cases.push_back(c);
    }

    // ---- composite3: T(x) = euler(bspline(translation(x))).
    auto composite3 = itk::CompositeTransform<double, 3>::New();
    composite3->AddTransform(euler);
    composite3->AddTransform(bspline);
    composite3->AddTransform(translation);
    {
      Case c = MakeCase("composite3", composite3);
      // Sample translation(x) in the B-spline domain: x = y - offset.
      std::vector<Sample> inDomain = DomainSamples(bsplineBox, nInside, nOutside, 115);
      for (auto& s : inDomain)
      {
        s.x = s.x - translation->GetOffset();
      }
      // Check the B-spline input points (x + offset), including x +- h e_j.
      std::vector<Sample> shifted = inDomain;
      for (auto& s : shifted)
      {
        s.x = translation->TransformPoint(s.x);
      }
      CheckBSplineRegion(bspline.GetPointer(), shifted, c.name);
      c.samples = inDomain;
      c.outsideMap = [euler, translation](const PointType& x)
      { return euler->TransformPoint(translation->TransformPoint(x)); };
      c.notes.push_back(
        "# T(x) = euler(bspline(translation(x))); same euler, bspline, translation as those cases");
      c.notes.push_back(
        "# outside points: translation(x) outside the B-spline domain, T = euler(translation(x))");
      c.original = composite3;
      cases.push_back(c);
    }

    // Mark the linear cases that get .mat files and a Jacobian.
    for (auto& c : cases)
    {
      const bool nonlinear = c.name.rfind("bspline", 0) == 0 || c.name.rfind("composite", 0) == 0 ||
        c.name == "displacement";
      c.writeMat = !nonlinear;
      c.jacobian = c.name != "displacement";
    }

    std::cout << "ITK " << itk::Version::GetITKVersion() << ", h = " << kStep << " mm\n";
    for (const auto& c : cases)
    {
      const Summary s = ProcessCase(c, outDir);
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

    // Dense fold check of the two B-spline transforms.
    const auto r1 = DenseDeterminantRange(bspline, bsplineBox, 40);
    const auto r2 = DenseDeterminantRange(bsplineDeformable, deformableBox, 40);
    std::cout << "dense 40^3 det J: bspline [" << r1.first << ", " << r1.second
              << "], bspline_deformable [" << r2.first << ", " << r2.second << "]\n";
    Require(r1.first > 0.2 && r2.first > 0.2, "B-spline field folds or nearly folds");

    WriteTransformFile<double>(affine, outDir + "/affine.txt");
    Require(
      ReadTransformFile<double>(outDir + "/affine.txt")->GetParameters() == affine->GetParameters(),
      "affine.txt read-back differs");
  }
  catch (const std::exception& e)
  {
    std::cerr << "ItkTransformReference: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
