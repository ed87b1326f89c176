#include "wsd/core/files.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <unistd.h>

#include "wsd/core/errors.h"

namespace wsd {

void WriteFileAtomically(const std::string& path, const std::string& content, const std::string& key) {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw InputError(path, key, "", "cannot write file (does its folder exist?)");
    out << content;
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw InputError(path, key, "", "writing the file failed");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw InputError(path, key, "", "cannot replace the file");
  }
}

void MakeDirectories(const std::string& path, const std::string& key) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) throw InputError(path, key, "", "cannot create folder: " + error.message());
}

}  // namespace wsd
