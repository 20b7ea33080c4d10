// GLSL sources compiled into the binary from shaders/*.glsl at build time (cmake/EmbedShaders.cmake),
// so no program needs a working directory to find them.
#pragma once
#include <string>

namespace dtf::render {

// The text of shaders/<name>, e.g. embeddedShaderSource("mesh.vert.glsl"). Throws when unknown.
const std::string& embeddedShaderSource(const std::string& name);

}  // namespace dtf::render
