// planner::check_domain on the planner's own domains: Taxi and the Corridor pass the checks
// every hierarchy must pass (the soccer hierarchy is held to them in tests/agents), and a
// domain that breaks one is caught.
#include "planner/domain_checks.hpp"

#include <gtest/gtest.h>

#include "planner/domains/corridor.hpp"
#include "planner/domains/taxi.hpp"

namespace {

TEST(DomainChecks, TaxiAndCorridorPass) {
  const planner::taxi::Taxi taxi;
  // Taxi's rewards are −1 a step, +20 a delivery: its heuristic stays within 20 per task.
  const auto taxi_errors = planner::check_domain(taxi, taxi.start_states(), 20.0, 2);
  EXPECT_TRUE(taxi_errors.empty()) << taxi_errors.front();
  const planner::Corridor corridor;
  const auto corridor_errors = planner::check_domain(corridor, corridor.start_states(), 1e3, 2);
  EXPECT_TRUE(corridor_errors.empty()) << corridor_errors.front();
}

TEST(DomainChecks, AHeuristicBeyondTheBoundIsCaught) {
  const planner::taxi::Taxi taxi;
  // Taxi's H is within 20 but not within 0.001.
  EXPECT_FALSE(planner::check_domain(taxi, taxi.start_states(), 1e-3, 1).empty());
}

}  // namespace
