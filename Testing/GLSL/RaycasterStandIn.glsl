// What static_context.glsl and the files it requires read from VTK's ray
// caster, as uniforms that the harness sets the way VTK sets them (a compute
// shader has no vertex stage to pass ip_inverseTextureDataAdjusted on). The
// eye position is current VTK's uniform in_eyePosObjs, not the global
// g_eyePosObj that VTK 9.3.1 and later declare but never set: code reading
// that would not compile here, and the test completes this text with
// vtkDeformationRaycasterInterface::Complete() as the mapper does VTK's.
uniform sampler3D in_volume[1];
uniform vec4 in_volume_scale[1];
uniform vec4 in_volume_bias[1];
uniform mat4 ip_inverseTextureDataAdjusted;
uniform vec3 in_eyePosObjs[1];
uniform vec3 dc_harnessViewDirection;

vec3 computeRayDirection()
{
  // Unit length, as VTK's.
  return normalize(dc_harnessViewDirection);
}
