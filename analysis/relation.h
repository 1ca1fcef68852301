#pragma once
// Relation indicators of an edge (agent i -> neighbour j) and the paper's
// interaction scenarios of its Fig. 5: A close and head-on, B close and the same
// direction, C far and head-on, D far and the same direction (close: under close_m).
#include <Eigen/Core>
#include <array>
#include <string>

namespace modescope {

struct RelationOptions {
  double close_m = 2.0;          // closer than this is "close" (scenarios A, B)
  double same_deg = 45.0;        // headings within this are the same direction, and bearings the front
  double opposite_deg = 135.0;   // headings beyond this are opposite, and bearings the back
  double standing_mps = 0.1;     // slower than this is standing
  void Check() const;
};

enum class Direction { kSame, kOpposite, kCrossing, kStanding };
enum class Position { kFront, kBack, kSide, kUnknown };  // unknown: the agent stands (no heading)
enum class Scenario { kA, kB, kC, kD, kNone };

struct Relation {
  double distance_m = 0;
  double rel_speed_mps = 0;  // |v_i - v_j|
  Direction direction = Direction::kStanding;
  Position position = Position::kUnknown;
  bool approaching = false;  // d(distance)/dt < 0
  Scenario scenario = Scenario::kNone;
};

// Positions in metres, offsets in metres per step of step_s seconds.
Relation Relate(const Eigen::Vector2d& pos_i, const Eigen::Vector2d& off_i, const Eigen::Vector2d& pos_j,
                const Eigen::Vector2d& off_j, double step_s, const RelationOptions& o = {});

// One name table per enum, in enumerator order: Name() prints from it, the modes table's
// reader parses with it (analysis/mode_table.cpp).
inline constexpr std::array<const char*, 4> kDirectionNames = {"same", "opposite", "crossing", "standing"};
inline constexpr std::array<const char*, 4> kPositionNames = {"front", "back", "side", "unknown"};
inline constexpr std::array<const char*, 5> kScenarioNames = {"A", "B", "C", "D", "none"};
inline const char* Name(Direction d) { return kDirectionNames[static_cast<int>(d)]; }
inline const char* Name(Position p) { return kPositionNames[static_cast<int>(p)]; }
inline const char* Name(Scenario s) { return kScenarioNames[static_cast<int>(s)]; }

}  // namespace modescope
