// pitch conform, percept column: the sense_body and hear messages built after each step are
// compared with the trace's `received` messages text for text. A copy of a real segment with
// one received message changed must FAIL on exactly that message (and name it), a dropped
// message counts as a mismatch, every reference trace matches in full, and a malformed
// `received` entry is bad input naming file and line.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/support/test_files.hpp"
#include "tools/exit_codes.hpp"
#include "tools/conform/conform.hpp"
#include "tools/conform/conform_received.hpp"

namespace {

using namespace pitch::conform;

const std::string kData = std::string(PITCH_TEST_DATA) + "/conform/";
const std::string kRcss = std::string(PITCH_TEST_DATA) + "/rcss/";

/// dash_cut.jsonl with `from` replaced by `to` (once, which must be found).
std::string edited_copy(const pitch::testing::TempDir& dir, const std::string& from, const std::string& to) {
  std::string text = pitch::testing::read_text(kData + "dash_cut.jsonl");
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::string path = (dir.path / "dash_cut_edited.jsonl").string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(ConformPercepts, ReadsTheReceivedMessages) {
  const Trace t = read_trace(kData + "dash_cut.jsonl");
  const Received r = read_received(t);
  EXPECT_TRUE(r.sense_body_recorded);
  ASSERT_EQ(r.rows.size(), t.rounds.size());
  EXPECT_TRUE(r.rows[0].recorded);  // the warm-up row: recorded, empty, never compared
  EXPECT_TRUE(r.rows[0].by_player[0].empty());
  ASSERT_EQ(r.rows[1].by_player[0].size(), 2u);
  EXPECT_EQ(r.rows[1].by_player[0][0], "(hear 0 referee play_on)");
  EXPECT_EQ(r.rows[4].by_player[0][0].rfind("(sense_body 4 (view_mode high normal) (stamina 7835 1 130465)", 0), 0u);
  // The hand-made trace records its hear messages only (every row must hold `received`).
  const Received tiny = read_received(read_trace(kData + "tiny_roll.jsonl"));
  EXPECT_FALSE(tiny.sense_body_recorded);
  for (const ReceivedRow& row : tiny.rows) EXPECT_TRUE(row.recorded);
  ASSERT_EQ(tiny.rows[4].by_player[0].size(), 1u);
  EXPECT_EQ(tiny.rows[4].by_player[0][0], "(hear 4 self \"hi\")");
}

TEST(ConformPercepts, RealSegmentMatchesInFull) {
  const FileResult r = replay_trace(read_trace(kData + "dash_cut.jsonl"), Options{});
  ASSERT_EQ(r.segments.size(), 2u);
  EXPECT_EQ(r.segments[0].messages, 2);   // row 1: the referee's play_on and the sense_body
  EXPECT_EQ(r.segments[1].messages, 20);  // rows 2..21: one sense_body each
  for (const SegmentResult& s : r.segments) {
    EXPECT_EQ(s.message_mismatches, 0) << s.segment << ": " << s.first_message.sim << " vs " << s.first_message.rec;
    EXPECT_TRUE(s.pass);
  }
}

TEST(ConformPercepts, AChangedMessageFails) {
  const pitch::testing::TempDir dir("conform_percept");
  const std::string path = edited_copy(dir, "(sense_body 4 (view_mode high normal) (stamina 7835 1 130465) (speed 0.37 0) (head_angle 0) (kick 0) (dash 3)",
                                       "(sense_body 4 (view_mode high normal) (stamina 7835 1 130465) (speed 0.37 0) (head_angle 0) (kick 0) (dash 4)");
  const FileResult r = replay_trace(read_trace(path), Options{});
  ASSERT_EQ(r.segments.size(), 2u);
  EXPECT_TRUE(r.segments[0].pass);
  const SegmentResult& s = r.segments[1];
  EXPECT_FALSE(s.pass);
  EXPECT_EQ(s.messages, 20);
  EXPECT_EQ(s.message_mismatches, 1);
  EXPECT_EQ(s.state_mismatches, 0);  // the states themselves still agree
  EXPECT_EQ(s.first_message.field, "l1.sense_body");
  EXPECT_EQ(s.first_message.round, 4);
  EXPECT_NE(s.first_message.sim.find("(dash 3)"), std::string::npos) << s.first_message.sim;
  EXPECT_NE(s.first_message.rec.find("(dash 4)"), std::string::npos) << s.first_message.rec;
  EXPECT_EQ(s.first.field, "l1.sense_body");

  std::ostringstream out, err;
  EXPECT_EQ(run_conform({path}, Options{}, false, true, out, err), pitch::kExitFail);
  EXPECT_NE(out.str().find("1/20"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("first percept mismatch: r4 l1.sense_body"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("22 sense_body/hear messages compared, 1 differ"), std::string::npos) << out.str();
  std::ostringstream json_out;
  run_conform({path}, Options{}, true, false, json_out, err);
  const nlohmann::json j = nlohmann::json::parse(json_out.str());
  EXPECT_EQ(j["files"][0]["segments"][1]["message_mismatches"], 1);
  EXPECT_EQ(j["files"][0]["segments"][1]["messages"], 20);
  EXPECT_EQ(j["files"][0]["segments"][1]["first_message"]["field"], "l1.sense_body");
}

TEST(ConformPercepts, AMissingMessageFails) {
  const pitch::testing::TempDir dir("conform_percept");
  const std::string path = edited_copy(dir, "\"(hear 0 referee play_on)\", ", "");
  const FileResult r = replay_trace(read_trace(path), Options{});
  const SegmentResult& s = r.segments[0];
  EXPECT_FALSE(s.pass);
  EXPECT_EQ(s.messages, 2);  // ours has two, the recording one: both positions count
  EXPECT_EQ(s.message_mismatches, 2);
  EXPECT_EQ(s.first_message.field, "l1.hear");
  EXPECT_EQ(s.first_message.sim, "(hear 0 referee play_on)");
  EXPECT_EQ(s.first_message.rec.rfind("(sense_body 1 ", 0), 0u);
}

TEST(ConformPercepts, MalformedReceivedIsBadInput) {
  const pitch::testing::TempDir dir("conform_percept");
  for (const auto& [from, to, detail] :
       {std::tuple<std::string, std::string, std::string>{"\"l1\": [\"(hear 0", "\"x9\": [\"(hear 0",
                                                          "received.x9: not a player of the header"},
        {"\"l1\": [\"(hear 0 referee play_on)\", ", "\"l1\": [7, ", "received.l1: expected strings, got 7"}}) {
    const std::string path = edited_copy(dir, from, to);
    const Trace t = read_trace(path);
    try {
      read_received(t);
      ADD_FAILURE() << detail << ": accepted";
    } catch (const TraceError& e) {
      EXPECT_EQ(e.line(), 3) << e.what();
      EXPECT_NE(std::string(e.what()).find(detail), std::string::npos) << e.what();
    }
    std::ostringstream out, err;
    EXPECT_EQ(run_conform({path}, Options{}, false, false, out, err), pitch::kExitBadInput);
    EXPECT_NE(err.str().find(path + ":3: " + detail), std::string::npos) << err.str();
  }
}

TEST(ConformPercepts, EveryReferenceTraceMatches) {
  int messages = 0;
  for (const std::string& f : trace_files(kRcss)) {
    const FileResult r = replay_trace(read_trace(f), Options{});
    for (const SegmentResult& s : r.segments) {
      messages += s.messages;
      EXPECT_EQ(s.message_mismatches, 0)
          << f << " " << s.segment << " r" << s.first_message.round << "\n  sim " << s.first_message.sim << "\n  rec "
          << s.first_message.rec;
    }
    messages += r.noise_deterministic.messages;
    EXPECT_EQ(r.noise_deterministic.message_mismatches, 0) << f;
  }
  // Every sense_body (4862) and hear (144) message the players received after round 0.
  EXPECT_EQ(messages, 5006);
}

}  // namespace
