// A thread with a stack large enough for Assimp (meo/fbx/big_stack.hpp; docs/LIMITS.md, "FBX files").
#include "meo/fbx/big_stack.hpp"

#include <pthread.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <string>

namespace meo::fbx {
namespace {

struct Job {
  const std::function<void()>* body;
  std::string escaped;  // what an exception said, if one got out
};

void* run_job(void* arg) {
  auto* job = static_cast<Job*>(arg);
  try {
    (*job->body)();
  } catch (const std::exception& e) {
    job->escaped = e.what();
    if (job->escaped.empty()) job->escaped = "an exception";
  } catch (...) {
    job->escaped = "an unknown exception";
  }
  return nullptr;
}

}  // namespace

std::size_t assimp_stack_bytes(int64_t record_depth, int64_t model_depth) {
  constexpr std::size_t kBase = std::size_t{256} << 20;
  constexpr std::size_t kPerLevel = std::size_t{64} << 10;
  const auto levels = static_cast<std::size_t>(std::max<int64_t>(0, record_depth) + std::max<int64_t>(0, model_depth));
  return kBase + levels * kPerLevel;
}

Status run_on_big_stack(std::size_t stack_bytes, const std::function<void()>& body) {
  Job job{&body, {}};
  pthread_attr_t attr;
  if (pthread_attr_init(&attr) != 0) return OutOfRange("cannot set up a thread for Assimp");
  int rc = pthread_attr_setstacksize(&attr, stack_bytes);
  pthread_t thread;
  if (rc == 0) rc = pthread_create(&thread, &attr, run_job, &job);
  pthread_attr_destroy(&attr);
  if (rc != 0) {
    return OutOfRange("cannot start a thread with a " + std::to_string(stack_bytes >> 20) + " MiB stack for Assimp (" +
                      std::strerror(rc) + ")");
  }
  pthread_join(thread, nullptr);
  if (!job.escaped.empty()) return Status(StatusCode::kInternal, "Assimp threw " + job.escaped);
  return Status::Ok();
}

}  // namespace meo::fbx
