# shaders_cpu: shaders as plain C++ types, header-only, over raster.
add_library(shaders_cpu INTERFACE)
target_link_libraries(shaders_cpu INTERFACE raster)

# The pipeline of each shader, compiled once (docs/build.md): rendu_pipelines() writes, for a family of shader types,
# one file per part of the pipeline, so that ninja spreads the parts over the cores and a change to one shader
# rebuilds its family alone:
#   hot       prepare_draw and the hot path (halfspace, depth, perspective) for baseline x86-64;
#   teaching  the handout's scanline rasterizer, and depth off or affine varyings on either (raster/switches.h);
#   avx2      the hot path's back end again, flattened and compiled for AVX2 (a tree with RENDU_AVX2 off has none).
# Everything that draws links the library these files go into; a shader that no list names fails to link.
# rendu_pipelines(<target> <family> [NAMESPACE <ns>] HEADERS <header>... TYPES <type>...): the types are written
# as C++ inside `using namespace <ns>;` (shaders by default).
function(rendu_pipelines target family)
  cmake_parse_arguments(P "" "NAMESPACE" "HEADERS;TYPES" ${ARGN})
  if(NOT P_NAMESPACE)
    set(P_NAMESPACE shaders)
  endif()
  set(parts hot teaching)
  if(RENDU_AVX2)
    list(APPEND parts avx2)
  endif()
  set(macro_hot RENDU_PIPELINE)
  set(macro_teaching RENDU_PIPELINE_TEACHING)
  set(macro_avx2 RENDU_PIPELINE_AVX2)
  foreach(part IN LISTS parts)
    set(text "// Written by rendu_pipelines() in shaders_cpu/CMakeLists.txt: the ${part} part of the ${family} pipelines.\n")
    string(APPEND text "#include \"raster/draw_job.h\"\n")
    foreach(header IN LISTS P_HEADERS)
      string(APPEND text "#include \"${header}\"\n")
    endforeach()
    string(APPEND text "\nusing namespace ${P_NAMESPACE};\n")
    string(APPEND text "\n")
    foreach(type IN LISTS P_TYPES)
      string(APPEND text "${macro_${part}}(${type})\n")
    endforeach()
    set(file "${CMAKE_CURRENT_BINARY_DIR}/pipelines/${family}_${part}.cpp")
    file(CONFIGURE OUTPUT "${file}" CONTENT "${text}" @ONLY)   # rewritten only when it changes
    target_sources(${target} PRIVATE "${file}")
  endforeach()
endfunction()

add_library(shader_pipelines STATIC)
target_link_libraries(shader_pipelines PUBLIC shaders_cpu PRIVATE rendu_warnings)
# Every file of it parses the pipeline's headers: once, in a precompiled header. The shaders' headers stay out of it,
# so that a change to one shader rebuilds its family alone.
target_precompile_headers(shader_pipelines PRIVATE "${PROJECT_SOURCE_DIR}/raster/draw_job.h")

rendu_pipelines(shader_pipelines unlit HEADERS shaders_cpu/unlit.h
                TYPES "UnlitShader<Albedo::Uniform>" "UnlitShader<Albedo::VertexColor>")
rendu_pipelines(shader_pipelines flat HEADERS shaders_cpu/flat.h
                TYPES "FlatShader<Albedo::Uniform>" "FlatShader<Albedo::VertexColor>")
rendu_pipelines(shader_pipelines gouraud HEADERS shaders_cpu/gouraud.h
                TYPES "GouraudShader<Albedo::Uniform>" "GouraudShader<Albedo::VertexColor>")
rendu_pipelines(shader_pipelines phong HEADERS shaders_cpu/phong.h
                TYPES "PhongShader<Albedo::Uniform>" "PhongShader<Albedo::VertexColor>")
rendu_pipelines(shader_pipelines debug_views HEADERS shaders_cpu/debug_views.h
                TYPES NormalsShader DepthShader OverdrawShader)
rendu_pipelines(shader_pipelines visibility HEADERS shaders_cpu/visibility.h TYPES VisibilityShader)

# The textured shaders, a family per Sampling: level 0 (nearest or bilinear) and mipmapped (trilinear).
foreach(sampling Level0 Mipmapped)
  string(TOLOWER ${sampling} name)
  set(f Sampling::${sampling})
  rendu_pipelines(shader_pipelines textured_lit_${name} HEADERS shaders_cpu/textured.h
                  TYPES "TexturedGouraudShader<${f}>" "TexturedFlatShader<${f}>"
                        "TexturedUnlitShader<Albedo::Texture, ${f}>" "TexturedUnlitShader<Albedo::TextureVertexColor, ${f}>")
  rendu_pipelines(shader_pipelines textured_phong_${name} HEADERS shaders_cpu/textured.h
                  TYPES "TexturedPhongShader<Albedo::Texture, ${f}>" "TexturedPhongShader<Albedo::TextureVertexColor, ${f}>")
endforeach()
