/**
 * @class vtkSyntheticKneeSource
 * @brief A knee-like scalar volume of tissue layers (paper fig. 4's kind of
 * data): the anatomy that the static and dynamic context modes draw.
 *
 * The volume spans 153.6 x 153.6 x 160 mm, by default on 512 x 512 x 80
 * points of 0.3 x 0.3 x 2 mm (an anisotropic MR knee protocol); other
 * Dimensions sample the same anatomy more coarsely (the spacing follows), so
 * tests can downsample it. Along z, a leg of radius 70 mm: skin (1 mm), fat,
 * muscle; the femur above the joint at z = 80 mm and the tibia below, each a
 * cortical shell around marrow, capped with cartilage towards a joint gap of
 * 6 mm. Each boundary is a logistic step about 2.5 mm wide (10% to 90%), so
 * that gradients point along the surfaces' normals even at the test's 1.2 mm
 * sampling rather than along the voxel staircase. Values are float in [0, 1].
 */
#ifndef vtkSyntheticKneeSource_h
#define vtkSyntheticKneeSource_h

#include "DeformCastModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class DEFORMCAST_EXPORT vtkSyntheticKneeSource : public vtkImageAlgorithm
{
public:
  static vtkSyntheticKneeSource* New();
  vtkTypeMacro(vtkSyntheticKneeSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Points per axis (default 512, 512, 80; each at least 2).
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  /// The physical size of the volume along each axis, mm.
  static void GetSize(double size[3]);

  /// The anatomy's value at physical point @a x (mm).
  static double Evaluate(const double x[3]);

  static const char* ScalarArrayName() { return "Anatomy"; }

protected:
  vtkSyntheticKneeSource();
  ~vtkSyntheticKneeSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Dimensions[3] = { 512, 512, 80 };

private:
  void GetSpacing(double spacing[3]) const;

  vtkSyntheticKneeSource(const vtkSyntheticKneeSource&) = delete;
  void operator=(const vtkSyntheticKneeSource&) = delete;
};

#endif
