/**
 * @class vtkDeformationRaycasterInterface
 * @brief What DeformCast's splice takes from VTK's GPU ray caster
 * (raycasterfs.glsl and the code vtkVolumeShaderComposer.h puts in it), and
 * the one place that knows which VTK release provides it how.
 *
 * The splice puts code at five tags of the fragment shader template and reads
 * a fixed set of VTK's names. VTK 9.1 to 9.6 have every tag and every name
 * but one: the camera's position in the volume's dataset frame. VTK up to
 * 9.3.0 computes it in the shader, into the global `g_eyePosObj`; VTK 9.3.1
 * and later (ParaView 5.13 and 6.x) pass it as the uniform `in_eyePosObjs[]`,
 * still declare `g_eyePosObj` and never assign it. DeformCast's GLSL reads it
 * through `eyePositionInDataset()`, which Complete() defines in the finished
 * shader from what that shader itself provides, so nothing guesses VTK's
 * release.
 */
#ifndef vtkDeformationRaycasterInterface_h
#define vtkDeformationRaycasterInterface_h

#include "DeformCastModule.h" // For export macro

#include <string> // For API
#include <vector> // For API

class DEFORMCAST_EXPORT vtkDeformationRaycasterInterface
{
public:
  /// A tag of VTK's template where the splice puts code, and what DeformCast
  /// puts there.
  struct Tag
  {
    const char* Name;
    const char* Purpose;
  };

  /// The tags, in the order they come in VTK's template.
  enum TagIndex
  {
    DeclarationTag,
    RayInitTag,
    SampleTag,
    TerminationTag,
    RayExitTag
  };
  static const std::vector<Tag>& GetTags();
  static const char* GetTagName(TagIndex tag) { return GetTags()[tag].Name; }

  /// VTK's shader names (variables, uniforms, functions) that DeformCast's
  /// GLSL reads, the eye position aside.
  static const std::vector<std::string>& GetNames();

  /// The tags @a fragmentTemplate lacks: empty when the splice can go in.
  static std::vector<Tag> MissingTags(const std::string& fragmentTemplate);

  /// The names of GetNames() that @a finishedShader never mentions.
  static std::vector<std::string> MissingNames(const std::string& finishedShader);

  /**
   * The GLSL expression that holds the eye position in the dataset frame in
   * @a finishedShader (VTK's substitutions done): `in_eyePosObjs[0]` where it
   * declares that uniform, `g_eyePosObj.xyz` where it assigns that global,
   * and empty where it does neither.
   */
  static std::string EyePosition(const std::string& finishedShader);

  /**
   * Define `eyePositionInDataset()`, which DeformCast's GLSL declares, at the
   * end of @a finishedShader. False, with @a error set, when the shader holds
   * no eye position (a VTK release this code does not know).
   */
  static bool Complete(std::string& finishedShader, std::string* error);
};

#endif
