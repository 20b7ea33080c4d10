// glTF 2.0 export through tinygltf of a GltfScene (core/io/gltf_scene.h), self-contained:
// `.glb` (binary, one buffer in the BIN chunk) or `.gltf` (JSON with the buffer as a base64 data
// URI). Meshes get POSITION (with min/max), NORMAL (normalised) when present, COLOR_0 when present,
// and uint32 indices; point clouds a POINTS primitive; lines a LINES primitive with COLOR_0.
// Materials: meshes a white, fully rough, non-metallic PBR material (COLOR_0 shows as is under
// light), points and lines an unlit one (KHR_materials_unlit) so they show their colour exactly.
#pragma once
#include <filesystem>
#include <string>

#include "core/io/gltf_scene.h"

namespace dtf {

// Atomic write; the format follows the extension (.glb or .gltf, any case). Throws InputError
// naming the file for another extension, an unwritable folder, triangle or segment indices out of
// range, attribute counts that differ from the vertex count, or non-finite coordinates.
void exportGltf(const std::filesystem::path& file, const GltfScene& scene);

// The file's bytes without writing it (the viewer and tests use this). `where` names it in errors.
std::string gltfBytes(const GltfScene& scene, bool binary, const std::string& where = "glTF export");

}  // namespace dtf
