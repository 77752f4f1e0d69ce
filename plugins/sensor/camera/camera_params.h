#pragma once
// The camera sensor's parameters (declarations and reading them into the
// renderer's CameraSpec and Style).
#include <scincus/scincus.h>

#include "render.h"

namespace scincus::render {

std::vector<ParamDecl> camera_param_decls();

struct CameraOutput {
  double rate_hz = 30;
  int width = 1280, height = 720;
  bool png = true;
  int png_every = 1;
  int png_level = 1;
  bool video = false;
  double fps = 0;  // 0: rate_hz (real time)
  int crf = 20;
  std::string ffmpeg = "ffmpeg";
  std::string folder;  // relative to the run directory; empty: the instance name
};

void camera_from_params(const ParamSet& p, CameraSpec& cam, Style& style, CameraOutput& out);

}  // namespace scincus::render
