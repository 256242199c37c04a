#include "sim/segment_draw.h"

#include <cmath>

#include <GL/gl.h>

namespace tgrsim::sim {
namespace {

// Offsets of MuJoCo 2.2.2's built-in display lists from mjrContext::baseBuiltin (its
// render_context.h numbers them in this order).
enum BuiltinList : unsigned int {
  kSphere = 0,
  kSphereTop = 1,
  kSphereBottom = 2,
  kCylinder = 3,
  kCylinderOpen = 4,
  kBox = 6,
};

bool Drawable(const mjvGeom& geom) {
  switch (geom.type) {
    case mjGEOM_PLANE:
    case mjGEOM_SPHERE:
    case mjGEOM_CAPSULE:
    case mjGEOM_ELLIPSOID:
    case mjGEOM_CYLINDER:
    case mjGEOM_BOX:
    case mjGEOM_MESH: return true;
    default: return false;
  }
}

// The float arithmetic below is MuJoCo's, step for step, so that the matrices GL receives are the
// same to the bit: float operations in the same order, no reassociation.
void Normalise(float v[3]) {
  const float length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (length < 1e-10f) {
    v[0] = 0.0f;
    v[1] = 0.0f;
    v[2] = 1.0f;
    return;
  }
  const float scale = 1.0f / length;
  v[0] *= scale;
  v[1] *= scale;
  v[2] *= scale;
}

void Cross(float out[3], const float a[3], const float b[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

float Dot(const float a[3], const float b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Multiplies the model-view matrix by the view of an eye at `eye` looking along `forward`.
void MultiplyLookAt(const float eye[3], const float forward[3], const float up[3]) {
  float f[3] = {forward[0], forward[1], forward[2]};
  float s[3];
  float u[3];
  Normalise(f);
  Cross(s, f, up);
  Normalise(s);
  Cross(u, s, f);
  Normalise(u);
  const float view[16] = {s[0], u[0], -f[0], 0.0f, s[1],         u[1],         -f[1],       0.0f,
                          s[2], u[2], -f[2], 0.0f, -Dot(s, eye), -Dot(u, eye), Dot(f, eye), 1.0f};
  glMultMatrixf(view);
}

// True when the eye lies behind the geom's local xy plane (a plane is then seen from below).
bool EyeBehind(const float eye[3], const mjvGeom& geom) {
  return (eye[0] - geom.pos[0]) * geom.mat[2] + (eye[1] - geom.pos[1]) * geom.mat[5] + (eye[2] - geom.pos[2]) * geom.mat[8] <
         0.0f;
}

void DrawGeom(const mjvGeom& geom, const float eye[3], const mjrContext& context) {
  const unsigned int id = static_cast<unsigned int>(geom.segid + 1);
  const GLubyte colour[4] = {static_cast<GLubyte>(id & 0xFF), static_cast<GLubyte>((id >> 8) & 0xFF),
                             static_cast<GLubyte>((id >> 16) & 0xFF), 0xFF};
  glColor4ubv(colour);
  const float* size = geom.size;
  const float* R = geom.mat;  // row-major; GL takes column-major
  const float pose[16] = {R[0], R[3], R[6], 0.0f, R[1], R[4], R[7], 0.0f, R[2], R[5], R[8], 0.0f, 0.0f, 0.0f, 0.0f, 1.0f};
  glPushMatrix();
  glTranslatef(geom.pos[0], geom.pos[1], geom.pos[2]);
  glMultMatrixf(pose);
  switch (geom.type) {
    case mjGEOM_PLANE: {
      const bool flip = EyeBehind(eye, geom);
      GLint culled_face = GL_BACK;
      if (flip) {
        glGetIntegerv(GL_CULL_FACE_MODE, &culled_face);
        if (culled_face == GL_BACK) glCullFace(GL_FRONT);
      }
      if (geom.dataid >= 0) {
        glCallList(context.basePlane + static_cast<unsigned int>(geom.dataid) + 1);
      } else {
        glScalef(size[0], size[1], 1.0f);
        glCallList(context.basePlane);
      }
      if (flip && culled_face == GL_BACK) glCullFace(GL_BACK);
      break;
    }
    case mjGEOM_SPHERE:
    case mjGEOM_ELLIPSOID:
      glScalef(size[0], size[1], size[2]);
      glCallList(context.baseBuiltin + kSphere);
      break;
    case mjGEOM_CAPSULE: {
      // MuJoCo computes the caps' scale as 0.5 * (size0 + size1) in double, then stores a float
      const auto cap = static_cast<float>(0.5 * (size[0] + size[1]));
      glScalef(size[0], size[1], size[2]);
      glCallList(context.baseBuiltin + kCylinderOpen);
      glScalef(1.0f, 1.0f, cap / size[2]);
      glTranslatef(0.0f, 0.0f, (size[2] - cap) / cap);
      glCallList(context.baseBuiltin + kSphereTop);
      glTranslatef(0.0f, 0.0f, 2.0f * (cap - size[2]) / cap);
      glCallList(context.baseBuiltin + kSphereBottom);
      break;
    }
    case mjGEOM_CYLINDER:
      glScalef(size[0], size[1], size[2]);
      glCallList(context.baseBuiltin + kCylinder);
      break;
    case mjGEOM_BOX:
      glScalef(size[0], size[1], size[2]);
      glCallList(context.baseBuiltin + kBox);
      break;
    case mjGEOM_MESH:
      if (geom.dataid >= 0) glCallList(context.baseMesh + static_cast<unsigned int>(geom.dataid));
      break;
    default: break;  // refused by Drawable
  }
  glPopMatrix();
}

}  // namespace

bool CanDrawSegmentIds(const mjvScene& scene, std::span<const mjvGeom> geoms) {
  if (scene.enabletransform != 0) return false;
  for (const mjvGeom& geom : geoms) {
    if (geom.segid >= 0 && !Drawable(geom)) return false;
  }
  return true;
}

void DrawSegmentIds(const mjrRect& viewport, const mjrRect& scissor, const mjvScene& scene, std::span<const mjvGeom> geoms,
                    const mjrContext& context) {
  if (viewport.width <= 0 || viewport.height <= 0 || scissor.width <= 0 || scissor.height <= 0) return;
  const mjvGLCamera camera = mjv_averageCamera(scene.camera, scene.camera + 1);
  mjtNum eye_model[3];
  mjtNum forward_model[3];
  mjv_cameraInModel(eye_model, forward_model, nullptr, &scene);
  const float eye[3] = {static_cast<float>(eye_model[0]), static_cast<float>(eye_model[1]), static_cast<float>(eye_model[2])};

  // the state mjr_render sets that reaches an id colour or a depth
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LEQUAL);
  glDepthRange(0.0, 1.0);
  if (scene.flags[mjRND_CULL_FACE] != 0) {
    glEnable(GL_CULL_FACE);
  } else {
    glDisable(GL_CULL_FACE);
  }
  glFrontFace(GL_CCW);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glShadeModel(GL_FLAT);
  glDisable(GL_LIGHTING);
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_FOG);
  glDisable(GL_MULTISAMPLE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_CLIP_PLANE0);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glActiveTexture(GL_TEXTURE1);
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_TEXTURE_CUBE_MAP);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearDepth(1.0);

  glViewport(viewport.left, viewport.bottom, viewport.width, viewport.height);
  glScissor(scissor.left, scissor.bottom, scissor.width, scissor.height);
  glEnable(GL_SCISSOR_TEST);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // projection and view as mjr_render sets them (the frustum widened to the viewport's aspect)
  const float half_width = 0.5f * static_cast<float>(viewport.width) / static_cast<float>(viewport.height) *
                           (camera.frustum_top - camera.frustum_bottom);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(camera.frustum_center - half_width, camera.frustum_center + half_width, camera.frustum_bottom, camera.frustum_top,
            camera.frustum_near, camera.frustum_far);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  MultiplyLookAt(camera.pos, camera.forward, camera.up);

  for (const mjvGeom& geom : geoms) {
    if (geom.segid >= 0) DrawGeom(geom, eye, context);
  }
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace tgrsim::sim
