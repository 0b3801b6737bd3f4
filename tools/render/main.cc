// fleet-render: replays a Fleet LCM log offscreen into an MP4 and/or a path
// picture. Parses flags and hands over to run_render (render_app.h).
#include <iostream>
#include <string>
#include <vector>

#include "tools/render/options.h"
#include "tools/render/render_app.h"

int main(int argc, char** argv) {
  using fleet::render::UsageError;
  fleet::render::RenderOptions options;
  try {
    options = fleet::render::parse_options(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& error) {
    std::cerr << "fleet-render: " << error.what() << "\n";
    return 2;
  }
  if (options.help) {
    std::cout << fleet::render::usage();
    return 0;
  }
  return fleet::render::run_render(options, std::cout, std::cerr);
}
