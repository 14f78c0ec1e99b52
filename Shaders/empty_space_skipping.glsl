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

// Per ray, what each step would otherwise recompute (a software rasteriser
// hoists nothing out of the loop): the ray's map to blocks, its step in
// blocks, that step's reciprocal (0 where it is 0) and the steps to a face
// it never reaches (1e30 there, else 0), the axes it moves forward along,
// the grid's size.
mat4 g_dvRayToBlock;
vec3 g_dvBlockStep;
vec3 g_dvInverseBlockStep;
vec3 g_dvNeverExits;
bvec3 g_dvForward;
ivec3 g_dvSkipGridSize;

// Field voxel index over the block size: blocks are unit cubes.
vec3 blockPosition(vec3 rayPosition)
{
  return (g_dvRayToBlock * vec4(rayPosition, 1.0)).xyz;
}

void initializeSkipping()
{
  vec3 scale = dc_fieldDimensions / dc_skipBlockSize;
  mat4 textureToBlock = mat4(vec4(scale.x, 0.0, 0.0, 0.0), vec4(0.0, scale.y, 0.0, 0.0),
    vec4(0.0, 0.0, scale.z, 0.0), vec4(vec3(-0.5 / dc_skipBlockSize), 1.0));
  g_dvRayToBlock = textureToBlock * g_dvRayToField;
  g_dvBlockStep = mat3(g_dvRayToBlock) * g_dirStep;
  bvec3 moving = notEqual(g_dvBlockStep, vec3(0.0));
  g_dvInverseBlockStep = mix(vec3(0.0), 1.0 / g_dvBlockStep, moving);
  g_dvNeverExits = mix(vec3(1.0e30), vec3(0.0), moving);
  g_dvForward = greaterThan(g_dvBlockStep, vec3(0.0));
  g_dvSkipGridSize = textureSize(dc_skipGrid, 0);
}

// True where this step is skipped (g_skip set, the ray advanced to the last
// whole step inside the empty region); @a foldsOnly: only folds matter.
bool skipEmptySpace(bool foldsOnly)
{
  vec3 block = blockPosition(g_dataPos);
  ivec3 cell = ivec3(floor(block));
  if (any(lessThan(cell, ivec3(0))) || any(greaterThanEqual(cell, g_dvSkipGridSize)))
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
  vec3 toExit = (mix(low, high, g_dvForward) - block) * g_dvInverseBlockStep + g_dvNeverExits;
  float exitSteps = min(toExit.x, min(toExit.y, toExit.z));
  // Whole steps strictly inside the region; the blocks' one-voxel margin
  // (vtkDeformationSkipGrid) absorbs the round-off of this estimate.
  float skipped = clamp(ceil(exitSteps) - 1.0, 0.0, max(ceil(g_terminatePointMax - g_currentT), 0.0));
  g_dataPos += skipped * g_dirStep;
  g_currentT += skipped;
  g_skip = true;
  return true;
}
