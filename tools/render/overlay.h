// The text overlay of a video frame: sim time, tick and one status line per
// robot, drawn in software onto the read-back image.
#pragma once

#include <string>

#include "tools/render/frame.h"
#include "tools/render/image.h"

namespace fleet::render {

std::string behavior_name(int8_t behavior);  // "GOAL", "FORWARD", ..., "?" when unknown
std::string status_name(RobotStatus status);   // "RUNNING", "REACHED", "STUCK", "LOST"

// Draws the overlay in the top-left corner; `view_label` names the view (e.g. "TOP").
void draw_overlay(Image& image, const Frame& frame, const std::string& view_label);

}  // namespace fleet::render
