#pragma once
/// @file render.hpp
/// Off-screen images of scenes, runs, profiles and histograms, drawn with OpenCV (no display):
/// scene.hpp (one scene), plots.hpp (profiles, histograms), run_images.hpp (a finished run).
/// Rendering is deterministic: the same inputs give the same pixels.

#include "sim/render/plots.hpp"       // IWYU pragma: export
#include "sim/render/run_images.hpp"  // IWYU pragma: export
#include "sim/render/scene.hpp"       // IWYU pragma: export
