// Who a geom belongs to: set as ODE geom data so contacts and ray hits can be
// attributed without a lookup.
#pragma once

#include <cstdint>

namespace fleet::sim {

// Numbers match fleet::body_t::KIND_*; kGround is never published.
enum class BodyKind : int8_t { kGround = 0, kStatic = 1, kMoving = 2, kRobot = 3 };

struct BodyTag {
  BodyKind kind{BodyKind::kStatic};
  int id{};  // robot id, or index within its kind
};

}  // namespace fleet::sim
