"""DeformCast for VTK's Python: direct volume rendering of deformation fields
(Busking, Botha & Post, EuroVis 2009) inside VTK's GPU ray caster, with the
CPU reference filters.

    import deformcast
    source = deformcast.vtkSyntheticDeformationSource()
    source.SetPreset("fig2")
    mapper = deformcast.vtkDeformationVolumeMapper()
    mapper.SetFieldInputConnection(source.GetOutputPort())

The classes are those of the C++ module DeformCast::DeformCast, with the
same names and methods; they mix with vtkmodules' classes (python3-vtk9).
deformcast.__version__ is the version `deformcast --version` prints.
"""
from .DeformCast import *

__version__ = vtkDeformationVersion.GetVersion()
