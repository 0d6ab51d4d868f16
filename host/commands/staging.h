// staging.h — output folders filled all at once: every file of a command is written into a
// staging folder inside DIR (DIR/.staging-<pid>) and moved into DIR at the end, so a failure
// leaves nothing half-written (compare, sequence).
#pragma once

#include <string>

struct Staging {
  std::string dir;    // the output folder (--out)
  std::string folder; // where the files are written until published
};

/// Creates DIR (and its parents) and the staging folder inside it. False with an error naming
/// --out when either cannot be made (bad input, exit 2).
bool beginStaging(Staging& staging, const std::string& dir, std::string& error);

/// Moves everything in the staging folder into DIR, replacing older files and folders of the same
/// names, then removes the staging folder.
bool publishStaging(Staging& staging, std::string& error);

/// Removes the staging folder and everything in it (DIR keeps what it had).
void discardStaging(Staging& staging);
