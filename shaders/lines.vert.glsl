// Line sets: endpoints to camera frame; lines.geom.glsl widens each segment in screen space.
#version 330 core
layout(location = 0) in vec3 position;
layout(location = 2) in vec3 color;

uniform mat4 modelToCamera;

out vec3 vColor;
out vec4 vPositionCamera;

void main() {
  vPositionCamera = modelToCamera * vec4(position, 1.0);
  vColor = color;
}
