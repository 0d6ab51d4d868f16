// scene.h — scene files (TOML): what is drawn and seen. The filter comes from the command line.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

/// Limits of scene values (and of texture files): textures up to 8192 x 8192 (a float ripmap of
/// that is already 4 GiB), outputs up to 16384 x 16384 (Vulkan's common maxImageDimension2D).
/// Positions (mesh vertices, the eye) lie within kMaxCoordinate = 2^20 of the origin: there a
/// float's spacing is 1/8, and the rasteriser clips triangles against the near and far planes in
/// float (beyond, measured on lavapipe, a large plane misdraws or vanishes). Scene files are at
/// most kMaxSceneBytes (they are a few kB).
constexpr int kMaxTextureSize = 8192;
constexpr int kMaxOutputSize = 16384;
constexpr float kMaxCoordinate = 1048576.0f;
constexpr size_t kMaxSceneBytes = 1 << 20;

enum class TextureKind { Checker, Zoneplate, Miplevels, File };
enum class WrapMode { Repeat = 0, Clamp = 1, Mirror = 2 }; // values match shared.h kWrap*
enum class MeshKind { Plane, Quad, Cylinder, File };
enum class Projection { Perspective, Orthographic };

struct CameraDesc {
  glm::vec3 eye = {0.0f, 1.0f, 4.0f};
  glm::vec3 target = {0.0f, 0.0f, 0.0f};
  glm::vec3 up = {0.0f, 1.0f, 0.0f};
  Projection projection = Projection::Perspective;
  float fovYDeg = 60.0f;      // perspective: vertical field of view
  float orthoHeight = 2.0f;   // orthographic: world units spanned by the image height
  float nearPlane = 0.05f;
  float farPlane = 1000.0f;
};

struct TextureDesc {
  std::string name;      // [texture] name (default "default") or [[texture]] name; "" for a material's
  std::string label;     // for messages: "[texture]", "[[texture]] \"ground\"", "box.gltf material \"wood\""
  TextureKind kind = TextureKind::Checker;
  int size = 512;        // procedural kinds: width = height = size
  int squares = 16;      // checker: squares per side
  std::string path;      // file: absolute, resolved against the scene file's folder; embedded: "model.glb#*0"
  std::vector<unsigned char> embedded; // file: an image embedded in a model file (.glb), as stored there
  std::string embeddedFormat;          // its format as the model names it: "png", "jpg"
  bool srgb = true;      // integer data is sRGB-encoded (float files are always linear)
  bool srgbFromFile = true; // file: srgb from the file's colour-space metadata (the scene's `srgb` overrides)
  WrapMode wrap = WrapMode::Repeat;
};

struct Vertex {
  glm::vec3 position;
  float pad0;
  glm::vec2 uv;
  glm::vec2 pad1; // std430 array stride 32 bytes, matches the GLSL struct in scene.vert
};

/// A file mesh's model matrix: T * Rz * Ry * Rx * S (core/mesh_file.h meshTransformMatrix).
struct MeshTransform {
  glm::vec3 translate = {0.0f, 0.0f, 0.0f};
  glm::vec3 rotateDeg = {0.0f, 0.0f, 0.0f}; // about x, then y, then z
  glm::vec3 scale = {1.0f, 1.0f, 1.0f};
};

/// The triangles of a file mesh drawn with one texture (one per material of the file).
struct MeshPart {
  std::string name;               // "mesh 1 \"Cube\"", for messages
  std::vector<Vertex> triangles;  // 3 vertices per triangle, in world space, uv * repeat
  int texture = 0;                // index into Scene::textures
};

struct MeshDesc {
  MeshKind kind = MeshKind::Plane;
  int texture = 0;                    // primitives: index into Scene::textures (texture = "name")
  glm::vec2 repeat = {1.0f, 1.0f};    // uv scale: "repeat = 4.0" or "repeat = [4.0, 2.0]"
  // plane: y = 0, x and z in [-size/2, size/2]; uv = (x/size + 1/2, z/size + 1/2) * repeat
  float size = 100.0f;
  float rotateDeg = 0.0f; // plane: turned about its normal (y) by this angle, its uv with it
  // quad: centre, extent along axis_u and axis_v; uv (0,0) at centre - u/2 + v/2 (top-left when
  // axis_v points up on screen), u grows along axis_u, v grows along -axis_v (rows go down)
  glm::vec3 center = {0.0f, 0.0f, 0.0f};
  glm::vec2 extent = {1.0f, 1.0f};
  glm::vec3 axisU = {1.0f, 0.0f, 0.0f};
  glm::vec3 axisV = {0.0f, 1.0f, 0.0f};
  // cylinder: axis along -z from z = start to z = start - length, seen from inside;
  // u = angle / 2pi * repeat.x, v = depth / length * repeat.y
  float radius = 1.0f;
  float length = 20.0f;
  float start = 0.0f;
  int segments = 64;
  // file: a model file (core/mesh_file.h) loaded when the scene is read; its triangles per material
  std::string path;                   // absolute, resolved against the scene file's folder
  MeshTransform transform;
  int uvSet = 0;
  std::vector<MeshPart> parts;
};

enum class PathKind { None, Dolly, Orbit, Keyframes };

/// One point of a keyframes path.
struct PathKey {
  glm::vec3 eye = {0.0f, 0.0f, 0.0f};
  glm::vec3 target = {0.0f, 0.0f, -1.0f};
};

/// [path]: how the camera moves over a sequence (`texfilter sequence`). Frame 0 is always [camera]'s
/// eye and target (so render and compare show frame 0), the last frame the path's end, and the
/// frames between are evenly spaced along it: constant speed, no easing. Everything else of
/// [camera] (up, projection, fov, near, far) stays as it is.
///   dolly      eye and target both move by `move` (world units) from the first frame to the last
///   orbit      the eye turns by `degrees` about the line through target along `axis` (default
///              [camera] up; right-handed: counter-clockwise seen from the axis' tip); target stays
///   keyframes  [camera] then each [[path.key]] (eye, target) in turn, linearly; each segment gets
///              frames in proportion to its length in (eye, target) space,
///              sqrt(|eye1 - eye0|^2 + |target1 - target0|^2), so the speed is constant
/// Without [path] (kind None) the camera stands still and `sequence` needs --frames.
struct CameraPath {
  PathKind kind = PathKind::None;
  int frames = 0;                      // [path] frames: >= 2 (0 without a path)
  glm::vec3 move = {0.0f, 0.0f, 0.0f}; // dolly
  float degrees = 0.0f;                // orbit: total angle over the path
  glm::vec3 axis = {0.0f, 1.0f, 0.0f}; // orbit: unit axis through target
  std::vector<PathKey> keys;           // keyframes: the points after [camera]'s
};

struct Scene {
  std::string path;            // the file it was read from
  std::string name;
  std::string description;
  int width = 1280;
  int height = 720;
  CameraDesc camera;
  // Every texture the meshes use: the [texture] table or the [[texture]] tables in file order, then
  // the file meshes' material textures (one per distinct file and wrap). texture is textures[0],
  // what single-texture code (the CPU references) reads.
  std::vector<TextureDesc> textures;
  TextureDesc texture;
  std::vector<MeshDesc> meshes;
  bool affineUv = false;       // [render] affine_uv: interpolate uv in screen space (the classic error)
  CameraPath cameraPath;       // [path]: the camera's motion over a sequence (optional)
};

/// Reads and validates a scene file. On error returns false and sets error to "file:line: message"
/// (line of the offending key or table; file alone when the file cannot be read at all).
bool loadScene(Scene& scene, const std::string& path, std::string& error);

/// Parses scene text; sourceName is used in error messages and to resolve relative texture paths.
bool parseScene(Scene& scene, const std::string& text, const std::string& sourceName, std::string& error);

/// Appends the triangles of one primitive mesh (plane, quad, cylinder; a file mesh's are in its parts) (counter-clockwise seen from where it is meant to be seen;
/// the harness draws without culling) to a flat triangle list: 3 vertices per triangle.
void appendMeshTriangles(std::vector<Vertex>& triangles, const MeshDesc& mesh);

/// Scene::textures, or {Scene::texture} for a scene built in code that set only `texture`.
std::vector<TextureDesc> sceneTextures(const Scene& scene);

/// A run of the flat triangle list drawn with one texture.
struct DrawBatch {
  uint32_t firstVertex = 0;
  uint32_t vertexCount = 0;
  int texture = 0; // index into Scene::textures
};

/// The whole scene as one flat triangle list grouped into one batch per texture (in the order of
/// Scene::textures; textures no mesh uses get no batch).
void buildDrawList(const Scene& scene, std::vector<Vertex>& triangles, std::vector<DrawBatch>& batches);

/// The camera at `frame` of `frames` evenly spaced frames along the scene's path (frame 0: [camera];
/// frame frames-1: the path's end). Without a path, or with frames < 2, [camera] itself.
CameraDesc cameraAtFrame(const Scene& scene, int frame, int frames);

/// Checks the camera at every one of `frames` frames of the scene's path (cameraProblem at the
/// scene's aspect ratio); returns "" or "at frame N of M: <camera key>: <problem>".
std::string pathProblem(const Scene& scene, int frames);

/// World -> clip matrix for the camera at the given aspect ratio (Vulkan clip space: y down, z in [0,1]).
glm::mat4 cameraViewProj(const CameraDesc& camera, float aspect);

/// What makes a camera unusable at this aspect ratio (width / height), computed in float as
/// cameraViewProj does, or "" when there is nothing: eye and target must differ, the view
/// direction target - eye must normalise, up must normalise and not be parallel to it, the
/// projection's scale (1 / tan of half fov_y_deg, or 2 / ortho_height) must be finite and
/// non-zero, near and far must give a finite depth mapping, and the whole matrix must be finite.
/// `key` is set to the [camera] key the problem is about (for its file:line).
std::string cameraProblem(const CameraDesc& camera, float aspect, const char*& key);
