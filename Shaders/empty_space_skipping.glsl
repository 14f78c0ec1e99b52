//! DeformCast: empty-space skipping (vtkDeformationSkipGrid): where the
//! ray's block is certainly empty, the ray jumps by whole steps to the last
//! one inside the empty region around it. VTK's loop keeps
//! g_dataPos == start + g_currentT * g_dirStep; advancing both together
//! keeps jitter, clipping, the box exit and depth compositing with geometry
//! (g_terminatePointMax) as they were, and never snapping to the region's
//! exact boundary keeps every sample that is taken where it was.
//! requires: ray_to_field.glsl field_texture.glsl

// Per block of the field, in blocks: R, the chessboard radius of empty
// blocks around it for anything (0: something may show here), G the same
// for folds alone.
uniform sampler3D dc_skipGrid;
uniform float dc_skipBlockSize;

vec3 g_dvBlockStep;

// Field voxel index over the block size: blocks are unit cubes.
vec3 blockPosition(vec3 rayPosition)
{
  return (fieldTextureCoordinate(rayPosition) * dc_fieldDimensions - 0.5) / dc_skipBlockSize;
}

void initializeSkipping()
{
  g_dvBlockStep = mat3(g_dvRayToField) * g_dirStep * dc_fieldDimensions / dc_skipBlockSize;
}

// True where this step is skipped (g_skip set, the ray advanced to the last
// whole step inside the empty region); @a foldsOnly: only folds matter.
bool skipEmptySpace(bool foldsOnly)
{
  vec3 block = blockPosition(g_dataPos);
  ivec3 cell = ivec3(floor(block));
  if (any(lessThan(cell, ivec3(0))) || any(greaterThanEqual(cell, textureSize(dc_skipGrid, 0))))
  {
    return false;
  }
  vec2 radii = texelFetch(dc_skipGrid, cell, 0).rg;
  float radius = foldsOnly ? radii.g : radii.r;
  if (radius < 1.0)
  {
    return false;
  }
  // The empty region is the cube of blocks [cell - (R - 1), cell + R).
  vec3 low = vec3(cell) - (radius - 1.0);
  vec3 high = vec3(cell) + radius;
  vec3 toExit = vec3(1.0e30);
  for (int axis = 0; axis < 3; ++axis)
  {
    float step = g_dvBlockStep[axis];
    if (step != 0.0)
    {
      toExit[axis] = ((step > 0.0 ? high[axis] : low[axis]) - block[axis]) / step;
    }
  }
  float exitSteps = min(toExit.x, min(toExit.y, toExit.z));
  // Whole steps strictly inside the region; the blocks' one-voxel margin
  // (vtkDeformationSkipGrid) absorbs the round-off of this estimate.
  float skipped = clamp(ceil(exitSteps) - 1.0, 0.0, max(ceil(g_terminatePointMax - g_currentT), 0.0));
  g_dataPos += skipped * g_dirStep;
  g_currentT += skipped;
  g_skip = true;
  return true;
}
