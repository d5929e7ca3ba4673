// The options of the `maxq` team, given in the team name: `maxq:depth=3,nodes=64,search=best-first`.
#pragma once
#include <string>
#include <string_view>

namespace agents::maxq {

enum class Search { BestFirst, MaxqOp };

struct MaxqOptions {
  /// MaxSearchStep: macro actions along one searched chain (D[Attack]), 1..4.
  int depth = 3;
  /// MaxSearchNode: node expansions of one best-first search; for search=maxq-op the
  /// evaluations allowed per decision are nodes × kEvaluationsPerNode.
  int nodes = 12;
  Search search = Search::BestFirst;
};

/// EvaluateState entries per node of the maxq-op budget (one expansion of an attack
/// evaluates about this many children and their completions).
inline constexpr int kEvaluationsPerNode = 200;

/// Parses "key=value,key=value" (empty: the defaults). Throws std::invalid_argument naming
/// the option and the values it takes.
MaxqOptions parse_maxq_options(std::string_view text);

/// The options written back as text (the defaults included), e.g. for reports.
std::string to_string(const MaxqOptions& o);

}  // namespace agents::maxq
