// viewer_none.cpp — runView when the project is built without GLFW (TEXFILTER_VIEWER=OFF or no
// libglfw3-dev): the command exists, and says how to get it.
#include "commands/viewer.h"

int runView(ViewCommand&, const std::string&) {
  printError("this build has no viewer (configure with -DTEXFILTER_VIEWER=ON and libglfw3-dev)");
  return kExitBadInput;
}
