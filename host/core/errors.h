// errors.h — the one way an error reaches the user: "texfilter: <message>" on stderr. Scene
// errors keep their "file:line: message" after the prefix.
#pragma once

#include <string>

/// Prints "texfilter: <message>" and a newline to stderr.
void printError(const std::string& message);
