# glslang validates each file of Shaders/ as a fragment-shader translation
# unit: the file with everything it requires, after a stub that declares the
# names VTK's ray caster provides (RaycasterInterface.glsl).
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

add_executable(deformcast-shader-unit ShaderUnit.cxx)
target_link_libraries(deformcast-shader-unit PRIVATE DeformCast::DeformCast)

function (deformcast_add_glslang_test name expectation)
  add_test(NAME ${name}
    COMMAND "${CMAKE_COMMAND}"
      -DUNIT_TOOL=$<TARGET_FILE:deformcast-shader-unit>
      -DVALIDATOR=${GLSLANG_VALIDATOR}
      -DINTERFACE=${CMAKE_CURRENT_SOURCE_DIR}/RaycasterInterface.glsl
      -DUNIT=${CMAKE_CURRENT_BINARY_DIR}/${name}.frag
      -DEXPECT=${expectation}
      ${ARGN}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/ValidateUnit.cmake")
  set_tests_properties(${name} PROPERTIES LABELS "shader")
endfunction ()

file(GLOB shader_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/Shaders/*.glsl")
foreach (shader_file IN LISTS shader_files)
  get_filename_component(shader_name "${shader_file}" NAME)
  get_filename_component(shader_stem "${shader_file}" NAME_WE)
  deformcast_add_glslang_test(Glslang.${shader_stem} pass -DSHADER=${shader_name})
endforeach ()

# The check must be able to fail: a snippet with a type error is rejected.
deformcast_add_glslang_test(Glslang.RejectsBrokenSnippet fail
  -DSHADER=growth.glsl -DEXTRA=${CMAKE_CURRENT_SOURCE_DIR}/BrokenSnippet.glsl)

# Every variant the mapper can compose, as VTK compiles it: one frame each,
# captured and validated.
add_executable(deformcast-shader-variants DumpVariants.cxx)
target_link_libraries(deformcast-shader-variants PRIVATE
  DeformCast::DeformCast VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS deformcast-shader-variants MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
# In four shards, so that the suite's longest test runs on every core.
set(variant_shards 4)
math(EXPR last_shard "${variant_shards} - 1")
foreach (shard RANGE ${last_shard})
  add_test(NAME Glslang.ComposedVariants.${shard}of${variant_shards}
    COMMAND "${CMAKE_COMMAND}"
      -DDUMPER=$<TARGET_FILE:deformcast-shader-variants>
      -DVALIDATOR=${GLSLANG_VALIDATOR} -DSHARD=${shard} -DSHARDS=${variant_shards}
      -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/variants-${shard}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/ValidateVariants.cmake")
  # Mesa's softpipe compiles each of the tiny frames' shaders in a third
  # of llvmpipe's time (LLVM); where a Mesa has no softpipe it takes its default.
  set_tests_properties(Glslang.ComposedVariants.${shard}of${variant_shards}
    PROPERTIES LABELS "shader;render" ENVIRONMENT "GALLIUM_DRIVER=softpipe")
endforeach ()

deformcast_finish_test_folder()
