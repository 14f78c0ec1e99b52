//! DeformCast: the focus evaluated only where the skip grid says it may
//! matter. With the scalar drawn too, rays take every step for the scalar;
//! in a block where the focus can neither show nor (with contours) win
//! any interest, its fetches are spared and it counts as absent.
//! requires: empty_space_skipping.glsl

bool focusMayMatter()
{
  ivec3 cell = ivec3(floor(blockPosition(g_dataPos)));
  if (any(lessThan(cell, ivec3(0))) || any(greaterThanEqual(cell, textureSize(dc_skipGrid, 0))))
  {
    return true;
  }
  return texelFetch(dc_skipGrid, cell, 0).r < 1.0;
}
