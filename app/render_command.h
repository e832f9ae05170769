#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace footfall {

/// `footfall render RUN_DIR [--out DIR] [--no-camera]`: pictures and videos of
/// a finished run from its files (docs/camera.md, docs/formats.md):
/// `camera_NAME.mp4` per camera of the scenario (an automatic camera `auto`
/// when it has none), `birdseye.mp4`, `density.png`, `spacetime.png`.
void AddRenderCommand(CLI::App& app);

struct RenderOptions {
  std::filesystem::path run_dir;
  std::filesystem::path out_dir;  ///< Default: RUN_DIR/render.
  bool camera{true};              ///< Re-create the world and render the camera videos.
};

/// What AddRenderCommand's callback runs; returns the files written.
/// @throws InputError when RUN_DIR lacks scenario.yaml or gt.csv or a file is bad.
std::vector<std::filesystem::path> RenderRun(const RenderOptions& options);

}  // namespace footfall
