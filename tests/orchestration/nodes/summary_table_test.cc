#include "orchestration/nodes/summary_table.h"

#include <gtest/gtest.h>
#include <sstream>

namespace tcap {
namespace {

SummaryTable Example() {
  return {{"frames", true, {{"frames", int64_t{12}}, {"recorded", true}, {"camera", "0"}}},
          {"fit", false, {{"fit_p50_ms", 3.25, 1}}},
          {"latency", true, {{"p50_ms", 0.1234}}}};
}

TEST(SummaryTable, JsonHoldsEveryFigureOfEveryLine) {
  const nlohmann::json json = SummaryJson(Example());
  EXPECT_EQ(json.size(), 5u);
  EXPECT_EQ(json["frames"], 12);
  EXPECT_EQ(json["recorded"], true);
  EXPECT_EQ(json["camera"], "0");
  EXPECT_DOUBLE_EQ(json["fit_p50_ms"].get<double>(), 3.25);  // a line not printed still counts
  EXPECT_DOUBLE_EQ(json["p50_ms"].get<double>(), 0.1234);    // full precision, not the printed one
}

TEST(SummaryTable, PrintsThePrintedLinesWithTheirDecimals) {
  std::ostringstream out;
  PrintSummary(Example(), "tcap-x", out);
  EXPECT_EQ(out.str(),
            "tcap-x: frames: frames 12, recorded yes, camera 0\n"
            "tcap-x: latency: p50_ms 0.123\n");
}

TEST(SummaryTable, RowsPrintUnderTheirKeysAndBecomeAJsonArray) {
  const SummaryRows rows = {{{"name", "left"}, {"received", int64_t{10}}},
                            {{"name", "right"}, {"received", int64_t{9}}}};
  std::ostringstream out;
  PrintSummaryRows(rows, out);
  EXPECT_EQ(out.str(),
            "name       received\n"
            "left             10\n"
            "right             9\n");
  const nlohmann::json json = SummaryRowsJson(rows);
  ASSERT_EQ(json.size(), 2u);
  EXPECT_EQ(json[1]["name"], "right");
  EXPECT_EQ(json[1]["received"], 9);
  std::ostringstream none;
  PrintSummaryRows({}, none);
  EXPECT_EQ(none.str(), "");
}

}  // namespace
}  // namespace tcap
