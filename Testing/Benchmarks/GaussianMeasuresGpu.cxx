// deformcast-gaussian-gpu: the Gaussian-derivative growth of a field
// computed on the GPU (OpenGL 4.3 compute shaders in a headless context,
// Testing/GLSL/HeadlessContext.h): the alternative to building DeformCast's measure texture with
// vtkDeformationMeasures on the CPU, timed so the two can be compared.
//   deformcast-gaussian-gpu GROWTH.glsl FIELD.raw NX NY NZ SX SY SZ FACTOR M(9) OUT.raw
// The kernels follow vtkDeformationMeasures: sampled Gaussian and derivative
// half-kernels to ceil(FACTOR sigma), normalised to sum 1 and first moment
// 1, edge voxels replicated. Prints upload_seconds, compute_seconds and
// readback_seconds.
#include "HeadlessContext.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace
{
const char* const ConvolveSource = R"(#version 430 core
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Source { float source[]; };
layout(std430, binding = 1) writeonly buffer Target { float target[]; };
uniform ivec3 dimensions;
uniform int axis;
uniform int radius;
uniform bool derive;
uniform float weights[129];

vec3 fetch(ivec3 voxel)
{
  int index = 3 * (voxel.x + dimensions.x * (voxel.y + dimensions.y * voxel.z));
  return vec3(source[index], source[index + 1], source[index + 2]);
}

void main()
{
  int id = int((gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * 64u +
    gl_LocalInvocationID.x);
  if (id >= dimensions.x * dimensions.y * dimensions.z)
  {
    return;
  }
  ivec3 voxel = ivec3(id % dimensions.x, (id / dimensions.x) % dimensions.y,
    id / (dimensions.x * dimensions.y));
  vec3 sum = derive ? vec3(0.0) : weights[0] * fetch(voxel);
  for (int m = 1; m <= radius; ++m)
  {
    ivec3 plus = voxel, minus = voxel;
    plus[axis] = min(voxel[axis] + m, dimensions[axis] - 1);
    minus[axis] = max(voxel[axis] - m, 0);
    sum += weights[m] * (derive ? fetch(plus) - fetch(minus) : fetch(plus) + fetch(minus));
  }
  target[3 * id] = sum.x;
  target[3 * id + 1] = sum.y;
  target[3 * id + 2] = sum.z;
}
)";

// Growth from the three derivative columns; the growth functions are
// Shaders/growth.glsl, composed by the caller into GROWTH.glsl.
const char* const GrowthKernel = R"(
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer DerivativeX { float dx[]; };
layout(std430, binding = 1) readonly buffer DerivativeY { float dy[]; };
layout(std430, binding = 2) readonly buffer DerivativeZ { float dz[]; };
layout(std430, binding = 3) writeonly buffer Growth { float growthOut[]; };
uniform int voxels;
uniform mat3 physicalToIndex;

void main()
{
  int id = int((gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * 64u +
    gl_LocalInvocationID.x);
  if (id >= voxels)
  {
    return;
  }
  mat3 indexGradient = mat3(vec3(dx[3 * id], dx[3 * id + 1], dx[3 * id + 2]),
    vec3(dy[3 * id], dy[3 * id + 1], dy[3 * id + 2]),
    vec3(dz[3 * id], dz[3 * id + 1], dz[3 * id + 2]));
  growthOut[id] = growth(indexGradient * physicalToIndex);
}
)";

GLuint Program(const char* source)
{
  const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok)
  {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    std::cerr << log << "\n";
    std::exit(1);
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, shader);
  glLinkProgram(program);
  return program;
}

struct Kernels
{
  std::vector<float> Smooth, Derivative;
};

Kernels MakeKernels(double sigma, double factor)
{
  const int radius = static_cast<int>(std::ceil(factor * sigma));
  const double scale = 0.5 / (sigma * sigma);
  std::vector<double> smooth(radius + 1), derivative(radius + 1);
  double sum = 0.0, moment = 0.0;
  for (int m = 0; m <= radius; ++m)
  {
    smooth[m] = std::exp(-m * double(m) * scale);
    derivative[m] = m * std::exp(-(m * double(m) - 1.0) * scale);
    sum += (m == 0 ? 1.0 : 2.0) * smooth[m];
    moment += 2.0 * m * derivative[m];
  }
  Kernels kernels;
  for (int m = 0; m <= radius; ++m)
  {
    kernels.Smooth.push_back(static_cast<float>(smooth[m] / sum));
    kernels.Derivative.push_back(static_cast<float>(derivative[m] / moment));
  }
  return kernels;
}

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}
}

int main(int argc, char* argv[])
{
  if (argc != 20)
  {
    std::cerr
      << "usage: deformcast-gaussian-gpu GROWTH.glsl FIELD NX NY NZ SX SY SZ FACTOR M(9) OUT\n";
    return 2;
  }
  std::ifstream growthFile(argv[1]);
  const std::string growthSource = "#version 430 core\n" +
    std::string(std::istreambuf_iterator<char>(growthFile), std::istreambuf_iterator<char>()) +
    GrowthKernel;
  const int dimensions[3] = { std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]) };
  const double sigma[3] = { std::atof(argv[6]), std::atof(argv[7]), std::atof(argv[8]) };
  const double factor = std::atof(argv[9]);
  float physicalToIndex[9];
  for (int i = 0; i < 9; ++i)
  {
    physicalToIndex[i] = static_cast<float>(std::atof(argv[10 + i]));
  }
  const int voxels = dimensions[0] * dimensions[1] * dimensions[2];
  std::vector<float> field(3 * size_t(voxels));
  std::ifstream(argv[2], std::ios::binary)
    .read(reinterpret_cast<char*>(field.data()), field.size() * sizeof(float));

  HeadlessContext context;
  if (!context.IsCurrent())
  {
    return 1;
  }
  const GLuint convolve = Program(ConvolveSource);
  const GLuint growth = Program(growthSource.c_str());

  auto start = std::chrono::steady_clock::now();
  const GLsizeiptr bytes = GLsizeiptr(field.size() * sizeof(float));
  // 0 field, 1 smooth z, 2 derive z, 3 smooth zy, 4 smooth z derive y,
  // 5 derive z smooth y, 6-8 the derivatives along x, y, z, 9 growth.
  GLuint buffers[10];
  glGenBuffers(10, buffers);
  for (int i = 0; i < 9; ++i)
  {
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[i]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, bytes, i == 0 ? field.data() : nullptr, GL_DYNAMIC_COPY);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[9]);
  glBufferData(GL_SHADER_STORAGE_BUFFER, voxels * sizeof(float), nullptr, GL_DYNAMIC_READ);
  glFinish();
  const double upload = Seconds(start);

  start = std::chrono::steady_clock::now();
  // More groups than one dispatch dimension allows (65535): fold into two.
  const GLuint groups = GLuint((voxels + 63) / 64);
  const GLuint groupsX = groups < 65535u ? groups : 65535u;
  const GLuint groupsY = (groups + groupsX - 1) / groupsX;
  glUseProgram(convolve);
  glUniform3i(
    glGetUniformLocation(convolve, "dimensions"), dimensions[0], dimensions[1], dimensions[2]);
  auto pass = [&](int source, int target, int axis, bool derive)
  {
    const Kernels kernels = MakeKernels(sigma[axis], factor);
    const std::vector<float>& weights = derive ? kernels.Derivative : kernels.Smooth;
    glUniform1i(glGetUniformLocation(convolve, "axis"), axis);
    glUniform1i(glGetUniformLocation(convolve, "radius"), int(weights.size()) - 1);
    glUniform1i(glGetUniformLocation(convolve, "derive"), derive);
    glUniform1fv(
      glGetUniformLocation(convolve, "weights"), GLsizei(weights.size()), weights.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffers[source]);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffers[target]);
    glDispatchCompute(groupsX, groupsY, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  };
  pass(0, 1, 2, false);
  pass(0, 2, 2, true);
  pass(1, 3, 1, false);
  pass(1, 4, 1, true);
  pass(2, 5, 1, false);
  pass(3, 6, 0, true);
  pass(4, 7, 0, false);
  pass(5, 8, 0, false);
  glUseProgram(growth);
  glUniform1i(glGetUniformLocation(growth, "voxels"), voxels);
  glUniformMatrix3fv(glGetUniformLocation(growth, "physicalToIndex"), 1, GL_FALSE, physicalToIndex);
  for (int i = 0; i < 4; ++i)
  {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(i), buffers[6 + i]);
  }
  glDispatchCompute(groupsX, groupsY, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glFinish();
  const double compute = Seconds(start);

  start = std::chrono::steady_clock::now();
  std::vector<float> result(voxels);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[9]);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, voxels * sizeof(float), result.data());
  const double readback = Seconds(start);
  if (glGetError() != GL_NO_ERROR)
  {
    std::cerr << "OpenGL error\n";
    return 1;
  }
  std::ofstream(argv[19], std::ios::binary)
    .write(reinterpret_cast<const char*>(result.data()), result.size() * sizeof(float));
  std::cout << "upload_seconds=" << upload << " compute_seconds=" << compute
            << " readback_seconds=" << readback << "\n";
  return 0;
}
