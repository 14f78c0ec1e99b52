/**
 * @class vtkDeformationFieldReader
 * @brief Reads a displacement field (or any image vtkDeformationIO knows)
 * into a pipeline, with the vector frame as a property.
 *
 * The pipeline face of vtkDeformationIO::Read: .vti, .mhd/.mha, .nii and
 * .nii.gz, vectors as DeformCast's physical LPS displacements. VectorFrame
 * says what frame the file's vector components are in; FROM_HEADER (the
 * default) lets NIfTI's intent code decide (1006 RAS, 1007 LPS, FSL FNIRT,
 * NiftyReg and SPM fields converted, anything else LPS with a warning),
 * RAS and LPS override it for files that say nothing or say it wrong.
 *
 * Distributed, each piece is the update extent of the whole image.
 *
 * Assumptions the file leaves open are reported as VTK warnings and kept
 * (GetWarning); a file that cannot be read is a VTK error that names it.
 */
#ifndef vtkDeformationFieldReader_h
#define vtkDeformationFieldReader_h

#include "DeformCastModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // For the image read

#include <string> // For the file name
#include <vector> // For the warnings

class DEFORMCAST_EXPORT vtkDeformationFieldReader : public vtkImageAlgorithm
{
public:
  static vtkDeformationFieldReader* New();
  vtkTypeMacro(vtkDeformationFieldReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  enum VectorFrames
  {
    FROM_HEADER = 0,
    RAS = 1,
    LPS = 2
  };

  ///@{
  /// The frame of the file's vector components (default FROM_HEADER).
  vtkSetClampMacro(VectorFrame, int, FROM_HEADER, LPS);
  vtkGetMacro(VectorFrame, int);
  void SetVectorFrameToFromHeader() { this->SetVectorFrame(FROM_HEADER); }
  void SetVectorFrameToRAS() { this->SetVectorFrame(RAS); }
  void SetVectorFrameToLPS() { this->SetVectorFrame(LPS); }
  ///@}

  ///@{
  /// The warnings of the last read ("'path': ..." lines).
  int GetNumberOfWarnings() const { return static_cast<int>(this->Warnings.size()); }
  const char* GetWarning(int index) const;
  ///@}

protected:
  vtkDeformationFieldReader();
  ~vtkDeformationFieldReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkDeformationFieldReader(const vtkDeformationFieldReader&) = delete;
  void operator=(const vtkDeformationFieldReader&) = delete;

  char* FileName = nullptr;
  int VectorFrame = FROM_HEADER;
  std::vector<std::string> Warnings;
  /// Read in RequestInformation (its geometry is the information), handed out in RequestData.
  vtkSmartPointer<vtkImageData> Image;
};

#endif
