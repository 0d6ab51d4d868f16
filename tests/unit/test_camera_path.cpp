// test_camera_path.cpp — [path] in scene files (dolly, orbit, keyframes): parsing, its file:line
// errors, and the camera at each frame (constant speed, frame 0 = [camera], last = the path's end).
#include "core/scene.h"
#include "scene_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

// kMinimal's [camera]: eye (0, 1, 4), target (0, 0, 0), up y. A [path] appended starts at line 9.
Scene parseOk(const std::string& path) {
  Scene scene;
  std::string error;
  EXPECT_TRUE(parseScene(scene, std::string(kMinimal) + path, "path.toml", error)) << error;
  return scene;
}

// The error of kMinimal with `path` appended must be at bad.toml:<line> and contain `fragment`.
void expectPathError(const std::string& path, int line, const std::string& fragment) {
  expectError(std::string(kMinimal) + path, line, fragment);
}

void expectNear(glm::vec3 a, glm::vec3 b, float eps, const std::string& what) {
  EXPECT_LE(glm::length(a - b), eps) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", "
                                     << b.y << ", " << b.z << ")";
}

// The distance in (eye, target) space between two cameras: what keyframes keep constant per frame.
float jointDistance(const CameraDesc& a, const CameraDesc& b) {
  glm::vec3 de = b.eye - a.eye, dt = b.target - a.target;
  return std::sqrt(glm::dot(de, de) + glm::dot(dt, dt));
}

} // namespace

TEST(CameraPath, NoPathIsAStillCamera) {
  Scene scene = parseOk("");
  EXPECT_EQ(scene.cameraPath.kind, PathKind::None);
  EXPECT_EQ(scene.cameraPath.frames, 0);
  for (int frame : {0, 3, 9}) {
    CameraDesc c = cameraAtFrame(scene, frame, 10);
    EXPECT_EQ(c.eye, scene.camera.eye);
    EXPECT_EQ(c.target, scene.camera.target);
  }
  EXPECT_EQ(pathProblem(scene, 10), "");
}

TEST(CameraPath, DollyMovesEyeAndTargetAtConstantSpeed) {
  Scene scene = parseOk("[path]\nkind = \"dolly\"\nframes = 5\nmove = [0, 0, -2]\n");
  ASSERT_EQ(scene.cameraPath.kind, PathKind::Dolly);
  EXPECT_EQ(scene.cameraPath.frames, 5);
  // Four steps of (0, 0, -0.5): exact in binary floating point.
  for (int frame = 0; frame < 5; ++frame) {
    CameraDesc c = cameraAtFrame(scene, frame, 5);
    EXPECT_EQ(c.eye, glm::vec3(0.0f, 1.0f, 4.0f - 0.5f * float(frame))) << frame;
    EXPECT_EQ(c.target, glm::vec3(0.0f, 0.0f, -0.5f * float(frame))) << frame;
    EXPECT_EQ(c.up, scene.camera.up);
    EXPECT_EQ(c.fovYDeg, scene.camera.fovYDeg);
  }
  // Resampled to other frame counts (sequence --frames N): same start, same end.
  EXPECT_EQ(cameraAtFrame(scene, 0, 3).eye, scene.camera.eye);
  EXPECT_EQ(cameraAtFrame(scene, 2, 3).eye, glm::vec3(0.0f, 1.0f, 2.0f));
  EXPECT_EQ(cameraAtFrame(scene, 1, 3).eye, glm::vec3(0.0f, 1.0f, 3.0f));
}

TEST(CameraPath, OrbitTurnsTheEyeAboutTheTarget) {
  // 90 degrees about +y (right-handed): the arm (0, 1, 4) turns to (4, 1, 0).
  Scene scene = parseOk("[path]\nkind = \"orbit\"\nframes = 7\ndegrees = 90\n");
  ASSERT_EQ(scene.cameraPath.kind, PathKind::Orbit);
  EXPECT_EQ(scene.cameraPath.axis, glm::vec3(0.0f, 1.0f, 0.0f)); // [camera] up by default
  expectNear(cameraAtFrame(scene, 0, 7).eye, scene.camera.eye, 0.0f, "frame 0");
  expectNear(cameraAtFrame(scene, 6, 7).eye, glm::vec3(4.0f, 1.0f, 0.0f), 1e-5f, "last frame");
  float radius = glm::length(scene.camera.eye - scene.camera.target);
  for (int frame = 0; frame < 7; ++frame) {
    CameraDesc c = cameraAtFrame(scene, frame, 7);
    EXPECT_EQ(c.target, scene.camera.target);
    EXPECT_NEAR(glm::length(c.eye - c.target), radius, 1e-5f) << frame;
    EXPECT_NEAR(c.eye.y, 1.0f, 1e-6f) << frame; // turns about y: height kept
    if (frame == 0) continue;
    // Constant angular speed: 15 degrees between consecutive frames, measured in the xz plane.
    glm::vec3 a = cameraAtFrame(scene, frame - 1, 7).eye, b = c.eye;
    float step = std::atan2(a.z * b.x - a.x * b.z, a.x * b.x + a.z * b.z);
    EXPECT_NEAR(glm::degrees(step), 15.0f, 1e-3f) << frame;
  }
  // An explicit axis, normalized: about -y the eye goes the other way round.
  Scene other = parseOk("[path]\nkind = \"orbit\"\nframes = 2\ndegrees = 90\naxis = [0, -3, 0]\n");
  EXPECT_EQ(other.cameraPath.axis, glm::vec3(0.0f, -1.0f, 0.0f));
  expectNear(cameraAtFrame(other, 1, 2).eye, glm::vec3(-4.0f, 1.0f, 0.0f), 1e-5f, "about -y");
}

TEST(CameraPath, KeyframesAreLinearAtConstantSpeed) {
  // Segments of (eye, target)-length 1 (eye up by 1) and 3 (eye and target along x... by 3/sqrt(2)
  // each): over 5 frames the joint distance per frame is (1 + 3) / 4 = 1, so frame 1 lands on the
  // first key and frames 2..4 split the second segment in thirds.
  const float d = 3.0f / std::sqrt(2.0f);
  std::string text = "[path]\nkind = \"keyframes\"\nframes = 5\n[[path.key]]\neye = [0, 2, 4]\ntarget = [0, 0, 0]\n"
                     "[[path.key]]\neye = [" + std::to_string(d) + ", 2, 4]\ntarget = [" + std::to_string(d) + ", 0, 0]\n";
  Scene scene = parseOk(text);
  ASSERT_EQ(scene.cameraPath.kind, PathKind::Keyframes);
  ASSERT_EQ(scene.cameraPath.keys.size(), 2u);
  expectNear(cameraAtFrame(scene, 0, 5).eye, glm::vec3(0, 1, 4), 0.0f, "frame 0");
  expectNear(cameraAtFrame(scene, 1, 5).eye, glm::vec3(0, 2, 4), 1e-5f, "frame 1 = key 1");
  expectNear(cameraAtFrame(scene, 2, 5).eye, glm::vec3(d / 3, 2, 4), 1e-5f, "frame 2");
  expectNear(cameraAtFrame(scene, 4, 5).eye, scene.cameraPath.keys[1].eye, 0.0f, "last frame = last key");
  expectNear(cameraAtFrame(scene, 4, 5).target, scene.cameraPath.keys[1].target, 0.0f, "last frame's target");
  for (int frame = 1; frame < 5; ++frame)
    EXPECT_NEAR(jointDistance(cameraAtFrame(scene, frame - 1, 5), cameraAtFrame(scene, frame, 5)), 1.0f, 1e-5f) << frame;
  // Out-of-range frames clamp to the ends.
  expectNear(cameraAtFrame(scene, 9, 5).eye, scene.cameraPath.keys[1].eye, 0.0f, "past the end");
}

TEST(CameraPath, ShippedPathScenes) {
  for (const char* name : {"plane-dolly", "tunnel-fly"}) {
    Scene scene;
    std::string error;
    ASSERT_TRUE(loadScene(scene, std::string(TEXFILTER_SOURCE_DIR) + "/scenes/" + name + ".toml", error)) << error;
    EXPECT_NE(scene.cameraPath.kind, PathKind::None) << name;
    EXPECT_EQ(scene.cameraPath.frames, 32) << name;
    EXPECT_EQ(pathProblem(scene, 32), "") << name;
    EXPECT_EQ(pathProblem(scene, 1000), "") << name;
  }
  // plane-dolly is plane in motion: its frame 0 is plane's camera.
  Scene plane, dolly;
  std::string error;
  ASSERT_TRUE(loadScene(plane, std::string(TEXFILTER_SOURCE_DIR) + "/scenes/plane.toml", error)) << error;
  ASSERT_TRUE(loadScene(dolly, std::string(TEXFILTER_SOURCE_DIR) + "/scenes/plane-dolly.toml", error)) << error;
  EXPECT_EQ(cameraAtFrame(dolly, 0, 32).eye, plane.camera.eye);
  EXPECT_EQ(cameraAtFrame(dolly, 0, 32).target, plane.camera.target);
}

TEST(CameraPathErrors, KindAndFrames) {
  expectPathError("[path]\nframes = 4\n", 9, "[path]: missing required key kind");
  expectPathError("[path]\nkind = \"spline\"\nframes = 4\n", 10, "[path] kind = \"spline\": expected \"dolly\" | \"orbit\" | \"keyframes\"");
  expectPathError("[path]\nkind = \"dolly\"\nmove = [0, 0, 1]\n", 9, "[path]: missing required key frames");
  expectPathError("[path]\nkind = \"dolly\"\nframes = 1\nmove = [0, 0, 1]\n", 11, "[path] frames = 1: must be in [2, 100000]");
  expectPathError("[path]\nkind = \"dolly\"\nframes = 4.5\nmove = [0, 0, 1]\n", 11, "expected an integer");
  Scene scene;
  std::string error;
  EXPECT_FALSE(parseScene(scene, std::string("path = 3\n") + kMinimal, "bad.toml", error));
  EXPECT_EQ(error, "bad.toml:1: path = 3: expected a table [path]");
}

TEST(CameraPathErrors, KeysOfAnotherKind) {
  expectPathError("[path]\nkind = \"dolly\"\nframes = 4\nmove = [0, 0, 1]\ndegrees = 30\n", 13,
              "[path] (\"dolly\") degrees: unknown key");
  expectPathError("[path]\nkind = \"orbit\"\nframes = 4\ndegrees = 30\nmove = [0, 0, 1]\n", 13,
              "[path] (\"orbit\") move: unknown key");
  expectPathError("[path]\nkind = \"keyframes\"\nframes = 4\naxis = [0, 1, 0]\n[[path.key]]\neye = [1, 1, 1]\ntarget = [0, 0, 0]\n",
              12, "[path] (\"keyframes\") axis: unknown key");
}

TEST(CameraPathErrors, DollyAndOrbitValues) {
  expectPathError("[path]\nkind = \"dolly\"\nframes = 4\n", 9, "missing required key move");
  expectPathError("[path]\nkind = \"dolly\"\nframes = 4\nmove = [0, 0, 0]\n", 12, "must be non-zero");
  expectPathError("[path]\nkind = \"dolly\"\nframes = 4\nmove = [0, 0]\n", 12, "expected an array of 3 numbers");
  expectPathError("[path]\nkind = \"dolly\"\nframes = 4\nmove = [0, nan, 0]\n", 12, "must be a finite number");
  expectPathError("[path]\nkind = \"orbit\"\nframes = 4\n", 9, "missing required key degrees");
  expectPathError("[path]\nkind = \"orbit\"\nframes = 4\ndegrees = 0\n", 12, "[path] degrees = 0: must be non-zero");
  expectPathError("[path]\nkind = \"orbit\"\nframes = 4\ndegrees = 1e9\n", 12, "in [-36000, 36000]");
  expectPathError("[path]\nkind = \"orbit\"\nframes = 4\ndegrees = 30\naxis = [0, 0, 0]\n", 13, "[path] axis: must be non-zero");
  // The arm (0, 1, 4) lies on the axis through the target: the eye would not move.
  expectPathError("[path]\nkind = \"orbit\"\nframes = 4\ndegrees = 30\naxis = [0, 1, 4]\n", 13, "eye lies on the orbit's axis");
}

TEST(CameraPathErrors, KeyframesValues) {
  expectPathError("[path]\nkind = \"keyframes\"\nframes = 4\n", 9, "missing required [[path.key]]");
  expectPathError("[path]\nkind = \"keyframes\"\nframes = 4\nkey = 3\n", 12, "expected one or more [[path.key]] tables");
  expectPathError("[path]\nkind = \"keyframes\"\nframes = 4\n[[path.key]]\neye = [1, 1, 1]\n", 12,
              "[[path.key]] #1: missing required key target");
  expectPathError("[path]\nkind = \"keyframes\"\nframes = 4\n[[path.key]]\neye = [1, 1, 1]\ntarget = [0, 0, 0]\nup = [0, 1, 0]\n",
              15, "[[path.key]] #1 up: unknown key");
  expectPathError("[path]\nkind = \"keyframes\"\nframes = 4\n[[path.key]]\neye = [0, 1, 4]\ntarget = [0, 0, 0]\n", 12,
              "[[path.key]] #1: the same eye and target as [camera]");
  expectPathError("[path]\nkind = \"keyframes\"\nframes = 4\n[[path.key]]\neye = [1, 1, 1]\ntarget = [0, 0, 0]\n"
              "[[path.key]]\neye = [1, 1, 1]\ntarget = [0, 0, 0]\n",
              15, "[[path.key]] #2: the same eye and target as the key before");
  expectPathError("[path]\nkind = \"keyframes\"\nframes = 4\n[[path.key]]\neye = [1, 1, 1]\ntarget = [1, 1, true]\n", 14,
              "[[path.key]] #1 target[2] = true: expected a number");
}

TEST(CameraPathErrors, EveryFrameMustHaveADefinedView) {
  // Straight above the target at the last frame: up (y) is parallel to the view direction there.
  expectPathError("[path]\nkind = \"keyframes\"\nframes = 3\n[[path.key]]\neye = [0, 5, 0]\ntarget = [0, 0, 0]\n", 9,
              "[path]: at frame 2 of 3: up is zero or parallel to the view direction");
  // Eye and target swap places: half way, frame 2 of 5, they meet.
  expectPathError("[path]\nkind = \"keyframes\"\nframes = 5\n[[path.key]]\neye = [0, 0, 0]\ntarget = [0, 1, 4]\n", 9,
              "[path]: at frame 2 of 5: eye and target coincide");
  // The same path sampled at 4 frames never lands on the bad point: pathProblem checks what is rendered.
  Scene scene = parseOk("[path]\nkind = \"keyframes\"\nframes = 4\n[[path.key]]\neye = [0, 0, 0]\ntarget = [0, 1, 4]\n");
  EXPECT_EQ(pathProblem(scene, 4), "");
  EXPECT_NE(pathProblem(scene, 5), "");
}
