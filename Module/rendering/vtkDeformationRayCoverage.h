/**
 * @class vtkDeformationRayCoverage
 * @brief What VTK's ray caster casts through when both a scalar volume and a
 * displacement field are present: the scalar, grown on its own grid until
 * its box covers the field's, so the rays cover the union of both boxes
 * (VTK bounds its rays, and derives their sample distance, from the one
 * volume it uploads).
 *
 * Input 0 is the scalar volume, input 1 (optional) the field. Where the
 * field's box lies inside the scalar's, the scalar passes through untouched
 * (no copy). Otherwise the output keeps the scalar's spacing, origin and
 * direction, with an extent that reaches every corner of the field, and
 * every point array is copied in with each component's finite minimum
 * around it: the scalar range, and so the mapping of VTK's transfer
 * functions, stays that of the scalar, and a transfer function that hides
 * the background hides the padding as well.
 *
 * Where the two boxes overlap only partly, or not at all, the filter warns
 * once per execution: features outside the scalar's box have no anatomy
 * around them, which is seldom what a user meant.
 */
#ifndef vtkDeformationRayCoverage_h
#define vtkDeformationRayCoverage_h

#include "vtkImageAlgorithm.h"

class vtkDeformationRayCoverage : public vtkImageAlgorithm
{
public:
  static vtkDeformationRayCoverage* New();
  vtkTypeMacro(vtkDeformationRayCoverage, vtkImageAlgorithm);

  /// Whether the last execution padded the scalar.
  bool GetPadded() const { return this->Padded; }

protected:
  vtkDeformationRayCoverage();
  ~vtkDeformationRayCoverage() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  bool Padded = false;

  vtkDeformationRayCoverage(const vtkDeformationRayCoverage&) = delete;
  void operator=(const vtkDeformationRayCoverage&) = delete;
};

#endif
