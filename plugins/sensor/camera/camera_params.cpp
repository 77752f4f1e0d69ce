#include "camera_params.h"

namespace scincus::render {

namespace {
ParamDecl optional_vec3(std::string name, std::string unit, std::string doc) {
  ParamDecl d = vec3_param(std::move(name), Vec3::Zero(), std::move(unit), std::move(doc));
  d.default_value.reset();
  d.optional = true;
  return d;
}
ParamDecl rgb_param(std::string name, Vec3 v, std::string doc) {
  return vec3_param(std::move(name), v, "1", std::move(doc)).range(0, 1);
}
RGB rgb(const ParamSet& p, const char* key) {
  const Vec3 v = p.vec3(key);
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}
}  // namespace

std::vector<ParamDecl> camera_param_decls() {
  return {
      real_param("rate_hz", 30.0, "Hz", "frames per second of simulated time").range(0, 1e5).above(0),
      int_param("width", 1280, "image width in pixels").range(16, 8192),
      int_param("height", 720, "image height in pixels").range(16, 8192),
      choice_param("view", "top", {"top", "side", "perspective"},
                   "top: orthographic from above; side: orthographic from -y; perspective: position_m -> target_m"),
      optional_vec3("center_m", "m", "top/side: world point at the middle of the image (default: the scene's middle)"),
      real_param("extent_m", 0.0, "m", "top/side: visible width of the image (0: fit the container or the robot)")
          .at_least(0),
      optional_vec3("position_m", "m", "perspective: camera position (default: above and in front of the scene)"),
      optional_vec3("target_m", "m", "perspective: the point looked at (default: the scene's middle)"),
      real_param("fov_deg", 40.0, "deg", "perspective: vertical field of view").range(1, 170),
      bool_param("follow_robot", false, "the view moves with the robot's centre of mass"),
      choice_param("particle_color", "depth", {"depth", "speed", "fixed"},
                   "particles coloured by height in the bed, by speed, or all alike"),
      rgb_param("particle_rgb", Vec3(0.85, 0.72, 0.50), "fixed particle colour (RGB, 0 to 1)"),
      real_param("speed_max_m_s", 0.05, "m/s", "particle speed at the top of the speed colour scale").above(0),
      choice_param("cutaway", "none", {"none", "hide", "fade"},
                   "particles beyond the cut (above the robot, or in front of it) hidden or faded"),
      choice_param("cutaway_side", "auto", {"auto", "above", "front"},
                   "the cut: above the robot's top, or in front of its centre (toward the camera); auto: front for "
                   "the side view, above otherwise"),
      real_param("cutaway_margin_m", 0.0, "m", "the cut plane sits this far beyond the robot"),
      real_param("cutaway_radius_m", 0.0, "m", "> 0: only particles this close (in plan) to a robot body are cut")
          .at_least(0),
      real_param("fade_alpha", 0.15, "1", "opacity of faded particles").range(0, 1),
      rgb_param("segment_rgb", Vec3(0.20, 0.45, 0.85), "robot segment colour"),
      rgb_param("head_rgb", Vec3(0.90, 0.25, 0.20), "colour of the head segment (and of a one-body robot)"),
      rgb_param("body_rgb", Vec3(0.60, 0.62, 0.66), "colour of bodies that are not the robot's"),
      bool_param("alternate_segments", true, "every other segment drawn darker"),
      bool_param("robot_xray", false, "the robot also drawn ghosted over the particles (seen through the bed)"),
      real_param("xray_alpha", 0.55, "1", "opacity of the ghosted robot").range(0, 1),
      bool_param("container", true, "draw the container outline"),
      choice_param("floor", "auto", {"auto", "on", "off"},
                   "floor plane; auto: the scene's rigid floor, or one at floor_z_m when there is neither it nor a DEM bed"),
      real_param("floor_z_m", 0.0, "m", "height of the drawn floor (floor: on, or auto without a rigid floor)"),
      real_param("floor_grid_m", 0.05, "m", "floor grid spacing (0: no grid)").at_least(0),
      rgb_param("floor_rgb", Vec3(0.86, 0.86, 0.84), "floor colour"),
      rgb_param("background_rgb", Vec3(1, 1, 1), "background colour"),
      bool_param("lighting", true, "shaded spheres and bodies (false: flat colours)"),
      bool_param("overlay", true, "the Dear ImGui overlay (all of it)"),
      bool_param("overlay_title", true, "overlay: scene name"),
      string_param("overlay_label", "", "overlay: an extra line under the title"),
      bool_param("overlay_time", true, "overlay: simulated time"),
      bool_param("overlay_frequency", true, "overlay: gait frequency"),
      bool_param("overlay_speed", true, "overlay: running forward speed (over the last cycle)"),
      bool_param("overlay_efficiency", true, "overlay: running wave efficiency v_x / (f lambda)"),
      bool_param("overlay_com_plot", true, "overlay: plot of the centre of mass x(t)"),
      bool_param("overlay_joint_plot", true, "overlay: plot of the joint angles against time"),
      real_param("plot_window_s", 0.0, "s", "plots show the last window of time (0: the whole run)").at_least(0),
      real_param("overlay_font_scale", 1.0, "1", "overlay text size factor").range(0.25, 4),
      bool_param("png", true, "write frames as PNG (DIR/<folder>/frame_00000.png)"),
      int_param("png_every", 1, "write every n-th frame as PNG").range(1, 1000000),
      int_param("png_level", 1, "PNG zlib level (1: fast, 9: small)").range(0, 9),
      bool_param("video", false, "write DIR/<folder>.mp4 (ffmpeg, libx264, yuv420p; frames through a pipe)"),
      real_param("fps", 0.0, "Hz", "video frame rate (0: rate_hz, so the video runs in real time)").range(0, 240),
      int_param("crf", 20, "x264 quality (lower is better, 18 to 28 is usual)").range(0, 51),
      string_param("ffmpeg", "ffmpeg", "the ffmpeg program (looked up on PATH)").path(PathUse::Program),
      string_param("folder", "", "output folder and video name in the run directory (default: the instance name)")
          .path(PathUse::WriteInRun),
  };
}

void camera_from_params(const ParamSet& p, CameraSpec& cam, Style& s, CameraOutput& out) {
  out.rate_hz = p.real("rate_hz");
  out.width = static_cast<int>(p.integer("width"));
  out.height = static_cast<int>(p.integer("height"));
  out.png = p.boolean("png");
  out.png_every = static_cast<int>(p.integer("png_every"));
  out.png_level = static_cast<int>(p.integer("png_level"));
  out.video = p.boolean("video");
  out.fps = p.real("fps");
  out.crf = static_cast<int>(p.integer("crf"));
  out.ffmpeg = p.string("ffmpeg");
  out.folder = p.string("folder");

  cam.view = parse_view(p.choice("view"));
  auto vec = [&](const char* key, bool& has, double* dst) {
    has = p.has(key);
    if (has) {
      const Vec3 v = p.vec3(key);
      for (int k = 0; k < 3; ++k) dst[k] = v[k];
    }
  };
  vec("center_m", cam.has_center, cam.center);
  vec("position_m", cam.has_position, cam.position);
  vec("target_m", cam.has_target, cam.target);
  cam.extent_m = p.real("extent_m");
  cam.fov_deg = p.real("fov_deg");
  cam.follow_robot = p.boolean("follow_robot");

  const std::string& pc = p.choice("particle_color");
  s.particle_color = pc == "speed" ? ParticleColor::Speed : pc == "fixed" ? ParticleColor::Fixed : ParticleColor::Depth;
  s.particle_rgb = rgb(p, "particle_rgb");
  s.speed_max_m_s = p.real("speed_max_m_s");
  const std::string& cut = p.choice("cutaway");
  s.cutaway = cut == "hide" ? Cutaway::Hide : cut == "fade" ? Cutaway::Fade : Cutaway::None;
  const std::string& side = p.choice("cutaway_side");
  s.cut_side = side == "above" ? CutSide::Above : side == "front" ? CutSide::Front : CutSide::Auto;
  s.cut_margin_m = p.real("cutaway_margin_m");
  s.cut_radius_m = p.real("cutaway_radius_m");
  s.fade_alpha = static_cast<float>(p.real("fade_alpha"));
  s.segment_rgb = rgb(p, "segment_rgb");
  s.head_rgb = rgb(p, "head_rgb");
  s.body_rgb = rgb(p, "body_rgb");
  s.alternate_segments = p.boolean("alternate_segments");
  s.robot_xray = p.boolean("robot_xray");
  s.xray_alpha = static_cast<float>(p.real("xray_alpha"));
  s.container = p.boolean("container");
  const std::string& fl = p.choice("floor");
  s.floor = fl == "on" ? FloorMode::On : fl == "off" ? FloorMode::Off : FloorMode::Auto;
  s.floor_z_m = p.real("floor_z_m");
  s.floor_grid_m = p.real("floor_grid_m");
  s.floor_rgb = rgb(p, "floor_rgb");
  s.background = rgb(p, "background_rgb");
  s.lighting = p.boolean("lighting");
  OverlaySpec& o = s.overlay;
  o.enabled = p.boolean("overlay");
  o.title = p.boolean("overlay_title");
  o.label = p.string("overlay_label");
  o.time = p.boolean("overlay_time");
  o.frequency = p.boolean("overlay_frequency");
  o.speed = p.boolean("overlay_speed");
  o.efficiency = p.boolean("overlay_efficiency");
  o.com_plot = p.boolean("overlay_com_plot");
  o.joint_plot = p.boolean("overlay_joint_plot");
  o.plot_window_s = p.real("plot_window_s");
  o.font_scale = p.real("overlay_font_scale");
}

}  // namespace scincus::render
