// The background writer of `pitch render`: jobs run in posting order, one at a time, and a
// failure reaches the poster.
#include "tools/render_jobs/ordered_worker.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace {

TEST(OrderedWorker, RunsJobsInOrder) {
  std::vector<int> done;
  pitch::OrderedWorker w(2);
  for (int i = 0; i < 200; ++i) w.post([&done, i] { done.push_back(i); });
  w.finish();
  ASSERT_EQ(done.size(), 200u);
  for (int i = 0; i < 200; ++i) EXPECT_EQ(done[static_cast<std::size_t>(i)], i);
  w.finish();  // nothing left: returns at once
}

TEST(OrderedWorker, FailureReachesThePoster) {
  std::atomic<int> ran{0};
  pitch::OrderedWorker w(1);
  w.post([&] { ++ran; });
  w.post([] { throw std::runtime_error("disk full"); });
  bool thrown = false;
  try {
    for (int i = 0; i < 100; ++i) w.post([&] { ++ran; });
    w.finish();
  } catch (const std::runtime_error& e) {
    thrown = true;
    EXPECT_STREQ(e.what(), "disk full");
  }
  EXPECT_TRUE(thrown);
  EXPECT_THROW(w.finish(), std::runtime_error);
  // Jobs after the failure never run (at most the one queued before it was seen).
  EXPECT_LE(ran.load(), 2);
}

TEST(OrderedWorker, DestructorRunsWhatIsQueued) {
  std::vector<int> done;
  {
    pitch::OrderedWorker w(4);
    for (int i = 0; i < 4; ++i) w.post([&done, i] { done.push_back(i); });
  }
  EXPECT_EQ(done, (std::vector<int>{0, 1, 2, 3}));
}

}  // namespace
