// `scincus rft-solve`: the quasi-static RFT swimmer from the command line.
//
//   scincus rft-solve --medium media/study_beads_rft.yaml [--segments N|smooth|5,7,15,smooth]
//                     [--A-over-lambda 0.2 | --amplitude-rad B] [--wavelengths 1] [--frequency-hz 0.5]
//                     [--length-m 0.48] [--width-m 0.028] [--no-end-caps] [--elements-per-segment 8]
//                     [--steps 32] [--cap-leading-share S | --no-cap-law] [--memory-m L [--memory-along]]
//                     [--json FILE] [--series FILE] [--bench]
//
// Prints one JSON object per body (a JSON list with several --segments) with
// the forward speed, wavelength, wave speed and wave efficiency, and the
// medium's force on each segment over the cycle; exit codes as
// `scincus`: 0 done, 2 bad input, 1 internal error.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <scincus/locomotion/wave_shape.h>
#include "medium.h"
#include "quasi_static.h"

namespace {

using namespace scincus;
using namespace scincus::rft;

// The smooth limit: a chain this fine is within 1e-4 of the continuum (eta
// changes by < 1e-4 from N = 120 to 480 for the study's gait).
constexpr int kSmoothSegments = 240;

const char* kUsage =
    "usage: scincus rft-solve --medium FILE [--segments N|smooth|N1,N2,...] [--A-over-lambda X | --amplitude-rad B]\n"
    "                         [--wavelengths XI] [--frequency-hz F] [--length-m L] [--width-m W] [--no-end-caps]\n"
    "                         [--elements-per-segment M] [--steps K] [--cap-leading-share S | --no-cap-law]\n"
    "                         [--memory-m L [--memory-along]] [--json FILE] [--series FILE] [--bench]\n"
    "Quasi-static RFT swimmer (in-plane law of the medium file): forward speed and wave efficiency.\n"
    "A medium with a `caps` law gives it to the head's and tail's free caps; --cap-leading-share S replaces\n"
    "the medium's split of the caps' axial force (JSON cap_leading_share -1: the medium's), --no-cap-law\n"
    "gives the caps the plane law. --memory-m L: the force across each segment relaxes toward the law's\n"
    "over L metres of its travel (the bed's memory; 0, the default: none), marched until the cycle repeats;\n"
    "--memory-along: the force along it too.\n";

struct Args {
  std::string medium;
  std::vector<int> segments{7};  // 0: smooth
  double A_over_lambda = 0.2;
  double amplitude_rad = 0.0;
  double wavelengths = 1.0;
  double frequency_hz = 0.5;
  double length_m = 0.48;
  double width_m = 0.028;
  bool end_caps = true;
  int elements = 8;
  int steps = 32;
  double cap_leading_share = -1.0;  // < 0: the medium's
  bool cap_law = true;
  double memory_m = 0.0;
  bool memory_along = false;
  std::string json, series;
  bool bench = false;
};

struct Bad : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double to_number(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x)) throw Bad(flag + ": not a number: '" + v + "'");
  return x;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    std::string k = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw Bad(k + " needs a value");
      return argv[++i];
    };
    if (k == "--medium") a.medium = value();
    else if (k == "--segments") {
      a.segments.clear();
      std::string list = value(), item;
      for (size_t p = 0; p <= list.size(); ++p) {
        if (p == list.size() || list[p] == ',') {
          if (item == "smooth") a.segments.push_back(0);
          else {
            double n = to_number(k, item);
            if (n < 1 || n != std::floor(n)) throw Bad("--segments: a positive integer or 'smooth', got '" + item + "'");
            a.segments.push_back(static_cast<int>(n));
          }
          item.clear();
        } else {
          item += list[p];
        }
      }
    } else if (k == "--A-over-lambda") a.A_over_lambda = to_number(k, value());
    else if (k == "--amplitude-rad") a.amplitude_rad = to_number(k, value());
    else if (k == "--wavelengths") a.wavelengths = to_number(k, value());
    else if (k == "--frequency-hz") a.frequency_hz = to_number(k, value());
    else if (k == "--length-m") a.length_m = to_number(k, value());
    else if (k == "--width-m") a.width_m = to_number(k, value());
    else if (k == "--no-end-caps") a.end_caps = false;
    else if (k == "--elements-per-segment") a.elements = static_cast<int>(to_number(k, value()));
    else if (k == "--steps") a.steps = static_cast<int>(to_number(k, value()));
    else if (k == "--cap-leading-share") {
      a.cap_leading_share = to_number(k, value());
      if (!(a.cap_leading_share >= 0 && a.cap_leading_share <= 1)) throw Bad("--cap-leading-share must be in [0, 1]");
    } else if (k == "--no-cap-law") a.cap_law = false;
    else if (k == "--memory-m") {
      a.memory_m = to_number(k, value());
      if (!(a.memory_m >= 0)) throw Bad("--memory-m must be zero (no memory) or a positive travel in metres");
    } else if (k == "--memory-along") a.memory_along = true;
    else if (k == "--json") a.json = value();
    else if (k == "--series") a.series = value();
    else if (k == "--bench") a.bench = true;
    else if (k == "-h" || k == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else throw Bad("unknown argument '" + k + "'");
  }
  if (a.medium.empty()) throw Bad("--medium FILE is required");
  if (a.memory_along && !(a.memory_m > 0)) throw Bad("--memory-along needs --memory-m L > 0");
  if (!(a.frequency_hz > 0)) throw Bad("--frequency-hz must be positive");
  if (!(a.length_m > 0) || !(a.width_m >= 0)) throw Bad("--length-m must be positive and --width-m >= 0");
  if (!(a.wavelengths > 0)) throw Bad("--wavelengths must be positive");
  if (a.elements < 1 || a.steps < 4) throw Bad("--elements-per-segment >= 1 and --steps >= 4");
  if (a.amplitude_rad <= 0 && !(a.A_over_lambda > 0 && a.A_over_lambda < 1))
    throw Bad("--A-over-lambda must be in (0, 1) (or give --amplitude-rad)");
  return a;
}

struct Case {
  int segments = 7;
  bool smooth = false;
  double beta0 = 0.0;
  QsResult result;
  double wall_s = 0.0;
};

std::string json_of(const Case& c, const Args& a, const Medium& m) {
  char buf[2048];
  const QsResult& r = c.result;
  std::snprintf(buf, sizeof buf,
                "{\"medium\": \"%s\", \"segments\": %d, \"smooth\": %s, \"length_m\": %.9g, \"width_m\": %.9g, "
                "\"end_caps\": %s, \"frequency_hz\": %.9g, \"wavelengths\": %.9g, \"A_over_lambda_target\": %.9g, "
                "\"amplitude_rad\": %.9g, \"A_over_lambda\": %.9g, \"forward_speed_m_s\": %.9g, "
                "\"lateral_speed_m_s\": %.3g, \"rotation_per_cycle_rad\": %.3g, \"wavelength_m\": %.9g, "
                "\"wave_speed_m_s\": %.9g, \"wave_efficiency\": %.9g, \"body_lengths_per_cycle\": %.9g, "
                "\"max_relative_force\": %.3g, \"max_relative_torque\": %.3g, \"converged\": %s, "
                "\"cap_law\": %s, \"cap_leading_share\": %.6g, \"memory_m\": %.6g, \"memory_along\": %s, \"cycles\": %d, "
                "\"solves\": %d, \"wall_s\": %.6g}",
                m.path.c_str(), c.segments, c.smooth ? "true" : "false", a.length_m, a.width_m,
                a.end_caps ? "true" : "false", a.frequency_hz, a.wavelengths,
                a.amplitude_rad > 0 ? 0.0 : a.A_over_lambda, c.beta0, r.A_over_lambda, r.forward_speed_m_s,
                r.lateral_speed_m_s, r.rotation_per_cycle_rad, r.wavelength_m, r.wave_speed_m_s, r.wave_efficiency,
                r.body_lengths_per_cycle, r.max_relative_force, r.max_relative_torque,
                r.converged ? "true" : "false", m.has_caps ? "true" : "false", a.cap_leading_share,
                a.memory_m, a.memory_along ? "true" : "false", r.cycles, r.solves, c.wall_s);
  // The per-segment forces (as sensor/segment_forces reports a DEM swim's),
  // appended: a smooth body has hundreds.
  std::string out(buf);
  out.pop_back();
  auto list = [&](const char* key, const std::vector<double>& v) {
    out += std::string(", \"") + key + "\": [";
    for (size_t i = 0; i < v.size(); ++i) {
      char num[32];
      std::snprintf(num, sizeof num, "%s%.6g", i ? ", " : "", v[i]);
      out += num;
    }
    out += "]";
  };
  list("segment_force_along_N", r.segment_force_along_N);
  list("segment_force_across_abs_N", r.segment_force_across_abs_N);
  return out + "}";
}

QuasiStaticSwimmer make(const Args& a, const Medium& m, int n, double beta0) {
  ChainBody body;
  body.segments = n;
  body.length_m = a.length_m;
  body.width_m = a.width_m;
  body.end_caps = a.end_caps;
  body.elements_per_segment = n >= 48 ? std::max(1, a.elements / 4) : a.elements;
  WaveGait g;
  g.amplitude_rad = beta0;
  g.wavelengths = a.wavelengths;
  g.frequency_hz = a.frequency_hz;
  QsOptions o;
  o.steps_per_cycle = a.steps;
  o.memory_m = a.memory_m;
  o.memory_along = a.memory_along;
  return QuasiStaticSwimmer(body, g, m.plane, o, m.has_caps ? m.caps : CapLaw{});
}

void bench(const Args& a, const Medium& m) {
  const int n = a.segments.empty() || a.segments[0] == 0 ? 7 : a.segments[0];
  const double beta0 = calibrate_amplitude_rad(0.2, n, 1.0);
  // One prediction: the median of 21 solves.
  std::vector<double> times;
  double eta = 0;
  for (int k = 0; k < 21; ++k) {
    auto t0 = std::chrono::steady_clock::now();
    eta = make(a, m, n, beta0).solve_cycle().wave_efficiency;
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(times.begin(), times.end());
  std::printf("bench: one quasi-static prediction (N = %d, %d elements/segment, %d steps): %.2f ms (median of 21), "
              "eta = %.4f; target <= 10 ms\n",
              n, a.elements, a.steps, times[10] * 1e3, eta);
  // 1000 gaits: amplitudes x wavelengths on the body, given beta0 (the
  // calibration is a separate, cacheable step), on 2 threads.
  const int count = 1000;
  std::vector<double> out(count);
  omp_set_num_threads(2);
  auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i < count; ++i) {
    Args b = a;
    b.wavelengths = 0.5 + 1.5 * (i % 25) / 24.0;
    const double amp = 0.2 + 1.0 * (i / 25) / 39.0;
    out[i] = make(b, m, n, amp).solve_cycle().wave_efficiency;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double lo = 1e9, hi = -1e9;
  for (double e : out) {
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  std::printf("bench: sweep of %d gaits (beta0 0.2..1.2 rad x xi 0.5..2) on 2 threads: %.2f s (eta %.3f..%.3f); "
              "target <= 10 s\n",
              count, wall, lo, hi);
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  Medium medium;
  try {
    a = parse(argc, argv);
    medium = load_medium(a.medium);
    if (!medium.has_plane) throw Bad(a.medium + ": the medium has no `plane` law");
    if (!a.cap_law) medium.has_caps = false;
    if (a.cap_leading_share >= 0) {
      if (!medium.has_caps) throw Bad("--cap-leading-share: the medium " + a.medium + " has no `caps` law");
      medium.caps.split_axial(a.cap_leading_share);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scincus rft-solve: %s\n%s", e.what(), kUsage);
    return 2;
  }
  try {
    if (a.bench) {
      bench(a, medium);
      return 0;
    }
    std::vector<Case> cases;
    for (int n : a.segments) {
      Case c;
      c.smooth = n == 0;
      c.segments = c.smooth ? kSmoothSegments : n;
      try {
        c.beta0 = a.amplitude_rad > 0 ? a.amplitude_rad
                                      : calibrate_amplitude_rad(a.A_over_lambda, c.segments, a.wavelengths);
      } catch (const std::domain_error& e) {
        std::fprintf(stderr, "scincus rft-solve: %s\n", e.what());
        return 2;
      }
      auto t0 = std::chrono::steady_clock::now();
      c.result = make(a, medium, c.segments, c.beta0).solve_cycle();
      c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      cases.push_back(std::move(c));
    }
    std::string text;
    if (cases.size() == 1) {
      text = json_of(cases[0], a, medium) + "\n";
    } else {
      text = "[\n";
      for (size_t i = 0; i < cases.size(); ++i) text += "  " + json_of(cases[i], a, medium) + (i + 1 < cases.size() ? ",\n" : "\n");
      text += "]\n";
    }
    std::fputs(text.c_str(), stdout);
    if (!a.json.empty()) {
      FILE* f = std::fopen(a.json.c_str(), "w");
      if (!f) {
        std::fprintf(stderr, "scincus rft-solve: cannot write %s\n", a.json.c_str());
        return 2;
      }
      std::fputs(text.c_str(), f);
      std::fclose(f);
    }
    if (!a.series.empty()) {
      FILE* f = std::fopen(a.series.c_str(), "w");
      if (!f) {
        std::fprintf(stderr, "scincus rft-solve: cannot write %s\n", a.series.c_str());
        return 2;
      }
      std::fprintf(f, "segments,t_s,vx_body_m_s,vy_body_m_s,omega_rad_s,net_force_N,net_torque_N_m,drag_scale_N,iterations\n");
      for (const Case& c : cases)
        for (const QsInstant& q : c.result.instants)
          std::fprintf(f, "%d,%.9g,%.9g,%.9g,%.9g,%.3g,%.3g,%.6g,%d\n", c.segments, q.t_s, q.velocity_m_s.x(),
                       q.velocity_m_s.y(), q.angular_velocity_rad_s, q.net_force_N, q.net_torque_N_m, q.drag_scale_N,
                       q.iterations);
      std::fclose(f);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scincus rft-solve: %s\n", e.what());
    return 1;
  }
  return 0;
}
