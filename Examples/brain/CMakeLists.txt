# The brain example (paper fig. 7): WarpBrain makes the two scans, brain.sh
# registers them with elastix and renders the field with deformcast.
add_executable(WarpBrain WarpBrain.cxx)
target_link_libraries(WarpBrain PRIVATE DeformCast::DeformCast
  VTK::CommonCore VTK::CommonDataModel)
