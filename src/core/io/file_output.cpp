// Safe file input and output (include/meo/core/io/file_output.hpp, docs/LIMITS.md "Files").
#include "meo/core/io/file_output.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace meo {
namespace {

// The temporaries that exist now, for remove_live_temporaries(), which a signal handler calls: a
// fixed table of path buffers (no heap, no lock), each slot free, being filled, live or being
// removed. A path that does not fit, or a full table, is simply not listed (the temporary is still
// removed on every failure, only not by a signal). A removed slot is freed by its writer.
enum TempState : int { kFree, kFilling, kLive, kRemoving, kRemoved };
constexpr int kTempSlots = 32;
constexpr size_t kTempPathBytes = 4096;
// No initialiser: static storage starts zeroed, kFree is 0, so the table costs nothing at start-up.
struct TempSlot {
  std::atomic<int> state;
  char path[kTempPathBytes];
};
static_assert(kFree == 0, "a zeroed slot is free");
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");
TempSlot g_temps[kTempSlots];

int list_temp(const std::string& path) {
  if (path.size() >= kTempPathBytes) return -1;
  for (int i = 0; i < kTempSlots; ++i) {
    int free = kFree;
    if (!g_temps[i].state.compare_exchange_strong(free, kFilling)) continue;
    std::memcpy(g_temps[i].path, path.c_str(), path.size() + 1);
    g_temps[i].state.store(kLive, std::memory_order_release);
    return i;
  }
  return -1;
}

// After the temporary was renamed or removed. A slot a handler is removing now stays taken (the
// process is about to end).
void unlist_temp(int* slot) {
  if (*slot < 0) return;
  int state = kLive;
  if (!g_temps[*slot].state.compare_exchange_strong(state, kFree) && state == kRemoved) {
    g_temps[*slot].state.compare_exchange_strong(state, kFree);
  }
  *slot = -1;
}

// SIGINT and SIGTERM are held while a temporary is created and listed, so that no signal lands
// between the two.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t both;
    sigemptyset(&both);
    sigaddset(&both, SIGINT);
    sigaddset(&both, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &both, &old_);
  }
  ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t old_;
};

void remove_temporaries_and_reraise(int sig) {
  remove_live_temporaries();
  // SA_RESETHAND restored the default action; the signal is blocked until this handler returns,
  // then it ends the process as it would have without meo.
  ::raise(sig);
}

// Test only (tests/tools/signal_cleanup_test.sh, docs/LIMITS.md "Files"): MEO_TEST_WRITE_PAUSE_MS
// holds each written temporary open that long before it is closed and renamed, so that a signal
// can be sent while the write is under way.
void pause_for_tests() {
  const char* ms = std::getenv("MEO_TEST_WRITE_PAUSE_MS");
  if (ms == nullptr) return;
  const long n = std::strtol(ms, nullptr, 10);
  if (n <= 0 || n > 600000) return;
  timespec t{n / 1000, (n % 1000) * 1000000L};
  ::nanosleep(&t, nullptr);
}

std::string why() { return std::strerror(errno); }

// "a directory", "a FIFO (named pipe)", ... for a file that is not regular.
std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

std::string not_regular(const std::string& path, mode_t mode) {
  if (S_ISDIR(mode)) return path + ": is a directory, not a file";
  return path + ": is " + kind_of(mode) + ", not a regular file";
}

Expected<std::string> read_all(int fd, std::uint64_t max_bytes, const std::string& name, const std::string& what,
                               size_t expected = 0) {
  // Straight into the string: room for the expected size plus one byte, so that a file of the
  // size stat gave reaches end of file without growing; a stream (or a file that grew) grows it.
  std::string out;
  size_t used = 0;
  out.resize(std::max<size_t>(static_cast<size_t>(std::min<std::uint64_t>(expected, max_bytes)) + 1, 1 << 16));
  while (true) {
    if (used == out.size()) {
      const std::uint64_t cap = max_bytes < UINT64_MAX ? max_bytes + 1 : max_bytes;  // one past the limit is enough
      out.resize(static_cast<size_t>(std::min<std::uint64_t>(static_cast<std::uint64_t>(out.size()) * 2, cap)));
      if (used == out.size()) {
        return OutOfRange(name + ": the " + what + " is larger than the limit of " + std::to_string(max_bytes) +
                          " bytes");
      }
    }
    const ssize_t n = ::read(fd, &out[used], out.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      return IoError(name + ": read error (" + why() + ")");
    }
    if (n == 0) break;
    used += static_cast<size_t>(n);
    if (used > max_bytes) {
      return OutOfRange(name + ": the " + what + " is larger than the limit of " + std::to_string(max_bytes) +
                        " bytes");
    }
  }
  out.resize(used);
  return out;
}

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string base_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The process umask without changing it (Linux reports it in /proc/self/status; elsewhere the
// classic set-and-restore).
mode_t current_umask() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::strtoul(line.c_str() + 6, nullptr, 8));
  }
  const mode_t m = ::umask(022);
  ::umask(m);
  return m;
}

// A unique name beside `path` that does not exist now (for a hard-link backup). mkstemp makes it
// with O_EXCL; it is removed again so that link() can take the name (link never follows a symlink
// and fails if the name was taken meanwhile).
// The name is listed for remove_live_temporaries() (*slot) before link() can create it.
bool fresh_name(const std::string& path, const char* tag, std::string* out, int* slot) {
  std::string tmpl = folder_of(path) + "/." + base_of(path) + tag + "XXXXXX";
  SignalsHeld held;
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) return false;
  ::close(fd);
  ::unlink(tmpl.c_str());
  *slot = list_temp(tmpl);
  *out = tmpl;
  return true;
}

// Checks that `path` is a regular file or absent; sets *exists.
Status check_target(const std::string& path, bool* exists, struct stat* st) {
  if (path.empty()) return InvalidArgument("output file name is empty");
  if (::lstat(path.c_str(), st) != 0) {
    if (errno == ENOENT) {
      *exists = false;
      return Status::Ok();
    }
    return IoError(path + ": cannot write (" + why() + ")");
  }
  *exists = true;
  if (S_ISLNK(st->st_mode)) {
    return IoError(path + ": is a symbolic link; meo does not write through or over links (give the file's own path)");
  }
  if (!S_ISREG(st->st_mode)) return IoError(not_regular(path, st->st_mode) + "; not overwriting it");
  return Status::Ok();
}

}  // namespace

void remove_live_temporaries() {
  for (TempSlot& slot : g_temps) {
    int live = kLive;
    if (!slot.state.compare_exchange_strong(live, kRemoving, std::memory_order_acquire)) continue;
    ::unlink(slot.path);
    slot.state.store(kRemoved, std::memory_order_release);
  }
}

void install_temp_cleanup_on_signals() {
  for (const int sig : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0) continue;
    const bool has_handler = (old.sa_flags & SA_SIGINFO) != 0 || old.sa_handler != SIG_DFL;
    if (has_handler) continue;  // ignored (nohup, a background job) or the host's own: left alone
    struct sigaction act {};
    act.sa_handler = remove_temporaries_and_reraise;
    sigemptyset(&act.sa_mask);
    sigaddset(&act.sa_mask, SIGINT);
    sigaddset(&act.sa_mask, SIGTERM);
    act.sa_flags = SA_RESETHAND;
    ::sigaction(sig, &act, nullptr);
  }
}

Expected<std::string> read_regular_file(const std::string& path, std::uint64_t max_bytes, const std::string& what) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat on the same descriptor then
  // tells what was opened, so nothing can swap the file between the check and the read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return IoError(path + ": cannot open " + what + " (" + why() + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const Status s = IoError(path + ": cannot read " + what + " (" + why() + ")");
    ::close(fd);
    return s;
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return IoError(not_regular(path, st.st_mode));
  }
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    return OutOfRange(path + ": the " + what + " is " + std::to_string(st.st_size) + " bytes, over the limit of " +
                      std::to_string(max_bytes) + " bytes");
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  auto text = read_all(fd, max_bytes, path, what, static_cast<size_t>(st.st_size));
  ::close(fd);
  return text;
}

Expected<std::string> read_stream_fd(int fd, std::uint64_t max_bytes, const std::string& name) {
  return read_all(fd, max_bytes, name, "input");
}

OutputBatch::~OutputBatch() {
  if (!done_) discard();
}

void OutputBatch::discard() {
  for (Staged& s : staged_) {
    if (!s.temp.empty()) ::unlink(s.temp.c_str());
    unlist_temp(&s.temp_slot);
    s.temp.clear();
  }
  staged_.clear();
}

Status OutputBatch::add(const std::string& path, const std::string& data) {
  if (done_) return InvalidArgument(path + ": this batch of outputs was already committed");
  bool exists = false;
  struct stat st {};
  if (Status s = check_target(path, &exists, &st); !s.ok()) return s;
  for (const Staged& other : staged_) {
    struct stat ost {};
    const bool same_file =
        exists && ::stat(other.target.c_str(), &ost) == 0 && ost.st_dev == st.st_dev && ost.st_ino == st.st_ino;
    if (other.target == path || same_file) {
      return InvalidArgument(path + ": named for two outputs of one command");
    }
  }
  std::string temp = folder_of(path) + "/." + base_of(path) + ".meo-XXXXXX";
  int fd = -1;
  int slot = -1;
  {
    SignalsHeld held;
    fd = ::mkstemp(temp.data());  // O_CREAT|O_EXCL, mode 0600
    if (fd >= 0) slot = list_temp(temp);
  }
  if (fd < 0) {
    return IoError(path + ": cannot create a file in folder '" + folder_of(path) + "' (" + why() + ")");
  }
  // The new file gets the old one's permissions, or the usual 0666 less the umask.
  const mode_t mode = exists ? (st.st_mode & 07777) : (0666 & ~current_umask());
  Status failed = Status::Ok();
  if (::fchmod(fd, mode) != 0) failed = IoError(path + ": cannot set permissions (" + why() + ")");
  size_t at = 0;
  while (failed.ok() && at < data.size()) {
    const ssize_t n = ::write(fd, data.data() + at, data.size() - at);
    if (n < 0) {
      if (errno == EINTR) continue;
      failed = IoError(path + ": write failed (" + why() + ")");
      break;
    }
    at += static_cast<size_t>(n);
  }
  if (failed.ok()) pause_for_tests();
  if (failed.ok() && options_.fsync && ::fsync(fd) != 0) failed = IoError(path + ": fsync failed (" + why() + ")");
  if (::close(fd) != 0 && failed.ok()) failed = IoError(path + ": write failed (" + why() + ")");
  if (!failed.ok()) {
    ::unlink(temp.c_str());
    unlist_temp(&slot);
    return failed;
  }
  Staged s;
  s.target = path;
  s.temp = std::move(temp);
  s.temp_slot = slot;
  staged_.push_back(std::move(s));
  return Status::Ok();
}

Status OutputBatch::commit() {
  if (done_) return InvalidArgument("this batch of outputs was already committed");
  Status failed = Status::Ok();
  size_t i = 0;
  for (; i < staged_.size(); ++i) {
    Staged& s = staged_[i];
    // Again now: the target may have changed since add().
    struct stat st {};
    failed = check_target(s.target, &s.existed, &st);
    if (!failed.ok()) break;
    if (s.existed && staged_.size() > 1) {
      // Keep the previous file under a second name so a later failure can put it back.
      if (!fresh_name(s.target, ".meo-old-", &s.backup, &s.backup_slot) ||
          ::link(s.target.c_str(), s.backup.c_str()) != 0) {
        failed = IoError(s.target + ": cannot keep the previous file while replacing it (" + why() + ")");
        unlist_temp(&s.backup_slot);
        s.backup.clear();
        break;
      }
    }
    if (::rename(s.temp.c_str(), s.target.c_str()) != 0) {
      failed = IoError(s.target + ": cannot replace the file (" + why() + ")");
      if (!s.backup.empty()) ::unlink(s.backup.c_str());
      unlist_temp(&s.backup_slot);
      s.backup.clear();
      break;
    }
    unlist_temp(&s.temp_slot);
    s.temp.clear();
    s.renamed = true;
  }
  if (!failed.ok()) {
    // Put back, newest first, what the renames so far replaced.
    for (size_t j = i; j-- > 0;) {
      Staged& s = staged_[j];
      if (!s.renamed) continue;
      if (!s.backup.empty()) {
        ::rename(s.backup.c_str(), s.target.c_str());
      } else if (!s.existed) {
        ::unlink(s.target.c_str());
      }
      unlist_temp(&s.backup_slot);
      s.backup.clear();
    }
    discard();
    done_ = true;
    return failed;
  }
  for (Staged& s : staged_) {
    if (!s.backup.empty()) ::unlink(s.backup.c_str());
    unlist_temp(&s.backup_slot);
  }
  if (options_.fsync) {
    for (const Staged& s : staged_) {
      const int dfd = ::open(folder_of(s.target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
      }
    }
  }
  staged_.clear();
  done_ = true;
  return Status::Ok();
}

Status write_file_atomic(const std::string& path, const std::string& data, const FileWriteOptions& options) {
  OutputBatch batch(options);
  if (Status s = batch.add(path, data); !s.ok()) return s;
  return batch.commit();
}

}  // namespace meo
