// make_sense_body: every field from the post-step world, checked as the exact rcss text
// (first two rows of turn_neck_view.jsonl, then one field group at a time).
#include <gtest/gtest.h>

#include "sim/perceive.hpp"
#include "sim/text/percept_text.hpp"
#include "tests/sim/physics_fixture.hpp"

namespace sim {
namespace {

class SenseBodyTest : public testing::PhysicsTest {
 protected:
  std::string text(int slot = 0, int version = 19) {
    return format_sense_body(make_sense_body(sim(), slot), version);
  }
  /// The text of one group, e.g. group("arm") == "(arm (movable 0) ...)".
  std::string group(const std::string& name, int slot = 0) {
    const std::string t = text(slot);
    const std::size_t at = t.find(" (" + name);
    if (at == std::string::npos) return "missing: " + t;
    int depth = 0;
    for (std::size_t i = at + 1; i < t.size(); ++i) {
      if (t[i] == '(') ++depth;
      if (t[i] == ')' && --depth == 0) return t.substr(at + 1, i - at);
    }
    return "unbalanced: " + t;
  }
};

TEST_F(SenseBodyTest, TheFirstRowsOfTurnNeckView) {
  // turn_neck_view.jsonl: the trainer puts l1 at (-10, 5) facing 30 degrees; rounds 1 and 2.
  place(0, {-10.0, 5.0}, 30.0);
  sim().step();
  EXPECT_EQ(text(),
            "(sense_body 1 (view_mode high normal) (stamina 8000 1 130600) (speed 0 -29) (head_angle 0) (kick 0) "
            "(dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (change_focus 0) (arm "
            "(movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) "
            "(count 0)) (collision none) (foul (charged 0) (card none)) (focus_point 0 0))");
  run(0, Command::turn_neck(30));
  EXPECT_EQ(text(),
            "(sense_body 2 (view_mode high normal) (stamina 8000 1 130600) (speed 0 -59) (head_angle 29) (kick 0) "
            "(dash 0) (turn 0) (say 0) (turn_neck 1) (catch 0) (move 0) (change_view 0) (change_focus 0) (arm "
            "(movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) "
            "(count 0)) (collision none) (foul (charged 0) (card none)) (focus_point 0 0))");
}

TEST_F(SenseBodyTest, SpeedIsQuantizedAndRelativeToTheHead) {
  place(0, {-30.0, 0.0}, 0.0, {0.3, 0.4});
  sim().step();  // v = (0.3, 0.4) * 0.4 after the decay: |v| = 0.2 at 53.13 degrees
  const SenseBody s = make_sense_body(sim(), 0);
  EXPECT_EQ(s.speed, std::rint(0.2 / 0.01) * 0.01);
  EXPECT_EQ(s.speed_dir, 53);
  EXPECT_EQ(group("speed"), "(speed 0.2 53)");
  // Relative to body + neck, truncated toward zero: 53.13 - 90 = -36.87 -> -36.
  player().neck = deg2rad(90.0);
  EXPECT_EQ(make_sense_body(sim(), 0).speed_dir, -36);
}

TEST_F(SenseBodyTest, CountersAndViewMode) {
  run(0, Command::dash(50));
  run(0, Command::change_view(ViewWidth::Narrow));
  run(0, Command::turn(20));
  EXPECT_EQ(group("view_mode"), "(view_mode high narrow)");
  EXPECT_EQ(group("dash"), "(dash 1)");
  EXPECT_EQ(group("turn"), "(turn 1)");
  EXPECT_EQ(group("change_view"), "(change_view 1)");
  // A classic-mode (pre-v18) player may switch to low quality.
  sim().connect(Side::Left, 2, false, 17);
  run(1, Command::change_view(ViewWidth::Wide, false));
  EXPECT_EQ(group("view_mode", 1), "(view_mode low wide)");
}

TEST_F(SenseBodyTest, ArmWhilePointing) {
  run(0, Command::pointto(10.0, 45.0));
  // The step ages the arm to 1: not movable for 4 more cycles, pointing for 19.
  EXPECT_EQ(group("arm"), "(arm (movable 4) (expires 19) (target 10 45) (count 1))");
  run(0, Command::turn_neck(90));  // the target stays put; relative to the new head it is at -45
  EXPECT_EQ(group("arm"), "(arm (movable 3) (expires 18) (target 10 -45) (count 1))");
  run(0, Command::pointto(3.0, 0.0));  // not movable yet: ignored
  EXPECT_EQ(group("arm"), "(arm (movable 2) (expires 17) (target 10 -45) (count 1))");
  for (int i = 0; i < 17; ++i) sim().step();
  EXPECT_EQ(group("arm"), "(arm (movable 0) (expires 0) (target 0 0) (count 1))");
}

TEST_F(SenseBodyTest, ArmTargetIsRoundedToATenthThenTruncated) {
  // Target 12.34 m at 33.37 degrees of the head: dist rint(123.4)*0.1 = 12.3, dir (int)33.4 = 33.
  run(0, Command::pointto(12.34, 33.37));
  const SenseBody s = make_sense_body(sim(), 0);
  EXPECT_EQ(format_number(s.arm_target_dist), "12.3");
  EXPECT_EQ(s.arm_target_dir, 33.0);
  run(0, Command::turn(-50.0));  // the head now faces -50 (turn moment at rest): 83.37 -> (int)83.4 = 83
  EXPECT_EQ(make_sense_body(sim(), 0).arm_target_dir, 83.0);
}

TEST_F(SenseBodyTest, FocusTackleFoulAndFocusPoint) {
  sim().connect(Side::Right, 3);
  Command attention;
  attention.type = CommandType::AttentionTo;
  attention.message = "opp";
  attention.unum = 3;
  sim().execute(0, attention);
  run(0, Command::change_focus(5.0, 20.0));
  EXPECT_EQ(group("focus"), "(focus (target r 3) (count 1))");
  EXPECT_EQ(group("focus_point"), "(focus_point 5 20)");
  Command off;
  off.type = CommandType::AttentionToOff;
  run(0, off);
  EXPECT_EQ(group("focus"), "(focus (target none) (count 2))");

  run(0, Command::tackle(0.0));
  EXPECT_EQ(group("tackle"), "(tackle (expires 9) (count 1))");
  sim().step();
  EXPECT_EQ(group("tackle"), "(tackle (expires 8) (count 1))");

  player().foul_cycles = 3;
  player().yellow_cards = 1;
  EXPECT_EQ(group("foul"), "(foul (charged 3) (card yellow))");
  player().red_card = true;
  EXPECT_EQ(group("foul"), "(foul (charged 3) (card red))");
}

TEST_F(SenseBodyTest, CollisionsOfTheStepBeforeTheyAreCleared) {
  // The ball overlaps the player: the step's collision check sets the ball flag.
  sim().trainer_move_ball(player().pos + Vec2{0.3, 0.0}, {0.0, 0.0});
  sim().step();
  EXPECT_EQ(group("collision"), "(collision (ball))");
  player().collided_player = true;
  player().collided_post = true;
  EXPECT_EQ(group("collision"), "(collision (ball) (player) (post))");
  // The simulator clears the flags before the next command, once sense_body has been built.
  sim().execute(0, Command::turn(0));
  EXPECT_EQ(group("collision"), "(collision none)");
}

TEST_F(SenseBodyTest, TheV17LayoutOfAClassicPlayer) {
  sim().connect(Side::Left, 2, false, 17);
  sim().step();
  const std::string v17 = text(1, 17);
  EXPECT_EQ(v17.find("change_focus"), std::string::npos) << v17;
  EXPECT_EQ(v17.find("focus_point"), std::string::npos) << v17;
  EXPECT_NE(v17.find(" (change_view 0) (arm "), std::string::npos) << v17;
  EXPECT_NE(text(0).find(" (change_view 0) (change_focus 0) (arm "), std::string::npos);
}

}  // namespace
}  // namespace sim
