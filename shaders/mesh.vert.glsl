// Triangle meshes: positions to camera frame (OpenCV: +x right, +y down, +z forward), then the
// pinhole projection of render/pinhole_projection.h.
#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 color;
layout(location = 3) in vec3 extra;

uniform mat4 modelToCamera;
uniform mat3 normalToCamera;
uniform mat4 projection;

out vec3 vPositionCamera;
out vec3 vNormalCamera;
out vec3 vColor;
out vec3 vExtra;

void main() {
  vec4 p = modelToCamera * vec4(position, 1.0);
  vPositionCamera = p.xyz;
  vNormalCamera = normalToCamera * normal;
  vColor = color;
  vExtra = extra;
  gl_Position = projection * p;
}
