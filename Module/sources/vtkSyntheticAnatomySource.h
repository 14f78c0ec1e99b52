/**
 * @class vtkSyntheticAnatomySource
 * @brief A synthetic scalar volume with tissue-like layers: the context for
 * the synthetic deformation scenes where no scan is at hand.
 *
 * The "knee" preset (the default; paper figs. 3 and 4, an osteoarthritis
 * MRI) is a knee-like T1-weighted volume of 512 x 512 x 80 points at
 * 0.3 x 0.3 x 2 mm, the paper's anisotropic grid: the leg runs along y with
 * the joint line at y = 76 mm; femur (shaft and two condyles) above it,
 * tibia (plateau and shaft) below, patella in front (+x), each bone a dark
 * cortical shell around bright marrow, covered by a layer of cartilage with
 * a thin film of joint fluid between the bones; muscle around them and a
 * bright subcutaneous fat layer under the skin; air outside. Every boundary
 * is anti-aliased over about one millimetre, so a coarser grid over the
 * same box (SetDimensionsOverBox, e.g. 128 x 128 x 40 for tests on a CPU
 * rasteriser) samples the same anatomy.
 *
 * Output: one point array, Anatomy (float, arbitrary units from 0 for air
 * to about 1000 for fat), set as the active scalars. The tissue values are
 * in the .cxx beside their reasons. Threaded with vtkSMPTools.
 */
#ifndef vtkSyntheticAnatomySource_h
#define vtkSyntheticAnatomySource_h

#include "DeformCastModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For presets
#include <vector> // For presets

class DEFORMCAST_EXPORT vtkSyntheticAnatomySource : public vtkImageAlgorithm
{
public:
  static vtkSyntheticAnatomySource* New();
  vtkTypeMacro(vtkSyntheticAnatomySource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The grid (default: the knee's, 512 x 512 x 80 at 0.3 x 0.3 x 2, origin 0).
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  /**
   * Dimensions, with the spacing that keeps the grid's physical box (the
   * distance from the first point to the last): the same anatomy, sampled
   * more coarsely or finely.
   */
  void SetDimensionsOverBox(int nx, int ny, int nz);

  /// Replace the grid with a named preset's; false for an unknown name.
  bool ApplyPreset(const std::string& name);
  /// The names ApplyPreset accepts.
  static std::vector<std::string> GetPresetNames();

  static const char* AnatomyArrayName() { return "Anatomy"; }

protected:
  vtkSyntheticAnatomySource();
  ~vtkSyntheticAnatomySource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Dimensions[3] = { 512, 512, 80 };
  double Spacing[3] = { 0.3, 0.3, 2.0 };
  double Origin[3] = { 0.0, 0.0, 0.0 };

private:
  vtkSyntheticAnatomySource(const vtkSyntheticAnatomySource&) = delete;
  void operator=(const vtkSyntheticAnatomySource&) = delete;
};

#endif
