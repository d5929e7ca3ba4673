// Reading `received`: a second pass over the trace file, cycle rows only; the first pass
// (read_trace) has already checked the file's structure and the round numbers.
#include "tools/conform/conform_received.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

namespace pitch::conform {

using nlohmann::json;

Received read_received(const Trace& t) {
  std::ifstream in(t.path, std::ios::binary);
  if (!in) throw TraceError(t.path, 0, "cannot open");
  Received out;
  out.rows.resize(t.rounds.size());
  for (ReceivedRow& row : out.rows) row.by_player.resize(t.players.size());
  std::string text;
  int line_no = 0;
  while (std::getline(in, text)) {
    ++line_no;
    if (text.empty() || text == "\r") continue;
    json row;
    try {
      row = json::parse(text);
    } catch (const json::exception& e) {
      throw TraceError(t.path, line_no, std::string("invalid JSON: ") + e.what());
    }
    const auto type = row.find("type");
    if (type == row.end() || !type->is_string()) continue;
    if (*type == "header") {
      const auto rec = row.find("recorded");
      if (rec != row.end() && rec->is_object()) {
        const auto sb = rec->find("sense_body");
        out.sense_body_recorded = sb != rec->end() && sb->is_boolean() && sb->get<bool>();
      }
      continue;
    }
    if (*type != "cycle") continue;
    const auto round = row.find("round");
    if (round == row.end() || !round->is_number_integer() || round->get<long>() < 0 ||
        round->get<long>() >= static_cast<long>(t.rounds.size()))
      throw TraceError(t.path, line_no, "round: not a round of this trace");
    const auto received = row.find("received");
    if (received == row.end() || received->is_null()) continue;
    if (!received->is_object()) throw TraceError(t.path, line_no, "received: expected an object");
    ReceivedRow& r = out.rows[static_cast<std::size_t>(round->get<long>())];
    r.recorded = true;
    for (const auto& [client, messages] : received->items()) {
      if (client == "trainer") continue;
      std::size_t i = 0;
      while (i < t.players.size() && t.players[i].id != client) ++i;
      if (i == t.players.size()) throw TraceError(t.path, line_no, "received." + client + ": not a player of the header");
      if (!messages.is_array()) throw TraceError(t.path, line_no, "received." + client + ": expected a list of messages");
      for (const json& m : messages) {
        if (!m.is_string()) throw TraceError(t.path, line_no, "received." + client + ": expected strings, got " + m.dump());
        r.by_player[i].push_back(m.get<std::string>());
      }
    }
  }
  if (in.bad()) throw TraceError(t.path, line_no, "read error");
  return out;
}

}  // namespace pitch::conform
