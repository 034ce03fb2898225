// Safe inputs and outputs (include/meo/core/io/file_output.hpp): symlinks at the old predictable
// temporary name and at the target, a directory target, FIFO, /dev/zero and directory inputs, a
// read-only folder, the all-or-nothing commit of several outputs with its rollback, and the
// temporaries SIGINT/SIGTERM remove once install_temp_cleanup_on_signals() ran.
#include "meo/core/io/file_output.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <future>
#include <sstream>
#include <string>
#include <vector>

namespace meo {
namespace {

class FileOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/meo_file_output_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    ::chmod(dir_.c_str(), 0755);
    const std::string cmd = "rm -rf '" + dir_ + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    DIR* d = ::opendir(dir_.c_str());
    while (dirent* e = d ? ::readdir(d) : nullptr) {
      const std::string n = e->d_name;
      if (n != "." && n != "..") out.push_back(n);
    }
    if (d) ::closedir(d);
    return out;
  }

  std::string dir_;
};

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void put(const std::string& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

bool contains(const Status& s, const std::string& what) { return s.message().find(what) != std::string::npos; }

TEST_F(FileOutput, WritesANewFileWithTheUsualPermissions) {
  const mode_t old = ::umask(022);
  const Status s = write_file_atomic(path("out.bvh"), "hello");
  ::umask(old);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(slurp(path("out.bvh")), "hello");
  struct stat st {};
  ASSERT_EQ(::stat(path("out.bvh").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  EXPECT_EQ(entries(), std::vector<std::string>{"out.bvh"}) << "a temporary was left behind";
}

TEST_F(FileOutput, ReplacingKeepsTheOldPermissions) {
  put(path("out.bvh"), "old");
  ASSERT_EQ(::chmod(path("out.bvh").c_str(), 0640), 0);
  ASSERT_TRUE(write_file_atomic(path("out.bvh"), "new").ok());
  EXPECT_EQ(slurp(path("out.bvh")), "new");
  struct stat st {};
  ASSERT_EQ(::stat(path("out.bvh").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST_F(FileOutput, ASymlinkAtTheOldTemporaryNameIsNotFollowed) {
  // Before: OUT.meo-tmp was opened with O_TRUNC, so a link there overwrote its target.
  put(path("victim"), "precious");
  ASSERT_EQ(::symlink(path("victim").c_str(), path("out.bvh.meo-tmp").c_str()), 0);
  ASSERT_TRUE(write_file_atomic(path("out.bvh"), "motion").ok());
  EXPECT_EQ(slurp(path("victim")), "precious");
  EXPECT_EQ(slurp(path("out.bvh")), "motion");
  struct stat st {};
  ASSERT_EQ(::lstat(path("out.bvh.meo-tmp").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(entries().size(), 3u);  // victim, the link, out.bvh: no temporary left
}

TEST_F(FileOutput, ASymlinkTargetIsRefused) {
  put(path("victim"), "precious");
  ASSERT_EQ(::symlink(path("victim").c_str(), path("out.bvh").c_str()), 0);
  const Status s = write_file_atomic(path("out.bvh"), "motion");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(contains(s, path("out.bvh") + ": is a symbolic link")) << s.message();
  EXPECT_EQ(slurp(path("victim")), "precious");
  struct stat st {};
  ASSERT_EQ(::lstat(path("out.bvh").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(entries().size(), 2u);
}

TEST_F(FileOutput, ADirectoryTargetIsRefused) {
  ASSERT_EQ(::mkdir(path("out.bvh").c_str(), 0755), 0);
  const Status s = write_file_atomic(path("out.bvh"), "motion");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(contains(s, "out.bvh: is a directory")) << s.message();
  struct stat st {};
  ASSERT_EQ(::stat(path("out.bvh").c_str(), &st), 0);
  EXPECT_TRUE(S_ISDIR(st.st_mode));
  EXPECT_EQ(entries().size(), 1u);
}

TEST_F(FileOutput, AMissingFolderNamesTheFolder) {
  const Status s = write_file_atomic(path("no/such/out.bvh"), "motion");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(contains(s, "cannot create a file in folder '" + path("no/such") + "'")) << s.message();
  EXPECT_TRUE(entries().empty());
}

// As root, permissions do not stop a write; the check then runs in a child as "nobody".
int write_as_unprivileged(const std::string& target) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(3);
    const Status s = write_file_atomic(target, "motion");
    ::_exit(s.ok() ? 0 : (s.message().find("cannot create a file in folder") != std::string::npos ? 1 : 2));
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(FileOutput, AReadOnlyFolderIsAClearErrorAndStaysEmpty) {
  ASSERT_EQ(::chmod(dir_.c_str(), 0555), 0);
  EXPECT_EQ(write_as_unprivileged(path("out.bvh")), 1);
  ::chmod(dir_.c_str(), 0755);
  EXPECT_TRUE(entries().empty());
}

TEST_F(FileOutput, AFifoInputIsRefusedWithoutBlocking) {
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0644), 0);
  auto read = std::async(std::launch::async, [&] { return read_regular_file(path("pipe"), 1 << 20, "program"); });
  if (read.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
    // Unblock the reader so that the test ends, then fail.
    const int fd = ::open(path("pipe").c_str(), O_WRONLY);
    if (fd >= 0) ::close(fd);
    FAIL() << "reading a FIFO blocked";
  }
  const auto r = read.get();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kIoError);
  EXPECT_TRUE(contains(r.status(), path("pipe") + ": is a FIFO (named pipe), not a regular file"))
      << r.status().message();
}

TEST_F(FileOutput, DevZeroIsRefusedBeforeReading) {
  const auto start = std::chrono::steady_clock::now();
  const auto r = read_regular_file("/dev/zero", std::uint64_t{1} << 30, "BVH file");
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(contains(r.status(), "/dev/zero: is a character device, not a regular file")) << r.status().message();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST_F(FileOutput, ADirectoryInputSaysSo) {
  const auto r = read_regular_file(dir_, 1 << 20, "BVH file");
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(contains(r.status(), dir_ + ": is a directory")) << r.status().message();
  EXPECT_FALSE(contains(r.status(), "empty"));
}

TEST_F(FileOutput, InputsOverTheLimitAndMissingOnes) {
  put(path("big"), std::string(100, 'x'));
  auto r = read_regular_file(path("big"), 99, "program");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kOutOfRange);
  EXPECT_TRUE(contains(r.status(), "the program is 100 bytes, over the limit of 99 bytes")) << r.status().message();
  r = read_regular_file(path("big"), 100, "program");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->size(), 100u);
  r = read_regular_file(path("none"), 100, "program");
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(contains(r.status(), path("none") + ": cannot open program (No such file or directory)"))
      << r.status().message();
}

TEST_F(FileOutput, ABatchCommitsAllOutputs) {
  put(path("a.bvh"), "old a");
  OutputBatch batch;
  ASSERT_TRUE(batch.add(path("a.bvh"), "new a").ok());
  ASSERT_TRUE(batch.add(path("r.json"), "report").ok());
  // Nothing is replaced before the commit.
  EXPECT_EQ(slurp(path("a.bvh")), "old a");
  ASSERT_TRUE(batch.commit().ok());
  EXPECT_EQ(slurp(path("a.bvh")), "new a");
  EXPECT_EQ(slurp(path("r.json")), "report");
  EXPECT_EQ(entries().size(), 2u) << "a temporary or backup was left behind";
}

TEST_F(FileOutput, AFailedAddLeavesEverythingAsItWas) {
  put(path("a.bvh"), "old a");
  {
    OutputBatch batch;
    ASSERT_TRUE(batch.add(path("a.bvh"), "new a").ok());
    const Status s = batch.add("/nonexistent/r.json", "report");
    ASSERT_FALSE(s.ok());
    EXPECT_TRUE(contains(s, "/nonexistent/r.json")) << s.message();
  }  // not committed: the temporary of a.bvh goes
  EXPECT_EQ(slurp(path("a.bvh")), "old a");
  EXPECT_EQ(entries(), std::vector<std::string>{"a.bvh"});
}

TEST_F(FileOutput, AFailedRenameRollsBackTheEarlierOnes) {
  put(path("a.bvh"), "old a");
  OutputBatch batch;
  ASSERT_TRUE(batch.add(path("a.bvh"), "new a").ok());
  ASSERT_TRUE(batch.add(path("new.bvh"), "new file").ok());
  ASSERT_TRUE(batch.add(path("r.json"), "report").ok());
  // Between writing and committing, the last target becomes a directory.
  ASSERT_EQ(::mkdir(path("r.json").c_str(), 0755), 0);
  const Status s = batch.commit();
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(contains(s, "r.json: is a directory")) << s.message();
  EXPECT_EQ(slurp(path("a.bvh")), "old a") << "the first output was not rolled back";
  struct stat st {};
  EXPECT_NE(::lstat(path("new.bvh").c_str(), &st), 0) << "a new output survived the rollback";
  std::vector<std::string> left = entries();
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"a.bvh", "r.json"}));
}

TEST_F(FileOutput, OneTargetTwiceIsRefused) {
  OutputBatch batch;
  ASSERT_TRUE(batch.add(path("a.bvh"), "a").ok());
  const Status s = batch.add(path("a.bvh"), "b");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(contains(s, "named for two outputs")) << s.message();
}

bool has_temporary(const std::vector<std::string>& names) {
  return std::any_of(names.begin(), names.end(),
                     [](const std::string& n) { return n.find(".meo-") != std::string::npos; });
}

// A child process with two outputs staged (their temporaries exist) is sent SIGTERM or SIGINT: it
// dies of that signal, as without meo, and leaves no temporary. 40 finished writes before it show
// that the fixed table's slots are given back.
TEST_F(FileOutput, ASignalRemovesTheTemporariesOfAWriteUnderWay) {
  for (const int sig : {SIGTERM, SIGINT}) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      install_temp_cleanup_on_signals();
      for (int i = 0; i < 40; ++i) {
        if (!write_file_atomic(path("done.bvh"), "frame " + std::to_string(i)).ok()) ::_exit(2);
      }
      OutputBatch batch;
      if (!batch.add(path("a.bvh"), std::string(1 << 20, 'a')).ok() || !batch.add(path("b.json"), "{}").ok()) {
        ::_exit(3);
      }
      if (!has_temporary(entries())) ::_exit(4);  // the test would prove nothing
      ::kill(::getpid(), sig);
      ::_exit(5);  // not reached: the signal ends the process
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "signal " << sig << ": exit " << WEXITSTATUS(status);
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_EQ(entries(), std::vector<std::string>{"done.bvh"}) << "signal " << sig;
    EXPECT_EQ(slurp(path("done.bvh")), "frame 39");
  }
}

// The library never installs a handler: only install_temp_cleanup_on_signals() does, and it keeps
// an ignored signal ignored and a host's own handler.
TEST_F(FileOutput, OnlyTheInstallCallSetsHandlersAndItKeepsTheHostsOwn) {
  ASSERT_TRUE(write_file_atomic(path("x.bvh"), "x").ok());
  struct sigaction now {};
  ASSERT_EQ(::sigaction(SIGTERM, nullptr, &now), 0);
  EXPECT_EQ(now.sa_handler, SIG_DFL) << "writing a file installed a SIGTERM handler";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGINT, SIG_IGN);
    install_temp_cleanup_on_signals();
    struct sigaction i {
    }, t{};
    ::sigaction(SIGINT, nullptr, &i);
    ::sigaction(SIGTERM, nullptr, &t);
    if (i.sa_handler != SIG_IGN) ::_exit(2);
    if (t.sa_handler == SIG_DFL || t.sa_handler == SIG_IGN) ::_exit(3);
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: an ignored SIGINT was taken over; 3: no SIGTERM handler";
}

// What a host's own handler calls: the temporaries go, the write under way then fails cleanly.
TEST_F(FileOutput, RemoveLiveTemporariesForAHostsHandler) {
  OutputBatch batch;
  ASSERT_TRUE(batch.add(path("a.bvh"), "a").ok());
  ASSERT_TRUE(has_temporary(entries()));
  remove_live_temporaries();
  EXPECT_TRUE(entries().empty());
  const Status s = batch.commit();
  EXPECT_EQ(s.code(), StatusCode::kIoError) << s.message();
  EXPECT_TRUE(entries().empty());
  // The slots were given back: later writes are listed and finish as usual.
  for (int i = 0; i < 40; ++i) ASSERT_TRUE(write_file_atomic(path("b.bvh"), "b").ok());
  EXPECT_EQ(entries(), std::vector<std::string>{"b.bvh"});
}

}  // namespace
}  // namespace meo
