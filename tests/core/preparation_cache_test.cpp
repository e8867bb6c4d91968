// The preparation cache (core/preparation_cache.h): one build per key however
// many ask, at once or later; statistics that count what happened; the one
// eviction rule (beyond the budget the least recently used entry the current
// render does not use goes, and one it uses never does); nothing shared
// between two caches; a failed build keeps nothing.
#include "core/preparation_cache.h"

#include "core/check.h"
#include "support/preparation_stats.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace limner {
namespace {

ContentKey key_of(uint64_t n) { return ContentHasher().add(n).key(); }

// Gets entry `n` of kind "test", made `bytes` big; counts builds in `builds`.
std::shared_ptr<const int> get(PreparationCache& cache, uint64_t n, size_t bytes, int* builds = nullptr) {
  return cache.get<int>("test", key_of(n), [&] {
    if (builds) ++*builds;
    return Prepared<int>{std::make_shared<const int>(int(n)), bytes};
  });
}

PreparationKindStats stats_of(const PreparationCache& cache, const std::string& kind) {
  return testing::kind_stats(cache, kind);
}

TEST(PreparationCache, BuildsOnceAndCountsHitsAndMisses) {
  PreparationCache cache;
  int builds = 0;
  const auto first = get(cache, 1, 10, &builds);
  const auto again = get(cache, 1, 10, &builds);
  EXPECT_EQ(first.get(), again.get());
  EXPECT_EQ(*first, 1);
  EXPECT_EQ(builds, 1);
  get(cache, 2, 5, &builds);
  EXPECT_EQ(builds, 2);
  const PreparationKindStats s = stats_of(cache, "test");
  EXPECT_EQ(s.entries, 2u);
  EXPECT_EQ(s.bytes, 15u);
  EXPECT_EQ(s.hits, 1u);
  EXPECT_EQ(s.misses, 2u);
  EXPECT_EQ(s.builds, 2u);
  EXPECT_EQ(s.evictions, 0u);
  EXPECT_EQ(cache.bytes(), 15u);
}

TEST(PreparationCache, KindsAreSeparateAndOneKindHasOneType) {
  PreparationCache cache;
  get(cache, 1, 1);
  const auto other = cache.get<int>("other", key_of(1), [] { return Prepared<int>{std::make_shared<const int>(7), 1}; });
  EXPECT_EQ(*other, 7);
  EXPECT_EQ(*get(cache, 1, 1), 1);
  EXPECT_THROW(cache.get<double>("test", key_of(1), [] { return Prepared<double>{std::make_shared<const double>(1), 1}; }),
               InvariantViolation);
}

TEST(PreparationCache, ThreadsAskingAtOnceShareOneBuild) {
  PreparationCache cache;
  std::atomic<int> builds{0};
  std::vector<std::shared_ptr<const int>> got(8);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] {
      got[t] = cache.get<int>("slow", key_of(3), [&] {
        ++builds;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the others arrive meanwhile
        return Prepared<int>{std::make_shared<const int>(3), 1};
      });
    });
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(builds.load(), 1);
  for (const auto& value : got) EXPECT_EQ(value.get(), got[0].get());
  const PreparationKindStats s = stats_of(cache, "slow");
  EXPECT_EQ(s.misses + s.hits, got.size());
  EXPECT_EQ(s.builds, 1u);
  EXPECT_GT(s.build_seconds, 0.04);
}

TEST(PreparationCache, BeyondTheBudgetTheLeastRecentlyUsedGoes) {
  PreparationCache cache(100);
  int builds = 0;
  get(cache, 1, 40, &builds);
  get(cache, 2, 40, &builds);
  get(cache, 1, 40, &builds);  // 1 is now more recent than 2
  cache.begin_render();
  get(cache, 3, 40, &builds);  // 120 bytes: 2, the least recently used, goes
  EXPECT_EQ(stats_of(cache, "test").evictions, 1u);
  EXPECT_EQ(cache.bytes(), 80u);
  EXPECT_EQ(builds, 3);
  get(cache, 1, 40, &builds);
  EXPECT_EQ(builds, 3);  // kept
  get(cache, 2, 40, &builds);
  EXPECT_EQ(builds, 4);  // made again
}

TEST(PreparationCache, AnEntryTheCurrentRenderUsesIsNeverDropped) {
  PreparationCache cache(100);
  cache.begin_render();
  const auto* first = get(cache, 1, 80).get();
  get(cache, 2, 80);  // over budget, but this render uses both
  EXPECT_EQ(stats_of(cache, "test").evictions, 0u);
  EXPECT_EQ(get(cache, 1, 80).get(), first);
  EXPECT_EQ(cache.bytes(), 160u);
  // The next render: what the last one used least recently goes first, until within budget.
  cache.begin_render();
  EXPECT_EQ(stats_of(cache, "test").evictions, 1u);
  EXPECT_EQ(cache.bytes(), 80u);
  int builds = 0;
  EXPECT_EQ(get(cache, 1, 80, &builds).get(), first);  // 1 was used last
  EXPECT_EQ(builds, 0);
}

TEST(PreparationCache, AnEntryStillHeldOutlivesItsEviction) {
  PreparationCache cache(10);
  const auto held = get(cache, 1, 10);
  cache.begin_render();
  get(cache, 2, 10);
  EXPECT_EQ(stats_of(cache, "test").evictions, 1u);
  EXPECT_EQ(*held, 1);  // the cache forgot it; its holder still has it
}

TEST(PreparationCache, TwoCachesShareNothing) {
  PreparationCache one, two;
  int builds = 0;
  get(one, 1, 1, &builds);
  get(two, 1, 1, &builds);
  EXPECT_EQ(builds, 2);
  EXPECT_EQ(stats_of(two, "test").hits, 0u);
}

TEST(PreparationCache, AFailedBuildKeepsNothing) {
  PreparationCache cache;
  EXPECT_THROW(cache.get<int>("test", key_of(1), []() -> Prepared<int> { throw std::runtime_error("bad"); }),
               std::runtime_error);
  EXPECT_EQ(cache.bytes(), 0u);
  int builds = 0;
  EXPECT_EQ(*get(cache, 1, 4, &builds), 1);
  EXPECT_EQ(builds, 1);
}

TEST(ContentKey, EveryInputAndItsOrderCount) {
  EXPECT_EQ(ContentHasher().add("ab").add("c").key(), ContentHasher().add("ab").add("c").key());
  EXPECT_NE(ContentHasher().add("ab").add("c").key(), ContentHasher().add("a").add("bc").key());
  EXPECT_NE(ContentHasher().add(uint64_t(1)).key(), ContentHasher().add(uint64_t(2)).key());
  EXPECT_EQ(ContentHasher().add(0.0).key(), ContentHasher().add(-0.0).key());
}

}  // namespace
}  // namespace limner
