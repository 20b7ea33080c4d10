// One pass writes every target (render/render_targets.h): shaded colour, camera z in metres (exact:
// z is affine on a triangle, and perspective-correct interpolation reproduces it), the object id,
// and the mesh's per-vertex attribute, unlit (e.g. NOCS coordinates for the data generator).
#version 330 core
in vec3 vPositionCamera;
in vec3 vNormalCamera;
in vec3 vColor;
in vec3 vExtra;

uniform int objectId;
uniform int lit;
uniform int useUniformColor;
uniform vec3 uniformColor;

layout(location = 0) out vec4 outColor;
layout(location = 1) out float outCameraZ;
layout(location = 2) out int outId;
layout(location = 3) out vec4 outAttribute;

void main() {
  vec3 albedo = useUniformColor != 0 ? uniformColor : vColor;
  vec3 shaded = albedo;
  if (lit != 0) {
    // Two-sided: open or thin surfaces show their inside lit too.
    vec3 n = normalize(vNormalCamera);
    if (!gl_FrontFacing) n = -n;
    vec3 toEye = normalize(-vPositionCamera);
    // A key light above-left of the camera (-y is up in the OpenCV frame) and a headlight fill,
    // so that shape reads from any viewpoint.
    vec3 key = normalize(vec3(-0.4, -0.6, -0.7));
    float diffuse = 0.55 * max(dot(n, key), 0.0) + 0.35 * max(dot(n, toEye), 0.0);
    float specular = 0.12 * pow(max(dot(n, normalize(key + toEye)), 0.0), 32.0);
    shaded = albedo * (0.2 + diffuse) + vec3(specular);
  }
  outColor = vec4(clamp(shaded, 0.0, 1.0), 1.0);
  outCameraZ = vPositionCamera.z;
  outId = objectId;
  outAttribute = vec4(vExtra, 1.0);
}
