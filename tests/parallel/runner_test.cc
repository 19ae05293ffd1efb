// parallel::run_items in one process: records in item order for any thread count
// and chunk size, a failing item ends the job with its index, committed chunks are reused
// by a resume (and only the missing items computed), a different campaign is refused.
#include <gtest/gtest.h>


#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "unthrottled/parallel/item_runner.h"
#include "unthrottled/parallel/record.h"
#include "test_support.h"

namespace unthrottled::parallel {
namespace {

// Item i's record: a few doubles and a text of length depending on i.
std::string record_of(std::int64_t i) {
  RecordWriter w;
  w.i64(i).f64(1.0 / (i + 1)).text(std::string(static_cast<std::size_t>(i % 7), 'a' + i % 26));
  return w.take();
}

ItemJob job_of(std::int64_t items, std::atomic<int>* calls = nullptr) {
  ItemJob job;
  job.name = "test";
  job.items = items;
  job.identity = {{"seed", "1"}};
  job.run = [calls](std::int64_t i) {
    if (calls) ++*calls;
    return record_of(i);
  };
  return job;
}

void expect_in_order(const Records& records, std::int64_t items) {
  ASSERT_EQ(records.size(), items);
  std::int64_t expected = 0;
  records.for_each([&](std::int64_t i, std::string_view r) {
    EXPECT_EQ(i, expected++);
    EXPECT_EQ(std::string(r), record_of(i));
  });
  EXPECT_EQ(expected, items);
}

TEST(ParallelRunner, RecordsInItemOrderForAnyThreadsAndChunks) {
  for (int threads : {1, 2, 5})
    for (std::int64_t chunk : {1, 7, 100}) {
      RunOptions o;
      o.threads = threads;
      o.chunk_items = chunk;
      const auto records = run_items(job_of(53), o);
      ASSERT_TRUE(records.has_value());
      expect_in_order(*records, 53);
    }
  const auto none = run_items(job_of(0), RunOptions{});
  ASSERT_TRUE(none.has_value());
  EXPECT_EQ(none->to_vector().size(), 0u);
}

TEST(ParallelRunner, DefaultChunkIsAHundredthWithinBounds) {
  EXPECT_EQ(default_chunk_items(5), 1);
  EXPECT_EQ(default_chunk_items(20000), 200);
  EXPECT_EQ(default_chunk_items(10000000), 1000);
}

TEST(ParallelRunner, FailingItemEndsTheJobNamingIt) {
  ItemJob job = job_of(40);
  job.run = [](std::int64_t i) -> std::string {
    if (i == 17) throw std::runtime_error("no periodic orbit");
    return record_of(i);
  };
  RunOptions o;
  o.threads = 2;
  o.chunk_items = 5;
  try {
    run_items(job, o);
    FAIL() << "no error";
  } catch (const JobError& e) {
    EXPECT_EQ(e.exit_code(), 1);
    EXPECT_NE(std::string(e.what()).find("item 17: no periodic orbit"), std::string::npos) << e.what();
  }
}

TEST(ParallelRunner, ResumeComputesOnlyMissingChunks) {
  const testing::TempDir temp("resume");
  const std::string dir = temp.str();
  RunOptions o;
  o.threads = 2;
  o.chunk_items = 10;
  o.checkpoint_dir = dir;
  std::atomic<int> calls{0};
  const auto first = run_items(job_of(95, &calls), o);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(calls.load(), 95);
  ASSERT_TRUE(std::filesystem::exists(dir + "/chunks/manifest.json"));
  ASSERT_TRUE(std::filesystem::exists(dir + "/chunks/chunk_00000009"));
  // As if killed: two chunks never committed, one left half-written.
  std::filesystem::remove(dir + "/chunks/chunk_00000003");
  std::filesystem::remove(dir + "/chunks/chunk_00000009");
  std::filesystem::resize_file(dir + "/chunks/chunk_00000005", 40);
  std::ofstream(dir + "/chunks/chunk_00000004.tmp.123") << "partial";
  calls = 0;
  o.resume = true;
  o.chunk_items = 3;  // a resume keeps the manifest's chunk size
  const auto resumed = run_items(job_of(95, &calls), o);
  ASSERT_TRUE(resumed.has_value());
  EXPECT_EQ(calls.load(), 10 + 5 + 10);
  expect_in_order(*resumed, 95);
  EXPECT_FALSE(std::filesystem::exists(dir + "/chunks/chunk_00000004.tmp.123"));
  resumed->discard();
  EXPECT_FALSE(std::filesystem::exists(dir + "/chunks"));
}

TEST(ParallelRunner, ResumeRefusesAnotherCampaign) {
  const testing::TempDir temp("refuse");
  const std::string dir = temp.str();
  RunOptions o;
  o.checkpoint_dir = dir;
  ASSERT_TRUE(run_items(job_of(30), o).has_value());
  o.resume = true;
  ItemJob other = job_of(30);
  other.identity = {{"seed", "2"}};
  try {
    run_items(other, o);
    FAIL() << "no error";
  } catch (const JobError& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find("seed 1, this one 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(run_items(job_of(31), o), JobError);  // another item count
  // Without --resume the old chunks are dropped and the campaign starts afresh.
  o.resume = false;
  const auto fresh = run_items(other, o);
  ASSERT_TRUE(fresh.has_value());
  expect_in_order(*fresh, 30);
}

TEST(ParallelRecord, DoublesAndTextsRoundTripBitForBit) {
  RecordWriter w;
  w.f64(0.1 + 0.2).f64(-0.0).i64(-5).boolean(true).text("a,b\n");
  RecordReader r(w.bytes());
  EXPECT_EQ(r.f64(), 0.1 + 0.2);
  EXPECT_TRUE(std::signbit(r.f64()));
  EXPECT_EQ(r.i64(), -5);
  EXPECT_TRUE(r.boolean());
  EXPECT_EQ(r.text(), "a,b\n");
  EXPECT_TRUE(r.done());
  EXPECT_THROW(r.f64(), std::out_of_range);
}

}  // namespace
}  // namespace unthrottled::parallel
