<ServerManagerConfiguration>
  <!-- DeformCast's ParaView plugin: the synthetic source, the measures,
       contourness and statistics filters, and the "Deformation Volume"
       representation.
       Property names are new to ParaView: an existing name would replace
       ParaView's own property. -->
  <ProxyGroup name="sources">
    <SourceProxy name="SyntheticDeformationSource" class="vtkSyntheticDeformationSource"
                 label="Synthetic Deformation">
      <Documentation short_help="Synthetic displacement fields of the paper's figures.">
        Sums of flow primitives (Wejchert and Haumann) with their analytic Jacobian: the
        displacement as the point vectors Displacement, and AnalyticDeterminant and
        AnalyticGrowth. The presets are the paper's scenes: fig2 (64^3: a source, a sink,
        a rotation, a translation), fig6 (128^3: a saddle with a rotation) and knee (the
        knee of fig. 4 on vtkSyntheticKneeSource's box).
      </Documentation>
      <StringVectorProperty name="Preset" command="SetPreset" number_of_elements="1"
                            default_values="fig2">
        <StringListDomain name="list">
          <String value="fig2" />
          <String value="fig6" />
          <String value="knee" />
        </StringListDomain>
        <Documentation>The scene: its grid and primitives.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ComputeAnalyticJacobian" command="SetComputeJacobian"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Also output the 9-component AnalyticJacobian (row-major).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SyntheticOutputPrecision" command="SetOutputPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single" />
          <Entry value="1" text="Double" />
        </EnumerationDomain>
        <Documentation>Float or double arrays; the arithmetic is double either way.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="DeformCast" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="DeformationFieldReader" class="vtkDeformationFieldReader"
                 label="DeformCast Field Reader">
      <Documentation short_help="A displacement field with DeformCast's conventions.">
        A displacement field as DeformCast reads it: NIfTI (.nii, .nii.gz: its intent codes,
        vector frames and ANTs' 5-D warps), MetaImage (.mha, .mhd: transformix's fields,
        with their direction matrix) and .vti, the vectors as physical LPS displacements in
        the point array Displacement.
      </Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName"
                            number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The field's file.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="VectorFrame" command="SetVectorFrame" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="From Header" />
          <Entry value="1" text="RAS" />
          <Entry value="2" text="LPS" />
        </EnumerationDomain>
        <Documentation>The frame of the file's vectors: what its header says (NIfTI's intent code; LPS for the others), or RAS or LPS for files that say nothing or say it wrong.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="nii mha mhd" filename_patterns="*.nii.gz"
                       file_description="Displacement Field (DeformCast)" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="DeformationTransformFieldReader" class="vtkDeformationTransformFieldReader"
                 label="DeformCast Transform Reader">
      <Documentation short_help="A registration's transform, drawn exactly.">
        The transform a registration tool wrote (elastix TransformParameters.N.txt with its
        initial transforms, ITK .tfm and .h5, ANTs .mat), sampled as the point array
        Displacement on the reference image's grid or, without one, on the grid the files
        name (elastix's fixed image, or the B-spline's domain at a quarter of its node
        spacing). The Deformation Volume representation draws the transform itself: a linear
        + B-spline chain with its exact Jacobian at every sample.
      </Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName"
                            number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The transform's file (of an elastix chain, its last).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ReferenceFileName" animateable="0" command="SetReferenceFileName"
                            number_of_elements="1" default_values="">
        <FileListDomain name="files" />
        <Documentation>An image whose grid to sample on (empty: the files' own).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NonlinearOnly" command="SetNonlinearOnly" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Leave the linear pieces out: the warp's det J without the affine's global scaling.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="tfm" filename_patterns="TransformParameters*.txt *.h5 *GenericAffine.mat"
                       file_description="Registration Transform (DeformCast)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="DeformationMeasures" class="vtkDeformationMeasures"
                 label="Deformation Measures">
      <Documentation short_help="Growth, Jacobian determinant, magnitude and folds of a displacement field.">
        The CPU reference of DeformCast's GPU measures: Magnitude |u|, Determinant det J,
        Growth (paper eq. 1), FoldMask, and on request LogDeterminant and the 9-component
        Jacobian, J = I + grad u in physical coordinates. Distributed, each piece asks for
        as many ghost levels as its derivative stencil reaches, so every rank outputs the
        values of the whole grid.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_vectors" attribute_type="point" number_of_components="3" />
        <Documentation>An image with a 3-component point array u(x), x + u(x) in the moving image.</Documentation>
      </InputProperty>
      <StringVectorProperty name="DisplacementArray" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Vectors" input_domain_name="input_vectors">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The displacement, a 3-component point array.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MeasuresDerivativeMethod" command="SetDerivativeMethod"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Central Differences" />
          <Entry value="1" text="Gaussian" />
        </EnumerationDomain>
        <Documentation>How derivatives are estimated.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MeasuresScale" command="SetScale" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="1" max="1000" />
        <Documentation>Central-difference sample spacing h in voxels (h >= 1; fractional h interpolates).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="MeasuresDerivativeMethod" value="0" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MeasuresSigma" command="SetSigma" number_of_elements="3"
                            default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1000 1000 1000" />
        <Documentation>Gaussian standard deviation per index axis, in voxels (0: central differences at h = 1 along that axis).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="MeasuresDerivativeMethod" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="KernelRadiusFactor" command="SetKernelRadiusFactor"
                            number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="10" />
        <Documentation>Gaussian kernels reach ceil(KernelRadiusFactor * sigma) voxels.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MeasuresReverseSemantics" command="SetReverseSemantics"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Negate growth: read the field as moving to fixed.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeMagnitudeArray" command="SetComputeMagnitude" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Output the point array Magnitude.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeDeterminantArray" command="SetComputeDeterminant" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Output the point array Determinant.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeGrowthArray" command="SetComputeGrowth" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Output the point array Growth.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeFoldMaskArray" command="SetComputeFoldMask" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Output the point array FoldMask.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MeasuresFoldCriterion" command="SetFoldCriterion" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Central" />
          <Entry value="1" text="Digital" />
        </EnumerationDomain>
        <Documentation>What FoldMask calls a fold: det J &lt;= 0 by the derivatives above (Central), or any of Liu et al.'s ten stencils &lt;= 0 (Digital, which also outputs NonDiffeomorphicVolume).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeLogDeterminantArray" command="SetComputeLogDeterminant" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Output the point array LogDeterminant.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeJacobianArray" command="SetComputeJacobian" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Output the point array Jacobian.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MeasuresOutputPrecision" command="SetOutputPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single" />
          <Entry value="1" text="Double" />
        </EnumerationDomain>
        <Documentation>Float or double output arrays; the arithmetic is double either way.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="DeformCast" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="DeformationContourness" class="vtkDeformationContourness"
                 label="Deformation Contourness">
      <Documentation short_help="Contourness of a scalar volume: its silhouettes for one camera.">
        The CPU reference of the static-context mode (paper eq. 2): c = s |grad s| (1 -
        min(1, |n . e|))^kappa, bright where a boundary is seen edge-on, as the point array
        Contourness.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_scalars" attribute_type="point" number_of_components="1" />
        <Documentation>An image with a one-component point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="ContournessScalars" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_scalars">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The scalar whose contours are wanted.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="ContournessCameraPosition" command="SetCameraPosition"
                            number_of_elements="3" default_values="0 0 1">
        <Documentation>Camera position in physical coordinates (perspective).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContournessViewDirection" command="SetViewDirection"
                            number_of_elements="3" default_values="0 0 -1">
        <Documentation>Direction the camera looks in (parallel projection).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ContournessParallelProjection" command="SetParallelProjection"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Parallel projection: the eye vector is -ViewDirection everywhere.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ContournessSharpness" command="SetSharpness"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1" max="1000" />
        <Documentation>The exponent kappa: higher is thinner.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="DeformCast" />
      </Hints>
    </SourceProxy>

    <!-- Three input ports: the field (0) and the optional Mask (1) and
         Labels (2). port_index makes the command SetInputConnection(port,
         ...); null_on_empty disconnects the port when the property is
         emptied; the Optional hint (ParaView 5.11 to 6.1, as their
         statistics filters' ModelInput) spares the input dialog. -->
    <SourceProxy name="DeformationStatistics" class="vtkDeformationStatistics"
                 label="Deformation Statistics">
      <Documentation short_help="The evaluation numbers of a displacement field, whole and per label, as a table.">
        The numbers registration evaluations report (det J, folds, non-diffeomorphic
        volume, SDlogJ, volume change), each defined as its reference computes it: the
        README's section "Evaluation numbers". The displacement is the field's active point
        vectors, else its first 3-component point array, in physical units. Rows: the whole
        field, or the Mask where there is one (region "whole" or "mask", label -1), then
        one per nonzero value N of Labels, in increasing order (region "label N", label N,
        within the mask). Columns: voxels and volume_mm3, the region's voxels and their
        volume (the grid's physical unit cubed); det_min, det_max, det_mean, det_std,
        det_p01, det_p50, det_p99, det J by Deformation Measures' central differences (h =
        1) over its finite values (std with divisor n, percentiles as numpy's default);
        folds_central(_percent), the voxels with det J &lt;= 0 or not finite;
        folds_digital(_percent), those where any of the ten digital stencils of Liu et al.
        (IJCV 2024) is &lt;= 0; ndv, ndv_mm3, ndv_percent, their non-diffeomorphic volume
        in voxels, in volume and in percent; sdlogj, the standard deviation of ln det J
        over the finite det J &gt; 0, and sdlogj_excluded, the voxels left out; sdlogj_l2r,
        Learn2Reg's SDlogJ, the standard deviation of log(clip(det J + 3, 1e-9, 1e9)) with
        det J from zero-padded central differences in voxel units, over the voxels at
        least 2 from every face; volume_change_mm3 and volume_change_percent, the sum of
        (det J - 1) times the voxel volume and 100 times the mean of det J - 1 (+ grew, -
        shrank); nonfinite, the voxels whose det J is not finite (left out of det_* and
        volume_change_*). Percentages are of the region's voxels; a region without voxels
        has 0 counts and NaN elsewhere. Distributed, every rank is given the whole field,
        mask and label map, and the first rank's table holds the rows, the others' only
        the columns: the numbers are the whole field's, each row once.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_vectors" attribute_type="point" number_of_components="3" />
        <Documentation>The displacement field: an image with a 3-component point array u(x), x + u(x) in the moving image.</Documentation>
      </InputProperty>
      <InputProperty name="Mask" command="SetInputConnection" port_index="1" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_scalars" attribute_type="point" number_of_components="1" />
        <Hints>
          <Optional />
        </Hints>
        <Documentation>Optional: an image whose active point scalars (one component, whole numbers) are nonzero where the statistics are taken. On another grid it is resampled nearest-neighbour onto the field's (0 outside it).</Documentation>
      </InputProperty>
      <InputProperty name="Labels" command="SetInputConnection" port_index="2" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_scalars" attribute_type="point" number_of_components="1" />
        <Hints>
          <Optional />
        </Hints>
        <Documentation>Optional: a label map, an image whose active point scalars (one component, whole numbers) name a structure by each nonzero value, one row per value. On another grid it is resampled nearest-neighbour onto the field's (0 outside it).</Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="DeformCast" />
        <Visibility replace_input="0" />
        <View type="SpreadSheetView" />
      </Hints>
    </SourceProxy>
    <!-- Two inputs: Anatomy (port 0) and Field (port 1); the hints show the
         pair with the image representations, as Deformation Volume. -->
    <SourceProxy name="DeformationAnatomyFieldPair" class="vtkDeformationAnatomyFieldPair"
                 label="DeformCast Anatomy And Field">
      <Documentation short_help="The anatomy and its deformation field, each on its own grid, drawn together by the Deformation Volume.">
        Pairs an anatomy image (the scalar context) with a displacement field (a field
        reader's or a transform reader's output) without resampling either: the output is a
        multiblock of two images, Anatomy and Field, on their own origins, spacings and
        direction matrices. Shown as Deformation Volume, colour by the anatomy's array:
        the rays cover both boxes and each image is read on its own grid. A transform the
        Field names is drawn exactly where it can be. Distributed, every rank holds both
        images whole and draws its slab of the boxes' union.
      </Documentation>
      <InputProperty name="Anatomy" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_scalars" attribute_type="point" />
        <Documentation>The anatomy: an image whose point array is drawn as the scalar context.</Documentation>
      </InputProperty>
      <InputProperty name="Field" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_vectors" attribute_type="point" number_of_components="3" />
        <Documentation>The displacement field: an image with a 3-component point array u(x) in physical units.</Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="DeformCast" />
        <Visibility replace_input="2" />
        <Representation view="RenderView" type="UniformGridRepresentation" />
        <RepresentationType view="RenderView" type="Deformation Volume" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="deformcast_properties">
    <!-- Every parameter of vtkDeformationVolumeProperty, in the groups of the
         representation's panel (see the Extension below). -->
    <Proxy name="DeformationVolumeProperty" class="vtkDeformationVolumeProperty"
           processes="client|renderserver|dataserver">
      <Documentation>The Deformation Volume's parameters.</Documentation>
      <!-- Focus -->
      <IntVectorProperty name="FocusMeasure" command="SetFocusMeasure" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Growth" />
          <Entry value="1" text="Magnitude" />
        </EnumerationDomain>
        <Documentation>What the focus shows: Growth, the growth measure of the Jacobian (paper fig. 2b: shrinkage and growth in their own colours), or Magnitude, the length of the displacement (fig. 2a).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DerivativeMethod" command="SetDerivativeMethod" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="2" text="Analytic (Transforms), Else Central" />
          <Entry value="0" text="Central Differences" />
          <Entry value="1" text="Gaussian" />
        </EnumerationDomain>
        <Documentation>How the Jacobian is estimated: central differences at the scale DerivativeScale (free to change), Gaussian derivatives with DerivativeSigma (a measure texture computed once per sigma), or Analytic (the default), a transform's own where the input is one (the DeformCast Transform Reader's: a linear + B-spline chain exact at every sample, other chains at the measure texture's texels) and central differences where it is a field.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DerivativeScale" command="SetScale" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="1" max="1000" />
        <Documentation>Central-difference sample spacing h in voxels of the field (h &gt;= 1): larger h looks at coarser features.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DerivativeSigma" command="SetSigma" number_of_elements="3" default_values="1.0 1.0 1.0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1000 1000 1000" />
        <Documentation>Gaussian standard deviation per index axis of the field, in voxels (0 along an axis: central differences at h = 1 there); the kernels reach 3 sigma.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BSplineFiltering" command="SetBSplineFiltering" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>With an exact cubic B-spline, read its coefficients by the GPU's trilinear filtering (24 reads a sample instead of 64); most GPUs keep 8 bits of the filtering weights.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReverseSemantics" command="SetReverseSemantics" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Negate growth: read the field as mapping moving to fixed instead of fixed to moving.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GrowthColor" panel_widget="color_selector" command="SetGrowthColor" number_of_elements="3" default_values="0.2 0.4 1.0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Colour where the volume grows (g &gt; 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShrinkageColor" panel_widget="color_selector" command="SetShrinkageColor" number_of_elements="3" default_values="1.0 0.85 0.1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Colour where the volume shrinks (g &lt; 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MagnitudeColor" panel_widget="color_selector" command="SetMagnitudeColor" number_of_elements="3" default_values="1.0 0.55 0.1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Colour of the Magnitude focus.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LimbDarkening" command="SetLimbDarkening" number_of_elements="1" default_values="0.6">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Rim darkening strength (paper 3.4): feature rims darken where their transfer function is soft; 0 compiles it out.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ShowFolds" command="SetShowFolds" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Draw folding (det J &lt;= 0) and non-finite input in FoldColor.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FoldCriterion" command="SetFoldCriterion" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Central" />
          <Entry value="1" text="Digital" />
        </EnumerationDomain>
        <Documentation>What a fold is: det J &lt;= 0 by the focus's derivatives (Central), or a voxel that any of the ten finite-difference stencils of Liu et al. (IJCV 2024) folds (Digital), which also sees a voxel moving against both its neighbours; central differences cannot. README: Evaluation numbers.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FoldColor" panel_widget="color_selector" command="SetFoldColor" number_of_elements="3" default_values="1.0 0.0 1.0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Colour of folds.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FoldOpacity" command="SetFoldOpacity" number_of_elements="1" default_values="0.8">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Opacity per unit length of folds.</Documentation>
      </DoubleVectorProperty>
      <ProxyProperty name="GrowthOpacityFunction" command="SetGrowthOpacity" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions" />
        </ProxyGroupDomain>
        <Documentation>Opacity per unit length as a function of |g| on [0, 1] (a piecewise function proxy, e.g. CreatePiecewiseFunction); none: 0 below 0.1, rising to 0.5 at 0.3.</Documentation>
      </ProxyProperty>
      <ProxyProperty name="MagnitudeOpacityFunction" command="SetMagnitudeOpacity" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions" />
        </ProxyGroupDomain>
        <Documentation>Opacity per unit length as a function of |u| in physical units (a piecewise function proxy); none: a ramp from 30% to 100% of the field's largest |u|.</Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="DeformationOpacityUnitDistance" command="SetOpacityUnitDistance" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="1e-06" max="1000000.0" />
        <Documentation>Ray length over which the deformation opacities apply, in physical units.</Documentation>
      </DoubleVectorProperty>
      <!-- Static context -->
      <IntVectorProperty name="StaticContext" command="SetStaticContext" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Contours of the scalar (the colour array) where its boundaries are seen edge-on (paper fig. 3b). Needs a scalar array besides the field.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ContourSharpness" command="SetContourSharpness" number_of_elements="1" default_values="8.0">
        <DoubleRangeDomain name="range" min="1" max="1000" />
        <Documentation>Contourness exponent kappa: higher is thinner.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContourColor" panel_widget="color_selector" command="SetContourColor" number_of_elements="3" default_values="0.1 0.1 0.1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Colour of the contours.</Documentation>
      </DoubleVectorProperty>
      <ProxyProperty name="ContourOpacityFunction" command="SetContourOpacity" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions" />
        </ProxyGroupDomain>
        <Documentation>Opacity per unit length as a function of contourness (a piecewise function proxy); none: 0 below 0.01, rising to 0.3 at 0.05.</Documentation>
      </ProxyProperty>
      <IntVectorProperty name="ScalarTransferFunction" command="SetScalarTransferFunction" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Also draw the scalar with the representation's own colour and opacity transfer functions, composited after the deformation's sample.</Documentation>
      </IntVectorProperty>
      <!-- Dynamic context -->
      <DoubleVectorProperty name="Morph" command="SetMorph" number_of_elements="1" default_values="0.0">
        <DoubleRangeDomain name="range" min="-1000" max="1000" />
        <Documentation>The morph's t: the context is sampled at p + t u(p); outside [0, 1] it exaggerates the deformation.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Overlay" command="SetOverlay" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Overlay the contours deformed to t = OverlayMorph in OverlayColor.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="OverlayMorph" command="SetOverlayMorph" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="-1000" max="1000" />
        <Documentation>The overlay's t1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OverlayColor" panel_widget="color_selector" command="SetOverlayColor" number_of_elements="3" default_values="0.9 0.3 0.1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Colour of the overlaid deformed contours.</Documentation>
      </DoubleVectorProperty>
      <!-- Texture -->
      <IntVectorProperty name="Smear" command="SetSmear" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Smeared spot noise along u as dynamic context on the volume (paper fig. 3c), lit as lines along u.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmearLength" command="SetSmearLength" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>The smear's lambda runs over [0, SmearLength], in units of u.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmearSamples" command="SetSmearSamples" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>Values of lambda sampled along the smear.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmearSeed" command="SetSmearSeed" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="2147483647" />
        <Documentation>Seed of the spot noise.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmearDensity" command="SetSmearDensity" number_of_elements="1" default_values="0.004">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Noise spots per noise texel (a cube of half the field's smallest spacing).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmearColor" panel_widget="color_selector" command="SetSmearColor" number_of_elements="3" default_values="0.35 0.45 0.3">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Colour of the smear.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmearOpacity" command="SetSmearOpacity" number_of_elements="1" default_values="0.6">
        <DoubleRangeDomain name="range" min="0" max="1000000.0" />
        <Documentation>Opacity per unit length of the smear at full noise.</Documentation>
      </DoubleVectorProperty>
      <!-- Interest -->
      <DoubleVectorProperty name="FocusInterest" command="SetFocusInterest" number_of_elements="2" default_values="0.1 0.3">
        <DoubleRangeDomain name="range" min="0 0" max="1000000.0 1000000.0" />
        <Documentation>Interest ramp (a, b) of the focus on |g| (|u| for Magnitude): 0 below a, 1 above b.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StaticContextInterest" command="SetStaticContextInterest" number_of_elements="2" default_values="0.01 0.05">
        <DoubleRangeDomain name="range" min="0 0" max="1000000.0 1000000.0" />
        <Documentation>Interest ramp (a, b) of the static context on contourness.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DynamicContextInterest" command="SetDynamicContextInterest" number_of_elements="2" default_values="0.5 2.0">
        <DoubleRangeDomain name="range" min="0 0" max="1000000.0 1000000.0" />
        <Documentation>Interest ramp (a, b) of the dynamic context (overlay, smear) on |u|, physical units.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FocusWeight" command="SetFocusWeight" number_of_elements="1" default_values="0.8">
        <DoubleRangeDomain name="range" min="0" max="1000000.0" />
        <Documentation>Weight of the focus: per sample the mode of highest weight times interest shows.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StaticContextWeight" command="SetStaticContextWeight" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="1000000.0" />
        <Documentation>Weight of the static context.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DynamicContextWeight" command="SetDynamicContextWeight" number_of_elements="1" default_values="0.6">
        <DoubleRangeDomain name="range" min="0" max="1000000.0" />
        <Documentation>Weight of the dynamic context.</Documentation>
      </DoubleVectorProperty>
      <!-- Texture and lighting -->
      <IntVectorProperty name="Stripes" command="SetStripes" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Stripes along u on the focus's surfaces (paper 3.5, fig. 6): u projected onto the axis-aligned plane closest to the surface's tangent plane, fixed to the anatomy as the camera moves.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StripeWidth" command="SetStripeWidth" number_of_elements="1" default_values="2.0">
        <DoubleRangeDomain name="range" min="0.000001" max="1000000.0" />
        <Documentation>Width of a stripe, and of the gap after it, in physical units.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StripeColoring" command="SetStripeColoring" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Fixed colour" />
          <Entry value="1" text="Angle to the surface" />
          <Entry value="2" text="Magnitude" />
        </EnumerationDomain>
        <Documentation>What colours the stripes: StripeColor, or blue (low) to orange (high) by the angle between u and the surface (0 to 90 degrees) or by |u| (0 to StripeMagnitudeMaximum).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StripeColor" panel_widget="color_selector" command="SetStripeColor" number_of_elements="3" default_values="0.1 0.1 0.1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>The stripes' fixed colour.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StripeMagnitudeMaximum" command="SetStripeMagnitudeMaximum" number_of_elements="1" default_values="0.0">
        <DoubleRangeDomain name="range" min="0" max="1000000000000.0" />
        <Documentation>|u| at the orange end of the magnitude colouring, physical units; 0 takes the field's largest |u|.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="DeformationLighting" command="SetLighting" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Phong lighting (paper 3.4) by the view's first light, on the focus (normal from its measure) and on the contours and overlay (normal from the scalar's gradient). Limb darkening is the cheap alternative.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DeformationAmbient" command="SetAmbient" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Ambient lighting coefficient.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DeformationDiffuse" command="SetDiffuse" number_of_elements="1" default_values="0.7">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Diffuse lighting coefficient.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DeformationSpecular" command="SetSpecular" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Specular lighting coefficient.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DeformationSpecularPower" command="SetSpecularPower" number_of_elements="1" default_values="20.0">
        <DoubleRangeDomain name="range" min="1" max="128" />
        <Documentation>Specular exponent.</Documentation>
      </DoubleVectorProperty>
      <!-- Performance -->
      <IntVectorProperty name="EmptySpaceSkipping" command="SetEmptySpaceSkipping" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Rays jump over blocks where the focus can show nothing (the focus alone; with contours or VTK's transfer functions the scalar may show anywhere).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GrowthStorage" command="SetGrowthStorage" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="Live" />
          <Entry value="2" text="Float Texture" />
          <Entry value="3" text="Half Texture" />
        </EnumerationDomain>
        <Documentation>Where growth comes from: a texture of det J - 1 computed once per scale (Half Texture, what Automatic takes; Float Texture, twice the memory), or central differences of the field at every sample (Live, what Automatic takes while the scale is dragged). Gaussian derivatives always read a texture. README: What the frame computes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScalarGradientStorage" command="SetScalarGradientStorage" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="Live" />
          <Entry value="2" text="Texture" />
        </EnumerationDomain>
        <Documentation>Where the contours read the scalar and its gradient: a texture built once per scalar and context range (Texture; Automatic where it fits the GPU memory budget), or seven fetches of VTK's scalar at every sample (Live).</Documentation>
      </IntVectorProperty>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="representations">
    <RepresentationProxy name="DeformationVolumeRepresentation"
                         class="vtkDeformationVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation>
        The image volume representation drawn with vtkDeformationVolumeMapper: the
        displacement field (DeformationField) as focus, the colour array, if any, as the
        scalar context.
      </Documentation>
      <!-- The base's Input, redefined (override) with the field's domain. -->
      <!-- Composite data only as the pair of DeformCast Anatomy And Field:
           the representation refuses other trees with a message. -->
      <InputProperty name="Input" command="SetInputConnection" override="1">
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array_any" attribute_type="any" />
        <InputArrayDomain name="input_vectors" attribute_type="point" number_of_components="3" />
        <Documentation>An image holding the displacement field and optionally the scalar, or the pair of DeformCast Anatomy And Field.</Documentation>
      </InputProperty>
      <StringVectorProperty name="DeformationField" command="SetFieldArray"
                            number_of_elements="5" element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Vectors" input_domain_name="input_vectors">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The displacement field: a 3-component point array in physical units.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="DerivativeInUse" command="GetDerivativeDescription"
                            information_only="1">
        <SimpleStringInformationHelper />
        <Documentation>How the last frame took the focus's derivatives: exact at every sample (a transform's linear + B-spline chain), exact at a measure texture's texels, central differences or Gaussian.</Documentation>
      </StringVectorProperty>
      <SubProxy command="SetDeformationProperty">
        <Proxy name="DeformationVolumeProperty" proxygroup="deformcast_properties"
               proxyname="DeformationVolumeProperty" />
        <ExposedProperties>
        <Property name="FocusMeasure" />
        <Property name="DerivativeMethod" />
        <Property name="DerivativeScale" />
        <Property name="DerivativeSigma" />
        <Property name="BSplineFiltering" />
        <Property name="ReverseSemantics" />
        <Property name="GrowthColor" />
        <Property name="ShrinkageColor" />
        <Property name="MagnitudeColor" />
        <Property name="LimbDarkening" />
        <Property name="ShowFolds" />
        <Property name="FoldCriterion" />
        <Property name="FoldColor" />
        <Property name="FoldOpacity" />
        <Property name="GrowthOpacityFunction" />
        <Property name="MagnitudeOpacityFunction" />
        <Property name="DeformationOpacityUnitDistance" />
        <Property name="StaticContext" />
        <Property name="ContourSharpness" />
        <Property name="ContourColor" />
        <Property name="ContourOpacityFunction" />
        <Property name="ScalarTransferFunction" />
        <Property name="Morph" />
        <Property name="Overlay" />
        <Property name="OverlayMorph" />
        <Property name="OverlayColor" />
        <Property name="Smear" />
        <Property name="SmearLength" />
        <Property name="SmearSamples" />
        <Property name="SmearSeed" />
        <Property name="SmearDensity" />
        <Property name="SmearColor" />
        <Property name="SmearOpacity" />
        <Property name="FocusInterest" />
        <Property name="StaticContextInterest" />
        <Property name="DynamicContextInterest" />
        <Property name="FocusWeight" />
        <Property name="StaticContextWeight" />
        <Property name="DynamicContextWeight" />
        <Property name="Stripes" />
        <Property name="StripeWidth" />
        <Property name="StripeColoring" />
        <Property name="StripeColor" />
        <Property name="StripeMagnitudeMaximum" />
        <Property name="DeformationLighting" />
        <Property name="DeformationAmbient" />
        <Property name="DeformationDiffuse" />
        <Property name="DeformationSpecular" />
        <Property name="DeformationSpecularPower" />
        <Property name="EmptySpaceSkipping" />
        <Property name="GrowthStorage" />
        <Property name="ScalarGradientStorage" />
        </ExposedProperties>
      </SubProxy>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <Documentation>Adds "Deformation Volume" to the representations of images.</Documentation>
      <RepresentationType subproxy="DeformationVolumeRepresentation" text="Deformation Volume" />
      <SubProxy>
        <Proxy name="DeformationVolumeRepresentation" proxygroup="representations"
               proxyname="DeformationVolumeRepresentation" />
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Representation" />
        </ShareProperties>
        <ExposedProperties>
          <!-- One group per mode; a new mode is one more PropertyGroup here and
               its properties in DeformationVolumeProperty above. -->
          <PropertyGroup label="Deformation: Field">
            <Property name="DeformationField" />
            <Property name="DerivativeInUse" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Deformation Volume" />
            </Hints>
          </PropertyGroup>
            <PropertyGroup label="Deformation: Focus">
              <Property name="FocusMeasure" />
              <Property name="DerivativeMethod" />
              <Property name="DerivativeScale" />
              <Property name="DerivativeSigma" panel_visibility="advanced" />
              <Property name="BSplineFiltering" panel_visibility="advanced" />
              <Property name="ReverseSemantics" />
              <Property name="GrowthColor" />
              <Property name="ShrinkageColor" />
              <Property name="MagnitudeColor" />
              <Property name="LimbDarkening" panel_visibility="advanced" />
              <Property name="ShowFolds" />
              <Property name="FoldCriterion" />
              <Property name="FoldColor" panel_visibility="advanced" />
              <Property name="FoldOpacity" panel_visibility="advanced" />
              <Property name="GrowthOpacityFunction" panel_visibility="never" />
              <Property name="MagnitudeOpacityFunction" panel_visibility="never" />
              <Property name="DeformationOpacityUnitDistance" panel_visibility="advanced" />
              <Hints>
                <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Deformation Volume" />
              </Hints>
            </PropertyGroup>
            <PropertyGroup label="Deformation: Static context">
              <Property name="StaticContext" />
              <Property name="ContourSharpness" />
              <Property name="ContourColor" />
              <Property name="ContourOpacityFunction" panel_visibility="never" />
              <Property name="ScalarTransferFunction" panel_visibility="advanced" />
              <Hints>
                <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Deformation Volume" />
              </Hints>
            </PropertyGroup>
            <PropertyGroup label="Deformation: Dynamic context">
              <Property name="Morph" />
              <Property name="Overlay" />
              <Property name="OverlayMorph" />
              <Property name="OverlayColor" />
              <Hints>
                <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Deformation Volume" />
              </Hints>
            </PropertyGroup>
            <PropertyGroup label="Deformation: Texture">
              <Property name="Smear" />
              <Property name="SmearLength" />
              <Property name="SmearSamples" panel_visibility="advanced" />
              <Property name="SmearSeed" panel_visibility="advanced" />
              <Property name="SmearDensity" panel_visibility="advanced" />
              <Property name="SmearColor" />
              <Property name="SmearOpacity" />
              <Hints>
                <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Deformation Volume" />
              </Hints>
            </PropertyGroup>
            <PropertyGroup label="Deformation: Texture and lighting">
              <Property name="Stripes" />
              <Property name="StripeWidth" />
              <Property name="StripeColoring" />
              <Property name="StripeColor" />
              <Property name="StripeMagnitudeMaximum" panel_visibility="advanced" />
              <Property name="DeformationLighting" />
              <Property name="DeformationAmbient" panel_visibility="advanced" />
              <Property name="DeformationDiffuse" panel_visibility="advanced" />
              <Property name="DeformationSpecular" panel_visibility="advanced" />
              <Property name="DeformationSpecularPower" panel_visibility="advanced" />
              <Hints>
                <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Deformation Volume" />
              </Hints>
            </PropertyGroup>
            <PropertyGroup label="Deformation: Performance">
              <Property name="EmptySpaceSkipping" panel_visibility="advanced" />
              <Property name="GrowthStorage" panel_visibility="advanced" />
              <Property name="ScalarGradientStorage" panel_visibility="advanced" />
              <Hints>
                <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Deformation Volume" />
              </Hints>
            </PropertyGroup>
            <PropertyGroup label="Deformation: Interest">
              <Property name="FocusInterest" />
              <Property name="StaticContextInterest" />
              <Property name="DynamicContextInterest" />
              <Property name="FocusWeight" panel_visibility="advanced" />
              <Property name="StaticContextWeight" panel_visibility="advanced" />
              <Property name="DynamicContextWeight" panel_visibility="advanced" />
              <Hints>
                <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Deformation Volume" />
              </Hints>
            </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
