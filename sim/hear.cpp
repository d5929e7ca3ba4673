// hear: the delivery of one cycle's says to one listener, as rcss's newCycle() flushes the
// listener's cache (self messages, then Focused/Unfocused::getMsg until the cache is empty).
// rcss keys the cache by speaker address; here candidates are kept in say order, which is a
// different but equally arbitrary base order for the uniform draws.
#include "sim/hear.hpp"

#include "sim/protocol_angles.hpp"

namespace sim {
namespace {

/// The indices of sim.said() still to deliver: an inline buffer that spills into a vector only
/// in a cycle with more than 64 candidate messages, so an ordinary cycle allocates nothing.
class Pending {
 public:
  void push(int i) {
    if (n_ < kInline) inline_[static_cast<std::size_t>(n_)] = i;
    else spill_.push_back(i);
    ++n_;
  }
  int size() const { return n_; }
  int at(int k) const {
    return k < kInline ? inline_[static_cast<std::size_t>(k)] : spill_[static_cast<std::size_t>(k - kInline)];
  }
  /// Removes entry k, keeping the order of the others.
  void erase(int k) {
    for (int j = k; j + 1 < n_; ++j) set(j, at(j + 1));
    --n_;
    if (n_ >= kInline) spill_.pop_back();
  }

 private:
  void set(int k, int v) {
    if (k < kInline) inline_[static_cast<std::size_t>(k)] = v;
    else spill_[static_cast<std::size_t>(k - kInline)] = v;
  }
  static constexpr int kInline = 64;
  std::array<int, kInline> inline_{};
  std::vector<int> spill_;
  int n_ = 0;
};

}  // namespace

void append_referee_hears(const std::vector<RefereeMessage>& announcements, std::vector<Hear>& out) {
  for (const RefereeMessage& m : announcements) {
    Hear& h = out.emplace_back();
    h.time = m.time;
    h.source = Hear::Source::Referee;
    h.message = m.text;
  }
}

void make_hears(Simulator& sim, int slot, const std::array<Vec2, kNumPlayers>& say_pos, const Ear& ear,
                Rng& rng, std::vector<Hear>& out) {
  const std::vector<Simulator::Said>& said = sim.said();
  if (said.empty()) return;
  World& w = sim.world();
  const ServerParams& sp = sim.sp();
  Player& me = w.at(slot);
  if (!me.enabled) return;

  // Own messages, in the order said; never limited by range or capacity.
  for (const Simulator::Said& s : said) {
    if (s.slot != slot) continue;
    Hear& h = out.emplace_back();
    h.time = w.time;
    h.source = Hear::Source::Self;
    h.message = s.message;
  }

  // The others' messages that reach the cache: in range when said, ear not fully off.
  Pending pending;
  const Vec2 my_say_pos = say_pos[static_cast<std::size_t>(slot)];
  for (int i = 0; i < static_cast<int>(said.size()); ++i) {
    const int from = said[static_cast<std::size_t>(i)].slot;
    if (from == slot) continue;
    const Player& speaker = w.at(from);
    const std::size_t side = static_cast<std::size_t>(side_index(speaker.side));
    if (!ear.complete[side] && !ear.partial[side]) continue;
    const Vec2 d = say_pos[static_cast<std::size_t>(from)] - my_say_pos;
    if (!(d.r() <= sp.audio_cut_dist)) continue;
    pending.push(i);
  }

  const int focus = me.attention_side == Side::Neutral ? -1 : slot_of(me.attention_side, me.attention_unum);
  // Whether a message from `side` could still be delivered in some form.
  auto deliverable = [&](Side side) {
    const std::size_t k = static_cast<std::size_t>(side_index(side));
    const int capacity = side == me.side ? me.hear_capacity_our : me.hear_capacity_opp;
    return ear.partial[k] || (ear.complete[k] && capacity >= sp.hear_decay);
  };
  while (pending.size() > 0) {
    // Once nothing can be delivered the rest would only be dropped: stop drawing (rcss draws
    // on; this stream is pitch's own, so only its determinism matters).
    if (!deliverable(Side::Left) && !deliverable(Side::Right)) break;
    // Focused: one of the target's messages while any is left; otherwise any, uniformly.
    int count = 0, first = -1;
    if (focus >= 0) {
      for (int k = 0; k < pending.size(); ++k) {
        if (said[static_cast<std::size_t>(pending.at(k))].slot != focus) continue;
        if (count++ == 0) first = k;
      }
    }
    int pick;
    if (count > 0) {
      int nth = rng.irand(count);  // no draw for a single message
      pick = first;
      for (int k = first; k < pending.size(); ++k) {
        if (said[static_cast<std::size_t>(pending.at(k))].slot != focus) continue;
        if (nth-- == 0) {
          pick = k;
          break;
        }
      }
    } else {
      pick = rng.irand(pending.size());
    }
    const Simulator::Said& s = said[static_cast<std::size_t>(pending.at(pick))];
    pending.erase(pick);

    const Player& speaker = w.at(s.slot);
    const bool teammate = speaker.side == me.side;
    const std::size_t side = static_cast<std::size_t>(side_index(speaker.side));
    int& capacity = teammate ? me.hear_capacity_our : me.hear_capacity_opp;
    if (capacity >= sp.hear_decay) {
      if (!ear.complete[side]) continue;
      Hear& h = out.emplace_back();
      h.time = w.time;
      h.source = teammate ? Hear::Source::Teammate : Hear::Source::Opponent;
      h.dir = rad2ideg(normalize_angle((speaker.pos - me.pos).th() - me.body));
      h.unum = teammate ? speaker.unum : 0;
      h.message = s.message;
      capacity -= sp.hear_decay;
    } else if (ear.partial[side]) {
      Hear& h = out.emplace_back();
      h.time = w.time;
      h.source = teammate ? Hear::Source::Teammate : Hear::Source::Opponent;
      h.unum = teammate ? speaker.unum : 0;
      h.partial = true;
    }
  }
}

}  // namespace sim
