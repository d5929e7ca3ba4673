// The text forms of sense_body, hear and fullstate: exact rcss layouts for every protocol
// version (values from the reference traces where they have them), the number format, and the
// parsers: every sense_body and hear message the real server sent in tests/data/rcss parses
// and is written back byte for byte; malformed messages are rejected with the offset and what
// was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/text/percept_text.hpp"

namespace sim {
namespace {

TEST(PerceptNumber, LikeADefaultStream) {
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(-0.0), "-0");
  EXPECT_EQ(format_number(8000.0), "8000");
  EXPECT_EQ(format_number(130600.0), "130600");
  EXPECT_EQ(format_number(1234567.0), "1.23457e+06");
  EXPECT_EQ(format_number(std::rint(0.24 / 0.01) * 0.01), "0.24");  // 0.24000000000000002
  EXPECT_EQ(format_number(27.1), "27.1");
  EXPECT_EQ(format_number(-38.5), "-38.5");
  EXPECT_EQ(format_number(0.000123456789), "0.000123457");
  EXPECT_EQ(format_number(1e-5), "1e-05");
}

/// The state of collisions.jsonl round 2 (dash 100 from rest, l1).
SenseBody collisions_round2() {
  SenseBody s;
  s.time = 2;
  s.stamina = 7945;
  s.effort = 1;
  s.capacity = 130555;
  s.speed = std::rint(0.24 / 0.01) * 0.01;
  s.count.dash = 1;
  return s;
}

TEST(SenseBodyText, V19AsTheServerSendsIt) {
  EXPECT_EQ(format_sense_body(collisions_round2()),
            "(sense_body 2 (view_mode high normal) (stamina 7945 1 130555) (speed 0.24 0) (head_angle 0) (kick 0) "
            "(dash 1) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (change_focus 0) (arm "
            "(movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) "
            "(count 0)) (collision none) (foul (charged 0) (card none)) (focus_point 0 0))");
}

TEST(SenseBodyText, EveryGroupFilled) {
  SenseBody s;
  s.time = 1234;
  s.view_high = false;
  s.view_width = ViewWidth::Wide;
  s.stamina = 4321.5;
  s.effort = 0.8;
  s.capacity = 98765.4321;
  s.speed = 1.07;
  s.speed_dir = -37;
  s.head_angle = 45;
  s.count = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};  // kick dash turn catch move turn_neck change_view say tackle pointto attentionto change_focus
  s.arm_movable = 3;
  s.arm_expires = 18;
  s.arm_target_dist = 12.3;
  s.arm_target_dir = -45;
  s.focus_side = Side::Right;
  s.focus_unum = 7;
  s.tackle_expires = 9;
  s.collision_ball = true;
  s.collision_post = true;
  s.foul_charged = 4;
  s.card = SenseBody::Card::Yellow;
  s.focus_dist = 2.5;
  s.focus_dir = -12.345678;
  EXPECT_EQ(format_sense_body(s),
            "(sense_body 1234 (view_mode low wide) (stamina 4321.5 0.8 98765.4) (speed 1.07 -37) (head_angle 45) "
            "(kick 1) (dash 2) (turn 3) (say 8) (turn_neck 6) (catch 4) (move 5) (change_view 7) (change_focus 12) "
            "(arm (movable 3) (expires 18) (target 12.3 -45) (count 10)) (focus (target r 7) (count 11)) "
            "(tackle (expires 9) (count 9)) (collision (ball) (post)) (foul (charged 4) (card yellow)) "
            "(focus_point 2.5 -12.3457))");
  s.collision_ball = s.collision_post = false;
  s.collision_player = true;
  s.card = SenseBody::Card::Red;
  const std::string t = format_sense_body(s);
  EXPECT_NE(t.find(" (collision (player)) (foul (charged 4) (card red)) "), std::string::npos) << t;
}

TEST(SenseBodyText, OlderLayoutsDropFieldsByVersion) {
  SenseBody s = collisions_round2();
  s.speed_dir = 12;
  s.head_angle = -30;
  // v17 (the observation_v17 observer): no change_focus, no focus_point.
  EXPECT_EQ(format_sense_body(s, 17),
            "(sense_body 2 (view_mode high normal) (stamina 7945 1 130555) (speed 0.24 12) (head_angle -30) (kick 0) "
            "(dash 1) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (arm (movable 0) (expires 0) "
            "(target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) (collision none) "
            "(foul (charged 0) (card none)))");
  EXPECT_EQ(format_sense_body(s, 14), format_sense_body(s, 17));
  const std::string v13 =
      "(sense_body 2 (view_mode high normal) (stamina 7945 1 130555) (speed 0.24 12) (head_angle -30) (kick 0) "
      "(dash 1) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (arm (movable 0) (expires 0) "
      "(target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) (collision none))";
  EXPECT_EQ(format_sense_body(s, 13), v13);
  const std::string v12 =
      "(sense_body 2 (view_mode high normal) (stamina 7945 1) (speed 0.24 12) (head_angle -30) (kick 0) "
      "(dash 1) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (arm (movable 0) (expires 0) "
      "(target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) (collision none))";
  EXPECT_EQ(format_sense_body(s, 12), v12);
  const std::string v8 =
      "(sense_body 2 (view_mode high normal) (stamina 7945 1) (speed 0.24 12) (head_angle -30) (kick 0) "
      "(dash 1) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (arm (movable 0) (expires 0) "
      "(target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)))";
  EXPECT_EQ(format_sense_body(s, 8), v8);
  EXPECT_EQ(format_sense_body(s, 11), v8);
  EXPECT_EQ(format_sense_body(s, 7),
            "(sense_body 2 (view_mode high normal) (stamina 7945 1) (speed 0.24 12) (head_angle -30) (kick 0) "
            "(dash 1) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))");
  EXPECT_EQ(format_sense_body(s, 6),
            "(sense_body 2 (view_mode high normal) (stamina 7945 1) (speed 0.24 12) (head_angle -30) (kick 0) "
            "(dash 1) (turn 0) (say 0) (turn_neck 0))");
  EXPECT_EQ(format_sense_body(s, 5),
            "(sense_body 2 (view_mode high normal) (stamina 7945 1) (speed 0.24) (head_angle -30) (kick 0) "
            "(dash 1) (turn 0) (say 0) (turn_neck 0))");
  EXPECT_EQ(format_sense_body(s, 4),
            "(sense_body 2 (view_mode high normal) (stamina 7945 1) (speed 0.24) (kick 0) (dash 1) (turn 0) "
            "(say 0))");
  // Every layout reads back into the same text.
  for (int v = 1; v <= 19; ++v) {
    SenseBody back;
    std::string error;
    ASSERT_TRUE(parse_sense_body(format_sense_body(s, v), back, &error, v)) << "v" << v << ": " << error;
    EXPECT_EQ(format_sense_body(back, v), format_sense_body(s, v)) << "v" << v;
  }
}

TEST(SenseBodyText, ParsesIntoTheFields) {
  SenseBody s;
  std::string error;
  ASSERT_TRUE(parse_sense_body(
      "(sense_body 1234 (view_mode low wide) (stamina 4321.5 0.8 98765.4) (speed 1.07 -37) (head_angle 45) "
      "(kick 1) (dash 2) (turn 3) (say 8) (turn_neck 6) (catch 4) (move 5) (change_view 7) (change_focus 12) "
      "(arm (movable 3) (expires 18) (target 12.3 -45) (count 10)) (focus (target r 7) (count 11)) "
      "(tackle (expires 9) (count 9)) (collision (ball) (post)) (foul (charged 4) (card yellow)) "
      "(focus_point 2.5 -12.3457))",
      s, &error))
      << error;
  EXPECT_EQ(s.time, 1234);
  EXPECT_FALSE(s.view_high);
  EXPECT_EQ(s.view_width, ViewWidth::Wide);
  EXPECT_EQ(s.stamina, 4321.5);
  EXPECT_EQ(s.capacity, 98765.4);
  EXPECT_EQ(s.speed_dir, -37);
  EXPECT_EQ(s.count.say, 8);
  EXPECT_EQ(s.count.catch_, 4);
  EXPECT_EQ(s.count.change_focus, 12);
  EXPECT_EQ(s.count.pointto, 10);
  EXPECT_EQ(s.count.attentionto, 11);
  EXPECT_EQ(s.count.tackle, 9);
  EXPECT_EQ(s.arm_target_dist, 12.3);
  EXPECT_EQ(s.arm_target_dir, -45.0);
  EXPECT_EQ(s.focus_side, Side::Right);
  EXPECT_EQ(s.focus_unum, 7);
  EXPECT_TRUE(s.collision_ball);
  EXPECT_FALSE(s.collision_player);
  EXPECT_TRUE(s.collision_post);
  EXPECT_EQ(s.foul_charged, 4);
  EXPECT_EQ(s.card, SenseBody::Card::Yellow);
  EXPECT_EQ(s.focus_dir, -12.3457);
  // A negative zero survives the round trip.
  SenseBody z;
  z.focus_dir = -0.0;
  ASSERT_TRUE(parse_sense_body(format_sense_body(z), s, &error)) << error;
  EXPECT_TRUE(std::signbit(s.focus_dir));
}

TEST(SenseBodyText, MalformedMessagesSayWhereAndWhat) {
  const std::string good = format_sense_body(collisions_round2());
  SenseBody s;
  std::string error;
  // The v17 layout read as v19: change_focus is missing where the arm starts.
  SenseBody v17;
  ASSERT_FALSE(parse_sense_body(format_sense_body(collisions_round2(), 17), v17, &error, 19));
  EXPECT_NE(error.find("sense_body: at offset 177: expected 'change_focus', found 'arm (movable...'"), std::string::npos)
      << error;
  struct Bad {
    std::string text;
    std::string expect;
  };
  const std::vector<Bad> bad = {
      {"(see 2 ((b) 1 0))", "at offset 0: expected '(sense_body '"},
      {"(sense_body x (view_mode high normal)", "at offset 12: expected an integer, found 'x (view_mode...'"},
      {std::string(good).replace(good.find("high"), 4, "best"), "expected high or low, found ' normal) (st...'"},
      {std::string(good).replace(good.find("normal"), 6, "medium"), "expected narrow, normal or wide"},
      {std::string(good).replace(good.find("7945"), 4, "7x45"), "expected a number, found '7x45"},
      {std::string(good).replace(good.find("card none"), 9, "card blue"), "expected none, yellow or red"},
      {std::string(good).replace(good.find("collision none"), 14, "collision (wall)"),
       "expected none, (ball), (player) or (post)"},
      {good + " ", "expected the end of the message, found ' '"},
      {good.substr(0, good.size() - 1), "expected ')', found the end of the text"},
  };
  for (const Bad& b : bad) {
    EXPECT_FALSE(parse_sense_body(b.text, s, &error)) << b.text;
    EXPECT_NE(error.find(b.expect), std::string::npos) << b.text << "\n  -> " << error;
    EXPECT_EQ(error.rfind("sense_body: at offset ", 0), 0u) << error;
  }
}

TEST(HearText, EveryForm) {
  auto hear = [](Hear::Source src, int time, int dir, int unum, bool partial, std::string msg) {
    Hear h;
    h.source = src;
    h.time = time;
    h.dir = dir;
    h.unum = unum;
    h.partial = partial;
    h.message = std::move(msg);
    return h;
  };
  using S = Hear::Source;
  const std::vector<std::pair<Hear, std::string>> forms = {
      {hear(S::Referee, 0, 0, 0, false, "play_on"), "(hear 0 referee play_on)"},
      {hear(S::Referee, 7, 0, 0, false, "goal_l_1"), "(hear 7 referee goal_l_1)"},
      {hear(S::Self, 12, 0, 0, false, "pass 9"), "(hear 12 self \"pass 9\")"},
      {hear(S::Teammate, 12, -37, 4, false, "(go)+1"), "(hear 12 -37 our 4 \"(go)+1\")"},
      {hear(S::Opponent, 12, 180, 0, false, "x"), "(hear 12 180 opp \"x\")"},
      {hear(S::Teammate, 12, 0, 11, true, ""), "(hear 12 our 11)"},
      {hear(S::Opponent, 12, 0, 0, true, ""), "(hear 12 opp)"},
      {hear(S::Coach, 3, 0, 0, false, "hello all"), "(hear 3 coach \"hello all\")"},
      {hear(S::OnlineCoachLeft, 3, 0, 0, false, "go"), "(hear 3 online_coach_left \"go\")"},
      {hear(S::OnlineCoachRight, 3, 0, 0, false, "(info (6000 (true) (do our {1} (pos (rec (pt -10 -10) (pt 10 10))))))"),
       "(hear 3 online_coach_right (info (6000 (true) (do our {1} (pos (rec (pt -10 -10) (pt 10 10)))))))"},
  };
  for (const auto& [h, text] : forms) {
    EXPECT_EQ(format_hear(h), text);
    Hear back;
    std::string error;
    ASSERT_TRUE(parse_hear(text, back, &error)) << text << ": " << error;
    EXPECT_EQ(back.source, h.source) << text;
    EXPECT_EQ(back.time, h.time) << text;
    EXPECT_EQ(back.dir, h.dir) << text;
    EXPECT_EQ(back.unum, h.unum) << text;
    EXPECT_EQ(back.partial, h.partial) << text;
    EXPECT_EQ(back.message, h.message) << text;
  }
}

TEST(HearText, MalformedMessagesSayWhereAndWhat) {
  Hear h;
  std::string error;
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"(sense_body 1)", "hear: at offset 0: expected '(hear '"},
      {"(hear 3 12 ours 4 \"x\")", "at offset 10: expected ' our UNUM \"MSG\"' or ' opp \"MSG\"'"},
      {"(hear 3 12 our 4 x)", "at offset 17: expected '\"'"},
      {"(hear 3 self \"open)", "expected a closing '\"'"},
      {"(hear 3 self \"hi\") ", "expected the end of the message"},
      {"(hear 3 referee play_on", "expected a message and the closing ')'"},
      {"(hear x referee play_on)", "at offset 6: expected an integer"},
  };
  for (const auto& [text, expect] : bad) {
    EXPECT_FALSE(parse_hear(text, h, &error)) << text;
    EXPECT_NE(error.find(expect), std::string::npos) << text << "\n  -> " << error;
  }
}

FullState two_player_state() {
  FullState f;
  f.time = 57;
  f.mode = "goalie_catch_ball_l";
  f.view_width = ViewWidth::Narrow;
  f.count = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  f.arm_movable = 2;
  f.arm_expires = 17;
  f.arm_target_dist = 7.0710678118654755;
  f.arm_target_dir = 45;
  f.score_own = 1;
  f.score_opp = 2;
  f.ball_x = -50.25;
  f.ball_y = 3.125;
  f.ball_vx = 0;
  f.ball_vy = -0.0;
  FullStatePlayer g;
  g.side = Side::Left;
  g.unum = 1;
  g.goalie = true;
  g.x = -50.5;
  g.y = 3.0;
  g.body = 30;
  g.neck = -90;
  g.pointing = true;
  g.arm_dist = 7.0710678118654755;
  g.arm_dir = 0.7853981633974483;  // radians (Q8)
  g.focus_dist = 1.5;
  g.focus_dir = 20;
  g.stamina = 7000.123456;
  g.effort = 0.9;
  g.recovery = 1;
  g.capacity = 130000;
  g.action = 'k';
  g.card = 'y';
  FullStatePlayer r;
  r.side = Side::Right;
  r.unum = 9;
  r.type = 12;
  r.x = 10;
  r.y = -20;
  r.vx = 0.5;
  r.vy = -0.25;
  r.body = -180;
  r.stamina = 8000;
  r.effort = 1;
  r.recovery = 1;
  r.capacity = 130600;
  r.action = 'f';
  f.players = {g, r};
  return f;
}

TEST(FullStateText, V19Layout) {
  const FullState f = two_player_state();
  const std::string v19 =
      "(fullstate 57 (pmode goalie_catch_ball_l) (vmode high narrow) (count 1 2 3 4 5 6 7 8 12) "
      "(arm (movable 2) (expires 17) (target 7.07107 45) (count 10)) (score 1 2) ((b) -50.25 3.125 0 -0) "
      "((p l 1 g 0) -50.5 3 0 0 30 -90 7.07107 0.785398 (focus_point 1.5 20) (stamina 7000.12 0.9 1 130000) k y) "
      "((p r 9 12) 10 -20 0.5 -0.25 -180 0 (focus_point 0 0) (stamina 8000 1 1 130600) f))";
  EXPECT_EQ(format_fullstate(f), v19);
  FullState back;
  std::string error;
  ASSERT_TRUE(parse_fullstate(v19, back, &error)) << error;
  EXPECT_EQ(format_fullstate(back), v19);
  ASSERT_EQ(back.players.size(), 2u);
  EXPECT_TRUE(back.players[0].goalie);
  EXPECT_TRUE(back.players[0].pointing);
  EXPECT_EQ(back.players[0].action, 'k');
  EXPECT_EQ(back.players[0].card, 'y');
  EXPECT_FALSE(back.players[1].pointing);
  EXPECT_EQ(back.players[1].type, 12);
  EXPECT_EQ(back.players[1].action, 'f');
  EXPECT_EQ(back.count.change_focus, 12);
  EXPECT_EQ(back.count.pointto, 10);
  EXPECT_EQ(back.score_opp, 2);
  EXPECT_TRUE(std::signbit(back.ball_vy));
}

TEST(FullStateText, OlderLayouts) {
  const FullState f = two_player_state();
  EXPECT_EQ(format_fullstate(f, 17),
            "(fullstate 57 (pmode goalie_catch_ball_l) (vmode high narrow) (count 1 2 3 4 5 6 7 8) "
            "(arm (movable 2) (expires 17) (target 7.07107 45) (count 10)) (score 1 2) ((b) -50.25 3.125 0 -0) "
            "((p l 1 g 0) -50.5 3 0 0 30 -90 7.07107 0.785398 (stamina 7000.12 0.9 1 130000) k y) "
            "((p r 9 12) 10 -20 0.5 -0.25 -180 0 (stamina 8000 1 1 130600) f))");
  // v13: tackle/kick flags only; v8–12: no flags, no capacity, "g" in place of a goalie's type.
  EXPECT_NE(format_fullstate(f, 13).find("(stamina 7000.12 0.9 1 130000) k) ((p r 9 12)"), std::string::npos);
  EXPECT_NE(format_fullstate(f, 13).find("(stamina 8000 1 1 130600)))"), std::string::npos);
  EXPECT_NE(format_fullstate(f, 12).find("((p l 1 g) -50.5 3 0 0 30 -90 7.07107 0.785398 (stamina 7000.12 0.9 1)) "
                                         "((p r 9 12) 10 -20 0.5 -0.25 -180 0 (stamina 8000 1 1)))"),
            std::string::npos)
      << format_fullstate(f, 12);
  for (int v : {8, 12, 13, 14, 17, 18, 19}) {
    FullState back;
    std::string error;
    ASSERT_TRUE(parse_fullstate(format_fullstate(f, v), back, &error, v)) << "v" << v << ": " << error;
    EXPECT_EQ(format_fullstate(back, v), format_fullstate(f, v)) << "v" << v;
  }
  FullState back;
  std::string error;
  EXPECT_FALSE(parse_fullstate(format_fullstate(f, 17), back, &error, 19));
  EXPECT_NE(error.find("fullstate: at offset"), std::string::npos) << error;
}

// Every sense_body and hear message of the reference traces reads back into the same text.
TEST(PerceptText, EveryRecordedMessageRoundTrips) {
  namespace fs = std::filesystem;
  int sense_bodies = 0, hears = 0;
  for (const auto& entry : fs::directory_iterator(std::string(PITCH_TEST_DATA) + "/rcss")) {
    if (entry.path().extension() != ".jsonl") continue;
    std::ifstream in(entry.path());
    std::string line;
    std::map<std::string, int> version;
    while (std::getline(in, line)) {
      const nlohmann::json j = nlohmann::json::parse(line);
      if (j["type"] == "header") {
        for (const auto& p : j["players"]) version[p["id"]] = p["version"];
        continue;
      }
      if (j["type"] != "cycle" || !j.contains("received")) continue;
      for (const auto& [who, messages] : j["received"].items()) {
        if (who == "trainer") continue;
        for (const auto& m : messages) {
          const std::string text = m.get<std::string>();
          std::string error;
          if (text.rfind("(sense_body ", 0) == 0) {
            SenseBody s;
            ASSERT_TRUE(parse_sense_body(text, s, &error, version.at(who))) << entry.path() << ": " << error;
            EXPECT_EQ(format_sense_body(s, version.at(who)), text);
            ++sense_bodies;
          } else if (text.rfind("(hear ", 0) == 0) {
            Hear h;
            ASSERT_TRUE(parse_hear(text, h, &error)) << entry.path() << ": " << error;
            EXPECT_EQ(format_hear(h), text);
            ++hears;
          }
        }
      }
    }
  }
  EXPECT_EQ(sense_bodies, 4862);
  EXPECT_EQ(hears, 144);
}

}  // namespace
}  // namespace sim
