// The ear command (spec §4.12): its text, the settings it leaves in the player, and what the
// player then hears through the perception.
#include <gtest/gtest.h>

#include "sim/command.hpp"
#include "sim/perceive.hpp"
#include "tests/sim/physics_fixture.hpp"

namespace sim {
namespace {

Command parse_one(const std::string& text) {
  Commands out;
  std::string error;
  EXPECT_TRUE(parse_commands(text, out, &error)) << text << ": " << error;
  return out.empty() ? Command{} : out.front();
}

std::string parse_error(const std::string& text) {
  Commands out;
  std::string error;
  EXPECT_FALSE(parse_commands(text, out, &error)) << text;
  return error;
}

TEST(EarText, ParsesEveryForm) {
  Command c = parse_one("(ear (on))");
  EXPECT_EQ(c.type, CommandType::Ear);
  EXPECT_TRUE(c.ear_on);
  EXPECT_EQ(c.message, "");
  EXPECT_TRUE(c.ear_complete && c.ear_partial);
  c = parse_one("(ear (off opp partial))");
  EXPECT_FALSE(c.ear_on);
  EXPECT_EQ(c.message, "opp");
  EXPECT_TRUE(c.ear_partial);
  EXPECT_FALSE(c.ear_complete);
  c = parse_one("(ear (on HELIOS_base c))");
  EXPECT_EQ(c.message, "HELIOS_base");
  EXPECT_TRUE(c.ear_complete);
  EXPECT_FALSE(c.ear_partial);
  c = parse_one("(ear ( off  p ) )");
  EXPECT_FALSE(c.ear_on);
  EXPECT_EQ(c.message, "");
  EXPECT_TRUE(c.ear_partial);
  EXPECT_FALSE(c.ear_complete);
  for (const char* text : {"(ear (on))", "(ear (off opp partial))", "(ear (on l complete))", "(ear (off Team-1))"})
    EXPECT_EQ(format_command(parse_one(text)), text);
}

TEST(EarText, BadFormsAreErrors) {
  EXPECT_FALSE(parse_error("(ear on)").empty());
  EXPECT_FALSE(parse_error("(ear (maybe))").empty());
  EXPECT_FALSE(parse_error("(ear (on opp sometimes))").empty());
  EXPECT_FALSE(parse_error("(ear (on opp partial)").empty());
}

class EarTest : public testing::PhysicsTest {
 protected:
  EarTest() {
    sim().set_team_name(Side::Left, "L");
    sim().set_team_name(Side::Right, "R");
    sim().connect(Side::Left, 2);
    sim().connect(Side::Right, 1);
    place(1, {-25.0, 0.0}, 0.0);
    place(slot_of(Side::Right, 1), {-35.0, 0.0}, 180.0);
  }
  const Player& me() { return world().at(0); }
  /// What slot 0 hears after a teammate and an opponent both say something.
  std::vector<Hear> heard_after_says() {
    sim().execute(1, Command::say("mate"));
    sim().execute(slot_of(Side::Right, 1), Command::say("opp"));
    sim().step();
    Perception perception(3);
    perception.sense(sim());
    return perception.percept(0).hears;
  }
};

TEST_F(EarTest, SetsTheSidesAndKindsItNames) {
  EXPECT_EQ(me().ear_complete, (std::array<bool, 2>{true, true}));
  EXPECT_EQ(me().ear_partial, (std::array<bool, 2>{false, false}));
  sim().execute(0, Command::ear(true, "opp", false, true));  // partial on for the right side
  EXPECT_EQ(me().ear_partial, (std::array<bool, 2>{false, true}));
  EXPECT_EQ(me().ear_complete, (std::array<bool, 2>{true, true}));
  sim().execute(0, Command::ear(false, "L"));                 // own team by name: both kinds off
  EXPECT_EQ(me().ear_complete, (std::array<bool, 2>{false, true}));
  EXPECT_EQ(me().ear_partial, (std::array<bool, 2>{false, true}));
  sim().execute(0, Command::ear(true, "nobody"));             // unknown team: nothing changes
  EXPECT_EQ(me().ear_complete, (std::array<bool, 2>{false, true}));
  sim().execute(0, Command::ear(true));                       // both sides, both kinds
  EXPECT_EQ(me().ear_complete, (std::array<bool, 2>{true, true}));
  EXPECT_EQ(me().ear_partial, (std::array<bool, 2>{true, true}));
}

TEST_F(EarTest, AnEarOffForOpponentsHearsOnlyTeammates) {
  std::vector<Hear> h = heard_after_says();
  ASSERT_EQ(h.size(), 2u);
  sim().execute(0, Command::ear(false, "opp"));
  h = heard_after_says();
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].source, Hear::Source::Teammate);
  EXPECT_EQ(h[0].message, "mate");
  sim().execute(0, Command::ear(false, "our"));
  EXPECT_TRUE(heard_after_says().empty());
}

}  // namespace
}  // namespace sim
