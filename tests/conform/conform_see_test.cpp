// pitch conform, see column: every recorded see message of a trace with recorded.see is compared
// with ours (tools/conform/conform_see.hpp). Both reference observation traces pass with the counts
// tests/conform/see_trace_test.cpp reports; a copy of observation.jsonl with one distance changed in
// one see must FAIL on exactly that see, and name it in the row, the table and the JSON.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/support/test_files.hpp"
#include "tools/exit_codes.hpp"
#include "tools/conform/conform.hpp"

namespace {

using namespace pitch::conform;

const std::string kRcss = std::string(PITCH_TEST_DATA) + "/rcss/";

SeeTally see_total(const FileResult& r) {
  SeeTally y;
  for (const SegmentResult& s : r.segments) y.add(s.see);
  return y;
}

void expect_trace_passes(const std::string& name, int messages, int entries) {
  const FileResult r = replay_trace(read_trace(kRcss + name), Options{});
  EXPECT_TRUE(r.pass()) << name;
  for (const SegmentResult& s : r.segments) {
    EXPECT_TRUE(s.pass) << name << " " << s.segment << ": " << s.note;
    EXPECT_FALSE(s.first_see.set()) << s.first_see.field << " sim " << s.first_see.sim << " rec " << s.first_see.rec;
  }
  const SeeTally y = see_total(r);
  EXPECT_EQ(y.messages, messages) << name;
  EXPECT_EQ(y.entries, entries) << name;
  EXPECT_EQ(y.messages_bad, 0) << name;
  EXPECT_EQ(y.entries_bad, 0) << name;
  EXPECT_EQ(y.messages_exact + y.messages_random_only, messages) << name;
  EXPECT_EQ(y.entries_exact + y.entries_random, entries) << name;
  // Every allowed difference is one of the three random forms, and some of each kind occur.
  EXPECT_EQ(y.form_change + y.form_team + y.form_unum, y.entries_random) << name;
  EXPECT_GT(y.form_change, 0) << name;
}

TEST(ConformSee, V19ObservationTracePasses) { expect_trace_passes("observation.jsonl", 303, 6019); }

TEST(ConformSee, V17ClassicObservationTracePasses) { expect_trace_passes("observation_v17.jsonl", 358, 7439); }

TEST(ConformSee, ACorruptedSeeFailsWithTheDifferenceShown) {
  const pitch::testing::TempDir dir("conform_see");
  std::string text = pitch::testing::read_text(kRcss + "observation.jsonl");
  const std::string from = "(see 1 ((f r b) 18.7 48 0 0)", to = "(see 1 ((f r b) 19.7 48 0 0)";
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(text.find(from, at + 1), std::string::npos);  // r2's see of row 1, the only one
  text.replace(at, from.size(), to);
  const std::string path = (dir.path / "observation_edited.jsonl").string();
  std::ofstream(path, std::ios::binary) << text;

  const FileResult r = replay_trace(read_trace(path), Options{});
  EXPECT_FALSE(r.pass());
  const SeeTally y = see_total(r);
  EXPECT_EQ(y.messages, 303);
  EXPECT_EQ(y.messages_bad, 1);
  EXPECT_EQ(y.entries_bad, 1);
  int failing = 0;
  for (const SegmentResult& s : r.segments) {
    if (s.pass) continue;
    ++failing;
    EXPECT_EQ(s.see.messages_bad, 1);
    EXPECT_EQ(s.message_mismatches, 0);  // sense_body and hear still agree
    EXPECT_EQ(s.state_mismatches, 0);
    EXPECT_EQ(s.first_see.round, 1);
    EXPECT_EQ(s.first_see.field, "r2.see: distance (entry 0)");
    EXPECT_EQ(s.first_see.sim, "((f r b) 18.7 48 0 0)");
    EXPECT_EQ(s.first_see.rec, "((f r b) 19.7 48 0 0)");
    EXPECT_EQ(s.first.field, s.first_see.field);
  }
  EXPECT_EQ(failing, 1);

  std::ostringstream out, err;
  EXPECT_EQ(run_conform({path}, Options{}, false, true, out, err), pitch::kExitFail);
  const std::string o = out.str();
  EXPECT_NE(o.find("first see mismatch: r1 r2.see: distance (entry 0)\n      sim: ((f r b) 18.7 48 0 0)\n"
                   "      rec: ((f r b) 19.7 48 0 0)"),
            std::string::npos)
      << o;
  EXPECT_NE(o.find("303 see messages compared"), std::string::npos) << o;
  EXPECT_NE(o.find(" 1 wrong"), std::string::npos) << o;

  std::ostringstream json_out;
  run_conform({path}, Options{}, true, false, json_out, err);
  const nlohmann::json j = nlohmann::json::parse(json_out.str());
  EXPECT_EQ(j["messages"]["see"]["messages"], 303);
  EXPECT_EQ(j["messages"]["see"]["wrong"], 1);
  EXPECT_EQ(j["messages"]["see"]["entries_wrong"], 1);
  EXPECT_FALSE(j["pass"].get<bool>());
}

}  // namespace
