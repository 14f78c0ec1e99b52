// What VTK's raycasterfs.glsl and vtkVolumeShaderComposer.h declare before
// DeformCast's snippets, reduced to the names those snippets use. Keeping the
// list here documents exactly which VTK internals DeformCast depends on.
out vec4 fragOutput0;
vec3 g_dataPos;
vec3 g_dirStep;
vec4 g_fragColor;
vec4 g_srcColor;
vec4 g_eyePosObj;
bool g_skip;
bool g_exit;
uniform sampler3D in_volume[1];
uniform vec4 in_volume_scale[1];
uniform vec4 in_volume_bias[1];
in mat4 ip_inverseTextureDataAdjusted;
uniform float in_sampleDistance;
vec3 computeRayDirection();
float g_currentT;
float g_terminatePointMax;
const float g_opacityThreshold = 1.0 - 1.0 / 255.0;
