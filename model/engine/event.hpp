#pragma once
// The kinds of event, and the one pending event each sphere carries.
#include <cstdint>
#include <limits>
#include <string_view>

namespace granular {

enum class EventKind : std::uint8_t {
  none,        // nothing pending (a sphere at rest with nothing around: never happens with gravity)
  pair,        // contact with another sphere: partner = its index
  side_wall,   // contact with a side wall: partner = Wall
  lid,         // contact with the lid
  plate,       // contact with the vibrating plate
  cell_cross,  // leaves its cell: partner = CellGrid::Direction
  recheck,     // bookkeeping: predict again (the plate search ran out of steps)
};

[[nodiscard]] constexpr std::string_view to_string(EventKind kind) {
  switch (kind) {
    case EventKind::none: return "none";
    case EventKind::pair: return "pair";
    case EventKind::side_wall: return "side_wall";
    case EventKind::lid: return "lid";
    case EventKind::plate: return "plate";
    case EventKind::cell_cross: return "cell_cross";
    case EventKind::recheck: return "recheck";
  }
  return "?";
}

// Side walls, by the axis they bound and the side.
enum Wall : std::int32_t { wall_x_low = 0, wall_x_high = 1, wall_y_low = 2, wall_y_high = 3 };

struct Event {
  double time = std::numeric_limits<double>::infinity();
  EventKind kind = EventKind::none;
  std::int32_t partner = -1;
  std::uint64_t partner_contacts = 0;  // the partner's counter at prediction: stale if it moved on
};

}  // namespace granular
