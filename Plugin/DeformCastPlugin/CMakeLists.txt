# The module (the repository's Module/) and the representation (Plugin/
# Representation/), wrapped for ParaView's server manager, with the proxies
# of DeformCast.xml.
paraview_add_plugin(DeformCastPlugin
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES
    DeformCast::DeformCast
    DeformCast::ParaViewRepresentation
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/../../Module/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Representation/vtk.module"
  SERVER_MANAGER_XML DeformCast.xml
  XML_DOCUMENTATION OFF)
