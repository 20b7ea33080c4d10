// Wide lines as screen-space quads: core profiles need not support glLineWidth above 1.
// Segments are first clipped at the near plane, since the widening divides by clip w.
#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

in vec3 vColor[];
in vec4 vPositionCamera[];

uniform mat4 projection;
uniform vec2 viewportSize;
uniform float lineWidth;

out vec3 fColor;
out float fCameraZ;

void main() {
  vec4 p0 = vPositionCamera[0], p1 = vPositionCamera[1];
  vec3 c0 = vColor[0], c1 = vColor[1];
  vec4 q0 = projection * p0, q1 = projection * p1;
  float d0 = q0.z + q0.w, d1 = q1.z + q1.w;  // >= 0 in front of the near plane
  if (d0 < 0.0 && d1 < 0.0) return;
  if (d0 < 0.0) {
    float t = d0 / (d0 - d1);
    p0 = mix(p0, p1, t); q0 = mix(q0, q1, t); c0 = mix(c0, c1, t);
  } else if (d1 < 0.0) {
    float t = d1 / (d1 - d0);
    p1 = mix(p1, p0, t); q1 = mix(q1, q0, t); c1 = mix(c1, c0, t);
  }
  vec2 s0 = q0.xy / q0.w * 0.5 * viewportSize, s1 = q1.xy / q1.w * 0.5 * viewportSize;
  vec2 direction = s1 - s0;
  if (dot(direction, direction) < 1e-12) direction = vec2(1.0, 0.0);
  vec2 offsetPx = normalize(vec2(-direction.y, direction.x)) * 0.5 * lineWidth;
  vec2 offsetNdc = offsetPx / (0.5 * viewportSize);

  fColor = c0; fCameraZ = p0.z;
  gl_Position = vec4(q0.xy + offsetNdc * q0.w, q0.zw); EmitVertex();
  gl_Position = vec4(q0.xy - offsetNdc * q0.w, q0.zw); EmitVertex();
  fColor = c1; fCameraZ = p1.z;
  gl_Position = vec4(q1.xy + offsetNdc * q1.w, q1.zw); EmitVertex();
  gl_Position = vec4(q1.xy - offsetNdc * q1.w, q1.zw); EmitVertex();
  EndPrimitive();
}
