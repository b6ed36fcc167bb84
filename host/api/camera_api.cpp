// lookout::Camera (include/lookout/camera.h) on the article's math (host/math).
#include "api/convert.h"
#include "api/guard.h"

namespace lookout::api {

InCamera internalCamera(const v1::Camera& c) {
  InCamera k;
  k.R = fromRows(vec(c.right), vec(c.up), vec(c.out));
  k.eye = vec(c.eye);
  k.worldUp = vec(c.worldUp);
  k.rotationsSinceRepair = c.rotationsSinceRepair;
  return k;
}

v1::Camera publicCamera(const InCamera& k, const v1::Camera& lens) {
  v1::Camera c = lens;
  c.right = vec(right(k.R));
  c.up = vec(up(k.R));
  c.out = vec(out(k.R));
  c.eye = vec(k.eye);
  c.worldUp = vec(k.worldUp);
  c.rotationsSinceRepair = k.rotationsSinceRepair;
  return c;
}

namespace {

// The view space of a convention to the article's (x Right, y Up, z Out): a sign per axis, its
// own inverse (as the command line's --view-convention).
glm::dmat4 conventionSigns(v1::ViewConvention convention) {
  glm::dmat4 C(1.0);
  if (convention == v1::ViewConvention::OpenGL) C[2][2] = -1.0;  // looks down -z
  if (convention == v1::ViewConvention::OpenCV) C[1][1] = -1.0;  // y down, looks down +z
  return C;
}

v1::Camera& moved(v1::Camera& c, Move::Kind kind, double amount) {
  InCamera k = internalCamera(c);
  guarded([&] { applyMove(k, Move{kind, amount, amount}); });
  c = publicCamera(k, c);
  return c;
}

}  // namespace

}  // namespace lookout::api

namespace lookout::v1 {

Camera Camera::lookAt(Vec3 eye, Vec3 target, Vec3 worldUp) {
  return api::guarded([&] {
    return api::publicCamera(makeCamera(api::vec(eye), api::vec(target), api::vec(worldUp)),
                             Camera{});
  });
}

Camera Camera::article() {
  return api::guarded([] {
    api::InCamera k = makeCamera(glm::dvec3(-1, 0, 1), glm::dvec3(-2, 0, 2));
    applyMove(k, moveFrom(Move::Pitch, 45.0));  // in degrees, as the command line converts them
    return api::publicCamera(k, Camera{});
  });
}

Camera Camera::fromViewMatrix(const std::array<double, 16>& m, ViewConvention convention) {
  return api::guarded([&] {
    const glm::dmat4 Tr = api::conventionSigns(convention) * matrixFromRows(m);
    const Pose pose = poseFromTr(Tr, io::kCameraFileTolerance);
    api::InCamera k;
    k.R = pose.R;
    k.eye = pose.eye;
    return api::publicCamera(k, Camera{});
  });
}

Camera& Camera::yaw(double radians) {
  return api::moved(*this, Move::Yaw, radians);
}
Camera& Camera::pitch(double radians) {
  return api::moved(*this, Move::Pitch, radians);
}
Camera& Camera::roll(double radians) {
  return api::moved(*this, Move::Roll, radians);
}
Camera& Camera::forward(double n) {
  return api::moved(*this, Move::Forward, n);
}
Camera& Camera::strafe(double n) {
  return api::moved(*this, Move::Strafe, n);
}
Camera& Camera::rise(double n) {
  return api::moved(*this, Move::Rise, n);
}

std::array<double, 16> Camera::viewMatrix(ViewConvention convention) const {
  const glm::dmat4 V = api::conventionSigns(convention) * transformOf(api::internalCamera(*this));
  std::array<double, 16> m{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m[4 * i + j] = V[j][i];  // GLM is column-major
  return m;
}

}  // namespace lookout::v1
