// Unlit points and lines: colour, camera z, id; the attribute target gets zeros.
#version 330 core
in vec3 fColor;
in float fCameraZ;

uniform int objectId;
uniform int roundPoints;
uniform int useUniformColor;
uniform vec3 uniformColor;

layout(location = 0) out vec4 outColor;
layout(location = 1) out float outCameraZ;
layout(location = 2) out int outId;
layout(location = 3) out vec4 outAttribute;

void main() {
  if (roundPoints != 0) {
    vec2 d = gl_PointCoord - vec2(0.5);
    if (dot(d, d) > 0.25) discard;
  }
  outColor = vec4(useUniformColor != 0 ? uniformColor : fColor, 1.0);
  outCameraZ = fCameraZ;
  outId = objectId;
  outAttribute = vec4(0.0);
}
