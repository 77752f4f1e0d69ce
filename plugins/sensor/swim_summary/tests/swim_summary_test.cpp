// The swim summary measures whole cycles after the start-up one. A duration
// of whole cycles is rounded to whole steps: a run that stops within half a
// step of a cycle's end has covered it (it once reported no cycle at 0.75 Hz
// with dt 2e-5 s, the reduced swim scenes' step); one that stops a step
// earlier has not.
#include <gtest/gtest.h>

#include "test_util.h"

namespace {

using scincus::test::json_number;
using scincus::test::read_text;

int measured_cycles(const std::string& duration_s) {
  const std::string dir = scincus::test::make_temp_dir("swim_summary");
  scincus::test::write_text(dir + "/s.yaml",
                            "world: {dt_s: 9.0e-3, duration_s: " + duration_s + ", gravity_m_s2: [0, 0, 0]}\n"
                            "robot: {type: segmented, segments: 5, motion: fixed_depth}\n"
                            "gait: {type: traveling_wave, frequency_hz: 0.75}\n"
                            "sensors: {swim_summary: {}}\n");
  auto r = scincus::test::run_scincus("run " + dir + "/s.yaml --quiet --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return static_cast<int>(json_number(read_text(dir + "/out/summary.json"), "measured_cycles"));
}

TEST(SwimSummary, RunEndingWithinHalfAStepOfACycleMeasuresIt) {
  // 2 cycles at 0.75 Hz = 2.6667 s = 296.3 steps of 9 ms: the run stops at 2.664 s.
  EXPECT_EQ(measured_cycles("2.6666666666666667"), 1);
}

TEST(SwimSummary, RunEndingAStepShortOfACycleDoesNotMeasureIt) {
  EXPECT_EQ(measured_cycles("2.655"), 0);  // stops 11.7 ms (1.3 steps) short
}

}  // namespace
