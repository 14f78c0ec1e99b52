/**
 * @class vtkDeformationSliceView
 * @brief One plane through a deformation field (and its anatomy) as
 * registration users read it: the scalar's slice in grey, a measure of the
 * field over it, the field's grid moved by u, arrows of u, isolines of |u|,
 * orientation letters and a legend, all drawn by VTK's own filters into a
 * vtkRenderer.
 *
 * The plane is AXIAL, CORONAL or SAGITTAL in the patient's LPS frame (the
 * frame of every DeformCast field: x to the patient's left, y to the
 * posterior, z to the superior), at Position mm along its normal (z, y or x).
 * Both images are resampled with vtkProbeFilter onto one axis-aligned grid
 * in that plane, which honours any direction matrix: a field on a flipped or
 * rotated grid gives the same picture, and the letters come from the LPS
 * frame of the picture itself. The plane's grid spans the union of the two
 * images' bounds at their finest spacing (at most MaximumSamples along each
 * axis); samples outside an image are transparent.
 *
 * Overlays (the measures of vtkDeformationMeasures, over the whole field, by
 * central differences):
 *   GROWTH       g in [-1, 1], LOG_DETERMINANT ln det J in [-M, M],
 *   DETERMINANT  det J in [1 - M, 1 + M] (M the largest |ln det J| or
 *                |det J - 1| of the field): a diverging map through VTK's
 *                diverging colour space (Moreland's), from ShrinkageColor to
 *                GrowthColor, the volume's colours;
 *   MAGNITUDE    |u| in [0, max |u|]: ColorBrewer's sequential yellow to
 *                brown (vtkColorSeries), interpolated in CIELAB;
 *   FOLDS        the fold mask alone.
 * Threshold hides the overlay where |g|, |ln det J|, |det J - 1| or |u| is
 * below it; beyond it the overlay's opacity rises linearly to full over a
 * quarter of the rest of the map's reach (nearly neutral values stay
 * faint). Folds (FoldMask under FoldCriterion, sampled nearest-neighbour:
 * an interpolated mask of at least 1/2) are drawn in FoldColor over every
 * overlay but MAGNITUDE, whatever the threshold: they are never hidden.
 *
 * GridSpacing > 0 draws the lines of a regular grid in the plane (through
 * the field's lower in-plane corner, every GridSpacing mm), each sampled
 * densely (its nodes are vertices), moved by u projected into the plane:
 * vtkProbeFilter of the field at the vertices, then vtkWarpVector.
 * GlyphSpacing > 0 draws vtkGlyph3D arrows of the in-plane u every
 * GlyphSpacing mm, GlyphScale times as long as u (0: automatic, the longest
 * arrow GlyphSpacing long); the legend states the scale. Isoline levels draw
 * vtkContourFilter lines of |u| (mm) on the plane.
 *
 * The camera looks along the plane's normal in parallel projection:
 * RADIOLOGICAL (default) axial from the feet and coronal from the front
 * (the patient's right on the image's left), NEUROLOGICAL from the head and
 * from behind (right on the right); sagittal from the patient's left in
 * both (anterior on the left). Window and level of the scalar are its 1st
 * and 99th percentiles (vtkImageHistogramStatistics) unless
 * AutomaticWindowLevel is off.
 */
#ifndef vtkDeformationSliceView_h
#define vtkDeformationSliceView_h

#include "DeformCastModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For members

#include <string> // For the overlay's title
#include <vector> // For isoline levels

class vtkAbstractTransform;
class vtkDataArray;
class vtkImageData;
class vtkImageProperty;
class vtkLookupTable;
class vtkPolyData;
class vtkRenderer;

class DEFORMCAST_EXPORT vtkDeformationSliceView : public vtkObject
{
public:
  static vtkDeformationSliceView* New();
  vtkTypeMacro(vtkDeformationSliceView, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The displacement field: its active vectors (else its only 3-component
  /// point array), physical units, LPS. Required.
  void SetFieldData(vtkImageData* field);
  vtkImageData* GetFieldData();
  ///@}

  ///@{
  /// The transform the field was sampled from, if any
  /// (vtkDeformationTransformSampler): the measures are then the
  /// transform's own on the field's grid (vtkDeformationMeasures' ANALYTIC),
  /// while the grid and the arrows follow the field.
  void SetFieldTransform(vtkAbstractTransform* transform);
  vtkAbstractTransform* GetFieldTransform();
  ///@}

  ///@{
  /// The anatomy: a 1-component point scalar (optional).
  void SetScalarData(vtkImageData* scalar);
  vtkImageData* GetScalarData();
  ///@}

  enum Planes
  {
    AXIAL = 0,
    CORONAL = 1,
    SAGITTAL = 2
  };
  ///@{
  vtkSetClampMacro(Plane, int, AXIAL, SAGITTAL);
  vtkGetMacro(Plane, int);
  void SetPlaneToAxial() { this->SetPlane(AXIAL); }
  void SetPlaneToCoronal() { this->SetPlane(CORONAL); }
  void SetPlaneToSagittal() { this->SetPlane(SAGITTAL); }
  static const char* GetPlaneName(int plane);
  /// The LPS axis normal to @a plane: 2 (z) for axial, 1 for coronal, 0 for sagittal.
  static int GetNormalAxis(int plane);
  ///@}

  ///@{
  /// Where the plane lies along its normal, mm (default 0; see GetCentre).
  vtkSetMacro(Position, double);
  vtkGetMacro(Position, double);
  ///@}

  /// The field's extent along the plane's normal, mm (false without a field).
  bool GetPositionRange(double range[2]);
  /// The middle of GetPositionRange: the field's centre.
  double GetCentre();
  /**
   * The position of the field's voxel plane @a index along the grid axis
   * closest to the plane's normal (at the grid's centre in the other two);
   * false when the index is outside the grid.
   */
  bool GetIndexPosition(int index, double* position);

  enum Overlays
  {
    OVERLAY_NONE = 0,
    OVERLAY_GROWTH,
    OVERLAY_LOG_DETERMINANT,
    OVERLAY_DETERMINANT,
    OVERLAY_MAGNITUDE,
    OVERLAY_FOLDS
  };
  ///@{
  /// What the overlay shows (default OVERLAY_GROWTH).
  vtkSetClampMacro(Overlay, int, OVERLAY_NONE, OVERLAY_FOLDS);
  vtkGetMacro(Overlay, int);
  static const char* GetOverlayName(int overlay);
  ///@}

  ///@{
  /// The overlay's opacity over the scalar, in [0, 1] (default 0.7).
  vtkSetClampMacro(OverlayOpacity, double, 0.0, 1.0);
  vtkGetMacro(OverlayOpacity, double);
  ///@}

  ///@{
  /// Nothing of the overlay is drawn where its distance from neutral is below
  /// this (default 0: everything).
  vtkSetClampMacro(Threshold, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /// vtkDeformationMeasures::FOLD_CENTRAL (default) or FOLD_DIGITAL.
  vtkSetClampMacro(FoldCriterion, int, 0, 1);
  vtkGetMacro(FoldCriterion, int);
  ///@}

  ///@{
  /// The volume's colours (vtkDeformationVolumeProperty's defaults).
  vtkSetVector3Macro(ShrinkageColor, double);
  vtkGetVector3Macro(ShrinkageColor, double);
  vtkSetVector3Macro(GrowthColor, double);
  vtkGetVector3Macro(GrowthColor, double);
  vtkSetVector3Macro(FoldColor, double);
  vtkGetVector3Macro(FoldColor, double);
  ///@}

  ///@{
  /// The deformed grid's line spacing, mm (default 0: no grid).
  vtkSetClampMacro(GridSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(GridSpacing, double);
  ///@}

  ///@{
  /// The arrows' spacing, mm (default 0: no arrows), and their length per
  /// unit of in-plane |u| (default 0: automatic).
  vtkSetClampMacro(GlyphSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(GlyphSpacing, double);
  vtkSetClampMacro(GlyphScale, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(GlyphScale, double);
  /// The scale the last Populate drew the arrows with.
  vtkGetMacro(GlyphScaleUsed, double);
  ///@}

  ///@{
  /// Levels of |u| (mm) whose isolines are drawn (default none).
  void AddIsolineLevel(double level);
  void RemoveAllIsolineLevels();
  int GetNumberOfIsolineLevels() const { return static_cast<int>(this->IsolineLevels.size()); }
  double GetIsolineLevel(int i) const { return this->IsolineLevels.at(i); }
  ///@}

  ///@{
  /// A colour legend with units, and notes on grid, arrows and isolines
  /// (default off).
  vtkSetMacro(Legend, vtkTypeBool);
  vtkGetMacro(Legend, vtkTypeBool);
  vtkBooleanMacro(Legend, vtkTypeBool);
  ///@}

  enum Conventions
  {
    RADIOLOGICAL = 0,
    NEUROLOGICAL = 1
  };
  ///@{
  vtkSetClampMacro(Convention, int, RADIOLOGICAL, NEUROLOGICAL);
  vtkGetMacro(Convention, int);
  ///@}

  ///@{
  /// The scalar's window and level; automatic (default) from its 1st and
  /// 99th percentiles.
  vtkSetMacro(AutomaticWindowLevel, vtkTypeBool);
  vtkGetMacro(AutomaticWindowLevel, vtkTypeBool);
  vtkBooleanMacro(AutomaticWindowLevel, vtkTypeBool);
  vtkSetMacro(Window, double);
  vtkGetMacro(Window, double);
  vtkSetMacro(Level, double);
  vtkGetMacro(Level, double);
  ///@}

  ///@{
  /// The most samples of the plane's grid along each axis (default 1024).
  vtkSetClampMacro(MaximumSamples, int, 16, 8192);
  vtkGetMacro(MaximumSamples, int);
  ///@}

  /**
   * Computes the slice and adds its props to @a renderer (and sets its
   * camera, to fit the renderer's viewport). False, with an error, without a
   * field or where Position lies outside the field.
   */
  bool Populate(vtkRenderer* renderer);

  ///@{
  /// What the last Populate made: the plane's resampled images (point arrays
  /// of the field's and measures' arrays, and "Scalar"), the grid's lines
  /// before and after the warp (the same points in the same order), and the
  /// letters at the image's left, right, top and bottom edges.
  vtkImageData* GetSlice();
  vtkPolyData* GetGridLines();
  vtkPolyData* GetWarpedGridLines();
  const char* GetEdgeLetter(int edge) const;
  ///@}

  /// The letter of LPS direction @a direction: L, R, P, A, S or I.
  static const char* GetDirectionLetter(const double direction[3]);

protected:
  vtkDeformationSliceView();
  ~vtkDeformationSliceView() override;

  int Plane = AXIAL;
  double Position = 0.0;
  int Overlay = OVERLAY_GROWTH;
  double OverlayOpacity = 0.7;
  double Threshold = 0.0;
  int FoldCriterion = 0;
  double ShrinkageColor[3];
  double GrowthColor[3];
  double FoldColor[3];
  double GridSpacing = 0.0;
  double GlyphSpacing = 0.0;
  double GlyphScale = 0.0;
  double GlyphScaleUsed = 0.0;
  std::vector<double> IsolineLevels;
  vtkTypeBool Legend = false;
  int Convention = RADIOLOGICAL;
  vtkTypeBool AutomaticWindowLevel = true;
  double Window = 1.0;
  double Level = 0.5;
  int MaximumSamples = 1024;

private:
  vtkDeformationSliceView(const vtkDeformationSliceView&) = delete;
  void operator=(const vtkDeformationSliceView&) = delete;

  struct Internals;
  Internals* Internal;

  /// The steps of Populate, in order, each on the state they share.
  struct Frame;
  bool CheckInputs(Frame& frame);
  void SetScreenFrame(Frame& frame);
  bool ComputeMeasures(Frame& frame);
  void ResamplePlane(Frame& frame);
  /// A layer of the plane's image stack showing @a values; its property.
  vtkImageProperty* AddImageLayer(Frame& frame, vtkDataArray* values);
  void AddScalarLayer(Frame& frame);
  /// The overlay's array, title, neutral value and colour range.
  void OverlayScale(vtkImageData* measured, const char*& arrayName, std::string& title,
    double& neutral, double& low, double& high) const;
  vtkSmartPointer<vtkLookupTable> OverlayTable(double neutral, double low, double high) const;
  void AddOverlayLayer(Frame& frame);
  void AddFoldLayer(Frame& frame);
  vtkSmartPointer<vtkPolyData> GridLinesInPlane(const Frame& frame, double step, int perCell) const;
  void AddDeformedGrid(Frame& frame);
  /// The arrows' seeds, with their in-plane u (0 outside the field), and
  /// its largest length.
  vtkSmartPointer<vtkImageData> GlyphSeeds(const Frame& frame, double step, double& largest) const;
  void AddGlyphs(Frame& frame);
  void AddIsolines(Frame& frame);
  void MeasureViewport(Frame& frame);
  void AddLegend(Frame& frame);
  void AddEdgeLetters(Frame& frame);
  void PlaceCamera(Frame& frame);
};

#endif
