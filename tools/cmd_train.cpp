// meo train ...: runs meo-train, the trainer beside this program (it links libtorch, so it is a
// separate program; tools/train_main.cpp).
#include <limits.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace meo::cli {

int cmd_train(int argc, char** argv) {
  // The directory of this very program (not of argv[0], which may be a link or a bare name).
  std::string dir;
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    const std::string path(self, static_cast<size_t>(n));
    dir = path.substr(0, path.find_last_of('/') + 1);
  }
  const std::string helper = dir + "meo-train";
  std::vector<char*> args;
  args.push_back(const_cast<char*>(helper.c_str()));
  for (int i = 0; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  if (!dir.empty()) execv(helper.c_str(), args.data());
  const int first_error = errno;
  execvp("meo-train", args.data());
  std::fprintf(stderr, "meo: cannot run %s (meo-train is built only with libtorch): %s\n", helper.c_str(),
               std::strerror(dir.empty() ? errno : first_error));
  return 1;
}

}  // namespace meo::cli
