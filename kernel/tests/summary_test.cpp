// summary.json as JSON tools read it: keys in the order written, numbers as
// the shortest text that reads back exactly, non-finite values as null,
// strings escaped; and the number text shared by every writer.
#include <gtest/gtest.h>
#include <scincus/number_text.h>
#include <scincus/summary.h>

#include <cmath>
#include <cstdlib>

namespace {

TEST(Summary, WritesShortestRoundTripNumbersAndNullForNonFinite) {
  scincus::Summary s;
  s.set("status", std::string("ok"));
  s.set("wall_s", 1.155881836);
  s.set("mu_pp", 0.08);
  s.set("steps", 152500LL);
  s.set("eta_per_cycle", std::vector<double>{0.634, NAN, 1.0 / 3.0});
  s.set("note", std::string("a \"quoted\"\nline"));
  const std::string text = s.to_json();
  EXPECT_EQ(text,
            "{\n"
            "  \"status\": \"ok\",\n"
            "  \"wall_s\": 1.155881836,\n"
            "  \"mu_pp\": 0.08,\n"
            "  \"steps\": 152500,\n"
            "  \"eta_per_cycle\": [0.634,null,0.3333333333333333],\n"
            "  \"note\": \"a \\\"quoted\\\"\\nline\"\n"
            "}\n");
}

TEST(NumberText, ShortestTextReadsBackExactly) {
  for (double v : {0.08, 0.1 + 0.2, 1e-5, 2.5e10, -1.0 / 3.0, 6.02214076e23, 5e-324, 1.7976931348623157e308}) {
    const std::string text = scincus::shortest_number_text(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
  }
  EXPECT_EQ(scincus::shortest_number_text(0.08), "0.08");
  EXPECT_EQ(scincus::shortest_number_text(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(scincus::shortest_number_text(NAN), "nan");
  EXPECT_EQ(scincus::shortest_number_text(-INFINITY), "-inf");
}

}  // namespace
