#include "DeformationLinearTransforms.h"

#include "vtkMatrix4x4.h"
#include "vtkTransform.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

namespace
{
/// A and t of x -> A (x - c) + c + t, from a type's parameters.
struct LinearPart
{
  glm::dmat3 Matrix = glm::dmat3(1.0); // column-major, as GLM
  glm::dvec3 Translation = glm::dvec3(0.0);
};

using Parameters = std::vector<double>;

/// Row-major 3 x 3 from @a values.
glm::dmat3 RowMajor(const double* values)
{
  glm::dmat3 matrix;
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      matrix[column][row] = values[3 * row + column];
    }
  }
  return matrix;
}

glm::dvec3 Vector(const double* values)
{
  return glm::dvec3(values[0], values[1], values[2]);
}

/// ITK's versor from its vector part: VersorRigid3DTransform::SetParameters.
glm::dmat3 VersorMatrix(const double* vector)
{
  glm::dvec3 v = Vector(vector);
  const double norm = glm::length(v);
  const double epsilon = 1e-10;
  if (norm >= 1.0 - epsilon)
  {
    v /= norm + epsilon * norm;
  }
  const double w = std::sqrt(1.0 - glm::dot(v, v));
  const double xx = v.x * v.x, yy = v.y * v.y, zz = v.z * v.z;
  const double xy = v.x * v.y, xz = v.x * v.z, yz = v.y * v.z;
  const double xw = v.x * w, yw = v.y * w, zw = v.z * w;
  const double rows[9] = { 1.0 - 2.0 * (yy + zz), 2.0 * (xy - zw), 2.0 * (xz + yw), 2.0 * (xy + zw),
    1.0 - 2.0 * (xx + zz), 2.0 * (yz - xw), 2.0 * (xz - yw), 2.0 * (yz + xw),
    1.0 - 2.0 * (xx + yy) };
  return RowMajor(rows);
}

/// ITK's Euler3DTransform::ComputeMatrix.
glm::dmat3 EulerMatrix(const double* angles, bool zyx)
{
  const double cx = std::cos(angles[0]), sx = std::sin(angles[0]);
  const double cy = std::cos(angles[1]), sy = std::sin(angles[1]);
  const double cz = std::cos(angles[2]), sz = std::sin(angles[2]);
  const double x[9] = { 1, 0, 0, 0, cx, -sx, 0, sx, cx };
  const double y[9] = { cy, 0, sy, 0, 1, 0, -sy, 0, cy };
  const double z[9] = { cz, -sz, 0, sz, cz, 0, 0, 0, 1 };
  return zyx ? RowMajor(z) * RowMajor(y) * RowMajor(x) : RowMajor(z) * RowMajor(x) * RowMajor(y);
}

/// R + diag(s - 1): ITK's ScaleVersor3DTransform::ComputeMatrix.
glm::dmat3 AddScales(glm::dmat3 matrix, const double* scales)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    matrix[axis][axis] += scales[axis] - 1.0;
  }
  return matrix;
}

struct TypeRule
{
  size_t ParameterCount;
  std::function<LinearPart(const Parameters&, const Parameters&)> Make;
};

const std::map<std::string, TypeRule>& Rules()
{
  static const std::map<std::string, TypeRule> rules = {
    { "IdentityTransform",
      { 0, [](const Parameters&, const Parameters&) { return LinearPart(); } } },
    { "TranslationTransform",
      { 3,
        [](const Parameters& p, const Parameters&) {
          return LinearPart{ glm::dmat3(1.0), Vector(p.data()) };
        } } },
    { "AffineTransform",
      { 12,
        [](const Parameters& p, const Parameters&) {
          return LinearPart{ RowMajor(p.data()), Vector(p.data() + 9) };
        } } },
    { "MatrixOffsetTransformBase",
      { 12,
        [](const Parameters& p, const Parameters&) {
          return LinearPart{ RowMajor(p.data()), Vector(p.data() + 9) };
        } } },
    { "Euler3DTransform",
      { 6,
        [](const Parameters& p, const Parameters& fixed)
        {
          return LinearPart{ EulerMatrix(p.data(), fixed.size() > 3 && fixed[3] != 0.0),
            Vector(p.data() + 3) };
        } } },
    { "VersorTransform",
      { 3,
        [](const Parameters& p, const Parameters&) {
          return LinearPart{ VersorMatrix(p.data()), glm::dvec3(0.0) };
        } } },
    { "VersorRigid3DTransform",
      { 6,
        [](const Parameters& p, const Parameters&) {
          return LinearPart{ VersorMatrix(p.data()), Vector(p.data() + 3) };
        } } },
    { "Similarity3DTransform",
      { 7,
        [](const Parameters& p, const Parameters&) {
          return LinearPart{ p[6] * VersorMatrix(p.data()), Vector(p.data() + 3) };
        } } },
    { "ScaleVersor3DTransform",
      { 9,
        [](const Parameters& p, const Parameters&) {
          return LinearPart{ AddScales(VersorMatrix(p.data()), p.data() + 6),
            Vector(p.data() + 3) };
        } } },
    { "ScaleSkewVersor3DTransform",
      { 15,
        [](const Parameters& p, const Parameters&)
        {
          glm::dmat3 matrix = AddScales(VersorMatrix(p.data()), p.data() + 6);
          const double* k = p.data() + 9;
          matrix[1][0] += k[0]; // row 0, column 1
          matrix[2][0] += k[1];
          matrix[0][1] += k[2];
          matrix[2][1] += k[3];
          matrix[0][2] += k[4];
          matrix[1][2] += k[5];
          return LinearPart{ matrix, Vector(p.data() + 3) };
        } } },
  };
  return rules;
}

std::string Count(size_t count, const char* what)
{
  return std::to_string(count) + " " + what + (count == 1 ? "" : "s");
}
}

namespace deformcast
{
bool IsLinearTransformType(const std::string& type)
{
  return Rules().count(type) != 0;
}

vtkSmartPointer<vtkTransform> MakeLinearTransform(const std::string& type,
  const Parameters& parameters, const Parameters& fixedParameters, std::string& problem)
{
  const auto rule = Rules().find(type);
  if (rule == Rules().end())
  {
    problem = "'" + type + "' is not a linear transform type";
    return nullptr;
  }
  const size_t centreCount = type == "Euler3DTransform" ? 4 : 3;
  if (parameters.size() != rule->second.ParameterCount)
  {
    problem = type + " has " + Count(parameters.size(), "parameter") + "; it needs " +
      std::to_string(rule->second.ParameterCount);
    return nullptr;
  }
  if (!fixedParameters.empty() && fixedParameters.size() != 3 &&
    fixedParameters.size() != centreCount)
  {
    problem = type + " has " + Count(fixedParameters.size(), "fixed parameter") +
      "; it needs 3 (the centre)" + (centreCount == 4 ? " or 4" : "");
    return nullptr;
  }
  for (const Parameters* values : { &parameters, &fixedParameters })
  {
    const auto bad =
      std::find_if(values->begin(), values->end(), [](double v) { return !std::isfinite(v); });
    if (bad != values->end())
    {
      std::ostringstream text;
      text << type << "'s " << (values == &parameters ? "parameter " : "fixed parameter ")
           << (bad - values->begin()) + 1 << " is " << *bad << "; it must be a finite number";
      problem = text.str();
      return nullptr;
    }
  }
  const LinearPart part = rule->second.Make(parameters, fixedParameters);
  const double determinant = glm::determinant(part.Matrix);
  // Finite parameters of some 1e300 still overflow the determinant.
  if (!std::isfinite(determinant))
  {
    problem = type + "'s matrix is too large: its determinant is not a finite number";
    return nullptr;
  }
  if (!(std::abs(determinant) > 1e-12))
  {
    std::ostringstream text;
    text << type << "'s matrix is singular (determinant " << determinant
         << "): it maps space onto a plane";
    problem = text.str();
    return nullptr;
  }
  const glm::dvec3 centre =
    fixedParameters.size() >= 3 ? Vector(fixedParameters.data()) : glm::dvec3(0.0);
  const glm::dvec3 offset = part.Translation + centre - part.Matrix * centre;
  vtkNew<vtkMatrix4x4> matrix;
  for (int row = 0; row < 3; ++row)
  {
    for (int column = 0; column < 3; ++column)
    {
      matrix->SetElement(row, column, part.Matrix[column][row]);
    }
    matrix->SetElement(row, 3, offset[row]);
  }
  auto transform = vtkSmartPointer<vtkTransform>::New();
  transform->SetMatrix(matrix);
  return transform;
}
}
