// Files written so that a failure never leaves a partial file behind.
#pragma once

#include <string>

namespace wsd {

// Writes `content` to `path` through a temporary file in the same folder and a rename; on failure
// throws an InputError naming `path` (and `key`, the option that named it) and leaves nothing.
void WriteFileAtomically(const std::string& path, const std::string& content, const std::string& key = "");

// Creates `path` and its parents; an InputError naming the path if that fails.
void MakeDirectories(const std::string& path, const std::string& key = "");

}  // namespace wsd
