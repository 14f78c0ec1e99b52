"""pvpython: the slice view registration users read, from ParaView's own
filters over DeformCast's measures: growth on an axial plane in a symmetric
diverging map, the plane's grid moved by u projected into the plane (Warp
By Vector), and arrows of the in-plane u (Glyph).

    pvpython slice_view.py OUT.png [FIELD]

FIELD: a displacement field ParaView reads (.vti, .mha, .nii, ...), LPS and
in mm; without it, the plugin's Synthetic Deformation (paper fig. 2). The
plugin is loaded from PV_PLUGIN_PATH (DeformCastPlugin), or from the file
DEFORMCAST_PLUGIN names. The plane is axial (normal +z, the patient's
superior), through the field's centre, seen radiologically: from the feet,
anterior up, the patient's right on the left.
"""
import os
import sys

# Debian's pvpython puts python3-vtk9's modules before PYTHONPATH, where
# ParaView's own (an unpacked python3-paraview) must win.
sys.path[:0] = [path for path in os.environ.get("PYTHONPATH", "").split(os.pathsep) if path]

from paraview import simple  # noqa: E402


def load_deformcast(namespace):
    plugin = os.environ.get("DEFORMCAST_PLUGIN")
    if plugin:
        simple.LoadPlugin(plugin, remote=False, ns=namespace)
    else:
        simple.LoadDistributedPlugin("DeformCastPlugin", remote=False, ns=namespace)


def slice_view(deformcast, field, view, grid_voxels=3, glyph_stride=3, glyph_scale=2.0):
    """Shows the slice view of @a field (a proxy with a Displacement point
    array) in @a view, with the plugin's proxies in the namespace
    @a deformcast (load_deformcast's); returns the proxies by name."""
    proxies = {}
    measures = deformcast["DeformationMeasures"](Input=field)
    measures.UpdatePipeline()
    information = measures.GetDataInformation()
    bounds = information.GetBounds()
    extent = information.GetExtent()
    spacing = [(bounds[2 * a + 1] - bounds[2 * a]) / max(1, extent[2 * a + 1] - extent[2 * a])
               for a in range(3)]
    # Through the voxels nearest the centre: the plane's values are the
    # field's own there, not interpolated between two planes.
    centre = [bounds[2 * a] + spacing[a] * round(0.5 * (extent[2 * a + 1] - extent[2 * a]))
              for a in range(3)]

    # Growth on the plane: ParaView's Slice of the measures.
    plane = simple.Slice(Input=measures)
    plane.SliceType = "Plane"
    plane.SliceType.Origin = centre
    plane.SliceType.Normal = [0.0, 0.0, 1.0]
    # u projected into the plane, for the grid and the arrows.
    in_plane = simple.Calculator(Input=plane)
    in_plane.ResultArrayName = "InPlane"
    in_plane.Function = "Displacement_X*iHat + Displacement_Y*jHat"
    shown = simple.Show(in_plane, view)
    simple.ColorBy(shown, ("POINTS", "Growth"))
    growth = simple.GetColorTransferFunction("Growth")
    growth.ApplyPreset("Cool to Warm", True)
    growth.RescaleTransferFunction(-0.5, 0.5)  # symmetric: g = 0 is white
    growth.AutomaticRescaleRangeMode = "Never"
    # The map's own colours, unshaded: a slice is a picture, not a surface.
    shown.Ambient = 1.0
    shown.Diffuse = 0.0
    bar = simple.GetScalarBar(growth, view)
    bar.Title = "growth g"
    bar.ComponentTitle = ""
    bar.WindowLocation = "Any Location"
    bar.Position = [0.8, 0.1]
    bar.RangeLabelFormat = "%-#.2f"
    bar.HorizontalTitle = 1
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    shown.SetScalarBarVisibility(view, True)

    # The grid: a coarser plane of the same field, its cells' edges moved by
    # the in-plane u.
    # One plane of nodes, every grid_voxels voxels in it, on voxels: u
    # there is the field's own.
    grid_plane = simple.ResampleToImage(Input=measures)
    nodes = [(extent[2 * a + 1] - extent[2 * a]) // grid_voxels + 1 for a in range(2)] + [1]
    grid_plane.UseInputBounds = 0
    grid_plane.SamplingBounds = sum(
        ([bounds[2 * a], bounds[2 * a] + (nodes[a] - 1) * grid_voxels * spacing[a]]
         for a in range(2)), []) + [centre[2], centre[2]]
    grid_plane.SamplingDimensions = nodes
    grid_in_plane = simple.Calculator(Input=grid_plane)
    grid_in_plane.ResultArrayName = "InPlane"
    grid_in_plane.Function = "Displacement_X*iHat + Displacement_Y*jHat"
    warped = simple.WarpByVector(Input=grid_in_plane)
    warped.Vectors = ["POINTS", "InPlane"]
    grid_shown = simple.Show(warped, view)
    grid_shown.SetRepresentationType("Wireframe")
    grid_shown.ColorArrayName = ["POINTS", ""]
    grid_shown.AmbientColor = grid_shown.DiffuseColor = [0.15, 0.15, 0.15]
    grid_shown.LineWidth = 1.0

    # Arrows of the in-plane u, every glyph_stride-th point, glyph_scale x |u|.
    arrows = simple.Glyph(Input=in_plane, GlyphType="Arrow")
    arrows.OrientationArray = ["POINTS", "InPlane"]
    arrows.ScaleArray = ["POINTS", "InPlane"]
    arrows.ScaleFactor = glyph_scale
    arrows.GlyphMode = "Every Nth Point"
    arrows.Stride = glyph_stride * glyph_stride * 8
    arrows_shown = simple.Show(arrows, view)
    arrows_shown.ColorArrayName = ["POINTS", ""]
    arrows_shown.AmbientColor = arrows_shown.DiffuseColor = [0.1, 0.1, 0.1]

    # Radiological axial: from the feet (-z), anterior (-y in LPS) up.
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0], centre[1], centre[2] - 4.0 * (bounds[5] - bounds[4] + 1.0)]
    view.CameraViewUp = [0.0, -1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.55 * (bounds[3] - bounds[2])
    proxies.update(measures=measures, plane=plane, in_plane=in_plane, warped=warped,
                   grid_in_plane=grid_in_plane, arrows=arrows)
    return proxies


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: pvpython slice_view.py OUT.png [FIELD]")
    namespace = globals()
    load_deformcast(namespace)
    if len(sys.argv) == 3:
        field = simple.OpenDataFile(sys.argv[2])
    else:
        field = namespace["SyntheticDeformation"](Preset="fig2")
    view = simple.CreateRenderView()
    view.ViewSize = [400, 320]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    slice_view(namespace, field, view)
    simple.Render(view)
    simple.SaveScreenshot(sys.argv[1], view, ImageResolution=[400, 320])
    print("wrote " + sys.argv[1])
