// The see text: numbers like a default C++ stream, names by protocol version, and the parser
// (round trip, errors with their position).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/text/see_text.hpp"

namespace {

using sim::See;
using sim::SeenKind;
using sim::SeenObject;
using sim::SeeTextStyle;
using sim::Side;

SeenObject flag(int id, double dist, int dir) {
  SeenObject e;
  e.kind = SeenKind::Flag;
  e.id = id;
  e.dist = dist;
  e.dir = dir;
  return e;
}

TEST(SeeText, NumbersPrintLikeADefaultStream) {
  const SeeTextStyle style;
  SeenObject e = flag(0, 62.800000000000004, -33);
  EXPECT_EQ(sim::format_see_object(e, style), "((f c) 62.8 -33)");
  e.has_change = true;
  e.dist_change = 27.1 * 0.02;  // 0.54200000000000004
  e.dir_change = -0.0;          // a negative zero prints as -0
  EXPECT_EQ(sim::format_see_object(e, style), "((f c) 62.8 -33 0.542 -0)");
  e.dist = 123.456789;
  e.dist_change = 1e-5;
  e.dir_change = 1234567.0;
  EXPECT_EQ(sim::format_see_object(e, style), "((f c) 123.457 -33 1e-05 1.23457e+06)");
  e.dist = 11.0;
  e.dist_change = 0.0;
  e.dir_change = 52.5;
  EXPECT_EQ(sim::format_see_object(e, style), "((f c) 11 -33 0 52.5)");
}

TEST(SeeText, NamesFollowTheProtocolVersion) {
  SeeTextStyle v19, v5;
  v5.version = 5;
  SeenObject p;
  p.kind = SeenKind::Player;
  p.team_known = true;
  p.team = Side::Right;
  p.unum = 1;
  p.goalie = true;
  p.dist = 5.5;
  p.dir = -22;
  p.has_change = true;
  p.has_body_head = true;
  p.body_dir = 12;
  p.head_dir = -3;
  p.pointing = true;
  p.point_dir = 40;
  p.action = 'k';
  EXPECT_EQ(sim::format_see_object(p, v19), "((p \"Right\" 1 goalie) 5.5 -22 0 0 12 -3 40 k)");
  p.pointing = false;
  p.action = 0;
  EXPECT_EQ(sim::format_see_object(p, v5), "((player \"Right\" 1 goalie) 5.5 -22 0 0 12 -3)");
  p.unum = 0;
  p.goalie = false;
  p.has_change = p.has_body_head = false;
  EXPECT_EQ(sim::format_see_object(p, v19), "((p \"Right\") 5.5 -22)");
  p.team_known = false;
  EXPECT_EQ(sim::format_see_object(p, v19), "((p) 5.5 -22)");
  p.close = true;
  EXPECT_EQ(sim::format_see_object(p, v19), "((P) 5.5 -22)");
  EXPECT_EQ(sim::format_see_object(p, v5), "((Player) 5.5 -22)");

  SeenObject g = flag(11, 40, 3);
  g.kind = SeenKind::Goal;
  EXPECT_EQ(sim::format_see_object(g, v19), "((g l) 40 3)");
  EXPECT_EQ(sim::format_see_object(g, v5), "((goal l) 40 3)");
  g.close = true;
  EXPECT_EQ(sim::format_see_object(g, v19), "((G) 40 3)");
  EXPECT_EQ(sim::format_see_object(g, v5), "((Goal) 40 3)");
  SeenObject f = flag(1, 2, 3);
  f.close = true;
  f.has_dist = false;
  EXPECT_EQ(sim::format_see_object(f, v19), "((F) 3)");
  EXPECT_EQ(sim::format_see_object(f, v5), "((Flag) 3)");
  SeenObject b;
  b.kind = SeenKind::Ball;
  b.has_dist = false;
  b.dir = 18;
  EXPECT_EQ(sim::format_see_object(b, v19), "((b) 18)");
  EXPECT_EQ(sim::format_see_object(b, v5), "((ball) 18)");
  SeenObject l;
  l.kind = SeenKind::Line;
  l.id = 3;
  l.dist = 34.1;
  l.dir = 90;
  EXPECT_EQ(sim::format_see_object(l, v19), "((l b) 34.1 90)");
  EXPECT_EQ(sim::format_see_object(l, v5), "((line b) 34.1 90)");
}

TEST(SeeText, TeamNamesComeFromTheStyle) {
  SeeTextStyle style;
  style.team_names = {"Helios", "Wright"};
  SeenObject p;
  p.kind = SeenKind::Player;
  p.team_known = true;
  p.team = Side::Left;
  p.dist = 1;
  EXPECT_EQ(sim::format_see_object(p, style), "((p \"Helios\") 1 0)");
  const See back = sim::parse_see("(see 3 ((p \"Wright\" 7) 2 0 0 0 0 0))", style);
  ASSERT_EQ(back.objects.size(), 1u);
  EXPECT_EQ(back.objects[0].team, Side::Right);
  EXPECT_EQ(back.objects[0].unum, 7);
}

TEST(SeeText, WholeMessageRoundTrip) {
  const SeeTextStyle style;
  const std::string text =
      "(see 1 ((f c) 0 0 0 0) ((f r t) 62.8 -33) ((g r) 52.5 0) ((F) 0 90) ((b) 3.3 18 0 0) "
      "((p \"Left\" 2) 11 27 0 0 0 0) ((p \"Left\") 27.1 -26) ((p \"Right\" 1 goalie) 5.5 -22 -0 0.3 0 0 12 t) "
      "((p \"Right\") 44.7 27 -5 k) ((p) 60.3 1) ((P) 1.8 124) ((l r) 52.5 90))";
  const See see = sim::parse_see(text, style);
  EXPECT_EQ(see.time, 1);
  ASSERT_EQ(see.objects.size(), 12u);
  EXPECT_EQ(see.objects[1].id, 3);
  EXPECT_EQ(see.objects[2].kind, SeenKind::Goal);
  EXPECT_TRUE(see.objects[3].close);
  EXPECT_EQ(see.objects[3].id, -1);
  EXPECT_EQ(see.objects[4].kind, SeenKind::Ball);
  EXPECT_TRUE(see.objects[4].has_change);
  const SeenObject& g = see.objects[7];
  EXPECT_TRUE(g.goalie);
  EXPECT_TRUE(std::signbit(g.dist_change));
  EXPECT_EQ(g.dir_change, 0.3);
  EXPECT_TRUE(g.pointing);
  EXPECT_EQ(g.point_dir, 12);
  EXPECT_EQ(g.action, 't');
  EXPECT_EQ(see.objects[8].point_dir, -5);
  EXPECT_EQ(see.objects[8].action, 'k');
  EXPECT_FALSE(see.objects[9].team_known);
  EXPECT_EQ(see.objects[11].kind, SeenKind::Line);
  EXPECT_EQ(see.objects[11].id, 1);
  EXPECT_EQ(sim::format_see(see, style), text);
  EXPECT_EQ(sim::format_see(sim::parse_see("(see 12)", style), style), "(see 12)");
  // Low quality and long names.
  SeeTextStyle v5;
  v5.version = 5;
  const std::string low = "(see 4 ((flag c) 0) ((Flag) 90) ((ball) 18) ((player \"Right\" 1) -22) ((Player) -146) ((line r) 90))";
  const See l = sim::parse_see(low, v5);
  ASSERT_EQ(l.objects.size(), 6u);
  for (const SeenObject& e : l.objects) EXPECT_FALSE(e.has_dist);
  EXPECT_EQ(sim::format_see(l, v5), low);
}

/// The position a parse error reports, or -1 when the text parses.
long error_at(const std::string& text, const SeeTextStyle& style = {}) {
  try {
    sim::parse_see(text, style);
  } catch (const sim::SeeParseError& e) {
    EXPECT_NE(std::string(e.what()).find("see text: at " + std::to_string(e.position()) + ": "), std::string::npos);
    return static_cast<long>(e.position());
  }
  return -1;
}

TEST(SeeText, MalformedTextNamesThePosition) {
  EXPECT_EQ(error_at("(see 1 ((f c) 0 0)"), 18);    // missing the closing parenthesis
  EXPECT_EQ(error_at("(sea 1)"), 1);
  EXPECT_EQ(error_at("(see x)"), 5);
  EXPECT_EQ(error_at("see 1)"), 0);
  EXPECT_EQ(error_at("(see 1 ((f z) 1 2))"), 9);    // unknown landmark
  EXPECT_EQ(error_at("(see 1 ((p \"Nobody\" 2) 1 2))"), 11);
  EXPECT_EQ(error_at("(see 1 ((p \"Left\" 12) 1 2))"), 18);
  EXPECT_EQ(error_at("(see 1 ((b) 1 2 3))"), 7);    // a ball has 1, 2 or 4 numbers
  EXPECT_EQ(error_at("(see 1 ((b) 1 x))"), 14);
  EXPECT_EQ(error_at("(see 1 ((b) 1.5 2.5))"), 16);  // a direction is an integer
  EXPECT_EQ(error_at("(see 1 ((b)))"), 7);
  EXPECT_EQ(error_at("(see 1 ((f c) 1 2 t))"), 18);  // t|k only for players
  EXPECT_EQ(error_at("(see 1) x"), 8);
  EXPECT_EQ(error_at("(see 1 ((p \"Left"), 11);
  EXPECT_EQ(error_at("(see 1 ((l r) 1 2))"), -1);
}

}  // namespace
