// errors.cpp — printError.
#include "core/errors.h"

#include <cstdio>

void printError(const std::string& message) {
  std::fprintf(stderr, "texfilter: %s\n", message.c_str());
}
