// viewer.h — `texfilter view`: a GLFW window on the same renderer as the offscreen path.
#pragma once

#include "commands/cli.h"

struct ViewCommand {
  CommonOptions common;
  std::string filter = "trilinear";
  std::string split;       // second filter right of the divider ("" = none)
  int frames = 0;          // > 0: run this many frames, then exit
  std::string screenshot;  // save the last frame here (.png)
};

/// Runs the viewer; returns the exit code (kExitBadInput when built without GLFW).
int runView(ViewCommand& command, const std::string& deviceName);
