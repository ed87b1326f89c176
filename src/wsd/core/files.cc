#include "wsd/core/files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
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

// "a FIFO", "a device", … for a stat mode.
std::string ModeKind(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISLNK(mode)) return "a symlink";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "a special file";
}

// Refuses an output file path that exists and is anything but a regular file (a symlink included).
void CheckOutputFile(const std::string& path, const std::string& key) {
  struct stat info;
  if (::lstat(path.c_str(), &info) != 0) return;  // a new file
  if (S_ISDIR(info.st_mode)) throw InputError(path, key, "", "is a folder, not a file");
  if (S_ISLNK(info.st_mode))
    throw InputError(path, key, "", "is a symlink; refusing to write through it (name the file itself)");
  if (!S_ISREG(info.st_mode))
    throw InputError(path, key, "", "is " + ModeKind(info.st_mode) + " (a special file); refusing to replace it");
}

// Reads an open regular file of `size` bytes (fstat) to its end, at most max_bytes + 1 bytes: the
// size is checked against the bound by the caller before this is called, and the buffer reserved
// once, so a file that grows while it is read costs at most the bound, never a doubled buffer.
bool ReadAll(int fd, size_t size, size_t max_bytes, std::string* text) {
  text->clear();
  text->reserve(std::min(size, max_bytes) + 1);
  char buffer[65536];
  while (text->size() <= max_bytes) {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (got == 0) break;
    text->append(buffer, static_cast<size_t>(got));
  }
  return true;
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
  CheckOutputFile(path, key);
  static unsigned long long counter = 0;
  std::string temporary;
  int fd = -1;
  for (int attempt = 0; fd < 0 && attempt < 100; ++attempt) {
    temporary = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(++counter);
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0 && errno != EEXIST) break;
  }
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
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = ErrnoText();
    std::remove(temporary.c_str());
    throw IoError(path, "cannot replace the file: " + why);
  }
}

void MakeDirectories(const std::string& path, const std::string& key) {
  struct stat info;
  if (::lstat(path.c_str(), &info) == 0) {
    if (S_ISDIR(info.st_mode)) return;
    if (S_ISLNK(info.st_mode))
      throw InputError(path, key, "", "is a symlink; refusing to use it as a folder (name the folder itself)");
    throw InputError(path, key, "", "exists and is not a folder (" + ModeKind(info.st_mode) + "); refusing to use it");
  }
  std::error_code error;
  fs::create_directories(path, error);
  // A folder the system will not let us write (permissions, a read-only medium) is an I/O fault of
  // the environment (exit 1; Python: OSError), not a bad name.
  if (error == std::errc::permission_denied || error == std::errc::operation_not_permitted ||
      error == std::errc::read_only_file_system)
    throw IoError(path, "cannot create folder: " + error.message());
  if (error) throw InputError(path, key, "", "cannot create folder: " + error.message());
}

static std::string OwnedMarkerLine(const std::string& kind) { return std::string("wsd-owned: ") + kind + "\n"; }

void MarkFolderOwned(const std::string& dir, const std::string& kind) {
  WriteFileAtomically(dir + "/" + kOwnedMarker,
                      OwnedMarkerLine(kind) + "This folder was written by wsd; wsd may empty or replace it.\n");
}

bool FolderOwnedAs(const std::string& dir, const std::string& kind) {
  const std::string line = OwnedMarkerLine(kind);
  const int fd = ::open((dir + "/" + kOwnedMarker).c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat info;
  std::string head(line.size(), '\0');
  const bool ok = ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) &&
                  ::read(fd, head.data(), head.size()) == static_cast<ssize_t>(head.size());
  ::close(fd);
  return ok && head == line;
}

bool FolderHasEntries(const std::string& path) {
  struct stat info;
  if (::lstat(path.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) return false;
  std::error_code error;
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

void TruncateRegularFile(const std::string& path, size_t size) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
  struct stat info;
  if (fd < 0 || ::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    if (fd >= 0) ::close(fd);
    CheckRegularOrAbsent(path, "");
    throw IoError(path, "cannot open it to drop the torn last line");
  }
  const bool ok = ::ftruncate(fd, static_cast<off_t>(size)) == 0;
  const std::string reason = ok ? "" : ErrnoText();
  ::close(fd);
  if (!ok) throw IoError(path, "cannot drop the torn last line: " + reason);
}

std::string FileKind(const std::string& path) {
  struct stat info;
  if (::lstat(path.c_str(), &info) != 0) return "";
  return ModeKind(info.st_mode);
}

void CheckRegularOrAbsent(const std::string& path, const std::string& key) {
  const std::string kind = FileKind(path);
  if (!kind.empty() && kind != "a regular file")
    throw InputError(path, key, "", "is " + kind + ", not a regular file; refusing to read or modify it");
}

std::string ShownPath(const std::string& path) { return OneLine(path, 4 * kMaxMessageField); }

void RefuseOutputOverInputs(const std::string& output, const std::vector<std::string>& inputs, const std::string& key) {
  std::error_code error;
  const fs::path out = fs::weakly_canonical(fs::absolute(output, error), error);
  if (error) return;
  auto inside = [](const fs::path& inner, const fs::path& outer) {  // inner == outer or below it
    auto a = inner.begin(), b = outer.begin();
    for (; b != outer.end(); ++a, ++b) {
      if (b->empty()) continue;
      if (a == inner.end() || *a != *b) return false;
    }
    return true;
  };
  for (const std::string& input : inputs) {
    std::error_code input_error;
    if (!fs::exists(fs::symlink_status(input, input_error))) continue;
    const fs::path in = fs::weakly_canonical(fs::absolute(input, input_error), input_error);
    if (input_error) continue;
    if (inside(out, in) || inside(in, out))
      throw InputError("command line", key, output,
                       out == in         ? "is also an input (" + input + "); an output must not be one of the inputs"
                       : inside(in, out) ? "holds the input " + input + "; choose an output outside the inputs"
                                         : "lies inside the input " + input + "; choose an output outside the inputs");
  }
}

namespace {
// The pid holding a flock on the file (dev, inode), from /proc/locks; 0 when not found.
long HolderPid(dev_t device, ino_t inode) {
  std::ifstream locks("/proc/locks");
  std::string line;
  while (std::getline(locks, line)) {
    std::istringstream fields(line);
    std::string number, type, advisory, access, pid, where;
    fields >> number >> type;
    if (type == "->") fields >> type;  // a blocked waiter
    fields >> advisory >> access >> pid >> where;
    if (type != "FLOCK") continue;
    unsigned major_number = 0, minor_number = 0;
    unsigned long long lock_inode = 0;
    if (std::sscanf(where.c_str(), "%x:%x:%llu", &major_number, &minor_number, &lock_inode) != 3) continue;
    if (lock_inode != static_cast<unsigned long long>(inode)) continue;
    if (major_number != major(device) || minor_number != minor(device)) continue;
    return std::atol(pid.c_str());
  }
  return 0;
}
}  // namespace

FolderLock::FolderLock(const std::string& dir, const std::string& key, Mode mode) {
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd_ < 0) {
    const std::string reason = ErrnoText();
    const std::string kind = FileKind(dir);
    if (!kind.empty() && kind != "a folder")
      throw InputError(dir, key, "", "is " + kind + ", not a folder; refusing to use it as a results folder");
    throw InputError(dir, key, "", "cannot open the results folder: " + reason);
  }
  const int operation = (mode == Mode::kExclusive ? LOCK_EX : LOCK_SH) | LOCK_NB;
  while (::flock(fd_, operation) != 0) {
    if (errno == EINTR) continue;
    const int code = errno;
    struct stat info;
    const long pid = ::fstat(fd_, &info) == 0 ? HolderPid(info.st_dev, info.st_ino) : 0;
    ::close(fd_);
    fd_ = -1;
    if (code != EWOULDBLOCK)
      throw InputError(dir, key, "", "cannot lock the results folder: " + std::string(std::strerror(code)));
    const std::string holder = pid > 0 ? "process " + std::to_string(pid) : "another process";
    throw InputError(
        dir, key, "",
        "the results folder is in use by " + holder +
            (mode == Mode::kExclusive ? " (another wsd writing or reading it)" : " (another wsd writing it)") +
            "; wait for it to finish");
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

std::string ReadFileAtMost(const std::string& path, size_t max_bytes, const std::string& folder,
                           const std::string& unreadable, const std::string& too_large) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == EISDIR) throw InputError(path, "", "", folder);
    throw InputError(path, "", "", unreadable + " (" + ErrnoText() + ")");
  }
  struct stat info;
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    const bool is_folder = ::fstat(fd, &info) == 0 && S_ISDIR(info.st_mode);
    const std::string kind = ::fstat(fd, &info) == 0 ? ModeKind(info.st_mode) : "unknown";
    ::close(fd);
    if (is_folder) throw InputError(path, "", "", folder);
    throw InputError(path, "", "", "is " + kind + ", not a regular file; refusing to read it");
  }
  const size_t size = static_cast<size_t>(info.st_size);
  if (size > max_bytes) {
    ::close(fd);
    throw InputError(path, "", "", too_large);
  }
  std::string text;
  const bool ok = ReadAll(fd, size, max_bytes, &text);
  const std::string reason = ok ? "" : ErrnoText();
  ::close(fd);
  if (!ok) throw InputError(path, "", "", unreadable + " (" + reason + ")");
  if (text.size() > max_bytes) throw InputError(path, "", "", too_large);
  return text;
}

std::string ReadFile(const std::string& path, const std::string& key, size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    const std::string reason = ErrnoText();
    const std::string kind = FileKind(path);
    if (!kind.empty() && kind != "a regular file")
      throw InputError(path, key, "", "is " + kind + ", not a regular file; refusing to read it");
    throw InputError(path, key, "", "cannot read file (" + reason + ")");
  }
  struct stat info;
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    const std::string kind = ::fstat(fd, &info) == 0 ? ModeKind(info.st_mode) : "unknown";
    ::close(fd);
    throw InputError(path, key, "", "is " + kind + ", not a regular file; refusing to read it");
  }
  const std::string too_large = "holds more than " + std::to_string(max_bytes) + " bytes; refusing to read it";
  const size_t size = static_cast<size_t>(info.st_size);
  if (size > max_bytes) {
    ::close(fd);
    throw InputError(path, key, "", too_large);
  }
  std::string text;
  const bool ok = ReadAll(fd, size, max_bytes, &text);
  const std::string reason = ok ? "" : ErrnoText();
  ::close(fd);
  if (!ok) throw InputError(path, key, "", "cannot read file (" + reason + ")");
  if (text.size() > max_bytes) throw InputError(path, key, "", too_large);
  return text;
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
  CheckRegularOrAbsent(path, "");
  fd_ = ::open(path.c_str(),
               O_WRONLY | O_APPEND | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | (create ? O_CREAT | O_EXCL : 0), 0644);
  if (fd_ < 0) throw IoError(path, "cannot open for appending: " + ErrnoText());
  struct stat info;
  if (::fstat(fd_, &info) != 0) throw IoError(path, "cannot read its size: " + ErrnoText());
  if (!S_ISREG(info.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(path, "", "", "is " + ModeKind(info.st_mode) + ", not a regular file; refusing to append to it");
  }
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
