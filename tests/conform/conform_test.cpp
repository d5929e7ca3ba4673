// pitch conform: reading traces (and rejecting malformed ones with file and line), the
// trainer command forms, the replay comparison (a corrupted real segment must FAIL, its
// untouched copy PASS), the noise-on KS path and the command's exit codes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "sim/world.hpp"
#include "tools/exit_codes.hpp"
#include "tests/support/test_files.hpp"
#include "tools/conform/conform.hpp"

namespace {

using namespace pitch::conform;

const std::string kData = std::string(PITCH_TEST_DATA) + "/conform/";
const std::string kRcss = std::string(PITCH_TEST_DATA) + "/rcss/";

TEST(ConformTrainer, CommandForms) {
  const std::vector<TracePlayer> players{{"l1", "Left", sim::Side::Left, 1, false, 19, 0},
                                         {"r2", "Right", sim::Side::Right, 2, false, 19, 12}};
  TrainerCommand c;
  std::string error;
  ASSERT_TRUE(parse_trainer_command("(move (ball) 1.5 -2 0 2 0.5)", players, c, error)) << error;
  EXPECT_EQ(c.kind, TrainerCommand::Kind::MoveBall);
  EXPECT_EQ(c.pos, (sim::Vec2{1.5, -2.0}));
  ASSERT_TRUE(c.vel.has_value());
  EXPECT_EQ(*c.vel, (sim::Vec2{2.0, 0.5}));

  ASSERT_TRUE(parse_trainer_command("(move (ball) 3 4)", players, c, error)) << error;
  EXPECT_FALSE(c.dir.has_value());
  EXPECT_FALSE(c.vel.has_value());

  ASSERT_TRUE(parse_trainer_command("(move (player Right 2) 20 -20 180 0.1 0)", players, c, error)) << error;
  EXPECT_EQ(c.kind, TrainerCommand::Kind::MovePlayer);
  EXPECT_EQ(c.slot, sim::slot_of(sim::Side::Right, 2));
  EXPECT_EQ(c.dir.value_or(0), 180.0);
  EXPECT_EQ(c.vel.value_or(sim::Vec2{}), (sim::Vec2{0.1, 0.0}));

  ASSERT_TRUE(parse_trainer_command("(move (player Left 11) -30 0)", players, c, error)) << error;
  EXPECT_EQ(c.slot, 10);
  EXPECT_FALSE(c.dir.has_value());

  ASSERT_TRUE(parse_trainer_command("(move (player Left 1) 1 2 45)", players, c, error)) << error;
  EXPECT_EQ(c.dir.value_or(0), 45.0);
  EXPECT_FALSE(c.vel.has_value());

  ASSERT_TRUE(parse_trainer_command("(recover)", players, c, error)) << error;
  EXPECT_EQ(c.kind, TrainerCommand::Kind::Recover);
  ASSERT_TRUE(parse_trainer_command("(change_mode free_kick_r)", players, c, error)) << error;
  EXPECT_EQ(c.kind, TrainerCommand::Kind::ChangeMode);
  EXPECT_EQ(c.mode, sim::PlayMode::FreeKick_Right);

  // rcss rejects (move (ball) x y vx vy): the direction must come before the velocity.
  for (const char* bad : {"(move (ball) 1 2 3 4)", "(move (ball) 1)", "(move (player Blue 1) 0 0)",
                          "(move (player Left 12) 0 0)", "(move (goal) 0 0)", "(change_mode playon)",
                          "(recover now)", "(eye on)", "move (ball) 1 2", "(move (ball) 1 x)"}) {
    EXPECT_FALSE(parse_trainer_command(bad, players, c, error)) << bad;
    EXPECT_NE(error.find(bad), std::string::npos) << error;
  }
}

TEST(ConformTrace, ReadsTheHandMadeTrace) {
  const Trace t = read_trace(kData + "tiny_roll.jsonl");
  EXPECT_EQ(t.scenario, "tiny_roll");
  EXPECT_FALSE(t.noise);
  EXPECT_FALSE(t.referee_enabled);
  ASSERT_EQ(t.players.size(), 1u);
  EXPECT_EQ(t.players[0].id, "l1");
  EXPECT_EQ(t.players[0].slot, 0);
  // Header values are set through the name table; an unknown key is reported.
  EXPECT_EQ(t.params.server.player_rand, 0.0);
  EXPECT_EQ(t.params.server.ball_rand, 0.0);
  EXPECT_TRUE(t.params.server.wind_none);
  EXPECT_TRUE(t.params.server.coach);
  EXPECT_TRUE(t.params.player.allow_mult_default_type);
  EXPECT_EQ(t.type0.kick_rand, 0.0);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_NE(t.warnings[0].find("server_param.not_a_param"), std::string::npos) << t.warnings[0];

  ASSERT_EQ(t.rounds.size(), 5u);
  EXPECT_FALSE(t.rounds[0].state.has_value());
  ASSERT_EQ(t.rounds[0].trainer.size(), 3u);
  EXPECT_EQ(t.rounds[0].trainer[0].kind, TrainerCommand::Kind::ChangeMode);
  EXPECT_EQ(t.rounds[0].trainer[1].kind, TrainerCommand::Kind::MoveBall);
  EXPECT_EQ(t.rounds[0].trainer[2].kind, TrainerCommand::Kind::MovePlayer);
  ASSERT_EQ(t.rounds[2].commands[0].size(), 2u);  // "(turn 90)(turn_neck -30)" is two commands
  EXPECT_EQ(t.rounds[2].commands[0][0].type, sim::CommandType::Turn);
  EXPECT_EQ(t.rounds[2].commands[0][1].type, sim::CommandType::TurnNeck);
  ASSERT_TRUE(t.rounds[4].state.has_value());
  EXPECT_TRUE(t.rounds[4].seg.empty());
  ASSERT_TRUE(t.rounds[2].state->ball.has_value());
  EXPECT_EQ(t.rounds[2].state->ball->x, 1.94);
  ASSERT_TRUE(t.rounds[2].state->players[0].has_value());
  EXPECT_EQ(t.rounds[2].state->players[0]->stamina, 7945.0);
  EXPECT_EQ(t.rounds[2].state->players[0]->counts[1], 1);

  ASSERT_EQ(t.segments.size(), 2u);
  EXPECT_EQ(t.segments[1].name, "run");
  EXPECT_EQ(t.segments[1].first_round, 1);
  EXPECT_EQ(t.segments[1].result_round, 4);
  EXPECT_EQ(t.segments[1].final_state.time, 4);
}

TEST(ConformTrace, HandMadeTracePasses) {
  const FileResult r = replay_trace(read_trace(kData + "tiny_roll.jsonl"), Options{});
  ASSERT_EQ(r.segments.size(), 2u);
  EXPECT_EQ(r.segments[0].cycles, 1);
  EXPECT_EQ(r.segments[1].cycles, 3);
  for (const SegmentResult& s : r.segments) EXPECT_TRUE(s.pass) << s.segment << ": " << s.first.field;
  EXPECT_TRUE(r.pass());
}

struct Malformed {
  const char* file;
  int line;
  const char* detail;
};

TEST(ConformTrace, MalformedTracesNameFileAndLine) {
  for (const Malformed& m : {Malformed{"malformed_command.jsonl", 4, "commands.l1: illegal_command_form"},
                             Malformed{"malformed_json.jsonl", 3, "invalid JSON"},
                             Malformed{"malformed_missing_field.jsonl", 5, "players.l1.vx: missing"},
                             Malformed{"malformed_truncated.jsonl", 8, "truncated"}}) {
    const std::string path = kData + m.file;
    try {
      read_trace(path);
      ADD_FAILURE() << m.file << " was accepted";
    } catch (const TraceError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), m.line) << e.what();
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path + ":" + std::to_string(m.line) + ": ", 0), 0u) << what;
      EXPECT_NE(what.find(m.detail), std::string::npos) << what;
    }
    std::ostringstream out, err;
    EXPECT_EQ(run_conform({path}, Options{}, false, false, out, err), pitch::kExitBadInput) << m.file;
    EXPECT_NE(err.str().find(path + ":" + std::to_string(m.line) + ":"), std::string::npos) << err.str();
  }
  try {
    read_trace(kData + "no_such_trace.jsonl");
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const TraceError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(ConformTrace, TextInMemoryReadsAsTheFileWould) {
  // parse_trace (the fuzz target's entry) gives what read_trace gives, and the same errors.
  const Trace file = read_trace(kData + "tiny_roll.jsonl");
  const Trace text = parse_trace(pitch::testing::read_text(kData + "tiny_roll.jsonl"), "mem.jsonl");
  EXPECT_EQ(text.path, "mem.jsonl");
  EXPECT_EQ(text.scenario, file.scenario);
  ASSERT_EQ(text.rounds.size(), file.rounds.size());
  EXPECT_EQ(text.segments.size(), file.segments.size());
  EXPECT_EQ(text.params.server.ball_decay, file.params.server.ball_decay);
  try {
    parse_trace(pitch::testing::read_text(kData + "malformed_command.jsonl"), "mem.jsonl");
    ADD_FAILURE() << "a malformed trace was accepted";
  } catch (const TraceError& e) {
    EXPECT_EQ(e.file(), "mem.jsonl");
    EXPECT_EQ(e.line(), 4) << e.what();
  }
  EXPECT_THROW(parse_trace("", "empty.jsonl"), TraceError);
}

TEST(ConformReplay, CorruptedRealSegmentFails) {
  // dash_cut is the setup and first segment of rcss/dash.jsonl; the corrupted copy moves
  // l1.vx of round 5 by 1e-6.
  const FileResult good = replay_trace(read_trace(kData + "dash_cut.jsonl"), Options{});
  ASSERT_EQ(good.segments.size(), 2u);
  EXPECT_TRUE(good.pass()) << good.segments[1].first.field << " r" << good.segments[1].first.round;

  const FileResult bad = replay_trace(read_trace(kData + "dash_cut_corrupted.jsonl"), Options{});
  ASSERT_EQ(bad.segments.size(), 2u);
  EXPECT_TRUE(bad.segments[0].pass);
  const SegmentResult& s = bad.segments[1];
  EXPECT_FALSE(s.pass);
  EXPECT_FALSE(bad.pass());
  EXPECT_EQ(s.segment, "dash_p100_d0");
  EXPECT_EQ(s.cycles, 20);
  EXPECT_NEAR(s.vel, 1e-6, 1e-12);
  EXPECT_EQ(s.first.field, "l1.vx");
  EXPECT_EQ(s.first.round, 5);
  EXPECT_EQ(s.worst.field, "l1.vx");
  // The replay is continuous: the corrupted row does not leak into the following ones.
  EXPECT_LE(s.pos, 1e-9);

  // A looser tolerance accepts the same file.
  Options loose;
  loose.tolerance = 1e-5;
  EXPECT_TRUE(replay_trace(read_trace(kData + "dash_cut_corrupted.jsonl"), loose).pass());

  std::ostringstream out, err;
  EXPECT_EQ(run_conform({kData + "dash_cut_corrupted.jsonl"}, Options{}, false, false, out, err), pitch::kExitFail);
  EXPECT_NE(out.str().find("FAIL"), std::string::npos);
  EXPECT_NE(out.str().find("first divergence: r5 l1.vx"), std::string::npos) << out.str();
  std::ostringstream ok_out;
  EXPECT_EQ(run_conform({kData + "dash_cut.jsonl"}, Options{}, false, false, ok_out, err), pitch::kExitOk);
}

TEST(ConformReplay, DiscreteMismatchesAreCounted) {
  // The hand-made trace replayed with the goalie flag set differs in the state bits of
  // every row; replayed with another ball decay it differs only in the ball.
  Trace t = read_trace(kData + "tiny_roll.jsonl");
  t.players[0].goalie = true;
  const FileResult r = replay_trace(t, Options{});
  EXPECT_FALSE(r.segments[1].pass);
  EXPECT_EQ(r.segments[1].state_mismatches, 3);
  EXPECT_EQ(r.segments[1].first.field, "l1.state");
  EXPECT_EQ(r.segments[1].first.sim, "0x9");
  EXPECT_EQ(r.segments[1].first.rec, "0x1");
  EXPECT_EQ(r.segments[1].mode_mismatches, 0);

  Trace decay = read_trace(kData + "tiny_roll.jsonl");
  decay.params.server.ball_decay = 0.9;
  const FileResult d = replay_trace(decay, Options{});
  EXPECT_FALSE(d.segments[0].pass);
  EXPECT_EQ(d.segments[0].first.field, "ball.vx");  // row 1: x = 1 either way, v = 0.9 vs 0.94
  EXPECT_FALSE(d.segments[1].pass);
  EXPECT_EQ(d.segments[1].first.field, "ball.x");  // row 2: 1.9 vs 1.94
  EXPECT_EQ(d.segments[1].first.round, 2);
  EXPECT_EQ(d.segments[1].state_mismatches, 0);
}

TEST(ConformReplay, JsonReport) {
  std::ostringstream out, err;
  const int rc = run_conform({kData + "dash_cut_corrupted.jsonl", kData + "tiny_roll.jsonl"}, Options{}, true,
                             false, out, err);
  EXPECT_EQ(rc, pitch::kExitFail);
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["exit_code"], pitch::kExitFail);
  EXPECT_FALSE(j["pass"].get<bool>());
  ASSERT_EQ(j["files"].size(), 2u);
  const nlohmann::json& seg = j["files"][0]["segments"][1];
  EXPECT_EQ(seg["segment"], "dash_p100_d0");
  EXPECT_FALSE(seg["pass"].get<bool>());
  EXPECT_EQ(seg["first"]["field"], "l1.vx");
  EXPECT_EQ(seg["first"]["round"], 5);
  EXPECT_TRUE(j["files"][1]["pass"].get<bool>());
  EXPECT_EQ(j["files"][1]["warnings"].size(), 1u);
}

TEST(ConformReplay, TraceFiles) {
  const std::vector<std::string> files = trace_files(kData);
  ASSERT_GE(files.size(), 7u);
  EXPECT_TRUE(std::is_sorted(files.begin(), files.end()));
  for (const std::string& f : files) EXPECT_EQ(f.substr(f.size() - 6), ".jsonl");
  EXPECT_EQ(trace_files(kData + "tiny_roll.jsonl").size(), 1u);
  EXPECT_THROW(trace_files(kData + "missing_dir"), TraceError);
  EXPECT_THROW(trace_files(std::string(PITCH_TEST_DATA) + "/rcg"), TraceError);  // no .jsonl there
}

TEST(ConformReplay, TackleOutcomesAreTakenFromTheRecording) {
  const Trace t = read_trace(kRcss + "tackle.jsonl");
  const FileResult r = replay_trace(t, Options{});
  // 97 tackles; the 24 certain failures (ball behind, fail >= 1) draw nothing and are not forced.
  EXPECT_EQ(r.note, "73 tackle outcomes taken from the recording");
  for (const SegmentResult& s : r.segments) EXPECT_TRUE(s.pass) << s.segment << ": " << s.first.field;
}

TEST(ConformReplay, NoiseTracesGiveSeededKsSamples) {
  const Trace t = read_trace(kRcss + "noise_kick.jsonl");
  ASSERT_TRUE(t.noise);
  const FileResult a = replay_trace(t, Options{});
  const FileResult b = replay_trace(t, Options{});
  ASSERT_EQ(a.noise_fields.size(), 1u);
  const NoiseFieldResult& f = a.noise_fields[0];
  EXPECT_EQ(f.field, "ball.vx@+1");
  EXPECT_EQ(f.ks.n, 200);
  EXPECT_EQ(f.ks.m, 200);
  EXPECT_EQ(f.recorded.front(), 2.41911670067234);  // rep0, one cycle after the kick
  EXPECT_EQ(f.simulated, b.noise_fields[0].simulated);  // the same seeds give the same samples
  EXPECT_NE(f.simulated.front(), f.simulated.back());   // but each rep draws afresh
  // A different seed gives different samples.
  Options other;
  other.noise_seed = 12345;
  EXPECT_NE(replay_trace(t, other).noise_fields[0].simulated, f.simulated);
  EXPECT_TRUE(a.segments.empty());
  EXPECT_EQ(a.noise_deterministic.cycles, 602);
}

}  // namespace

namespace {

// tests/data/rcss/collisions.jsonl was recorded by a server that had read its server.conf
// (ball vx 1.5 -> 1.4100000000000001 = 1.5 * 0.9400000000000001 in ball_into_player). Replayed
// with the parameters as that server's conf reader holds them, every player-player and
// ball-player segment is exact, the off-axis placement (0,-10)/(0.3,-10.1) included; with the
// nearest doubles that placement is off by 1.1e-16.
TEST(ConformReplay, CollisionsTraceIsExactWithTheServersConfValues) {
  const Trace t = read_trace(kRcss + "collisions.jsonl");
  Options from_conf;
  from_conf.params_from_conf = true;
  const FileResult exact = replay_trace(t, from_conf);
  const FileResult nearest = replay_trace(t, Options{});
  ASSERT_EQ(exact.segments.size(), nearest.segments.size());
  int checked = 0;
  for (std::size_t k = 0; k < exact.segments.size(); ++k) {
    const SegmentResult& s = exact.segments[k];
    if (s.segment.rfind("pp_", 0) != 0 && s.segment.find("ball_into") == std::string::npos &&
        s.segment.find("into_ball") == std::string::npos)
      continue;
    ++checked;
    EXPECT_EQ(s.pos, 0.0) << s.segment;
    EXPECT_EQ(s.vel, 0.0) << s.segment;
    if (s.segment == "pp_overlap_placed") {
      EXPECT_GT(nearest.segments[k].pos, 0.0);
    }
  }
  EXPECT_EQ(checked, 5);
  EXPECT_TRUE(exact.pass());
}

}  // namespace
