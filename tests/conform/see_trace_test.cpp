// The see messages of the real server (observation.jsonl: v19 observers in synch-see mode;
// observation_v17.jsonl: one v17 observer in classic mode, every width x quality) against ours,
// through the conformance library's see comparison (tools/conform/conform_see.hpp):
//  * the schedule: which rounds carry a see, and (classic mode) whether it came before the
//    cycle's commands or after them, from a phase derived from the first recorded sees;
//  * every entry: exactly the same text, or, where the server draws at random (change terms,
//    team name, number), one of the other allowed forms with identical deterministic fields.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "tools/conform/conform_see.hpp"
#include "tools/conform/conform_trace.hpp"

namespace {

using pitch::conform::SeeReport;
using pitch::conform::SeeTally;
using Tally = SeeTally;

const std::string kData = PITCH_TEST_DATA;

struct FileResult {
  Tally tally;
  int schedule_sees = 0;
  bool schedule_ok = true;
};

FileResult check_file(const std::string& name) {
  const pitch::conform::Trace t = pitch::conform::read_trace(kData + "/rcss/" + name);
  const SeeReport report = pitch::conform::compare_sees(t);
  FileResult result{report.total, report.schedule_sees, report.schedule_ok};
  for (std::size_t i = 0; i < t.players.size(); ++i) {
    const auto& p = report.players[i];
    if (!p.schedule_ok) {
      ADD_FAILURE() << name << " " << t.players[i].id << ": see schedule differs (phase counter " << p.phase_counter
                    << ", grid " << p.phase_grid << ")";
      continue;
    }
    std::cout << "[ see      ] " << name << " " << t.players[i].id << " (v" << t.players[i].version << "): " << p.sees
              << " sees, phase derived from the first " << p.phase_from << "\n";
  }
  const Tally& y = result.tally;
  std::cout << "[ see      ] " << name << ": " << y.messages << " see messages: " << y.messages_exact << " identical, "
            << y.messages_random_only << " differing only in random parts, " << y.messages_bad << " wrong; "
            << y.entries << " entries: " << y.entries_exact << " identical, " << y.entries_random
            << " another allowed random form, " << y.entries_bad << " wrong\n";
  std::cout << "[ see      ] " << name << ": " << y.entries_deterministic << " entries without a random part, "
            << y.entries_deterministic_exact << " of them identical\n";
  std::cout << "[ see      ] " << name << ": " << y.random_choices << " random choices (0 < P < 1): kept "
            << y.kept_rcss << " by rcss, " << y.kept_ours << " by us, " << y.kept_expected << " +- "
            << std::sqrt(y.kept_variance) << " expected\n";
  int shown = 0;
  for (const auto& m : report.messages) {
    if (m.tally.messages_bad == 0 || shown++ >= 20) continue;
    std::cout << "  " << name << " round " << m.round << " " << t.players[m.player].id << ": " << m.why << ": rcss "
              << m.rec << " ours " << m.ours << "\n";
  }
  return result;
}

/// Both the server's and our random choices agree with P = (n - far)/(too_far - far): the number
/// of parts kept lies within 4 standard deviations of its expectation (spec §8.3).
void expect_choices_consistent(const Tally& y) {
  ASSERT_GT(y.random_choices, 50);
  const double sd = std::sqrt(y.kept_variance);
  EXPECT_NEAR(y.kept_rcss, y.kept_expected, 4.0 * sd) << "the server's choices do not fit the model";
  EXPECT_NEAR(y.kept_ours, y.kept_expected, 4.0 * sd) << "our choices do not fit the model";
}

// Every recorded see of `file` on its cycle, no wrong message or entry, every entry without a
// random part identical, and random choices that fit the model.
void expect_file_matches_server(const std::string& file, int messages, int entries) {
  const FileResult r = check_file(file);
  EXPECT_TRUE(r.schedule_ok);
  EXPECT_EQ(r.tally.messages, messages);
  EXPECT_EQ(r.tally.entries, entries);
  EXPECT_GT(r.tally.messages, 100);
  EXPECT_EQ(r.tally.messages, r.schedule_sees);
  EXPECT_EQ(r.tally.messages_bad, 0);
  EXPECT_EQ(r.tally.entries_bad, 0);
  // Most entries carry nothing random; the rest must not all be the other form.
  EXPECT_GT(r.tally.entries_exact, r.tally.entries * 3 / 4);
  EXPECT_EQ(r.tally.entries_deterministic_exact, r.tally.entries_deterministic);
  expect_choices_consistent(r.tally);
}

TEST(SeeTrace, V19SynchSeeObserversMatchTheServer) { expect_file_matches_server("observation.jsonl", 303, 6019); }

TEST(SeeTrace, V17ClassicObserverEveryWidthAndQualityMatchesTheServer) {
  expect_file_matches_server("observation_v17.jsonl", 358, 7439);
}

}  // namespace
