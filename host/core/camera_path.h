// camera_path.h — the [path] table of scene files: read by scene.cpp (core/toml_read.h errors).
// The path's meaning, and the camera at each frame, are in core/scene.h (CameraPath, cameraAtFrame).
#pragma once

#include "core/scene.h"
#include "core/toml_read.h"

/// Reads [path] into scene.cameraPath; the scene's [camera] must have been read (frame 0 is its eye and
/// target, orbit's default axis its up). Every camera along the path is checked (eye != target,
/// up not parallel to the view): a bad one is an error at the [path] line naming the frame.
bool parsePath(toml_read::ParseContext& ctx, const toml::table& table, Scene& scene);
