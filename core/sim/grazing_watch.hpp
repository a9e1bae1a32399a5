// Near-grazings (docs/model.md §10): a switching function of the branch rule that turns
// within a hair of zero, where a perturbation of 10⁻⁶ could have moved it to the other side
// and the run to the other outcome: a drive that rises to zero and falls back without
// crossing, or only just crosses (it was slowing down to turn within the margin beyond:
// the jump there is then a coin toss), or a take-over point approached and left. A crossing
// at speed is a decision, not a graze, and so is the jump's turning the drive back (the
// sawtooth of §10). The simulator hands the watch the gaps at the end of every solver step
// (an event's included) and tells it of every restart; a turn is found from three steps of one
// smooth stretch (turn_of(), turn_after()).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "core/model/plant.hpp"

namespace smarm {

/// Which function grazed zero.
enum class GrazingKind {
  heating_drive,      ///< The heating branch's drive, the branch following or pending.
  cooling_drive,      ///< The cooling branch's.
  heating_take_over,  ///< x_A and the heating branch's take-over point, ξ holding.
  cooling_take_over,  ///< x_M and the cooling branch's.
};
inline constexpr std::size_t kGrazingKinds = 4;
/// "heating_drive", …: the names JSON gives them.
std::string_view to_string(GrazingKind k);

/// A drive that turns within this of zero, relative to the terms it is the balance of (micro-
/// watts on the watts of V²/R_wire), grazes: the size of what a 10⁻⁶ jitter moves.
inline constexpr double kGrazingDriveMargin = 1e-6;
/// A take-over point approached within this, K, grazes: 10⁻⁶ of the transformation
/// temperatures (about 90 °C), with room for their stress shift.
inline constexpr double kGrazingTakeOverMargin_K = 1e-4;
/// Turns of one function this close together are one grazing (the sawtooth of jumps at a
/// turning point of T turns the drive back and forth within milliseconds), s.
inline constexpr double kGrazingEpisode_s = 0.01;
/// The most grazings a log lists (it counts them all).
inline constexpr std::size_t kMaxListedGrazings = 100;

/// A turn of a switching function: when, and its value there.
struct Turn {
  double t_s;
  double value;
};

/// One near-grazing: when it began, which function, how many turns it took, and how near
/// zero the nearest came (relative for a drive, K for a take-over point).
struct Grazing {
  double t_s = 0.0;
  GrazingKind kind = GrazingKind::heating_drive;
  long turns = 0;
  double gap = 0.0;
};

/// Every near-grazing of a run counted, the first kMaxListedGrazings listed in time order.
struct GrazingLog {
  long count = 0;                             ///< Grazings (episodes of turns).
  long turns = 0;                             ///< Turns within the margin, in all.
  std::array<long, kGrazingKinds> by_kind{};  ///< Grazings of each kind.
  std::vector<Grazing> listed;
};

class GrazingWatch {
 public:
  /// The gaps at the end of a solver step at t_s (steps in time order).
  void add(double t_s, const GrazingGaps& gaps);
  /// The solver restarts (an event, a breakpoint, a live change): the function's smooth
  /// stretch ends. One that ends within a hair of zero while slowing down, as a crossing
  /// that only just crossed, grazed there; the steps after say nothing of the ones before.
  void restart();
  /// Back to no grazings (a run from the start).
  void clear();
  const GrazingLog& log() const { return log_; }

 private:
  struct Channel {
    std::array<double, 3> t{};
    std::array<double, 3> g{};
    int n = 0;
    double last_turn_s = -1e300;  ///< The channel's last turn within the margin.
    long listed = -1;             ///< Its grazing's index in the list, while listed.
  };
  void feed(Channel& c, GrazingKind kind, double t_s, double gap, double margin);
  void end_segment();
  void record(Channel& c, GrazingKind kind, const Turn& turn);
  std::array<Channel, kGrazingKinds> channels_;
  GrazingLog log_;
};

/// Where g turns at the middle point of three steps (rises then falls, or falls then rises;
/// times increasing), and its value there: the vertex of the parabola through the three, or
/// the middle point where the vertex is outside them; nothing otherwise.
std::optional<Turn> turn_of(const std::array<double, 3>& t, const std::array<double, 3>& g);
/// Where the parabola through the three turns after the last, when g is slowing down there
/// (slope and curvature of opposite signs), and its value there; nothing otherwise.
std::optional<Turn> turn_after(const std::array<double, 3>& t, const std::array<double, 3>& g);

}  // namespace smarm
