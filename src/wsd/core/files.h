// Safe outputs: every write is checked, results files are replaced atomically, rows are appended
// whole, and a path given by the user is never allowed to clobber a special file.
//
// Failure tiers: a path the user named badly (a FIFO, a device, a folder that already holds
// results) is an InputError (exit 2, nothing written); an I/O fault while writing (full disk,
// short write, read-only medium) is an IoError naming the path (exit 1).
//
// One rule for every file wsd reads or writes (docs/limits.md, "Files"):
//  - an input file (config, robot, URDF, mixture) is opened O_NONBLOCK and checked with fstat to be
//    a regular file before a byte is read, so a FIFO, /dev/zero or a folder is an InputError, never
//    a hang or an allocation failure; symlinks to regular files are followed;
//  - a file inside a results folder, and every output file, is looked up with lstat / opened with
//    O_NOFOLLOW: anything but a regular file — a symlink, FIFO, device, socket, folder — is an
//    InputError before anything is modified;
//  - a new or replaced file is written through a temporary file in the same folder (O_EXCL), then
//    renamed over the old one;
//  - a results folder is locked (FolderLock) by every writer for the whole command.
#pragma once

#include <sys/types.h>

#include <stdexcept>
#include <string>
#include <vector>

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

// Creates `path` and its parents; an InputError naming the path (and `key`) if `path` exists and
// is not a directory (a symlink, even to a folder, is refused) or cannot be created, an IoError
// when the system refuses the write (permission denied, not permitted, a read-only file system).
void MakeDirectories(const std::string& path, const std::string& key = "");

// The marker of a folder wsd owns (docs/limits.md, "Folders wsd owns"): a regular file
// `.wsd-owned` whose first line is "wsd-owned: KIND" (KIND results, bench, ...), written into every
// folder wsd or its scripts create for their output. Nothing is ever emptied or replaced (`--force`,
// scripts/bench.sh --out) unless it holds the marker of its kind: a folder with a meta.json that
// wsd did not write, or a folder of another kind, is left alone.
constexpr char kOwnedMarker[] = ".wsd-owned";
// Writes dir/.wsd-owned for `kind` (atomically; IoError on failure).
void MarkFolderOwned(const std::string& dir, const std::string& kind);
// Whether dir/.wsd-owned is a regular file (not a symlink) whose first line names `kind`.
bool FolderOwnedAs(const std::string& dir, const std::string& kind);

// Whether `path` names an existing folder that holds anything.
bool FolderHasEntries(const std::string& path);

// Whether `path` exists, or is a regular file (or a symlink to one). Never throw: a path the system
// refuses to look up (a name too long, a folder without permission) counts as absent.
bool PathExists(const std::string& path);
bool IsRegularFile(const std::string& path);

// The content of the input file `path` (symlinks followed), read up to `max_bytes`; an InputError
// naming `path` with `folder`, `unreadable` or `too_large` as its message when it is a folder,
// cannot be opened or holds more, and one naming the kind of file when it is not a regular file
// (a FIFO, a device, a socket: checked before reading, so nothing blocks).
std::string ReadFileAtMost(const std::string& path, size_t max_bytes, const std::string& folder,
                           const std::string& unreadable, const std::string& too_large);

// The content of a file inside a results folder (rows.csv, meta.json, an artifact), opened with
// O_NOFOLLOW: an InputError naming `path` and `key` if it is a symlink, not a regular file, larger
// than `max_bytes` or unreadable.
constexpr size_t kMaxResultsFileBytes = size_t{1} << 32;  // 4 GiB
std::string ReadFile(const std::string& path, const std::string& key = "", size_t max_bytes = kMaxResultsFileBytes);

// Truncates the regular file `path` (opened O_NOFOLLOW) to `size` bytes: an InputError if it is not a
// regular file, an IoError if truncating fails.
void TruncateRegularFile(const std::string& path, size_t size);

// What lstat says `path` is, for messages: "a symlink", "a FIFO", "a device", "a socket", "a folder",
// "a regular file", or "" when it does not exist.
std::string FileKind(const std::string& path);

// An InputError naming `path` and `key` unless `path` is absent or a regular file (not a symlink),
// so a later write or truncation cannot touch anything else.
void CheckRegularOrAbsent(const std::string& path, const std::string& key);

// A path as printed in a message or a success line: control characters and bytes that are not
// UTF-8 escaped (errors.h OneLine), so a file name holding a newline stays on one line.
std::string ShownPath(const std::string& path);

// Refuses (InputError naming `key` and `output`) an output path that is one of `inputs`, holds one
// of them (a folder that --force would empty) or lies inside one (an input folder that would be
// modified); paths are compared after resolving symlinks and `..`, so two spellings of one file
// are one file. Inputs that do not exist are ignored.
void RefuseOutputOverInputs(const std::string& output, const std::vector<std::string>& inputs, const std::string& key);

// An advisory lock on a results folder (flock(2) on the folder itself, so no lock file is left
// behind and a killed holder's lock is released by the kernel). Every writer of a folder — wsd run
// (new folders, --resume), plan, merge's output, the Python run — holds it exclusively for the
// whole command; merge holds it shared on its input shards, so a shard being written is not read.
// A folder locked by another process is an InputError naming `key`, the folder and the holder's
// pid (from /proc/locks). The folder must exist and not be a symlink.
class FolderLock {
 public:
  enum class Mode { kExclusive, kShared };
  FolderLock(const std::string& dir, const std::string& key, Mode mode = Mode::kExclusive);
  ~FolderLock();
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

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
