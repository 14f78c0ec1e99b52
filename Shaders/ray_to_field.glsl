//! DeformCast: from VTK's ray position to physical coordinates and to the
//! field's texture coordinates.
// VTK's g_dataPos is a texture coordinate of the ray-cast volume (or of the
// current brick of it); ip_inverseTextureDataAdjusted takes VTK's dataset
// (physical) coordinates to it, so its inverse, followed by the field's own
// physical-to-texture map, reaches the field on whatever grid it lives.

uniform mat4 dc_physicalToFieldTexture;

mat4 g_dvRayToPhysical;
mat4 g_dvRayToField;

void initializeRayToField()
{
  g_dvRayToPhysical = inverse(ip_inverseTextureDataAdjusted);
  g_dvRayToField = dc_physicalToFieldTexture * g_dvRayToPhysical;
}

vec3 physicalPosition(vec3 rayPosition)
{
  return (g_dvRayToPhysical * vec4(rayPosition, 1.0)).xyz;
}

vec3 fieldTextureCoordinate(vec3 rayPosition)
{
  return (g_dvRayToField * vec4(rayPosition, 1.0)).xyz;
}
