// Files in and out, safely (docs/LIMITS.md, "Files"). Inputs must be regular files read up to a
// byte limit: a directory, a FIFO, a device (/dev/zero) or a socket is refused by name before a
// byte is read, and the open never blocks on a FIFO. Outputs are written to a temporary created
// with mkstemp in the target's own folder (O_CREAT|O_EXCL: an existing name, a symlink included,
// is never followed) and renamed into place; the target must be a regular file or absent (a
// symlink, a directory or a device there is refused), and the temporary is removed on every
// failure (and on SIGINT/SIGTERM once install_temp_cleanup_on_signals() ran). OutputBatch commits
// several outputs of one command all or nothing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "meo/core/status.hpp"

namespace meo {

// The whole of the regular file `path`, at most `max_bytes` bytes (kOutOfRange past it).
// `what` names the file in messages ("BVH file", "program", "rig map"). Errors: kIoError when it
// cannot be opened or read, or is not a regular file ("PATH: is a directory", "PATH: is a FIFO
// (named pipe), not a regular file", ...).
Expected<std::string> read_regular_file(const std::string& path, std::uint64_t max_bytes,
                                        const std::string& what = "file");

// Everything readable from an already open descriptor (stdin), at most `max_bytes` bytes.
Expected<std::string> read_stream_fd(int fd, std::uint64_t max_bytes, const std::string& name);

struct FileWriteOptions {
  bool fsync = false;  // fsync the file before the rename and its folder after it
};

// Several outputs of one command, all or nothing: add() writes each to its temporary at once
// (so a folder that does not exist or a full disk fails before anything is replaced); commit()
// renames them into place in order and, when one rename fails, puts back what the earlier ones
// replaced (their previous contents are kept as hard links until the commit ends). Destroying a
// batch that was not committed removes its temporaries and touches no target.
class OutputBatch {
 public:
  explicit OutputBatch(FileWriteOptions options = {}) : options_(options) {}
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;

  // Writes `data` to a fresh temporary beside `path`. Errors name `path`: a target that is not a
  // regular file, the same target twice in one batch, a folder that is missing or read-only.
  Status add(const std::string& path, const std::string& data);

  // Renames every temporary onto its target; on failure the targets are as they were before.
  Status commit();

  size_t size() const { return staged_.size(); }

 private:
  struct Staged {
    std::string target;
    std::string temp;      // empty once renamed
    std::string backup;    // a hard link to the target's previous file while committing
    bool existed = false;  // the target existed when committing
    bool renamed = false;
    int temp_slot = -1;  // where temp and backup are listed for remove_live_temporaries()
    int backup_slot = -1;
  };
  void discard();
  FileWriteOptions options_;
  std::vector<Staged> staged_;
  bool done_ = false;
};

// One output: OutputBatch with a single file.
Status write_file_atomic(const std::string& path, const std::string& data, const FileWriteOptions& options = {});

// Temporaries and signals (docs/LIMITS.md, "Files"). The library lists every temporary and backup
// name it creates beside a target while it exists (a fixed table; it installs no handler itself).
//
// Makes SIGINT and SIGTERM remove the listed temporaries, then end the process as the signal's
// default action would (the same exit status). Only where the disposition is the default: an
// ignored signal (nohup, a background job) stays ignored and a handler already installed is kept.
// The CLI calls it first thing; a host program may call it too (once, before its threads start).
void install_temp_cleanup_on_signals();

// Removes the temporaries that exist now (async-signal-safe: unlink() only, no allocation, no
// lock), for a host's own SIGINT/SIGTERM handler. A write under way then fails instead of
// renaming into place.
void remove_live_temporaries();

}  // namespace meo
