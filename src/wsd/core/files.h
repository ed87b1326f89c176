// Safe outputs: every write is checked, results files are replaced atomically, rows are appended
// whole, and a path given by the user is never allowed to clobber a special file.
//
// Failure tiers: a path the user named badly (a FIFO, a device, a folder that already holds
// results) is an InputError (exit 2, nothing written); an I/O fault while writing (full disk,
// short write, read-only medium) is an IoError naming the path (exit 1).
//
// Symlinks: an output path that is a symlink is written through — the link stays and its target is
// replaced atomically — provided the target is a regular file (or, for folders, a directory);
// anything else (FIFO, device, socket, a link to one) is refused.
#pragma once

#include <sys/types.h>

#include <stdexcept>
#include <string>

namespace wsd {

// An I/O fault on a file that was accepted as an output: the CLI reports it on one line, exit 1.
class IoError : public std::runtime_error {
 public:
  IoError(const std::string& path, const std::string& problem);
};

// Writes `content` to `path` through a temporary file in the same folder, fsync and a rename; on
// failure removes the temporary and throws (InputError for a path that cannot be an output, with
// `key` the option that named it; IoError for a failed write). Leaves either the old file or the
// whole new one.
void WriteFileAtomically(const std::string& path, const std::string& content, const std::string& key = "");

// Creates `path` and its parents; an InputError naming the path (and `key`) if that fails or if
// `path` exists and is not a directory (or a symlink to one).
void MakeDirectories(const std::string& path, const std::string& key = "");

// Whether `path` names an existing folder (or a symlink to one) that holds anything.
bool FolderHasEntries(const std::string& path);

// Whether `path` exists, or is a regular file (or a symlink to one). Never throw: a path the system
// refuses to look up (a name too long, a folder without permission) counts as absent.
bool PathExists(const std::string& path);
bool IsRegularFile(const std::string& path);

// The content of `path`, read up to `max_bytes` (one byte past it at most, so /dev/zero or a huge
// file cannot fill the memory); an InputError naming `path` with `folder`, `unreadable` or
// `too_large` as its message when it is a folder, cannot be opened or holds more.
std::string ReadFileAtMost(const std::string& path, size_t max_bytes, const std::string& folder,
                           const std::string& unreadable, const std::string& too_large);

// The whole content of a file; an InputError naming `path` and `key` if it cannot be read.
std::string ReadFile(const std::string& path, const std::string& key = "");

// Replaces stdout's failure state by an IoError ("writing stdout: No space left on device") —
// call after the last write to stdout; fflush is part of the check.
void CheckStdout();

// A user-supplied name (planner, robot label, experiment) checked before it becomes one path
// component: it must be 1 ... kMaxFileNameLength characters of letters, digits, '-', '_', '.' and
// '+', and not only dots (so "a/b", "../x", "" and ".." are refused). Returns the name; else an
// InputError naming `source`, `key` and the value (cut to 40 characters). Rejecting rather than
// rewriting keeps two different names from mapping to one file.
constexpr size_t kMaxFileNameLength = 100;
std::string SafeFileName(const std::string& name, const std::string& source, const std::string& key);

// A file opened for appending whole records (rows.csv). Each Append is one write(2) of the whole
// record (retried on a short write, every return checked), so a process killed at any instant
// leaves only whole records plus at most one torn tail that a reader can drop; a failed write (full
// disk) is truncated back to the last whole record before the IoError is thrown. Records are
// flushed to the kernel at once (SIGKILL loses nothing appended) and made durable with fdatasync
// at most kSyncInterval seconds apart and at Close, so a power failure loses at most that window
// (an fdatasync per record costs ~5 ms on an ext4 virtual disk).
class AppendFile {
 public:
  static constexpr double kSyncInterval = 1.0;  // seconds

  // Opens (creating when `create`) `path` for appending; IoError if that fails.
  AppendFile(const std::string& path, bool create);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  void Append(const std::string& record);  // IoError naming the path on any failure
  void Close();                            // fdatasync and close; IoError on failure
  const std::string& path() const { return path_; }

 private:
  void Sync();
  std::string path_;
  int fd_ = -1;
  off_t size_ = 0;  // bytes of whole records: a failed Append truncates back to it
  double last_sync_ = 0.0;
};

}  // namespace wsd
