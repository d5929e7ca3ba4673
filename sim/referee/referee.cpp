// sim::Referee: the referee Core running on a Simulator.
#include "sim/referee/referee.hpp"

#include "sim/referee/core.hpp"
#include "sim/simulator.hpp"

namespace sim {

/// The Simulator's services as the referees see them.
class Referee::Adapter final : public referee::Stadium {
 public:
  explicit Adapter(Simulator& sim) : sim_(sim) {}

  World& world() override { return sim_.world(); }
  const Params& params() const override { return sim_.params(); }
  const PlayerType& type_of(const Player& p) const override { return sim_.type_of(p); }
  int num_types() const override { return static_cast<int>(sim_.types().size()); }
  Rng& rng() override { return sim_.rng(); }
  void collisions() override { sim_.collisions(); }
  void announce(std::string text) override { sim_.announce(std::move(text)); }
  void recover(Player& p) override { sim_.recover(p); }
  void set_player_type(int slot, int type) override { sim_.set_player_type(slot, type); }
  bool types_fixed(Side side) const override { return sim_.types_fixed(side); }

 private:
  Simulator& sim_;
};

Referee::Referee(Simulator& sim)
    : adapter_(std::make_unique<Adapter>(sim)), core_(std::make_unique<referee::Core>(*adapter_)) {}

Referee::~Referee() = default;

void Referee::analyse() { core_->analyse(); }
void Referee::change_mode(PlayMode mode) { core_->change_mode(mode); }
void Referee::kick_taken(int slot, double accel) { core_->kick_taken(slot, accel); }
void Referee::failed_kick_taken(int slot) { core_->failed_kick_taken(slot); }
void Referee::tackle_taken(int slot, double accel, bool foul) { core_->tackle_taken(slot, accel, foul); }
void Referee::failed_tackle_taken(int slot) { core_->failed_tackle_taken(slot); }
void Referee::ball_touched(int slot) { core_->ball_touched(slot); }
void Referee::ball_caught(int slot) { core_->ball_caught(slot); }
void Referee::ball_punched(int slot) { core_->ball_punched(slot); }
void Referee::kick_off() { core_->kick_off(); }
Side Referee::kick_off_side() const { return core_->kick_off_side(); }
Side Referee::penalty_winner() const { return core_->penalty_winner(); }
std::vector<referee::Substitution> Referee::take_substitutions() { return core_->take_substitutions(); }
const std::vector<referee::Substitution>& Referee::substitutions() const { return core_->substitutions(); }

}  // namespace sim
