#pragma once
/// @file run_images.hpp
/// The images of a finished run, drawn from its files alone (RunData): the overview, the
/// profiles, the latency histograms, scene images of chosen cycles and a video.

#include <string>
#include <vector>

#include "sim/render/plots.hpp"
#include "sim/render/run_data.hpp"
#include "sim/render/scene.hpp"

namespace sim {

/// The whole run: map around the route, the executed path coloured by speed (with a colour
/// bar), parked cars, where the planner failed or fell back, the collision spot.
cv::Mat render_overview(const RunData& run, const View& v);

/// The scene of one cycle of a run (the corridor as the planner used it, corridors_used.csv).
SceneInput cycle_scene(const RunData& run, int cycle);

struct RenderOptions {
  double window_m = 60.0;  ///< view across, following the ego; <= 0: the whole route
  int width = 1000, height = 700;
  double px_per_m = 0.0;    ///< if > 0 overrides window_m (same scale for every image of a run)
  std::vector<int> cycles;  ///< scene images of these cycles (empty: a few chosen ones)
  bool video = false;
};

/// Writes images/ (overview.png, profile_run.png, latency_hist.png, cycle_NNNN.png,
/// profile_cycle_NNNN.png) and, with video, video.avi into the run's folder. Returns the files.
std::vector<std::string> render_run(const RunData& run, const RenderOptions& o);

}  // namespace sim
