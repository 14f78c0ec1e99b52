//! DeformCast: deformed-contour overlay disabled (no uniform, no cost).

void overlayContours(vec3 physical, vec3 displacement, inout float c, inout vec3 color)
{
}
