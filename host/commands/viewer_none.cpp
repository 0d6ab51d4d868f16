// viewer_none.cpp — runView when the project is built without GLFW (TEXFILTER_VIEWER=OFF or no
// libglfw3-dev): the command exists, and says how to get it.
#include "commands/viewer.h"

#include <cstdio>

int runView(ViewCommand&, const std::string&) {
  std::fprintf(stderr, "texfilter: view: this build has no viewer (configure with -DTEXFILTER_VIEWER=ON and libglfw3-dev)\n");
  return kExitBadInput;
}
