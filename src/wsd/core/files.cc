#include "wsd/core/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "wsd/core/errors.h"

namespace wsd {
namespace {

namespace fs = std::filesystem;

double MonotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string ErrnoText() { return std::strerror(errno); }

// Writes all of `data` to `fd`, retrying short writes and EINTR; false with errno set on failure.
bool WriteAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(fd, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (written == 0) {
      errno = ENOSPC;
      return false;
    }
    data += written;
    size -= static_cast<size_t>(written);
  }
  return true;
}

// The file an output path really names: a symlink's (final) target, else the path itself; refuses
// special files.
std::string ResolveOutputFile(const std::string& path, const std::string& key) {
  struct stat link_info;
  if (::lstat(path.c_str(), &link_info) != 0) return path;  // a new file
  struct stat info;
  if (::stat(path.c_str(), &info) != 0) {
    if (S_ISLNK(link_info.st_mode))
      throw InputError(path, key, "", "is a dangling symlink; refusing to write through it");
    return path;
  }
  if (S_ISDIR(info.st_mode)) throw InputError(path, key, "", "is a folder, not a file");
  if (!S_ISREG(info.st_mode))
    throw InputError(path, key, "", "is a special file (FIFO, device or socket); refusing to replace it");
  if (!S_ISLNK(link_info.st_mode)) return path;
  std::error_code error;
  const fs::path target = fs::canonical(path, error);
  if (error) throw InputError(path, key, "", "cannot resolve the symlink: " + error.message());
  return target.string();
}

// Test hook for crash-safety tests: WSD_TEST_TEAR_RECORD=N makes the N-th Append of the process
// write half its record and then kill the process (SIGKILL), as a crash inside a write would.
long long TearRecordNumber() {
  const char* value = std::getenv("WSD_TEST_TEAR_RECORD");
  return value ? std::atoll(value) : 0;
}

}  // namespace

IoError::IoError(const std::string& path, const std::string& problem) : std::runtime_error(path + ": " + problem) {}

void WriteFileAtomically(const std::string& path, const std::string& content, const std::string& key) {
  const std::string target = ResolveOutputFile(path, key);
  const std::string temporary = target + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    const std::string reason = ErrnoText();
    throw InputError(path, key, "", "cannot write file (" + reason + "; does its folder exist?)");
  }
  const bool ok = WriteAll(fd, content.data(), content.size()) && ::fsync(fd) == 0;
  const std::string reason = ok ? "" : ErrnoText();
  if (::close(fd) != 0 || !ok) {
    std::remove(temporary.c_str());
    throw IoError(path, "writing failed: " + (ok ? ErrnoText() : reason));
  }
  if (std::rename(temporary.c_str(), target.c_str()) != 0) {
    const std::string why = ErrnoText();
    std::remove(temporary.c_str());
    throw IoError(path, "cannot replace the file: " + why);
  }
}

void MakeDirectories(const std::string& path, const std::string& key) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (fs::exists(status) && !fs::is_directory(status))
    throw InputError(path, key, "", "exists and is not a folder (a file, FIFO or device); refusing to use it");
  fs::create_directories(path, error);
  if (error) throw InputError(path, key, "", "cannot create folder: " + error.message());
}

bool FolderHasEntries(const std::string& path) {
  std::error_code error;
  if (!fs::is_directory(path, error)) return false;
  return fs::directory_iterator(path, error) != fs::directory_iterator();
}

bool PathExists(const std::string& path) {
  std::error_code error;
  return fs::exists(path, error);
}

bool IsRegularFile(const std::string& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

std::string ReadFileAtMost(const std::string& path, size_t max_bytes, const std::string& folder,
                           const std::string& unreadable, const std::string& too_large) {
  std::error_code error;
  if (fs::is_directory(path, error)) throw InputError(path, "", "", folder);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "", unreadable);
  std::string text(max_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > max_bytes) throw InputError(path, "", "", too_large);
  return text;
}

std::string ReadFile(const std::string& path, const std::string& key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, key, "", "cannot read file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void CheckStdout() {
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    throw IoError("stdout", std::string("writing failed: ") + (errno ? ErrnoText() : "stream error"));
  }
}

std::string SafeFileName(const std::string& name, const std::string& source, const std::string& key) {
  std::string shown;  // the value as shown in the message: cut, control characters escaped
  for (char c : name.substr(0, 40)) {
    char escaped[8];
    std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned char>(c));
    shown += static_cast<unsigned char>(c) < 0x20 ? std::string(escaped) : std::string(1, c);
  }
  if (name.size() > 40) shown += "...";
  if (name.size() > kMaxFileNameLength)
    throw InputError(source, key, shown,
                     "is longer than " + std::to_string(kMaxFileNameLength) + " characters, too long for a file name");
  for (char c : name) {
    const bool allowed = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                         c == '_' || c == '.' || c == '+';
    if (!allowed)
      throw InputError(source, key, shown, "a name used in file names may hold only letters, digits and - _ . +");
  }
  if (name.find_first_not_of('.') == std::string::npos)
    throw InputError(source, key, shown, "is not usable as a file name");
  return name;
}

AppendFile::AppendFile(const std::string& path, bool create) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC | (create ? O_CREAT | O_EXCL : 0), 0644);
  if (fd_ < 0) throw IoError(path, "cannot open for appending: " + ErrnoText());
  struct stat info;
  if (::fstat(fd_, &info) != 0) throw IoError(path, "cannot read its size: " + ErrnoText());
  size_ = info.st_size;
  last_sync_ = MonotonicSeconds();
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::Append(const std::string& record) {
  static const long long tear_at = TearRecordNumber();
  static long long appended = 0;
  if (tear_at > 0 && ++appended == tear_at) {
    WriteAll(fd_, record.data(), record.size() / 2);
    std::raise(SIGKILL);
  }
  if (!WriteAll(fd_, record.data(), record.size())) {
    const std::string reason = ErrnoText();
    if (::ftruncate(fd_, size_) != 0) throw IoError(path_, "writing failed: " + reason + "; the last line is torn");
    throw IoError(path_, "writing failed: " + reason);
  }
  size_ += static_cast<off_t>(record.size());
  if (MonotonicSeconds() - last_sync_ >= kSyncInterval) Sync();
}

void AppendFile::Sync() {
  if (::fdatasync(fd_) != 0) throw IoError(path_, "syncing failed: " + ErrnoText());
  last_sync_ = MonotonicSeconds();
}

void AppendFile::Close() {
  if (fd_ < 0) return;
  Sync();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw IoError(path_, "closing failed: " + ErrnoText());
}

}  // namespace wsd
