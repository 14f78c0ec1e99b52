#include "vtkDeformationTransformReader.h"

#include "DeformationNIfTI.h"
#include "DeformationTransformFiles.h"
#include "vtkDeformationBSplineTransform.h"
#include "vtkDeformationIO.h"

#include "vtkGeneralTransform.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"

#include <vtksys/SystemInformation.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

vtkStandardNewMacro(vtkDeformationTransformReader);

namespace
{
enum class TransformFormat
{
  Unknown,
  Elastix,
  ItkText,
  ItkHdf5,
  Matlab,
  DenseField,
  NiftyRegGrid
};

std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool EndsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() &&
    text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The format of @a path, by its extension and, for .txt, its first line.
TransformFormat FormatOf(const std::string& path)
{
  const std::string lower = Lower(path);
  if (EndsWith(lower, ".h5") || EndsWith(lower, ".hdf5"))
  {
    return TransformFormat::ItkHdf5;
  }
  if (EndsWith(lower, ".mat"))
  {
    return TransformFormat::Matlab;
  }
  if (EndsWith(lower, ".tfm"))
  {
    return TransformFormat::ItkText;
  }
  if (EndsWith(lower, ".txt"))
  {
    std::ifstream file(path, std::ios::binary);
    std::string first;
    std::getline(file, first);
    return deformcast::LooksLikeItkTextTransform(first) ? TransformFormat::ItkText
                                                        : TransformFormat::Elastix;
  }
  if (!vtkDeformationIO::IsSupportedFileName(path))
  {
    return TransformFormat::Unknown;
  }
  const bool nifti = EndsWith(lower, ".nii") || EndsWith(lower, ".nii.gz");
  return nifti && deformcast::IsNiftyRegSplineGrid(path) ? TransformFormat::NiftyRegGrid
                                                         : TransformFormat::DenseField;
}

/// Why @a path cannot be read at all; empty when it is a non-empty file.
std::string FileProblem(const std::string& path)
{
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    return "is a directory";
  }
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    return "no such file";
  }
  // A device (/dev/zero) would be read without end.
  if (!std::filesystem::is_regular_file(path))
  {
    return "is not a regular file";
  }
  return vtksys::SystemTools::FileLength(path) == 0 ? "the file is empty" : "";
}

/// The records of an ITK file, as one chain.
bool ReadItkFile(const std::string& path, TransformFormat format,
  const deformcast::TransformReadOptions& options, deformcast::TransformFileContents& contents,
  std::string& problem)
{
  std::vector<deformcast::ItkTransformRecord> records;
  const bool read = format == TransformFormat::ItkText
    ? deformcast::ReadItkTextTransformFile(path, records, problem)
    : format == TransformFormat::ItkHdf5
    ? deformcast::ReadItkHdf5TransformFile(path, options, records, problem)
    : deformcast::ReadMatlabTransformFile(path, records, problem);
  return read && deformcast::MakeItkTransformChain(records, options, contents, problem);
}

/// A NiftyReg control-point grid: a cubic B-spline whose border nodes slide.
bool ReadNiftyRegGrid(const std::string& path, const deformcast::TransformReadOptions& options,
  deformcast::TransformFileContents& contents, std::string& problem)
{
  std::vector<std::string> warnings;
  vtkSmartPointer<vtkImageData> nodes = deformcast::ReadNiftyRegSplineGrid(path, warnings, problem);
  if (!nodes)
  {
    problem = problem.empty() ? "cannot be read" : problem;
    return false;
  }
  options.Warnings->insert(options.Warnings->end(), warnings.begin(), warnings.end());
  auto bspline = vtkSmartPointer<vtkDeformationBSplineTransform>::New();
  bspline->SetCoefficients(nodes);
  bspline->SetBorderModeToClamp();
  bspline->Update();
  int size[3];
  nodes->GetDimensions(size);
  deformcast::TransformPiece piece;
  piece.Transform = bspline;
  piece.Description = "NiftyReg cubic B-spline grid (" + std::to_string(size[0]) + " x " +
    std::to_string(size[1]) + " x " + std::to_string(size[2]) + " nodes)";
  piece.Bytes = bspline->GetMemorySize();
  std::vector<vtkSmartPointer<vtkAbstractTransform>> kept;
  deformcast::AddPiece(piece, options, kept, contents);
  contents.Transform = kept.front();
  return true;
}

bool ReadDenseField(const std::string& path, const deformcast::TransformReadOptions& options,
  deformcast::TransformFileContents& contents, std::string& problem)
{
  std::string error;
  vtkSmartPointer<vtkImageData> field = vtkDeformationIO::Read(
    path, error, vtkDeformationIO::VectorFrame::FromHeader, options.Warnings);
  if (!field)
  {
    // vtkDeformationIO names the file itself; the reader names it once.
    const std::string located = "'" + path + "': ";
    problem = error.rfind(located, 0) == 0 ? error.substr(located.size()) : error;
    return false;
  }
  std::vector<vtkSmartPointer<vtkAbstractTransform>> kept;
  deformcast::AddPiece(
    deformcast::MakeFieldPiece(field, false, "dense field"), options, kept, contents);
  contents.Transform = kept.front();
  return true;
}
}

//------------------------------------------------------------------------------
vtkDeformationTransformReader::vtkDeformationTransformReader()
{
  vtksys::SystemInformation system;
  system.RunMemoryCheck();
  this->MemoryBudget = static_cast<double>(system.GetTotalPhysicalMemory()) * 1024.0 * 1024.0;
}

//------------------------------------------------------------------------------
vtkDeformationTransformReader::~vtkDeformationTransformReader() = default;

//------------------------------------------------------------------------------
void vtkDeformationTransformReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (const auto& file : this->Files)
  {
    os << indent << "FileName: " << file.first << (file.second ? " (inverted)" : "") << "\n";
  }
  os << indent << "NonlinearOnly: " << (this->NonlinearOnly ? "On" : "Off") << "\n";
  os << indent << "MemoryBudget: " << this->MemoryBudget << "\n";
  for (int piece = 0; piece < this->GetNumberOfPieces(); ++piece)
  {
    os << indent << "Piece " << piece << ": " << this->GetPieceDescription(piece) << "\n";
  }
}

//------------------------------------------------------------------------------
void vtkDeformationTransformReader::AddFileName(const char* fileName, bool invert)
{
  this->Files.emplace_back(fileName ? fileName : "", invert);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkDeformationTransformReader::RemoveAllFileNames()
{
  this->Files.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
const char* vtkDeformationTransformReader::GetFileName(int index) const
{
  return index >= 0 && index < this->GetNumberOfFileNames() ? this->Files[index].first.c_str()
                                                            : nullptr;
}

//------------------------------------------------------------------------------
bool vtkDeformationTransformReader::ReadFile(
  const std::string& path, bool invert, std::vector<vtkSmartPointer<vtkAbstractTransform>>& chain)
{
  deformcast::TransformReadOptions options;
  options.NonlinearOnly = this->NonlinearOnly;
  options.MemoryBudget = this->MemoryBudget;
  std::vector<std::string> warnings;
  options.Warnings = &warnings;
  std::string problem = FileProblem(path);
  const TransformFormat format = problem.empty() ? FormatOf(path) : TransformFormat::Unknown;
  if (problem.empty() && format == TransformFormat::Unknown)
  {
    problem = "unknown transform file (elastix .txt, ITK .tfm, .txt, .h5, .mat, or a field: " +
      vtkDeformationIO::DescribeExtensions() + ")";
  }
  deformcast::TransformFileContents contents;
  if (problem.empty())
  {
    const bool read = format == TransformFormat::Elastix
      ? deformcast::ReadElastixTransformFile(path, options, contents, problem)
      : format == TransformFormat::DenseField ? ReadDenseField(path, options, contents, problem)
      : format == TransformFormat::NiftyRegGrid
      ? ReadNiftyRegGrid(path, options, contents, problem)
      : ReadItkFile(path, format, options, contents, problem);
    problem = read ? "" : problem;
  }
  const bool linear = std::all_of(contents.Pieces.begin(), contents.Pieces.end(),
    [](const deformcast::TransformPiece& piece) { return piece.Linear; });
  if (problem.empty() && invert && !linear)
  {
    problem = "only a linear transform can be inverted (for an ANTs warp, take the "
              "1InverseWarp.nii.gz antsRegistration wrote beside it)";
  }
  for (const std::string& warning : warnings)
  {
    this->Warnings.push_back(warning.rfind("'", 0) == 0 ? warning : "'" + path + "': " + warning);
  }
  if (!problem.empty())
  {
    this->ErrorMessage = "'" + path + "': " + problem;
    return false;
  }
  if (contents.Transform)
  {
    chain.push_back(invert ? contents.Transform->GetInverse() : contents.Transform.Get());
  }
  if (!this->Grid && contents.Grid)
  {
    this->Grid = contents.Grid;
    this->GridDescription = contents.GridDescription;
  }
  for (deformcast::TransformPiece& piece : contents.Pieces)
  {
    // An elastix chain names the file of each of its pieces itself.
    piece.Description += (format == TransformFormat::Elastix ? "" : " from '" + path + "'") +
      (invert ? ", inverted" : "");
    this->Pieces.push_back(piece);
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkDeformationTransformReader::Update()
{
  this->ErrorMessage.clear();
  this->Transform = nullptr;
  this->Grid = nullptr;
  this->GridDescription.clear();
  this->Pieces.clear();
  this->Warnings.clear();
  if (this->Files.empty())
  {
    this->ErrorMessage = "no transform file given";
    return 0;
  }
  std::vector<vtkSmartPointer<vtkAbstractTransform>> chain;
  for (const auto& file : this->Files)
  {
    if (!this->ReadFile(file.first, file.second, chain))
    {
      this->Pieces.clear();
      this->Grid = nullptr;
      return 0;
    }
  }
  this->Transform = deformcast::ComposeInPointOrder(chain);
  if (!this->Transform)
  {
    this->Transform = vtkSmartPointer<vtkGeneralTransform>::New();
  }
  this->Transform->Update();
  return 1;
}

//------------------------------------------------------------------------------
vtkAbstractTransform* vtkDeformationTransformReader::GetTransform()
{
  return this->Transform;
}

//------------------------------------------------------------------------------
vtkImageData* vtkDeformationTransformReader::GetReferenceGrid()
{
  return this->Grid;
}

//------------------------------------------------------------------------------
int vtkDeformationTransformReader::GetNumberOfPieces() const
{
  return static_cast<int>(this->Pieces.size());
}

//------------------------------------------------------------------------------
const char* vtkDeformationTransformReader::GetPieceDescription(int piece) const
{
  return piece >= 0 && piece < this->GetNumberOfPieces() ? this->Pieces[piece].Description.c_str()
                                                         : nullptr;
}

//------------------------------------------------------------------------------
bool vtkDeformationTransformReader::GetPieceIsLinear(int piece) const
{
  return piece >= 0 && piece < this->GetNumberOfPieces() && this->Pieces[piece].Linear;
}

//------------------------------------------------------------------------------
bool vtkDeformationTransformReader::GetPieceIsLeftOut(int piece) const
{
  return piece >= 0 && piece < this->GetNumberOfPieces() && this->Pieces[piece].Dropped;
}

//------------------------------------------------------------------------------
double vtkDeformationTransformReader::GetMemorySize() const
{
  double bytes = 0.0;
  for (const deformcast::TransformPiece& piece : this->Pieces)
  {
    bytes += piece.Dropped ? 0.0 : static_cast<double>(piece.Bytes);
  }
  return bytes;
}

//------------------------------------------------------------------------------
const char* vtkDeformationTransformReader::GetWarning(int index) const
{
  return index >= 0 && index < this->GetNumberOfWarnings() ? this->Warnings[index].c_str()
                                                           : nullptr;
}
