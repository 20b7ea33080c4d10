// Point clouds: one square (or round) sprite of pointSize pixels per point, unlit.
#version 330 core
layout(location = 0) in vec3 position;
layout(location = 2) in vec3 color;

uniform mat4 modelToCamera;
uniform mat4 projection;
uniform float pointSize;

out vec3 fColor;
out float fCameraZ;

void main() {
  vec4 p = modelToCamera * vec4(position, 1.0);
  fColor = color;
  fCameraZ = p.z;
  gl_PointSize = pointSize;
  gl_Position = projection * p;
}
