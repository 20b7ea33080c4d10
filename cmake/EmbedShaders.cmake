# Turns GLSL files into a generated C++ source so no binary needs a working directory to find them.
# dtf_embed_shaders(OUT_VAR file1.glsl file2.glsl ...) sets OUT_VAR to the generated .cpp, which
# defines dtf::render::embeddedShaderSource(name) (see render/shader_sources.h).
function(dtf_embed_shaders out_var)
  set(generated ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
  # A CMake list (;-separated) would split the shell command: pass the files |-separated.
  string(REPLACE ";" "|" shader_files "${ARGN}")
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${generated} -DSHADERS=${shader_files}
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    DEPENDS ${ARGN} ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    COMMENT "Embedding shaders"
    VERBATIM)
  set(${out_var} ${generated} PARENT_SCOPE)
endfunction()
