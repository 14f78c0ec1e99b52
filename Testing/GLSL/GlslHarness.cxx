// deformcast-glsl-harness: runs DeformCast's GLSL functions on every voxel
// of a volume in a headless OpenGL 4.5 core context (HeadlessContext.h:
// OSMesa or EGL; no X, no VTK).
//
// Measures of a field: growth, det J - 1, the fold flag and |u| per voxel.
//   deformcast-glsl-harness SHADER.glsl KERNEL.comp FIELD.raw NX NY NZ SCALE
//     M00 M10 M20 M01 M11 M21 M02 M12 M22 OUT.raw
// SHADER.glsl is the composed Shaders/ code, KERNEL.comp the compute main,
// FIELD.raw float32 xyz per voxel (x fastest), M the column-major
// physical-to-index matrix, OUT.raw four float32 per voxel.
//
// A linear + B-spline chain at points (bspline_chain.glsl): u and du/dx.
//   deformcast-glsl-harness --bspline SHADER.glsl KERNEL.comp COEFFICIENTS.raw
//     NX NY NZ ORDER CLAMP UNIFORMS.raw POINTS.raw COUNT OUT.raw
// COEFFICIENTS.raw float32 xyz per node (x fastest), UNIFORMS.raw the
// chain's uniforms as float32, column-major, in bspline_chain.glsl's order
// (dc_fieldTextureToBSplineIndex, dc_bsplineIndexPerPhysical,
// dc_bsplinePostMatrix, dc_bsplineLinearGradient,
// dc_bsplineLinearDisplacement), POINTS.raw float32 field texture
// coordinates, OUT.raw twelve float32 per point: u, then du/dx column by column.
//
// Contourness of a scalar, with VTK's ray-caster names declared in SHADER
// (the stand-in RaycasterStandIn.glsl first, completed as the mapper
// completes VTK's shader) and set here as VTK sets them:
//   deformcast-glsl-harness --contourness SHADER.glsl KERNEL.comp
//     SCALAR.raw NX NY NZ T(16) SCALE BIAS RA RB EX EY EZ VX VY VZ PARALLEL KAPPA OUT.raw
// SCALAR.raw float32 per voxel, T the column-major physical-to-texture
// matrix (ip_inverseTextureDataAdjusted), SCALE and BIAS VTK's in_volume_scale
// and in_volume_bias, RA RB the mapper's dc_scalarRenormalisation (1 0: the
// scalar's own range), E the eye position, V the view direction (parallel
// projection), PARALLEL 0 or 1, OUT.raw one float32 per voxel.
#include "HeadlessContext.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::string ReadText(const char* path)
{
  std::ifstream file(path);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

bool Compile(const std::string& source, GLuint& program)
{
  const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  char log[8192] = "";
  if (!ok)
  {
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    std::cerr << "compute shader does not compile:\n" << log << "\n";
    return false;
  }
  program = glCreateProgram();
  glAttachShader(program, shader);
  glLinkProgram(program);
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok)
  {
    glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    std::cerr << "compute program does not link:\n" << log << "\n";
  }
  return ok != 0;
}

void Upload3D(GLenum internalFormat, GLenum format, int nx, int ny, int nz, const float* values)
{
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_3D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(GL_TEXTURE_3D, 0, internalFormat, nx, ny, nz, 0, format, GL_FLOAT, values);
  for (GLenum wrap : { GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R })
  {
    glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
  }
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

/// Run the bound program over nx * ny * nz voxels into @a results.
bool Dispatch(int nx, int ny, int nz, std::vector<float>& results)
{
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
  glBufferData(GL_SHADER_STORAGE_BUFFER, results.size() * sizeof(float), nullptr, GL_DYNAMIC_READ);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer);
  glDispatchCompute((nx + 3) / 4, (ny + 3) / 4, (nz + 3) / 4);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, results.size() * sizeof(float), results.data());
  if (glGetError() != GL_NO_ERROR)
  {
    std::cerr << "OpenGL error while running the kernel\n";
    return false;
  }
  return true;
}

template <typename T>
std::vector<T> ReadRaw(const char* path, size_t count)
{
  std::vector<T> values(count);
  std::ifstream(path, std::ios::binary)
    .read(reinterpret_cast<char*>(values.data()), values.size() * sizeof(T));
  return values;
}

int RunBSpline(int argc, char* argv[])
{
  if (argc != 14)
  {
    std::cerr << "usage: deformcast-glsl-harness --bspline SHADER KERNEL COEFFICIENTS "
                 "NX NY NZ ORDER CLAMP UNIFORMS POINTS COUNT OUT\n";
    return 2;
  }
  const int nx = std::atoi(argv[5]), ny = std::atoi(argv[6]), nz = std::atoi(argv[7]);
  const int count = std::atoi(argv[12]);
  const std::vector<float> coefficients = ReadRaw<float>(argv[4], 3 * size_t(nx) * ny * nz);
  const std::vector<float> uniforms = ReadRaw<float>(argv[10], 16 + 9 + 9 + 9 + 16);
  const std::vector<float> points = ReadRaw<float>(argv[11], 3 * size_t(count));

  HeadlessContext context;
  GLuint program = 0;
  if (!context.IsCurrent() ||
    !Compile("#version 430 core\n" + ReadText(argv[2]) + ReadText(argv[3]), program))
  {
    return 1;
  }
  glUseProgram(program);
  Upload3D(GL_RGBA32F, GL_RGB, nx, ny, nz, coefficients.data());
  glUniform1i(glGetUniformLocation(program, "dc_bsplineCoefficients"), 0);
  glUniform3f(glGetUniformLocation(program, "dc_bsplineSize"), float(nx), float(ny), float(nz));
  glUniform1i(glGetUniformLocation(program, "dc_bsplineOrder"), std::atoi(argv[8]));
  glUniform1i(glGetUniformLocation(program, "dc_bsplineClamp"), std::atoi(argv[9]));
  const float* u = uniforms.data();
  glUniformMatrix4fv(
    glGetUniformLocation(program, "dc_fieldTextureToBSplineIndex"), 1, GL_FALSE, u);
  glUniformMatrix3fv(
    glGetUniformLocation(program, "dc_bsplineIndexPerPhysical"), 1, GL_FALSE, u + 16);
  glUniformMatrix3fv(glGetUniformLocation(program, "dc_bsplinePostMatrix"), 1, GL_FALSE, u + 25);
  glUniformMatrix3fv(
    glGetUniformLocation(program, "dc_bsplineLinearGradient"), 1, GL_FALSE, u + 34);
  glUniformMatrix4fv(
    glGetUniformLocation(program, "dc_bsplineLinearDisplacement"), 1, GL_FALSE, u + 43);
  glUniform1i(glGetUniformLocation(program, "dc_harnessPointCount"), count);
  GLuint pointBuffer = 0;
  glGenBuffers(1, &pointBuffer);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, pointBuffer);
  glBufferData(
    GL_SHADER_STORAGE_BUFFER, points.size() * sizeof(float), points.data(), GL_STATIC_DRAW);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, pointBuffer);

  std::vector<float> results(12 * size_t(count));
  if (!Dispatch(count, 1, 1, results))
  {
    return 1;
  }
  std::ofstream(argv[13], std::ios::binary)
    .write(reinterpret_cast<const char*>(results.data()), results.size() * sizeof(float));
  return 0;
}

int RunContourness(int argc, char* argv[])
{
  if (argc != 37)
  {
    std::cerr << "usage: deformcast-glsl-harness --contourness SHADER KERNEL SCALAR "
                 "NX NY NZ T(16) SCALE BIAS RA RB EX EY EZ VX VY VZ PARALLEL KAPPA OUT\n";
    return 2;
  }
  auto number = [argv](int i) { return static_cast<float>(std::atof(argv[i])); };
  const int nx = std::atoi(argv[5]), ny = std::atoi(argv[6]), nz = std::atoi(argv[7]);
  float toTexture[16];
  for (int i = 0; i < 16; ++i)
  {
    toTexture[i] = number(8 + i);
  }
  const size_t voxels = static_cast<size_t>(nx) * ny * nz;
  std::vector<float> scalar(voxels);
  std::ifstream(argv[4], std::ios::binary)
    .read(reinterpret_cast<char*>(scalar.data()), scalar.size() * sizeof(float));

  HeadlessContext context;
  GLuint program = 0;
  if (!context.IsCurrent() ||
    !Compile("#version 430 core\n" + ReadText(argv[2]) + ReadText(argv[3]), program))
  {
    return 1;
  }
  glUseProgram(program);
  Upload3D(GL_R32F, GL_RED, nx, ny, nz, scalar.data());
  glUniform1i(glGetUniformLocation(program, "in_volume[0]"), 0);
  glUniformMatrix4fv(
    glGetUniformLocation(program, "ip_inverseTextureDataAdjusted"), 1, GL_FALSE, toTexture);
  const float scale[4] = { number(24), 1.0f, 1.0f, 1.0f };
  const float bias[4] = { number(25), 0.0f, 0.0f, 0.0f };
  glUniform4fv(glGetUniformLocation(program, "in_volume_scale[0]"), 1, scale);
  glUniform4fv(glGetUniformLocation(program, "in_volume_bias[0]"), 1, bias);
  glUniform2f(glGetUniformLocation(program, "dc_scalarRenormalisation"), number(26), number(27));
  glUniform3f(
    glGetUniformLocation(program, "in_eyePosObjs[0]"), number(28), number(29), number(30));
  glUniform3f(
    glGetUniformLocation(program, "dc_harnessViewDirection"), number(31), number(32), number(33));
  glUniform1i(glGetUniformLocation(program, "dc_parallelProjection"), std::atoi(argv[34]));
  glUniform1f(glGetUniformLocation(program, "dc_contourSharpness"), number(35));

  std::vector<float> results(voxels);
  if (!Dispatch(nx, ny, nz, results))
  {
    return 1;
  }
  std::ofstream(argv[36], std::ios::binary)
    .write(reinterpret_cast<const char*>(results.data()), results.size() * sizeof(float));
  return 0;
}
}

int main(int argc, char* argv[])
{
  if (argc > 1 && std::string(argv[1]) == "--contourness")
  {
    return RunContourness(argc, argv);
  }
  if (argc > 1 && std::string(argv[1]) == "--bspline")
  {
    return RunBSpline(argc, argv);
  }
  if (argc != 18)
  {
    std::cerr << "usage: deformcast-glsl-harness SHADER KERNEL FIELD NX NY NZ SCALE M(9) OUT\n";
    return 2;
  }
  const int nx = std::atoi(argv[4]), ny = std::atoi(argv[5]), nz = std::atoi(argv[6]);
  const float scale = static_cast<float>(std::atof(argv[7]));
  float physicalToIndex[9];
  for (int i = 0; i < 9; ++i)
  {
    physicalToIndex[i] = static_cast<float>(std::atof(argv[8 + i]));
  }
  const size_t voxels = static_cast<size_t>(nx) * ny * nz;
  std::vector<float> field(3 * voxels);
  std::ifstream(argv[3], std::ios::binary)
    .read(reinterpret_cast<char*>(field.data()), field.size() * sizeof(float));

  HeadlessContext context;
  GLuint program = 0;
  if (!context.IsCurrent() ||
    !Compile("#version 430 core\n" + ReadText(argv[1]) + ReadText(argv[2]), program))
  {
    return 1;
  }
  glUseProgram(program);
  Upload3D(GL_RGB32F, GL_RGB, nx, ny, nz, field.data());
  glUniform1i(glGetUniformLocation(program, "dc_field"), 0);
  glUniform3f(glGetUniformLocation(program, "dc_fieldDimensions"), float(nx), float(ny), float(nz));
  glUniform3f(glGetUniformLocation(program, "dc_fieldTexelSize"), 1.0f / float(nx),
    1.0f / float(ny), 1.0f / float(nz));
  glUniform1f(glGetUniformLocation(program, "dc_scale"), scale);
  glUniformMatrix3fv(
    glGetUniformLocation(program, "dc_physicalToIndex"), 1, GL_FALSE, physicalToIndex);

  std::vector<float> results(4 * voxels);
  if (!Dispatch(nx, ny, nz, results))
  {
    return 1;
  }
  std::ofstream(argv[17], std::ios::binary)
    .write(reinterpret_cast<const char*>(results.data()), results.size() * sizeof(float));
  return 0;
}
