// parse_commands / format_command: every player command of spec §4 in rcss syntax,
// malformed input, and the text → struct → text round trip.
#include <gtest/gtest.h>

#include <string>

#include "sim/command.hpp"

namespace {

using sim::Command;
using sim::CommandType;
using sim::Commands;

Command parse_one(const std::string& text) {
  Commands out;
  std::string error;
  EXPECT_TRUE(sim::parse_commands(text, out, &error)) << text << ": " << error;
  EXPECT_EQ(out.size(), 1u) << text;
  return out.empty() ? Command{} : out.front();
}

std::string parse_error(const std::string& text) {
  Commands out;
  std::string error;
  EXPECT_FALSE(sim::parse_commands(text, out, &error)) << text;
  return error;
}

bool same(const sim::DashArg& a, const sim::DashArg& b) {
  return a.given == b.given && a.power == b.power && a.dir == b.dir;
}

bool same(const Command& a, const Command& b) {
  return a.type == b.type && a.a == b.a && a.b == b.b && same(a.left, b.left) && same(a.right, b.right) &&
         a.bipedal == b.bipedal && a.foul == b.foul && a.width == b.width && a.high_quality == b.high_quality &&
         a.unum == b.unum && a.message == b.message;
}

TEST(CommandText, DashClassicForms) {
  const Command one = parse_one("(dash 100)");
  EXPECT_EQ(one.type, CommandType::Dash);
  EXPECT_FALSE(one.bipedal);
  EXPECT_TRUE(one.left.given);
  EXPECT_TRUE(one.right.given);
  EXPECT_EQ(one.left.power, 100.0);
  EXPECT_EQ(one.left.dir, 0.0);
  EXPECT_EQ(one.right.power, 100.0);

  const Command two = parse_one("(dash -50.5 -90)");
  EXPECT_EQ(two.left.power, -50.5);
  EXPECT_EQ(two.left.dir, -90.0);
  EXPECT_EQ(two.right.power, -50.5);
  EXPECT_EQ(two.right.dir, -90.0);
}

TEST(CommandText, DashBipedalEitherOrderEitherLeg) {
  const Command both = parse_one("(dash (l 100 0) (r 50 10))");
  EXPECT_TRUE(both.bipedal);
  EXPECT_TRUE(both.left.given);
  EXPECT_EQ(both.left.power, 100.0);
  EXPECT_EQ(both.left.dir, 0.0);
  EXPECT_TRUE(both.right.given);
  EXPECT_EQ(both.right.power, 50.0);
  EXPECT_EQ(both.right.dir, 10.0);

  const Command swapped = parse_one("(dash(r 50 10)(l 100 0))");
  EXPECT_TRUE(same(both, swapped));

  const Command left_only = parse_one("(dash (l 80 -30))");
  EXPECT_TRUE(left_only.left.given);
  EXPECT_FALSE(left_only.right.given);
  EXPECT_EQ(left_only.left.dir, -30.0);

  const Command right_only = parse_one("(dash (r 20 180))");
  EXPECT_FALSE(right_only.left.given);
  EXPECT_TRUE(right_only.right.given);
  EXPECT_EQ(right_only.right.power, 20.0);
}

TEST(CommandText, NumberForms) {
  EXPECT_EQ(parse_one("(turn 1e-5)").a, 1e-5);
  EXPECT_EQ(parse_one("(turn -0.5)").a, -0.5);
  EXPECT_EQ(parse_one("(turn 100)").a, 100.0);
  EXPECT_EQ(parse_one("(turn +30)").a, 30.0);
  EXPECT_EQ(parse_one("(turn .25)").a, 0.25);
  EXPECT_EQ(parse_one("(turn 2.5E+2)").a, 250.0);
  EXPECT_EQ(parse_one("(turn -3e2)").a, -300.0);
  // Not rcss numbers: a trailing dot, a bare exponent, words.
  parse_error("(turn 1.)");
  parse_error("(turn 1e)");
  parse_error("(turn inf)");
  parse_error("(turn nan)");
  parse_error("(turn 0x10)");
  parse_error("(turn 1.5.5)");
}

TEST(CommandText, EveryCommand) {
  const Command turn = parse_one("(turn 30)");
  EXPECT_EQ(turn.type, CommandType::Turn);
  EXPECT_EQ(turn.a, 30.0);

  const Command neck = parse_one("(turn_neck -90)");
  EXPECT_EQ(neck.type, CommandType::TurnNeck);
  EXPECT_EQ(neck.a, -90.0);

  const Command kick = parse_one("(kick 100 -120)");
  EXPECT_EQ(kick.type, CommandType::Kick);
  EXPECT_EQ(kick.a, 100.0);
  EXPECT_EQ(kick.b, -120.0);

  const Command tackle = parse_one("(tackle 60)");
  EXPECT_EQ(tackle.type, CommandType::Tackle);
  EXPECT_EQ(tackle.a, 60.0);
  EXPECT_FALSE(tackle.foul);
  EXPECT_TRUE(parse_one("(tackle 0 on)").foul);
  EXPECT_TRUE(parse_one("(tackle 0 true)").foul);
  EXPECT_FALSE(parse_one("(tackle 0 off)").foul);
  EXPECT_FALSE(parse_one("(tackle 0 false)").foul);

  const Command catch_ = parse_one("(catch -45)");
  EXPECT_EQ(catch_.type, CommandType::Catch);
  EXPECT_EQ(catch_.a, -45.0);

  const Command move = parse_one("(move -10 20.5)");
  EXPECT_EQ(move.type, CommandType::Move);
  EXPECT_EQ(move.a, -10.0);
  EXPECT_EQ(move.b, 20.5);

  const Command view = parse_one("(change_view wide)");
  EXPECT_EQ(view.type, CommandType::ChangeView);
  EXPECT_EQ(view.width, sim::ViewWidth::Wide);
  EXPECT_FALSE(view.high_quality.has_value());
  const Command view_low = parse_one("(change_view narrow low)");
  EXPECT_EQ(view_low.width, sim::ViewWidth::Narrow);
  ASSERT_TRUE(view_low.high_quality.has_value());
  EXPECT_FALSE(*view_low.high_quality);
  const Command view_high = parse_one("(change_view normal high)");
  EXPECT_EQ(view_high.width, sim::ViewWidth::Normal);
  EXPECT_TRUE(view_high.high_quality.value_or(false));

  const Command point = parse_one("(pointto 10 -30)");
  EXPECT_EQ(point.type, CommandType::PointTo);
  EXPECT_EQ(point.a, 10.0);
  EXPECT_EQ(point.b, -30.0);
  EXPECT_EQ(parse_one("(pointto off)").type, CommandType::PointToOff);

  const Command attention = parse_one("(attentionto opp 7)");
  EXPECT_EQ(attention.type, CommandType::AttentionTo);
  EXPECT_EQ(attention.message, "opp");
  EXPECT_EQ(attention.unum, 7);
  EXPECT_EQ(parse_one("(attentionto Left 11)").message, "Left");
  EXPECT_EQ(parse_one("(attentionto off)").type, CommandType::AttentionToOff);

  const Command focus = parse_one("(change_focus 5.5 -20)");
  EXPECT_EQ(focus.type, CommandType::ChangeFocus);
  EXPECT_EQ(focus.a, 5.5);
  EXPECT_EQ(focus.b, -20.0);

  EXPECT_EQ(parse_one("(synch_see)").type, CommandType::SynchSee);
  EXPECT_EQ(parse_one("(gaussian_see)").type, CommandType::GaussianSee);
}

TEST(CommandText, SayQuotedAndUnquoted) {
  const Command quoted = parse_one("(say \"pass (to) 9?\")");
  EXPECT_EQ(quoted.type, CommandType::Say);
  EXPECT_EQ(quoted.message, "pass (to) 9?");
  const Command bare = parse_one("(say hello+1)");
  EXPECT_EQ(bare.message, "hello+1");
  // rcss lexes unquoted say text as one longest match: it runs to the last ')'.
  const Command greedy = parse_one("(say hi)(turn 30)");
  EXPECT_EQ(greedy.message, "hi)(turn 30");
  // A quoted say ends at its quote, so commands can follow it.
  Commands out;
  ASSERT_TRUE(sim::parse_commands("(say \"hi\")(turn 30)", out));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].message, "hi");
  EXPECT_EQ(out[1].type, CommandType::Turn);
  parse_error("(say \"a,b\")");  // ',' is not an allowed character
  parse_error("(say \"\")");
  parse_error("(say \"open)");
}

TEST(CommandText, SeveralCommandsInOneString) {
  Commands out;
  std::string error;
  ASSERT_TRUE(sim::parse_commands(" (turn 30)(dash 100 0) (turn_neck -10)\n(change_view wide)", out, &error))
      << error;
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].type, CommandType::Turn);
  EXPECT_EQ(out[1].type, CommandType::Dash);
  EXPECT_EQ(out[2].type, CommandType::TurnNeck);
  EXPECT_EQ(out[3].type, CommandType::ChangeView);
}

TEST(CommandText, MalformedKeepsEarlierCommands) {
  Commands out;
  std::string error;
  EXPECT_FALSE(sim::parse_commands("(turn 30)(dash x)(kick 10 0)", out, &error));
  ASSERT_EQ(out.size(), 1u);  // rcss has already executed the commands before the bad one
  EXPECT_EQ(out[0].type, CommandType::Turn);
  EXPECT_NE(error.find("illegal_command_form"), std::string::npos) << error;
  EXPECT_NE(error.find("offset 15"), std::string::npos) << error;
}

TEST(CommandText, MalformedForms) {
  for (const char* bad : {"", "   ", "turn 30", "(turn)", "(turn 30", "(turn 30 40)", "(dash)", "(dash 1 2 3)",
                          "(dash100)", "(kick 10)", "(tackle 10 maybe)", "(tackle on)", "(catch)",
                          "(move 1)", "(change_view)", "(change_view huge)", "(change_view wide best)",
                          "(pointto 10)", "(pointto on)", "(attentionto our)", "(attentionto our 2.5)",
                          "(attentionto 3 4)", "(change_focus 1)", "(synch_see 1)", "(gaussian_see x)",
                          "(dash (l 100))", "(dash (x 100 0))", "(dash (l 1 0) (l 2 0))",
                          "(dash (l 1 0) (r 2 0) (l 3 0))", "(fly 1)", "()", ")", "(turn 30))", "(say)"}) {
    const std::string error = parse_error(bad);
    EXPECT_NE(error.find("illegal_command_form"), std::string::npos) << bad << " -> " << error;
  }
}

TEST(CommandText, FormatExamples) {
  EXPECT_EQ(sim::format_command(Command::dash(100, 45)), "(dash 100 45)");
  EXPECT_EQ(sim::format_command(Command::dash_legs({true, 100, 0}, {true, 50, -10.5})),
            "(dash (l 100 0) (r 50 -10.5))");
  EXPECT_EQ(sim::format_command(Command::dash_legs({}, {true, 50, 0})), "(dash (r 50 0))");
  EXPECT_EQ(sim::format_command(Command::turn(-0.5)), "(turn -0.5)");
  EXPECT_EQ(sim::format_command(Command::turn_neck(1e-5)), "(turn_neck 1e-05)");
  EXPECT_EQ(sim::format_command(Command::kick(100, -120)), "(kick 100 -120)");
  EXPECT_EQ(sim::format_command(Command::tackle(60, true)), "(tackle 60 on)");
  EXPECT_EQ(sim::format_command(Command::tackle(60)), "(tackle 60)");
  EXPECT_EQ(sim::format_command(Command::catch_ball(-45)), "(catch -45)");
  EXPECT_EQ(sim::format_command(Command::move(-10, 20.5)), "(move -10 20.5)");
  EXPECT_EQ(sim::format_command(Command::change_view(sim::ViewWidth::Narrow)), "(change_view narrow)");
  EXPECT_EQ(sim::format_command(Command::change_view(sim::ViewWidth::Wide, false)), "(change_view wide low)");
  EXPECT_EQ(sim::format_command(Command::say("hi there")), "(say \"hi there\")");
  EXPECT_EQ(sim::format_command(Command::pointto(10, -30)), "(pointto 10 -30)");
  EXPECT_EQ(sim::format_command(Command::change_focus(5.5, -20)), "(change_focus 5.5 -20)");
  Command off;
  off.type = CommandType::PointToOff;
  EXPECT_EQ(sim::format_command(off), "(pointto off)");
  off.type = CommandType::AttentionToOff;
  EXPECT_EQ(sim::format_command(off), "(attentionto off)");
  off.type = CommandType::SynchSee;
  EXPECT_EQ(sim::format_command(off), "(synch_see)");
  off.type = CommandType::GaussianSee;
  EXPECT_EQ(sim::format_command(off), "(gaussian_see)");
}

TEST(CommandText, RoundTrip) {
  const char* texts[] = {
      "(dash 100)", "(dash -100 180)", "(dash 33.333333333333336 -0.1)", "(dash (l 100 0) (r 50 10))",
      "(dash (r 50 10) (l 100 0))", "(dash (l 1e-5 3))", "(dash (r 7 -7))", "(turn 0.1)", "(turn -180)",
      "(turn_neck 90)", "(kick 99.99 -0.001)", "(tackle -90)", "(tackle 45 on)", "(tackle 45 false)",
      "(catch 12.5)", "(move -52.5 34)", "(change_view narrow)", "(change_view normal high)",
      "(change_view wide low)", "(say \"go (left) 1\")", "(say hello)", "(pointto 3.5 -45)",
      "(pointto off)", "(attentionto our 5)", "(attentionto r 1)", "(attentionto off)",
      "(change_focus -2 15)", "(synch_see)", "(gaussian_see)",
  };
  for (const char* text : texts) {
    const Command first = parse_one(text);
    const std::string formatted = sim::format_command(first);
    const Command second = parse_one(formatted);
    EXPECT_TRUE(same(first, second)) << text << " -> " << formatted;
    EXPECT_EQ(sim::format_command(second), formatted) << text;
  }
  // Full double precision survives the round trip.
  const double awkward = 0.1 + 0.2;
  EXPECT_EQ(parse_one(sim::format_command(Command::turn(awkward))).a, awkward);
}

}  // namespace
