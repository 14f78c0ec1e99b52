# The package deformcast for Debian's /usr/bin/python3 with python3-vtk9:
# the module's classes as VTK's own Python modules wrap theirs, in
#   build/lib/python3.X/site-packages/deformcast   (build tree)
#   PREFIX/lib/python3.X/site-packages/deformcast  (cmake --install)
vtk_module_python_default_destination(deformcast_python_destination)

vtk_module_wrap_python(
  MODULES             DeformCast::DeformCast
  TARGET              DeformCast::Python
  PYTHON_PACKAGE      deformcast
  MODULE_DESTINATION  "${deformcast_python_destination}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${deformcast_cmake_destination}"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF)

# The extension module finds libDeformCast from the install tree too:
# lib/python3.X/site-packages/deformcast -> lib.
set_target_properties(DeformCastPython PROPERTIES
  INSTALL_RPATH "$ORIGIN/../../..")

# The package's __init__.py: copied into the build tree so that the build
# tree imports as the install tree does.
set(deformcast_python_package_dir "${CMAKE_BINARY_DIR}/${deformcast_python_destination}/deformcast")
configure_file(deformcast/__init__.py "${deformcast_python_package_dir}/__init__.py" COPYONLY)
install(FILES deformcast/__init__.py DESTINATION "${deformcast_python_destination}/deformcast")
