// The LCM boundary of the renderer: world_state_t -> Frame.
#pragma once

#include <fleet/world_state_t.hpp>

#include "tools/render/frame.h"

namespace fleet::render {

// Throws std::runtime_error naming the tick when array counts disagree with
// their arrays or a body kind is unknown.
Frame to_frame(const fleet::world_state_t& message);

// Same, into an existing frame (keeps its vectors' capacity across frames).
void to_frame(const fleet::world_state_t& message, Frame& frame);

}  // namespace fleet::render
