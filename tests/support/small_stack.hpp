// Runs a test body on a thread with a small stack (std::thread cannot set one), so that a recursion
// the code must not have shows as a crash in the test (docs/LIMITS.md, tree walks).
#pragma once

#include <gtest/gtest.h>
#include <pthread.h>

#include <functional>

namespace meo::testing {

inline void on_stack_of(size_t bytes, const std::function<void()>& body) {
  pthread_attr_t attr;
  ASSERT_EQ(pthread_attr_init(&attr), 0);
  ASSERT_EQ(pthread_attr_setstacksize(&attr, bytes), 0);
  pthread_t thread;
  auto run = [](void* arg) -> void* {
    (*static_cast<const std::function<void()>*>(arg))();
    return nullptr;
  };
  ASSERT_EQ(pthread_create(&thread, &attr, run, const_cast<std::function<void()>*>(&body)), 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
}

}  // namespace meo::testing
