// The LCM boundary of the renderer: world_state_t -> Frame, scene_t -> its statics
// (FLEET_WORLD carries only what moves; the renderer adds the latest statics).
#pragma once

#include <vector>

#include <fleet/scene_t.hpp>
#include <fleet/world_state_t.hpp>

#include "tools/render/frame.h"

namespace fleet::render {

// Throws std::runtime_error naming the tick when array counts disagree with
// their arrays or a body kind is unknown.
Frame to_frame(const fleet::world_state_t& message);

// Same, into an existing frame (keeps its vectors' capacity across frames).
void to_frame(const fleet::world_state_t& message, Frame& frame);

// The statics of a FLEET_SCENE message (bodies of an unknown kind are left out).
void statics_of(const fleet::scene_t& scene, std::vector<Body>& statics);

}  // namespace fleet::render
