// What VTK's raycasterfs.glsl and vtkVolumeShaderComposer.h declare before
// DeformCast's snippets, reduced to the names those snippets use
// (vtkDeformationRaycasterInterface::GetNames()). The eye position is
// declared as current VTK (9.3.1 and later) declares it, the uniform
// in_eyePosObjs, and not as the global g_eyePosObj, which those releases
// still declare but never set: a snippet that read it would not compile
// here, and deformcast-shader-unit defines eyePositionInDataset() from this
// text as the mapper does from VTK's finished shader.
vec3 g_dataPos;
vec3 g_dirStep;
vec4 g_fragColor;
uniform vec3 in_eyePosObjs[1];
bool g_skip;
uniform sampler3D in_volume[1];
uniform vec4 in_volume_scale[1];
uniform vec4 in_volume_bias[1];
in mat4 ip_inverseTextureDataAdjusted;
uniform float in_sampleDistance;
vec3 computeRayDirection();
float g_currentT;
float g_terminatePointMax;
const float g_opacityThreshold = 1.0 - 1.0 / 255.0;
